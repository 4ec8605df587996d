#include "mesh/tri_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <vector>

namespace ipvf {

bool ReadTriMesh(const std::string& path, TriMesh* mesh, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    *error = path + ": no such file";
    return false;
  }
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl") {
    *error = path + ": unknown mesh extension '" + ext + "' (expected .obj, .off, .ply or .stl)";
    return false;
  }
  mesh->clear();
  OpenMesh::IO::Options options;
  // OpenMesh prints its own warnings (e.g. a missing .mtl next to an OBJ) to std::cerr;
  // ipvf reports problems itself, one line each.
  omerr().disable();
  omlog().disable();
  const bool read = OpenMesh::IO::read_mesh(*mesh, path, options);
  omerr().enable();
  omlog().enable();
  if (!read) {
    *error = path + ": could not be read as a mesh";
    return false;
  }
  if (mesh->n_faces() == 0) {
    *error = path + ": the mesh has no faces";
    return false;
  }
  for (const auto& vh : mesh->vertices()) {
    const auto& p = mesh->point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      *error = path + ": vertex " + std::to_string(vh.idx()) + " has a NaN or Inf coordinate";
      return false;
    }
  }
  return true;
}

int FaceComponents(const TriMesh& mesh, std::vector<int>* component_of_face) {
  component_of_face->assign(mesh.n_faces(), -1);
  int count = 0;
  std::vector<int> stack;
  for (const auto& seed : mesh.faces()) {
    if ((*component_of_face)[seed.idx()] >= 0) continue;
    (*component_of_face)[seed.idx()] = count;
    stack.push_back(seed.idx());
    while (!stack.empty()) {
      const auto fh = OpenMesh::make_smart(mesh.face_handle(stack.back()), mesh);
      stack.pop_back();
      for (const auto& heh : fh.halfedges()) {
        const auto gh = heh.opp().face();
        if (!gh.is_valid() || (*component_of_face)[gh.idx()] >= 0) continue;
        (*component_of_face)[gh.idx()] = count;
        stack.push_back(gh.idx());
      }
    }
    ++count;
  }
  return count;
}

}  // namespace ipvf
