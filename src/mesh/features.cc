#include "mesh/features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ipvf {
namespace {

Eigen::Vector3d Point(const TriMesh& mesh, int v) {
  const auto& p = mesh.point(mesh.vertex_handle(v));
  return {p[0], p[1], p[2]};
}

// DetectFeatures in steps: classify the edges, then (Walk) the vertices where feature curves
// meet or turn (corners), and the chains between them.
class FeatureDetector {
 public:
  FeatureDetector(const TriMesh& mesh, const MeshGeometry& geometry, const FeatureOptions& options)
      : mesh_(mesh),
        geometry_(geometry),
        options_(options),
        ne_(static_cast<int>(mesh.n_edges())),
        nv_(static_cast<int>(mesh.n_vertices())) {}

  Features Run() {
    out_.window = options_.window;
    out_.feature_edge.assign(ne_, false);
    ClassifyEdges();
    // Run twice when short sharp chains are ignored: their edges are removed and the rest
    // walked again, so that an ignored chain does not end (split) the chains it touches.
    Walk();
    if (!ignored_.empty()) {
      for (int e : ignored_) kind_[e] = 0;
      const int ignored_chains = out_.ignored_chains, ignored_edges = out_.ignored_edges;
      out_.feature_edge.assign(ne_, false);
      out_.chains.clear();
      out_.corners = 0;
      out_.length = 0.0;
      ignored_.clear();
      Walk();  // merged chains are only longer: none is ignored now
      out_.ignored_chains = ignored_chains;
      out_.ignored_edges = ignored_edges;
    }
    return out_;
  }

 private:
  // kind_ per edge: 0 no feature, 1 sharp (dihedral angle above the threshold), 2 boundary.
  void ClassifyEdges() {
    kind_.assign(ne_, 0);
    const double cos_sharp = std::cos(options_.sharp_angle_deg * M_PI / 180.0);
    for (const auto& eh : mesh_.edges()) {
      if (eh.is_boundary()) {
        if (options_.boundary) kind_[eh.idx()] = 2, ++out_.boundary_edges;
        continue;
      }
      if (!options_.given_sharp.empty()) {
        if (options_.given_sharp[eh.idx()]) kind_[eh.idx()] = 1, ++out_.sharp_edges;
        continue;
      }
      if (!(options_.sharp_angle_deg > 0.0)) continue;
      const int f = eh.h0().face().idx(), g = eh.h1().face().idx();
      if (geometry_.face_n[f].dot(geometry_.face_n[g]) < cos_sharp)
        kind_[eh.idx()] = 1, ++out_.sharp_edges;
    }
  }

  void Walk() {
    IncidentEdges();
    FindCorners();
    if (options_.window > 0.0) KeepSharpestCorners();
    WalkChains();
    for (int v = 0; v < nv_; ++v) {
      if (!corner_[v]) continue;
      bool kept = false;
      for (int e : at_[v]) kept |= out_.feature_edge[e];
      out_.corners += kept;
    }
  }

  // Per vertex, its feature edges.
  void IncidentEdges() {
    at_.assign(nv_, {});
    for (int e = 0; e < ne_; ++e)
      if (kind_[e] != 0) {
        const auto eh = mesh_.edge_handle(e);
        at_[mesh_.from_vertex_handle(mesh_.halfedge_handle(eh, 0)).idx()].push_back(e);
        at_[mesh_.to_vertex_handle(mesh_.halfedge_handle(eh, 0)).idx()].push_back(e);
      }
  }

  int OtherEnd(int e, int v) const {
    const auto h = mesh_.halfedge_handle(mesh_.edge_handle(e), 0);
    const int a = mesh_.from_vertex_handle(h).idx(), b = mesh_.to_vertex_handle(h).idx();
    return a == v ? b : a;
  }
  // Exactly two feature edges of the same kind meet at v (a curve passes through it).
  bool OnOneCurve(int v) const {
    return at_[v].size() == 2 && kind_[at_[v][0]] == kind_[at_[v][1]];
  }

