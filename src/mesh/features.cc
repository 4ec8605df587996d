#include "mesh/features.h"

#include <algorithm>
#include <cmath>

namespace ipvf {
namespace {

Eigen::Vector3d Point(const TriMesh& mesh, int v) {
  const auto& p = mesh.point(mesh.vertex_handle(v));
  return {p[0], p[1], p[2]};
}

}  // namespace

Features DetectFeatures(const TriMesh& mesh, const MeshGeometry& geometry,
                        const FeatureOptions& options) {
  Features out;
  out.window = options.window;
  const int ne = static_cast<int>(mesh.n_edges()), nv = static_cast<int>(mesh.n_vertices());
  out.feature_edge.assign(ne, false);
  // 0: no feature, 1: sharp, 2: boundary.
  std::vector<int> kind(ne, 0);
  const double cos_sharp = std::cos(options.sharp_angle_deg * M_PI / 180.0);
  for (const auto& eh : mesh.edges()) {
    if (eh.is_boundary()) {
      if (options.boundary) kind[eh.idx()] = 2, ++out.boundary_edges;
      continue;
    }
    if (!(options.sharp_angle_deg > 0.0)) continue;
    const int f = eh.h0().face().idx(), g = eh.h1().face().idx();
    if (geometry.face_n[f].dot(geometry.face_n[g]) < cos_sharp)
      kind[eh.idx()] = 1, ++out.sharp_edges;
  }
  // Corners and chains from the edges in `kind`; run twice when short sharp chains are
  // ignored: their edges are removed and the rest walked again, so that an ignored chain does
  // not end (split) the chains it touches.
  std::vector<int> ignored;
  auto walk = [&]() {
    // Per vertex, its feature edges; a vertex ends chains (a corner) unless exactly two of the
    // same kind meet there and the curve turns by less than the corner angle.
    std::vector<std::vector<int>> at(nv);
    for (int e = 0; e < ne; ++e)
      if (kind[e] != 0) {
        const auto eh = mesh.edge_handle(e);
        at[mesh.from_vertex_handle(mesh.halfedge_handle(eh, 0)).idx()].push_back(e);
        at[mesh.to_vertex_handle(mesh.halfedge_handle(eh, 0)).idx()].push_back(e);
      }
    auto other_end = [&](int e, int v) {
      const auto h = mesh.halfedge_handle(mesh.edge_handle(e), 0);
      const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
      return a == v ? b : a;
    };
    const double cos_corner = std::cos(options.corner_angle_deg * M_PI / 180.0);
    std::vector<bool> corner(nv, false);
    // Per vertex where two feature edges of one kind meet: the cosine of the angle between the
    // two ways the curve leaves it (-1 straight on), measured at the window's scale (the points
    // at arclength `window` along each side, or the next vertex when that is farther), and the
    // vertices closer than `window` along the curve.
    std::vector<double> straight(nv, 1.0);
    std::vector<std::vector<int>> near(nv);
    for (int v = 0; v < nv; ++v) {
      if (at[v].empty()) continue;
      if (at[v].size() != 2 || kind[at[v][0]] != kind[at[v][1]]) {
        corner[v] = true;
        continue;
      }
      const Eigen::Vector3d p = Point(mesh, v);
      auto ahead = [&](int e) {
        int u = v;
        double walked = 0.0;
        Eigen::Vector3d q = p;
        for (int guard = 0; guard < ne; ++guard) {
          const int w = other_end(e, u);
          q = Point(mesh, w);
          walked += (q - Point(mesh, u)).norm();
          if (w == v) break;
          if (walked < options.window) near[v].push_back(w);
          if (walked >= options.window || at[w].size() != 2 || kind[at[w][0]] != kind[at[w][1]])
            break;
          e = at[w][0] == e ? at[w][1] : at[w][0];
          u = w;
        }
        return q;
      };
      const Eigen::Vector3d a = (ahead(at[v][0]) - p).normalized();
      const Eigen::Vector3d b = (ahead(at[v][1]) - p).normalized();
      straight[v] = a.dot(b);
      corner[v] = -straight[v] < cos_corner;
    }
    // With a window, the vertices near a corner see its turn too: only the sharpest turn within
    // the window is a corner (the first vertex id on a tie), and none next to a junction.
    if (options.window > 0.0) {
      std::vector<bool> kept = corner;
      for (int v = 0; v < nv; ++v) {
        if (!corner[v] || at[v].size() != 2 || kind[at[v][0]] != kind[at[v][1]]) continue;
        for (int w : near[v]) {
          const bool junction = at[w].size() != 2 || kind[at[w][0]] != kind[at[w][1]];
          if (junction || straight[w] > straight[v] || (straight[w] == straight[v] && w < v))
            kept[v] = false;
        }
      }
      corner = kept;
    }
    // Walk the chains.
    std::vector<bool> walked(ne, false);
    for (int e0 = 0; e0 < ne; ++e0) {
      if (kind[e0] == 0 || walked[e0]) continue;
      const auto h = mesh.halfedge_handle(mesh.edge_handle(e0), 0);
      // Go backwards from e0's start to the chain's first vertex, then forwards along it.
      int v = mesh.from_vertex_handle(h).idx(), e = e0;
      for (int guard = 0; guard < ne && !corner[v]; ++guard) {
        const int next = at[v][0] == e ? at[v][1] : at[v][0];
        if (next == e0) break;  // a closed loop: start anywhere
        e = next;
        v = other_end(e, v);
      }
      FeatureChain chain;
      chain.boundary = kind[e0] == 2;
      // v is the first vertex and e the first edge (or v a vertex of a closed loop and e its edge).
      const int start = v;
      chain.vertices.push_back(v);
      for (int guard = 0; guard <= ne; ++guard) {
        walked[e] = true;
        chain.edges.push_back(e);
        v = other_end(e, v);
        chain.vertices.push_back(v);
        if (corner[v]) break;
        if (v == start) {
          chain.closed = true;
          break;
        }
        e = at[v][0] == e ? at[v][1] : at[v][0];
        if (walked[e]) break;
      }
      if (!chain.boundary && static_cast<int>(chain.edges.size()) < options.min_chain_edges) {
        ++out.ignored_chains;
        out.ignored_edges += static_cast<int>(chain.edges.size());
        ignored.insert(ignored.end(), chain.edges.begin(), chain.edges.end());
        continue;
      }
      for (int ce : chain.edges) {
        out.feature_edge[ce] = true;
        out.length += mesh.calc_edge_length(mesh.edge_handle(ce));
      }
      out.chains.push_back(std::move(chain));
    }
    for (int v = 0; v < nv; ++v) {
      if (!corner[v]) continue;
      bool kept = false;
      for (int e : at[v]) kept |= out.feature_edge[e];
      out.corners += kept;
    }
  };
  walk();
  if (!ignored.empty()) {
    for (int e : ignored) kind[e] = 0;
    const int ignored_chains = out.ignored_chains, ignored_edges = out.ignored_edges;
    out.feature_edge.assign(ne, false);
    out.chains.clear();
    out.corners = 0;
    out.length = 0.0;
    ignored.clear();
    walk();  // merged chains are only longer: none is ignored now
    out.ignored_chains = ignored_chains;
    out.ignored_edges = ignored_edges;
  }
  return out;
}

}  // namespace ipvf
