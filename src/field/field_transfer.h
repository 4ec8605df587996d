// Fields between two meshes with the same connectivity (the quad-scale design: a smoothed copy
// of the mesh). Face f of one is face f of the other, with its own plane
// and shape; T_f is the linear map that takes f's edge vectors on one mesh to those on the
// other.
//  - Tangent vectors (iso-line directions, constraints as users give them) go by T_f.
//  - Gradients (the optimized field) go by T_f^-T: the transferred vector x' has
//    <x', e'> = <x, e> on every edge of the face, so an edge's curl <x_f - x_g, e> is the same
//    number on both meshes, a field curl-free on one is curl-free on the other, the matchings
//    (chosen by curl) are the same, and the gradient of a piecewise-linear (u, v) on one is
//    the gradient of the same vertex values on the other: a parameterization's UVs carry over
//    unchanged, with the same flips and seams.
// The ordering Im(beta conj(alpha)) > 0 is kept (both T_f and T_f^-T preserve orientation in
// the faces' own frames).
#ifndef IPVF_FIELD_FIELD_TRANSFER_H_
#define IPVF_FIELD_FIELD_TRANSFER_H_

#include <Eigen/Core>
#include <vector>

#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

class FaceTransfer {
 public:
  // `from` and `to` must have the same faces with the same vertex order, and no degenerate
  // face; the geometries are kept by reference and must outlive the transfer.
  FaceTransfer(const TriMesh& from_mesh, const MeshGeometry& from, const TriMesh& to_mesh,
               const MeshGeometry& to);
  // A gradient field on `from` as a field on `to` (local frames of each).
  FrameField Gradients(const FrameField& field) const;
  // A world tangent vector of face f on `from` (projected to its plane) as one on `to`.
  Eigen::Vector3d Tangent(int f, const Eigen::Vector3d& v) const;

 private:
  // Per face, the edge vectors p1 - p0 and p2 - p0 on each mesh (world coordinates).
  std::vector<Eigen::Vector3d> from_e1_, from_e2_, to_e1_, to_e2_;
  const MeshGeometry& from_;
  const MeshGeometry& to_;
};

}  // namespace ipvf

#endif  // IPVF_FIELD_FIELD_TRANSFER_H_
