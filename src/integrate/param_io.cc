#include "integrate/param_io.h"

#include <cerrno>
#include <complex>
#include <cstdio>
#include <cstdlib>

#include "mesh/mesh_io.h"
#include "util/ply_format.h"
#include "util/text_reader.h"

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

std::string FormatParamPly(const TriMesh& mesh, const Parameterization& param) {
  PlyMesh ply = ToPlyMesh(mesh);
  ply.comment = "ipvf seamless parameterization: texcoord = (u, v) per face corner";
  for (const auto& fh : mesh.faces()) {
    std::vector<Eigen::Vector2d>& uv = ply.corner_uv.emplace_back();
    for (int j = 0; j < 3; ++j) {
      const std::complex<double>& t = param.uv[param.corner[fh.idx()][j]];
      uv.emplace_back(t.real(), t.imag());
    }
  }
  return FormatPly(ply);
}

std::string FormatSings(const Singularities& s, int n) {
  std::string out = std::to_string(n) + " " + std::to_string(s.vertex.size()) + "\n";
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

namespace {

// A 1-based OBJ index as 0-based, or -1 when it is not a number in [1, 2^31).
int Index(const char* text) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (end == text || errno != 0 || value < 1 || value > 2147483647L) return -1;
  return static_cast<int>(value - 1);
}

}  // namespace

bool ReadParamObj(const std::string& path, ParamObj* scene, std::string* error) {
  TextReader reader(path);
  if (!reader.ok()) {
    *error = reader.OpenError();
    return false;
  }
  std::vector<Eigen::Vector2d> uv;
  std::vector<std::array<int, 3>> face_uv;
  std::vector<std::string> t;
  while (reader.NextLine(&t)) {
    const std::string& tag = t[0];
    if (tag == "v") {
      Eigen::Vector3d p;
      if (!ParseNumbers(t, 1, 3, p.data(), /*finite=*/true)) {
        *error = reader.Error("a vertex needs 3 finite numbers");
        return false;
      }
      scene->vertices.push_back(p);
    } else if (tag == "vt") {
      Eigen::Vector2d uv_point;
      if (!ParseNumbers(t, 1, 2, uv_point.data(), /*finite=*/true)) {
        *error = reader.Error("a texture coordinate needs 2 finite numbers");
        return false;
      }
      uv.push_back(uv_point);
    } else if (tag == "f") {
      if (t.size() != 4) {
        *error = reader.Error("ipvf's param.obj has triangles only");
        return false;
      }
      std::array<int, 3> f{}, ft{};
      for (int k = 0; k < 3; ++k) {
        const std::string& corner = t[k + 1];
        const size_t slash = corner.find('/');
        f[k] = Index(corner.c_str());
        ft[k] = slash == std::string::npos ? -1 : Index(corner.c_str() + slash + 1);
        if (f[k] < 0 || f[k] >= static_cast<int>(scene->vertices.size()) || ft[k] < 0 ||
            ft[k] >= static_cast<int>(uv.size())) {
          *error = reader.Error("face corner '" + corner +
                                "' needs a vertex and a texture coordinate defined above");
          return false;
        }
      }
      scene->faces.push_back(f);
      face_uv.push_back(ft);
    }
  }
  if (scene->faces.empty()) {
    *error = reader.FileError("no faces");
    return false;
  }
  for (const auto& ft : face_uv) scene->corner_uv.push_back({uv[ft[0]], uv[ft[1]], uv[ft[2]]});
  return true;
}

}  // namespace ipvf
