// The closest point of a triangle to a point: the quad relaxation's projection onto the input
// surface (src/quad/quad_relaxation.cc) and the distance tools (benchmarks/hausdorff,
// benchmarks/quad_quality, benchmarks/edit_constraints), the proxy's closest faces
// (src/mesh/triangle_grid.h).
#ifndef IPVF_MESH_CLOSEST_POINT_H_
#define IPVF_MESH_CLOSEST_POINT_H_

#include <Eigen/Core>
#include <array>

#include "mesh/tri_mesh.h"

namespace ipvf {

using Triangle3 = std::array<Eigen::Vector3d, 3>;

// The corners of face f of the mesh, in its order.
inline Triangle3 FaceTriangle(const TriMesh& mesh, int f) {
  Triangle3 t;
  int k = 0;
  for (const auto& vh : mesh.fv_range(mesh.face_handle(f))) {
    const auto& p = mesh.point(vh);
    t[k++] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  return t;
}

// Ericson, Real-Time Collision Detection, 5.1.5: the closest point of triangle abc to p.
inline Eigen::Vector3d ClosestPoint(const Eigen::Vector3d& p, const Triangle3& t) {
  const Eigen::Vector3d &a = t[0], &b = t[1], &c = t[2];
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace ipvf

#endif  // IPVF_MESH_CLOSEST_POINT_H_
