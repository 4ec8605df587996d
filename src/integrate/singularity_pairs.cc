#include "integrate/singularity_pairs.h"

#include <glog/logging.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <tuple>
#include <utility>

#include "integrate/matchings.h"
#include "mesh/edge_paths.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

// The angle of a frame as a cross: alpha's for a cross (beta = i alpha); in general the
// direction halfway between alpha and beta turned back by an eighth of a turn.
double CrossAngle(const FrameField& field, int f) {
  const Complex a = field.alpha(f), b = field.beta(f);
  const Complex half =
      std::sqrt((b / std::abs(b)) * std::conj(a / std::abs(a)));  // sqrt of the turn a -> b
  return std::arg(a) + std::arg(half) - 0.25 * M_PI;
}

// Re-solves the frames of the region's free faces through their angles, each frame turned as a
// whole (its shape kept), with the other faces as boundary values (the period-jump formulation
// of Bommes et al. 2009):
//   min sum over interior edges touching the region of
//       (phi_g - phi_f - arg t_fg - (pi / 2) (k_fg + jump_e))^2,
// k_fg the field's own matching (the nearest quarter turn) and jump_e = +-1 on the mesh edges of
// the path from one singularity to the other, 0 elsewhere: the jumps along a path move one
// quarter turn of index from one end to the other, so the pair's indices become 0 when the
// sign is right (both are tried). The angle is real-valued: the solved field has no other
// singularity where its edge differences stay below an eighth of a turn.
bool SolveRegionAngles(const MeshGeometry& geometry, const std::vector<int>& unknown_of_face,
                       int num_unknowns, const std::vector<int>& jump_of_edge, FrameField* field) {
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(num_unknowns);
  std::vector<double> phi(field->num_faces());
  for (int f = 0; f < field->num_faces(); ++f) phi[f] = CrossAngle(*field, f);
  for (const InteriorEdge& e : geometry.interior_edges) {
    const int uf = unknown_of_face[e.f], ug = unknown_of_face[e.g];
    if (uf < 0 && ug < 0) continue;
    const double theta = std::arg(e.constants.t_fg);
    const double k = std::round((phi[e.g] - phi[e.f] - theta) / (0.5 * M_PI));
    const double target = theta + 0.5 * M_PI * (k + jump_of_edge[e.edge_index]);
    // residual phi_g - phi_f - target
    if (uf >= 0) triplets.emplace_back(uf, uf, 1.0);
    if (ug >= 0) triplets.emplace_back(ug, ug, 1.0);
    if (uf >= 0 && ug >= 0) {
      triplets.emplace_back(uf, ug, -1.0);
      triplets.emplace_back(ug, uf, -1.0);
      rhs[uf] -= target;
      rhs[ug] += target;
    } else if (uf >= 0) {
      rhs[uf] += phi[e.g] - target;
    } else {
      rhs[ug] += phi[e.f] + target;
    }
  }
  Eigen::SparseMatrix<double> N(num_unknowns, num_unknowns);
  N.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(N);
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::VectorXd x = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !x.allFinite()) return false;
  for (int f = 0; f < field->num_faces(); ++f) {
    const int u = unknown_of_face[f];
    if (u < 0) continue;
    const Complex turn = std::polar(1.0, x[u] - phi[f]);
    field->set(f, turn * field->alpha(f), turn * field->beta(f));
  }
  return true;
}

// The faces a region re-solve may change: those with every vertex in the region, plus the
// one-rings of `members`, less the fixed ones and those around a `kept` vertex (a singularity
// the re-solve must leave as it is: its index is that of its one-ring's frames). Returns the
// number of unknowns.
int RegionUnknowns(const TriMesh& mesh, const std::vector<bool>& in_region,
                   const std::vector<bool>& member, const std::vector<bool>& kept,
                   const std::vector<bool>& fixed, std::vector<int>* unknown_of_face) {
  unknown_of_face->assign(mesh.n_faces(), -1);
  int unknowns = 0;
  for (const auto& fh : mesh.faces()) {
    bool inside = true, ring = false, keep = false;
    for (const auto& vh : fh.vertices()) {
      inside &= in_region[vh.idx()];
      ring |= member[vh.idx()];
      keep |= kept[vh.idx()];
    }
    if (!(inside || ring) || keep || fixed[fh.idx()]) continue;
    (*unknown_of_face)[fh.idx()] = unknowns++;
  }
  return unknowns;
}

