#include "mesh/tri_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <vector>

#include "mesh/mesh_validation.h"

namespace ipvf {

bool ReadTriMesh(const std::string& path, TriMesh* mesh, std::string* error,
                 std::vector<std::string>* warnings, const MeshRepair& repair) {
  namespace fs = std::filesystem;
  std::vector<std::string> ignored;
  if (!warnings) warnings = &ignored;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    *error = path + ": no such file";
    return false;
  }
  if (!fs::is_regular_file(path, ec)) {
    *error = path + ": not a regular file";
    return false;
  }
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl") {
    *error = path + ": unknown mesh extension '" + ext + "' (expected .obj, .off, .ply or .stl)";
    return false;
  }
  PolygonSoup soup;
  if (ext == ".obj" || ext == ".off" || ext == ".ply") {
    const bool read = ext == ".obj"   ? ReadObj(path, &soup, error)
                      : ext == ".off" ? ReadOff(path, &soup, error)
                                      : ReadPly(path, &soup, error);
    if (!read) return false;
  } else {
    // STL: OpenMesh's reader, with status so that the faces it had to detach (it adds them with
    // duplicated vertices instead of failing) can be counted.
    TriMesh raw;
    raw.request_face_status();
    OpenMesh::IO::Options options;
    // OpenMesh prints its own warnings to std::cerr; ipvf reports problems itself, one line each.
    omerr().disable();
    omlog().disable();
    const bool read = OpenMesh::IO::read_mesh(raw, path, options);
    omerr().enable();
    omlog().enable();
    if (!read) {
      *error = path + ": could not be read as a mesh";
      return false;
    }
    int fixed = 0, first = -1;
    for (const auto& fh : raw.faces())
      if (raw.status(fh).fixed_nonmanifold() && fixed++ == 0) first = fh.idx();
    if (fixed > 0) {
      *error = path + ": " + std::to_string(fixed) +
               " faces are not 2-manifold or inconsistently oriented (first: face " +
               std::to_string(first) + "); ipvf needs a 2-manifold mesh";
      return false;
    }
    for (const auto& vh : raw.vertices()) {
      const auto& p = raw.point(vh);
      soup.points.push_back({p[0], p[1], p[2]});
      soup.point_line.push_back(0);
    }
    for (const auto& fh : raw.faces()) {
      std::vector<int> polygon;
      for (const auto& vh : fh.vertices()) polygon.push_back(vh.idx());
      soup.polygons.push_back(polygon);
      soup.polygon_line.push_back(0);
    }
  }
  return BuildValidatedMesh(path, std::move(soup), mesh, warnings, error, repair);
}

int FaceComponents(const TriMesh& mesh, std::vector<int>* component_of_face) {
  component_of_face->assign(mesh.n_faces(), -1);
  return TraverseFaces(
      mesh, [](int) { return true; },
      [&](int f, TriMesh::HalfedgeHandle, int c) { (*component_of_face)[f] = c; });
}

}  // namespace ipvf
