#include "quad/quad_mesh.h"

#include <cstdio>

#include "util/ply_format.h"

namespace ipvf {

std::string FormatQuadObj(const QuadMesh& quads) {
  std::string out = "# ipvf quad mesh\n";
  char line[128];
  for (const Eigen::Vector3d& p : quads.vertices) {
    std::snprintf(line, sizeof(line), "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    out += line;
  }
  for (const auto& f : quads.faces) {
    out += 'f';
    for (int v : f) out += ' ' + std::to_string(v + 1);
    out += '\n';
  }
  return out;
}

std::string FormatQuadPly(const QuadMesh& quads) {
  PlyMesh ply;
  ply.comment = "ipvf quad mesh";
  ply.vertices = quads.vertices;
  ply.faces = quads.faces;
  return FormatPly(ply);
}

}  // namespace ipvf
