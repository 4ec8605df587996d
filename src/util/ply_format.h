// ASCII PLY text of a polygon mesh, optionally with per-face-corner texture coordinates: the
// format MeshLab reads (Debian's MeshLab 2020.09 aborts on every OBJ file; it reads PLY). Header:
//   element vertex N   property double x, y, z
//   element face M     property list uchar int vertex_indices
//                      [property list uchar float texcoord]   2 floats per corner: u0 v0 u1 v1 ...
// Per-corner ("wedge") texture coordinates keep a seam's two sides apart on one shared vertex,
// as param.obj's vt indices do. Texture coordinates are floats (what MeshLab and Blender read):
// 7 significant digits, enough to view; param.obj keeps full precision.
#ifndef IPVF_UTIL_PLY_FORMAT_H_
#define IPVF_UTIL_PLY_FORMAT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ipvf {

struct PlyMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;  // 0-based, 3 to 255 corners each
  // Empty, or one (u, v) per corner of every face, in the faces' corner order.
  std::vector<std::vector<Eigen::Vector2d>> corner_uv;
  std::string comment;  // one header comment line (no newline), or empty
};

std::string FormatPly(const PlyMesh& mesh);

}  // namespace ipvf

#endif  // IPVF_UTIL_PLY_FORMAT_H_
