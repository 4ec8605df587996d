#include "field/field_transfer.h"

#include <glog/logging.h>

#include <complex>

namespace ipvf {
namespace {

void EdgeVectors(const TriMesh& mesh, std::vector<Eigen::Vector3d>* e1,
                 std::vector<Eigen::Vector3d>* e2) {
  e1->resize(mesh.n_faces());
  e2->resize(mesh.n_faces());
  for (const auto& fh : mesh.faces()) {
    Eigen::Vector3d p[3];
    int j = 0;
    for (const auto& vh : fh.vertices()) {
      const auto& q = mesh.point(vh);
      p[j++] = Eigen::Vector3d(q[0], q[1], q[2]);
    }
    (*e1)[fh.idx()] = p[1] - p[0];
    (*e2)[fh.idx()] = p[2] - p[0];
  }
}

// The vector x in the plane of (a, b) with <x, a> = da and <x, b> = db.
Eigen::Vector3d FromEdgeProducts(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double da,
                                 double db) {
  const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b);
  const double det = aa * bb - ab * ab;
  const double s = (bb * da - ab * db) / det, t = (aa * db - ab * da) / det;
  return s * a + t * b;
}

}  // namespace

FaceTransfer::FaceTransfer(const TriMesh& from_mesh, const MeshGeometry& from,
                           const TriMesh& to_mesh, const MeshGeometry& to)
    : from_(from), to_(to) {
  CHECK_EQ(from_mesh.n_faces(), to_mesh.n_faces());
  CHECK_EQ(from.num_faces(), to.num_faces());
  CHECK_EQ(from_mesh.n_faces(), static_cast<size_t>(from.num_faces()));
  EdgeVectors(from_mesh, &from_e1_, &from_e2_);
  EdgeVectors(to_mesh, &to_e1_, &to_e2_);
}

FrameField FaceTransfer::Gradients(const FrameField& field) const {
  CHECK_EQ(static_cast<size_t>(field.num_faces()), from_e1_.size());
  FrameField out(field.num_faces());
  for (int f = 0; f < field.num_faces(); ++f) {
    std::complex<double> v[2] = {field.alpha(f), field.beta(f)};
    for (auto& z : v) {
      const Eigen::Vector3d x = from_.ToWorld(f, z);
      const Eigen::Vector3d y =
          FromEdgeProducts(to_e1_[f], to_e2_[f], x.dot(from_e1_[f]), x.dot(from_e2_[f]));
      z = to_.ToLocal(f, y);
    }
    out.set(f, v[0], v[1]);
  }
  return out;
}

Eigen::Vector3d FaceTransfer::Tangent(int f, const Eigen::Vector3d& v) const {
  // v = s e1 + t e2 (least squares in the face plane), then the same combination on `to`.
  const Eigen::Vector3d &a = from_e1_[f], &b = from_e2_[f];
  const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b);
  const double det = aa * bb - ab * ab, da = v.dot(a), db = v.dot(b);
  const double s = (bb * da - ab * db) / det, t = (aa * db - ab * da) / det;
  return s * to_e1_[f] + t * to_e2_[f];
}

}  // namespace ipvf