// One cluster of singularities (connected by edge paths shorter than the distance) whose
// indices sum to `sum` in {-1, 0, +1}: its index is moved to the root along the shortest-path
// tree from the root (jump_e = the index carried over e, signed by e's direction), and the
// region within `margin` of the tree's paths re-solved. Kept when the region then holds no
// singularity (sum 0) or one of index `sum` besides the kept ones, and the mesh has that many
// fewer singularities (members - 1, or members when sum is 0).
bool CancelCluster(const TriMesh& mesh, const MeshGeometry& geometry,
                   const std::vector<bool>& fixed, const std::vector<int>& members, int root,
                   int sum, double reach, double margin, const std::vector<int>& index,
                   Singularities* s, FrameField* field) {
  const int nv = static_cast<int>(mesh.n_vertices());
  std::vector<double> dist(nv, INFINITY);
  std::vector<int> touched, parent_edge(nv, -1);
  EdgePathDistances(mesh, {root}, reach, &dist, &touched, &parent_edge);
  std::vector<bool> member(nv, false), on_path(nv, false);
  std::vector<int> jump(mesh.n_edges(), 0), path_vertices = {root};
  on_path[root] = member[root] = true;
  for (int m : members) {
    member[m] = true;
    if (m == root) continue;
    if (!std::isfinite(dist[m])) return false;
    // From m back to the root, carrying m's index: -index on an edge walked along its h0 (in
    // SolveRegionAngles' convention; the opposite sign moves the index away from the root).
    for (int v = m; v != root;) {
      if (!on_path[v]) path_vertices.push_back(v);
      on_path[v] = true;
      const auto eh = mesh.edge_handle(parent_edge[v]);
      const auto h0 = mesh.halfedge_handle(eh, 0);
      const int next = mesh.from_vertex_handle(h0).idx() == v ? mesh.to_vertex_handle(h0).idx()
                                                              : mesh.from_vertex_handle(h0).idx();
      jump[eh.idx()] += mesh.from_vertex_handle(h0).idx() == v ? -index[m] : index[m];
      v = next;
    }
  }
  std::vector<double> near(nv, INFINITY);
  std::vector<int> region;
  EdgePathDistances(mesh, path_vertices, margin, &near, &region);
  // Other singularities near the paths keep their one-rings' frames.
  std::vector<bool> in_region(nv, false), kept(nv, false);
  for (int v : region) {
    in_region[v] = true;
    kept[v] = !member[v] && index[v] != 0;
  }
  std::vector<int> unknown_of_face;
  const int unknowns = RegionUnknowns(mesh, in_region, member, kept, fixed, &unknown_of_face);
  if (unknowns == 0) return false;
  const FrameField saved = *field;
  if (SolveRegionAngles(geometry, unknown_of_face, unknowns, jump, field)) {
    const Singularities after =
        ComputeSingularities(mesh, geometry, *field, ComputeMatchings(mesh, geometry, *field));
    int left = 0;  // singularities in the region other than the kept ones
    bool as_asked = true;
    for (size_t k = 0; k < after.vertex.size(); ++k) {
      const int v = after.vertex[k];
      if ((in_region[v] || member[v]) && !(kept[v] && after.index[k] == index[v])) {
        ++left;
        as_asked &= after.index[k] == sum;
      }
    }
    if (as_asked && left == (sum != 0 ? 1 : 0) &&
        after.vertex.size() + members.size() == s->vertex.size() + left) {
      *s = after;
      return true;
    }
  }
  *field = saved;
  return false;
}

// The clusters: singularities joined when an edge path shorter than `distance` links them
// (union-find over each singularity's neighbourhood), with at least two members and an index
// sum of -1, 0 or +1 (so that one quad vertex, or none, can replace them). Same-sign clusters
// (sum -8 around a screw hole) are left: no field of that size removes their index.
std::vector<std::vector<int>> CloseClusters(const TriMesh& mesh, const Singularities& s,
                                            const std::vector<int>& index, double distance) {
  const int nv = static_cast<int>(mesh.n_vertices());
  std::vector<int> parent(nv);
  for (int v = 0; v < nv; ++v) parent[v] = v;
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<double> dist(nv, INFINITY);
  std::vector<int> touched;
  for (int a : s.vertex) {
    touched.clear();
    EdgePathDistances(mesh, {a}, distance, &dist, &touched);
    for (int v : touched)
      if (index[v] != 0) parent[find(v)] = find(a);
    for (int v : touched) dist[v] = INFINITY;
  }
  std::vector<std::vector<int>> by_root(nv);
  for (int a : s.vertex) by_root[find(a)].push_back(a);  // increasing, as s.vertex
  std::vector<std::vector<int>> clusters;
  for (int a : s.vertex) {
    std::vector<int>& c = by_root[find(a)];
    if (c.size() < 2 || c.front() != a) continue;
    int sum = 0;
    for (int v : c) sum += index[v];
    if (std::abs(sum) <= 1) clusters.push_back(c);
  }
  return clusters;
}

