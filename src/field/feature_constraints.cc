#include "field/feature_constraints.h"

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
  // Per face, the directions of its feature edges (unit; sign free: a direction).
  std::vector<std::vector<Eigen::Vector3d>> directions(nf);
  for (const auto& eh : mesh.edges()) {
    if (!features.feature_edge[eh.idx()]) continue;
    const auto h = eh.h0();
    const auto a = mesh.point(h.from()), b = mesh.point(h.to());
    const Eigen::Vector3d d = Eigen::Vector3d(b[0] - a[0], b[1] - a[1], b[2] - a[2]).normalized();
    for (const auto& side : {eh.h0(), eh.h1()})
      if (side.face().is_valid()) directions[side.face().idx()].push_back(d);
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
