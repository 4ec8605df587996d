// Output formats of the integration stage.
//  - param.obj: the input vertices in input order (`v`), one `vt` per cut-mesh vertex, the input
//    faces in input order as `f v/vt v/vt v/vt` (1-based): opens in Blender and MeshLab with the
//    parameterization as texture coordinates.
//  - singularities.sings (Directional): first line `4 #S`, then `vertex index` per line, the
//    index in quarter turns.
//  - seams.txt: one seam edge `v0 v1` per line (0-based vertex ids).
//  - param.ply: the same mesh and (u, v) as ASCII PLY with per-corner texture coordinates
//    (src/util/ply_format.h), for MeshLab.
#ifndef IPVF_INTEGRATE_PARAM_IO_H_
#define IPVF_INTEGRATE_PARAM_IO_H_

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "integrate/seamless_integration.h"

namespace ipvf {

std::string FormatParamObj(const TriMesh& mesh, const Parameterization& param);
std::string FormatParamPly(const TriMesh& mesh, const Parameterization& param);
std::string FormatSings(const Singularities& singularities, int n = 4);
std::string FormatSeams(const TriMesh& mesh, const CutGraph& cut);

// param.obj as read back: its vertices, its (triangle) faces, and per face the (u, v) of its
// three corners. The readers of ipvf_render and benchmarks/field_stats.
struct ParamObj {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  std::vector<std::array<Eigen::Vector2d, 3>> corner_uv;
};
// False with "path:line: problem" on a malformed file (a face that is not a triangle, a corner
// without a vertex and a texture coordinate defined above it, non-finite numbers, no faces).
bool ReadParamObj(const std::string& path, ParamObj* out, std::string* error);

}  // namespace ipvf

#endif  // IPVF_INTEGRATE_PARAM_IO_H_