// The cluster's root: a member of index `sum` (any member when sum is 0 or none has it) with
// the smallest sum of path distances to the others (the lowest vertex index on ties).
int ClusterRoot(const TriMesh& mesh, const std::vector<int>& cluster, const std::vector<int>& index,
                int sum, double reach) {
  const int nv = static_cast<int>(mesh.n_vertices());
  bool any_of_sum = false;
  for (int v : cluster) any_of_sum |= index[v] == sum;
  std::vector<double> dist(nv, INFINITY);
  std::vector<int> touched;
  int root = -1;
  double best = INFINITY;
  for (int r : cluster) {
    if (any_of_sum && index[r] != sum) continue;
    touched.clear();
    EdgePathDistances(mesh, {r}, reach, &dist, &touched);
    double total = 0.0;
    for (int v : cluster) total += dist[v];
    for (int v : touched) dist[v] = INFINITY;
    if (total < best) best = total, root = r;
  }
  return root;
}

// Each cluster (CloseClusters) becomes one singularity of its index, or none; *index (per vertex)
// and *s follow the field.
void CancelClusters(const TriMesh& mesh, const MeshGeometry& geometry,
                    const std::vector<bool>& fixed, double distance, double margin,
                    std::vector<int>* index, Singularities* s, FrameField* field,
                    ClusterCancellation* out) {
  const std::vector<std::vector<int>> clusters = CloseClusters(mesh, *s, *index, distance);
  out->close_clusters = static_cast<int>(clusters.size());
  for (const std::vector<int>& cluster : clusters) {
    int sum = 0;
    for (int v : cluster) sum += (*index)[v];
    const double reach = distance * static_cast<double>(cluster.size());
    const int root = ClusterRoot(mesh, cluster, *index, sum, reach);
    bool done = false;
    for (double m : {margin, std::max(0.5 * margin, 2.0 * geometry.mean_edge_length)})
      done = done ||
             CancelCluster(mesh, geometry, fixed, cluster, root, sum, reach, m, *index, s, field);
    if (!done) continue;
    ++out->cancelled_clusters;
    std::fill(index->begin(), index->end(), 0);
    for (size_t k = 0; k < s->vertex.size(); ++k) (*index)[s->vertex[k]] = s->index[k];
  }
}

}  // namespace

