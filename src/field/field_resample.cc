#include "field/field_resample.h"

#include <glog/logging.h>

#include "field/initial_field.h"

namespace ipvf {

std::vector<int> ClosestFaces(const TriangleGrid& from_grid, const TriMesh& to) {
  std::vector<int> closest(to.n_faces(), -1);
  for (const auto& fh : to.faces()) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& vh : fh.vertices()) {
      const auto& q = to.point(vh);
      c += Eigen::Vector3d(q[0], q[1], q[2]) / 3.0;
    }
    closest[fh.idx()] = from_grid.Closest(c).face;
  }
  return closest;
}

FrameField ResampleField(const MeshGeometry& from, const FrameField& field, const MeshGeometry& to,
                         const std::vector<int>& closest, int* repaired) {
  CHECK_EQ(closest.size(), static_cast<size_t>(to.num_faces()));
  FrameField out(to.num_faces());
  for (int f = 0; f < to.num_faces(); ++f) {
    const int g = closest[f];
    CHECK(g >= 0 && g < from.num_faces());
    // ToLocal keeps the components along f's frame: the projection to its plane.
    out.set(f, to.ToLocal(f, from.ToWorld(g, field.alpha(g))),
            to.ToLocal(f, from.ToWorld(g, field.beta(g))));
  }
  int flipped = 0;
  for (int f = 0; f < out.num_faces(); ++f) flipped += out.orientation(f) <= 0.0;
  const int nudged = RepairOrientation(&out);
  if (repaired) *repaired = flipped + nudged;
  return out;
}

}  // namespace ipvf