  // The point where the curve leaving v along e is at arclength `window` (or the next vertex
  // when that is farther); the vertices passed closer than `window` go into near_[v].
  Eigen::Vector3d Ahead(int v, int e) {
    const Eigen::Vector3d p = Point(mesh_, v);
    int u = v;
    double walked = 0.0;
    Eigen::Vector3d q = p;
    for (int guard = 0; guard < ne_; ++guard) {
      const int w = OtherEnd(e, u);
      q = Point(mesh_, w);
      walked += (q - Point(mesh_, u)).norm();
      if (w == v) break;
      if (walked < options_.window) near_[v].push_back(w);
      if (walked >= options_.window || !OnOneCurve(w)) break;
      e = at_[w][0] == e ? at_[w][1] : at_[w][0];
      u = w;
    }
    return q;
  }

  // A vertex ends chains (a corner) unless exactly two of the same kind meet there and the
  // curve turns by less than the corner angle. straight_[v]: the cosine of the angle between
  // the two ways the curve leaves v (-1 straight on), measured at the window's scale.
  void FindCorners() {
    const double cos_corner = std::cos(options_.corner_angle_deg * M_PI / 180.0);
    corner_.assign(nv_, false);
    straight_.assign(nv_, 1.0);
    near_.assign(nv_, {});
    for (int v = 0; v < nv_; ++v) {
      if (at_[v].empty()) continue;
      if (!OnOneCurve(v)) {
        corner_[v] = true;
        continue;
      }
      const Eigen::Vector3d p = Point(mesh_, v);
      const Eigen::Vector3d a = (Ahead(v, at_[v][0]) - p).normalized();
      const Eigen::Vector3d b = (Ahead(v, at_[v][1]) - p).normalized();
      straight_[v] = a.dot(b);
      corner_[v] = -straight_[v] < cos_corner;
    }
  }

  // With a window, the vertices near a corner see its turn too: only the sharpest turn within
  // the window is a corner (the first vertex id on a tie), and none next to a junction.
  void KeepSharpestCorners() {
    std::vector<bool> kept = corner_;
    for (int v = 0; v < nv_; ++v) {
      if (!corner_[v] || !OnOneCurve(v)) continue;
      for (int w : near_[v]) {
        const bool junction = !OnOneCurve(w);
        if (junction || straight_[w] > straight_[v] || (straight_[w] == straight_[v] && w < v))
          kept[v] = false;
      }
    }
    corner_ = kept;
  }

  // The chains from corner to corner (or closed loops); short sharp ones are ignored.
  void WalkChains() {
    std::vector<bool> walked(ne_, false);
    for (int e0 = 0; e0 < ne_; ++e0) {
      if (kind_[e0] == 0 || walked[e0]) continue;
      const auto h = mesh_.halfedge_handle(mesh_.edge_handle(e0), 0);
      // Go backwards from e0's start to the chain's first vertex, then forwards along it.
      int v = mesh_.from_vertex_handle(h).idx(), e = e0;
      for (int guard = 0; guard < ne_ && !corner_[v]; ++guard) {
        const int next = at_[v][0] == e ? at_[v][1] : at_[v][0];
        if (next == e0) break;  // a closed loop: start anywhere
        e = next;
        v = OtherEnd(e, v);
      }
      FeatureChain chain;
      chain.boundary = kind_[e0] == 2;
      // v is the first vertex and e the first edge (or v a vertex of a closed loop and e its edge).
      const int start = v;
      chain.vertices.push_back(v);
      for (int guard = 0; guard <= ne_; ++guard) {
        walked[e] = true;
        chain.edges.push_back(e);
        v = OtherEnd(e, v);
        chain.vertices.push_back(v);
        if (corner_[v]) break;
        if (v == start) {
          chain.closed = true;
          break;
        }
        e = at_[v][0] == e ? at_[v][1] : at_[v][0];
        if (walked[e]) break;
      }
      if (!chain.boundary && static_cast<int>(chain.edges.size()) < options_.min_chain_edges) {
        ++out_.ignored_chains;
        out_.ignored_edges += static_cast<int>(chain.edges.size());
        ignored_.insert(ignored_.end(), chain.edges.begin(), chain.edges.end());
        continue;
      }
      for (int ce : chain.edges) {
        out_.feature_edge[ce] = true;
        out_.length += mesh_.calc_edge_length(mesh_.edge_handle(ce));
      }
      out_.chains.push_back(std::move(chain));
    }
  }