PairCancellation CancelSingularityPairs(const TriMesh& mesh, const MeshGeometry& geometry,
                                        const std::vector<bool>& fixed, double distance,
                                        FrameField* field) {
  CHECK_EQ(fixed.size(), mesh.n_faces());
  CHECK_EQ(static_cast<size_t>(field->num_faces()), mesh.n_faces());
  const auto start = std::chrono::steady_clock::now();
  PairCancellation out;
  const int nv = static_cast<int>(mesh.n_vertices()), nf = static_cast<int>(mesh.n_faces());
  auto singularities = [&]() {
    return ComputeSingularities(mesh, geometry, *field, ComputeMatchings(mesh, geometry, *field));
  };
  Singularities s = singularities();
  out.singularities_before = out.singularities_after = static_cast<int>(s.vertex.size());
  std::vector<int> index(nv, 0);
  for (size_t k = 0; k < s.vertex.size(); ++k) index[s.vertex[k]] = s.index[k];

  // Pairs: each +1 with the -1 singularities within `distance`, nearest pairs first.
  std::vector<double> dist(nv, INFINITY);
  std::vector<int> touched;
  std::vector<std::tuple<double, int, int>> pairs;
  for (int a : s.vertex) {
    if (index[a] != 1) continue;
    touched.clear();
    EdgePathDistances(mesh, {a}, distance, &dist, &touched);
    for (int v : touched)
      if (index[v] == -1) pairs.emplace_back(dist[v], a, v);
    for (int v : touched) dist[v] = INFINITY;
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used(nv, false);
  std::vector<std::tuple<double, int, int>> chosen;
  for (const auto& [d, a, b] : pairs)
    if (!used[a] && !used[b]) {
      used[a] = used[b] = true;
      chosen.emplace_back(d, a, b);
    }
  out.close_pairs = static_cast<int>(chosen.size());

  std::vector<double> da(nv, INFINITY), db(nv, INFINITY);
  std::vector<int> touched_a, touched_b, parent_edge(nv, -1);
  // The region's margin around the pair: a quad edge, and at least two mesh edges.
  const double margin = std::max(distance, 2.0 * geometry.mean_edge_length);
  for (const auto& [d, a, b] : chosen) {
    // The region: vertices v with d(a, v) + d(v, b) <= d + 2 margin (an ellipse around the
    // pair), its faces those with every vertex in it, plus the one-rings of a and b.
    const double limit = d + 2.0 * margin;
    touched_a.clear();
    touched_b.clear();
    EdgePathDistances(mesh, {a}, limit, &da, &touched_a, &parent_edge);
    EdgePathDistances(mesh, {b}, limit, &db, &touched_b);
    std::vector<bool> in_region(nv, false);
    for (int v : touched_a) in_region[v] = da[v] + db[v] <= limit;
    in_region[a] = in_region[b] = true;
    bool clean = true;  // no other singularity inside
    for (int v : touched_a)
      if (in_region[v] && v != a && v != b && index[v] != 0) clean = false;
    // The path from b back to a (shortest, inside the region by construction).
    std::vector<int> path = {b};
    while (path.back() != a && parent_edge[path.back()] >= 0 && path.size() <= touched_a.size()) {
      const auto eh = mesh.edge_handle(parent_edge[path.back()]);
      const int v0 = mesh.to_vertex_handle(mesh.halfedge_handle(eh, 0)).idx();
      const int v1 = mesh.from_vertex_handle(mesh.halfedge_handle(eh, 0)).idx();
      path.push_back(v0 == path.back() ? v1 : v0);
    }
    clean &= path.back() == a;
    std::vector<int> unknown_of_face(nf, -1);
    int unknowns = 0;
    if (clean) {
      std::vector<bool> member(nv, false), kept(nv, false);
      member[a] = member[b] = true;
      unknowns = RegionUnknowns(mesh, in_region, member, kept, fixed, &unknown_of_face);
    }
    for (int v : touched_a) da[v] = INFINITY, parent_edge[v] = -1;
    for (int v : touched_b) db[v] = INFINITY;
    if (!clean || unknowns == 0) continue;
    const FrameField saved = *field;
    bool done = false;
    for (int sign = 1; sign >= -1 && !done; sign -= 2) {
      // +-1 on the path's edges, signed by the edge's direction (v0 -> v1) along the path.
      std::vector<int> jump(mesh.n_edges(), 0);
      for (size_t i = 0; i + 1 < path.size(); ++i) {
        const auto vh = mesh.vertex_handle(path[i]);
        for (const auto& h : mesh.voh_range(vh))
          if (h.to().idx() == path[i + 1]) {
            const auto h0 = h.edge().h0();
            jump[h.edge().idx()] = h0 == h ? sign : -sign;
          }
      }
      *field = saved;
      if (!SolveRegionAngles(geometry, unknown_of_face, unknowns, jump, field)) continue;
      const Singularities after = singularities();
      bool left = false;  // a singularity in the region
      for (int v : after.vertex) left |= in_region[v];
      if (left || after.vertex.size() + 2 != s.vertex.size()) continue;
      done = true;
      ++out.cancelled;
      s = after;
    }
    if (!done) {
      *field = saved;
      continue;
    }
    std::fill(index.begin(), index.end(), 0);
    for (size_t k = 0; k < s.vertex.size(); ++k) index[s.vertex[k]] = s.index[k];
  }
  out.singularities_after = static_cast<int>(s.vertex.size());
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

ClusterCancellation CancelSingularityClusters(const TriMesh& mesh, const MeshGeometry& geometry,
                                              const std::vector<bool>& fixed, double distance,
                                              FrameField* field) {
  CHECK_EQ(fixed.size(), mesh.n_faces());
  CHECK_EQ(static_cast<size_t>(field->num_faces()), mesh.n_faces());
  const auto start = std::chrono::steady_clock::now();
  ClusterCancellation out;
  Singularities s =
      ComputeSingularities(mesh, geometry, *field, ComputeMatchings(mesh, geometry, *field));
  out.singularities_before = static_cast<int>(s.vertex.size());
  std::vector<int> index(mesh.n_vertices(), 0);
  for (size_t k = 0; k < s.vertex.size(); ++k) index[s.vertex[k]] = s.index[k];
  // The region's margin around the paths, as the pairs': a quad edge, and at least two edges.
  const double margin = std::max(distance, 2.0 * geometry.mean_edge_length);
  CancelClusters(mesh, geometry, fixed, distance, margin, &index, &s, field, &out);
  out.singularities_after = static_cast<int>(s.vertex.size());
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace ipvf
