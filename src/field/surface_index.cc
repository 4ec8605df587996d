#include "field/surface_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ipvf {
namespace {

using Vec3 = Eigen::Vector3d;

// A bound on the rounds of ClosestNear's descent, which ends when the face does not change.
constexpr int kMaxDescentRounds = 10000;

Vec3 ToEigen(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

}  // namespace

Eigen::Vector3d SurfacePosition(const TriMesh& mesh, const SurfacePoint& point) {
  auto heh = OpenMesh::make_smart(mesh.face_handle(point.face), mesh).halfedge().next();
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < 3; ++i, heh = heh.next())
    p += point.bary[i] * ToEigen(mesh.point(heh.from()));
  return p;
}

Eigen::Vector3d NormalizedWeights(Eigen::Vector3d bary) {
  bary = bary.cwiseMax(0.0);
  const double sum = bary.sum();
  return sum > 0 ? Vec3(bary / sum) : Vec3(1, 0, 0);
}

SurfaceIndex::SurfaceIndex(const TriMesh& mesh) : mesh_(mesh) {
  const int n = static_cast<int>(mesh.n_faces());
  corners_.resize(n);
  triangles_.resize(n);
  center_.resize(n);
  radius_.resize(n);
  mean_edge_.resize(n);
  for (const auto& fh : mesh.faces()) {
    const int f = fh.idx();
    auto heh = fh.halfedge().next();
    for (int i = 0; i < 3; ++i) {
      corners_[f].v[i] = heh.from().idx();
      corners_[f].opposite[(i + 2) % 3] = heh;
      triangles_[f][i] = ToEigen(mesh.point(heh.from()));
      heh = heh.next();
    }
    const Triangle3& t = triangles_[f];
    center_[f] = (t[0] + t[1] + t[2]) / 3.0;
    radius_[f] = 0;
    for (const Vec3& p : t) radius_[f] = std::max(radius_[f], (p - center_[f]).norm());
    mean_edge_[f] = ((t[1] - t[0]).norm() + (t[2] - t[1]).norm() + (t[0] - t[2]).norm()) / 3.0;
  }
}

SurfacePoint SurfaceIndex::Closest(const Vec3& q, double* distance) const {
  SurfacePoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int f = 0; f < num_faces(); ++f) {
    const double bound = std::max(0.0, (q - center_[f]).norm() - radius_[f]);
    if (bound * bound > best_d2) continue;
    Consider(q, f, &best, &best_d2);
  }
  *distance = std::sqrt(best_d2);
  return best;
}

SurfacePoint SurfaceIndex::ClosestNear(const Vec3& q, int face, double* distance) const {
  SurfacePoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  Consider(q, face, &best, &best_d2);
  for (int round = 0; round < kMaxDescentRounds; ++round) {
    const int center = best.face;
    for (int v : corners_[center].v)
      for (const auto& fh : OpenMesh::make_smart(mesh_.vertex_handle(v), mesh_).faces())
        Consider(q, fh.idx(), &best, &best_d2);
    if (best.face == center) break;
  }
  *distance = std::sqrt(best_d2);
  return best;
}

void SurfaceIndex::Consider(const Vec3& q, int f, SurfacePoint* best, double* best_d2) const {
  const Vec3 bary = ClosestBarycentric(q, triangles_[f]);
  const double d2 = (Position(f, bary) - q).squaredNorm();
  if (d2 < *best_d2) {
    *best_d2 = d2;
    best->face = f;
    best->bary = NormalizedWeights(bary);
  }
}

}  // namespace ipvf
