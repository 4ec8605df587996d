// Measures of a polygon's corners over vertex positions, shared by the relaxation
// (quad_relaxation.cc) and the quads of a polygon (polygon_quadrangulation.cc).
// benchmarks/quad_quality measures the written quads with its own code, on purpose.
#ifndef IPVF_QUAD_QUAD_CORNERS_H_
#define IPVF_QUAD_QUAD_CORNERS_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace ipvf {

// The edges of polygon f (vertex indices into x) at its corner k: to the next corner and to
// the previous one.
inline void CornerEdges(const std::vector<Eigen::Vector3d>& x, const std::vector<int>& f, int k,
                        Eigen::Vector3d* to_next, Eigen::Vector3d* to_previous) {
  const int m = static_cast<int>(f.size());
  *to_next = x[f[(k + 1) % m]] - x[f[k]];
  *to_previous = x[f[(k + m - 1) % m]] - x[f[k]];
}

// Scaled Jacobian of f's corner k: ((e1 x e2) . n) / (|e1||e2|), e1 to the next corner, e2 to
// the previous one, n a unit normal (0 for a zero edge).
inline double ScaledJacobian(const std::vector<Eigen::Vector3d>& x, const std::vector<int>& f,
                             int k, const Eigen::Vector3d& n) {
  Eigen::Vector3d e1, e2;
  CornerEdges(x, f, k, &e1, &e2);
  const double l = e1.norm() * e2.norm();
  return l > 0.0 ? e1.cross(e2).dot(n) / l : 0.0;
}

// Newell's normal of polygon f, normalized (zero for a polygon of zero area).
inline Eigen::Vector3d NewellNormal(const std::vector<Eigen::Vector3d>& x,
                                    const std::vector<int>& f) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < f.size(); ++k) n += x[f[k]].cross(x[f[(k + 1) % f.size()]]);
  return n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : n;
}

}  // namespace ipvf

#endif  // IPVF_QUAD_QUAD_CORNERS_H_
