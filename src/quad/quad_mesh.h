// The quad mesh that the extraction writes (quad_extraction.h), with its OBJ and PLY text.
#ifndef IPVF_QUAD_QUAD_MESH_H_
#define IPVF_QUAD_QUAD_MESH_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ipvf {

struct QuadMesh {
  std::vector<Eigen::Vector3d> vertices;
  // Counter-clockwise; quads when extraction succeeds. Only closed cycles of 3 or more
  // distinct vertices are kept: every face is a simple polygon.
  std::vector<std::vector<int>> faces;
  std::vector<int> valence;       // quad edges per vertex
  std::vector<int> mesh_vertex;   // the input vertex a quad vertex was extracted on, or -1
  std::vector<int> mesh_face;     // a triangle of the input the quad vertex lies on
  std::vector<bool> on_boundary;  // on the input mesh's boundary
};

// OBJ text of the quad mesh (v, then f with 1-based indices).
std::string FormatQuadObj(const QuadMesh& quads);
// The same as ASCII PLY (src/util/ply_format.h), for MeshLab.
std::string FormatQuadPly(const QuadMesh& quads);

}  // namespace ipvf

#endif  // IPVF_QUAD_QUAD_MESH_H_
