// The closest triangle of a mesh to a point, for the proxy solve (src/pipeline/proxy_solve.h):
// fields and constraints go between two meshes of the same surface with different faces (the
// mesh and its decimated copy) by the closest face. A uniform grid over the triangles' bounding
// boxes, searched in rings of cells around the point until no unvisited cell can hold a closer
// triangle, so the answer is exact (the closest point of every candidate: ClosestPoint).
#ifndef IPVF_MESH_TRIANGLE_GRID_H_
#define IPVF_MESH_TRIANGLE_GRID_H_

#include <Eigen/Core>
#include <vector>

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

class TriangleGrid {
 public:
  // The mesh's faces (by index); the mesh may change or go after this.
  explicit TriangleGrid(const TriMesh& mesh);

  struct Hit {
    int face = -1;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    double squared_distance = 0.0;
  };
  // The closest face to p (the smallest index among equally close ones); face -1 when the mesh
  // has no face.
  Hit Closest(const Eigen::Vector3d& p) const;

  int num_faces() const { return static_cast<int>(triangles_.size()); }

 private:
  long CellIndex(long x, long y, long z) const { return (z * dims_[1] + y) * dims_[0] + x; }

  std::vector<Triangle3> triangles_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 1.0;
  long dims_[3] = {1, 1, 1};
  // Compressed rows: the faces whose bounding box meets cell c are
  // faces_[offsets_[c] .. offsets_[c + 1]).
  std::vector<int> offsets_, faces_;
};

}  // namespace ipvf

#endif  // IPVF_MESH_TRIANGLE_GRID_H_
