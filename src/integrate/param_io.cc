#include "integrate/param_io.h"

#include <cstdio>

namespace ipvf {

std::string FormatParamObj(const TriMesh& mesh, const Parameterization& param) {
  std::string out = "# ipvf seamless parameterization: vt = (u, v) per cut-mesh vertex\n";
  char line[160];
  for (const auto& vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    std::snprintf(line, sizeof(line), "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    out += line;
  }
  for (const auto& uv : param.uv) {
    std::snprintf(line, sizeof(line), "vt %.17g %.17g\n", uv.real(), uv.imag());
    out += line;
  }
  for (const auto& fh : mesh.faces()) {
    out += 'f';
    int j = 0;
    for (const auto& vh : fh.vertices()) {
      std::snprintf(line, sizeof(line), " %d/%d", vh.idx() + 1, param.corner[fh.idx()][j++] + 1);
      out += line;
    }
    out += '\n';
  }
  return out;
}

std::string FormatSings(const Singularities& s) {
  std::string out = "4 " + std::to_string(s.vertex.size()) + "\n";
  for (size_t i = 0; i < s.vertex.size(); ++i)
    out += std::to_string(s.vertex[i]) + " " + std::to_string(s.index[i]) + "\n";
  return out;
}

std::string FormatSeams(const TriMesh& mesh, const CutGraph& cut) {
  std::string out;
  for (const auto& eh : mesh.edges())
    if (cut.seam[eh.idx()])
      out += std::to_string(eh.v0().idx()) + " " + std::to_string(eh.v1().idx()) + "\n";
  return out;
}

}  // namespace ipvf
