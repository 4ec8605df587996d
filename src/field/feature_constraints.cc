#include "field/feature_constraints.h"

#include <algorithm>
#include <cmath>

namespace ipvf {

FeatureConstraintCounts AddFeatureConstraints(const TriMesh& mesh, const Features& features,
                                              std::vector<RawConstraint>* constraints) {
  FeatureConstraintCounts counts;
  const int nf = static_cast<int>(mesh.n_faces());
  if (features.feature_edge.size() != mesh.n_edges()) return counts;  // not this mesh's
  std::vector<bool> user(nf, false);
  for (const RawConstraint& c : *constraints)
    if (c.face >= 0 && c.face < nf) user[c.face] = true;
  // Per face, the directions of its feature edges (unit; sign free: a direction): each edge's
  // own, or for an edge shorter than the window the chord of its chain between the points at
  // arclength `window` before and after the edge's midpoint (clamped to the chain's ends, which
  // are corners or open ends; wrapped on a closed chain).
  std::vector<std::vector<Eigen::Vector3d>> directions(nf);
  auto point = [&](int v) {
    const auto p = mesh.point(mesh.vertex_handle(v));
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  for (const FeatureChain& chain : features.chains) {
    const int n = static_cast<int>(chain.edges.size());
    std::vector<double> s(n + 1, 0.0);  // arclength at chain.vertices[i]
    for (int i = 0; i < n; ++i)
      s[i + 1] = s[i] + (point(chain.vertices[i + 1]) - point(chain.vertices[i])).norm();
    const double total = s[n];
    // The point at arclength t along the chain.
    auto at = [&](double t) {
      if (chain.closed && total > 0.0) t -= total * std::floor(t / total);
      t = std::clamp(t, 0.0, total);
      const int i = static_cast<int>(std::upper_bound(s.begin(), s.end(), t) - s.begin()) - 1;
      if (i >= n) return point(chain.vertices[n]);
      const double l = s[i + 1] - s[i], w = l > 0.0 ? (t - s[i]) / l : 0.0;
      return ((1.0 - w) * point(chain.vertices[i]) + w * point(chain.vertices[i + 1])).eval();
    };
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d own = point(chain.vertices[i + 1]) - point(chain.vertices[i]);
      Eigen::Vector3d d = own;
      // Edges shorter than the window are finer than the quad scale: the chain's chord over
      // the window; longer ones keep their own direction.
      if (own.norm() < features.window && !(chain.closed && total <= 2.0 * features.window)) {
        const double mid = 0.5 * (s[i] + s[i + 1]);
        d = at(mid + features.window) - at(mid - features.window);
        if (d.dot(own) <= 0.0 || d.norm() < 1e-3 * own.norm()) d = own;
      }
      d.normalize();
      const auto eh = mesh.edge_handle(chain.edges[i]);
      for (int k = 0; k < 2; ++k) {
        const auto face = mesh.face_handle(mesh.halfedge_handle(eh, k));
        if (face.is_valid()) directions[face.idx()].push_back(d);
      }
    }
  }
  const double cos_apart = std::cos(20.0 * M_PI / 180.0);
  for (int f = 0; f < nf; ++f) {
    if (directions[f].empty()) continue;
    if (user[f]) {
      ++counts.user_kept;
      continue;
    }
    // The two directions furthest apart (as lines; the first pair on ties, so that whether
    // the face gets a full constraint does not depend on the order of its edges).
    const std::vector<Eigen::Vector3d>& ds = directions[f];
    const Eigen::Vector3d* a = &ds[0];
    const Eigen::Vector3d* b = nullptr;
    double best = cos_apart;
    for (size_t i = 0; i < ds.size(); ++i)
      for (size_t j = i + 1; j < ds.size(); ++j)
        if (std::abs(ds[i].dot(ds[j])) < best) {
          best = std::abs(ds[i].dot(ds[j]));
          a = &ds[i];
          b = &ds[j];
        }
    RawConstraint c;
    c.face = f;
    c.a = *a;
    c.full = b != nullptr;
    if (b) c.b = *b;
    constraints->push_back(c);
    (c.full ? counts.full : counts.partial)++;
  }
  return counts;
}

}  // namespace ipvf