  const TriMesh& mesh_;
  const MeshGeometry& geometry_;
  const FeatureOptions& options_;
  const int ne_, nv_;
  Features out_;
  std::vector<int> kind_;
  std::vector<std::vector<int>> at_;
  std::vector<bool> corner_;
  std::vector<double> straight_;
  std::vector<std::vector<int>> near_;
  std::vector<int> ignored_;  // edges of ignored chains
};

}  // namespace

Features DetectFeatures(const TriMesh& mesh, const MeshGeometry& geometry,
                        const FeatureOptions& options) {
  return FeatureDetector(mesh, geometry, options).Run();
}

std::vector<std::string> FeatureWarnings(const Features& features, const FeatureOptions& options) {
  std::vector<std::string> warnings;
  if (options.sharp_angle_deg <= 0.0) return warnings;
  char angle[32];
  std::snprintf(angle, sizeof angle, "%g", options.sharp_angle_deg);
  const std::string flag = std::string("--align_sharp_edges=") + angle;
  if (features.sharp_edges == 0) {
    warnings.push_back(flag + ": no edge has a dihedral angle above " + angle +
                       " degrees; there is no sharp edge to follow");
  } else if (4 * features.ignored_edges > features.sharp_edges) {
    const int percent =
        static_cast<int>(std::lround(100.0 * features.ignored_edges / features.sharp_edges));
    warnings.push_back(flag + ": " + std::to_string(features.ignored_edges) + " of the " +
                       std::to_string(features.sharp_edges) + " sharp edges (" +
                       std::to_string(percent) + "%) are in chains shorter than " +
                       std::to_string(options.min_chain_edges) +
                       " edges and are ignored: this looks like a tessellated smooth surface "
                       "(rounded edges), not creases; a larger angle, or none, may give better "
                       "quads");
  }
  return warnings;
}

std::vector<double> BoundaryLoopLengths(const TriMesh& mesh) {
  std::vector<bool> seen(mesh.n_halfedges(), false);
  std::vector<double> lengths;
  for (const auto& start : mesh.halfedges()) {
    if (!start.is_boundary() || seen[start.idx()]) continue;
    double length = 0.0;
    auto h = start;
    // A boundary halfedge's next is the next boundary halfedge along the same loop; a
    // non-manifold vertex can send the walk around another loop first, so it is bounded.
    for (size_t steps = 0; !seen[h.idx()] && steps < mesh.n_halfedges(); ++steps) {
      seen[h.idx()] = true;
      length += mesh.calc_edge_length(h.edge());
      h = h.next();
    }
    lengths.push_back(length);
  }
  return lengths;
}

std::string SmallHoleWarning(const TriMesh& mesh, double quad_edge) {
  if (!(quad_edge > 0.0)) return "";
  const std::vector<double> loops = BoundaryLoopLengths(mesh);
  int small = 0;
  double shortest = INFINITY;
  for (double length : loops)
    if (length < 4.0 * quad_edge) ++small, shortest = std::min(shortest, length);
  if (small == 0) return "";
  char line[320];
  std::snprintf(line, sizeof line,
                "%d of the %zu boundary loops are shorter than 4 quad edges (a quad edge is "
                "%.3g; the shortest loop is %.2f quad edges around): holes smaller than a quad, "
                "which no quad edge can follow; the quads there may be polygons or folded "
                "(report.json quads.defects)",
                small, loops.size(), quad_edge, shortest / quad_edge);
  return line;
}

}  // namespace ipvf
