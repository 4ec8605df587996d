#include "util/ply_format.h"

#include <cstdio>

namespace ipvf {

std::string FormatPly(const PlyMesh& mesh) {
  const bool uv = !mesh.corner_uv.empty();
  std::string out = "ply\nformat ascii 1.0\n";
  if (!mesh.comment.empty()) out += "comment " + mesh.comment + "\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) +
         "\nproperty double x\nproperty double y\nproperty double z\n";
  out += "element face " + std::to_string(mesh.faces.size()) +
         "\nproperty list uchar int vertex_indices\n";
  if (uv) out += "property list uchar float texcoord\n";
  out += "end_header\n";
  char line[96];
  for (const Eigen::Vector3d& p : mesh.vertices) {
    std::snprintf(line, sizeof(line), "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    out += line;
  }
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const std::vector<int>& face = mesh.faces[f];
    out += std::to_string(face.size());
    for (int v : face) out += ' ' + std::to_string(v);
    if (uv) {
      out += ' ' + std::to_string(2 * face.size());
      for (const Eigen::Vector2d& t : mesh.corner_uv[f]) {
        std::snprintf(line, sizeof(line), " %.9g %.9g", static_cast<float>(t.x()),
                      static_cast<float>(t.y()));
        out += line;
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace ipvf
