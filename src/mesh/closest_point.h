// The closest point of a triangle to a point: the quad relaxation's projection onto the input
// surface (src/quad/quad_relaxation.cc) and the distance tools (benchmarks/hausdorff,
// benchmarks/quad_quality, benchmarks/edit_constraints), the proxy's closest faces
// (src/mesh/triangle_grid.h), and as barycentric weights the strokes' snapping to the surface
// (src/field/surface_index.h).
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

// Where on triangle abc the point closest to p lies (Ericson, Real-Time Collision Detection,
// 5.1.5: the Voronoi regions of the vertices, then of the edges, then the face), and its
// parameters there: on edge ab at a + v (b - a), on ac at a + w (c - a), on bc at
// b + w (c - b), inside at a + v (b - a) + w (c - a).
struct TriangleFeature {
  enum Kind { kA, kB, kC, kAB, kAC, kBC, kFace };
  Kind kind = kA;
  double v = 0.0, w = 0.0;
};

inline TriangleFeature ClosestFeature(const Eigen::Vector3d& p, const Triangle3& t) {
  const Eigen::Vector3d &a = t[0], &b = t[1], &c = t[2];
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {TriangleFeature::kA};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {TriangleFeature::kB};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {TriangleFeature::kAB, d1 / (d1 - d3)};
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {TriangleFeature::kC};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {TriangleFeature::kAC, 0.0, d2 / (d2 - d6)};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return {TriangleFeature::kBC, 0.0, (d4 - d3) / ((d4 - d3) + (d5 - d6))};
  const double denom = 1.0 / (va + vb + vc);
  return {TriangleFeature::kFace, vb * denom, vc * denom};
}

// The closest point of triangle t to p.
inline Eigen::Vector3d ClosestPoint(const Eigen::Vector3d& p, const Triangle3& t) {
  const TriangleFeature x = ClosestFeature(p, t);
  switch (x.kind) {
    case TriangleFeature::kA:
      return t[0];
    case TriangleFeature::kB:
      return t[1];
    case TriangleFeature::kC:
      return t[2];
    case TriangleFeature::kAB:
      return t[0] + x.v * (t[1] - t[0]);
    case TriangleFeature::kAC:
      return t[0] + x.w * (t[2] - t[0]);
    case TriangleFeature::kBC:
      return t[1] + x.w * (t[2] - t[1]);
    case TriangleFeature::kFace:
      break;
  }
  return t[0] + (t[1] - t[0]) * x.v + (t[2] - t[0]) * x.w;
}

// The same point as the weights of t's corners (each >= 0 up to rounding, sum 1).
inline Eigen::Vector3d ClosestBarycentric(const Eigen::Vector3d& p, const Triangle3& t) {
  const TriangleFeature x = ClosestFeature(p, t);
  switch (x.kind) {
    case TriangleFeature::kA:
      return {1, 0, 0};
    case TriangleFeature::kB:
      return {0, 1, 0};
    case TriangleFeature::kC:
      return {0, 0, 1};
    case TriangleFeature::kAB:
      return {1 - x.v, x.v, 0};
    case TriangleFeature::kAC:
      return {1 - x.w, 0, x.w};
    case TriangleFeature::kBC:
      return {0, 1 - x.w, x.w};
    case TriangleFeature::kFace:
      break;
  }
  return {1 - x.v - x.w, x.v, x.w};
}

}  // namespace ipvf

#endif  // IPVF_MESH_CLOSEST_POINT_H_
