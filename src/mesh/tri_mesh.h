// The mesh type: an OpenMesh halfedge triangle mesh with double-precision points.
#ifndef IPVF_MESH_TRI_MESH_H_
#define IPVF_MESH_TRI_MESH_H_

#include <OpenMesh/Core/IO/MeshIO.hh>  // must precede the mesh headers
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <deque>
#include <string>
#include <vector>

namespace ipvf {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// Reads OBJ, OFF, PLY or STL and validates it (src/mesh/mesh_validation.h). Faces keep the
// file's order (face i = i-th face, 0-based; polygons are fan-triangulated in place). On failure
// returns false and a one-line message naming the file and the problem; repairs made are
// appended to `warnings`, one line each.
// What --repair may change in a defective mesh (src/mesh/mesh_validation.h).
struct MeshRepair {
  bool enabled = false;
  int min_component_faces = 10;  // with `enabled`: smaller components are dropped (0: none)
};
bool ReadTriMesh(const std::string& path, TriMesh* mesh, std::string* error,
                 std::vector<std::string>* warnings = nullptr,
                 const MeshRepair& repair = MeshRepair());

// Breadth-first traversal of the faces through the interior edges that `crossable(edge index)`
// allows, one component after the other, seeds in face order. Calls visit(face, halfedge,
// component) once per face: `halfedge` lies in the face it was reached from and points across
// the crossed edge, or is invalid for a seed. Returns the number of components. Shared by the
// face components, the cut graph's dual spanning tree and the integration's combing.
template <typename Crossable, typename Visit>
int TraverseFaces(const TriMesh& mesh, Crossable crossable, Visit visit) {
  std::vector<bool> visited(mesh.n_faces(), false);
  std::deque<int> queue;
  int components = 0;
  for (const auto& seed : mesh.faces()) {
    if (visited[seed.idx()]) continue;
    visited[seed.idx()] = true;
    visit(seed.idx(), TriMesh::HalfedgeHandle(), components);
    queue.push_back(seed.idx());
    while (!queue.empty()) {
      const auto fh = OpenMesh::make_smart(mesh.face_handle(queue.front()), mesh);
      queue.pop_front();
      for (const auto& heh : fh.halfedges()) {
        const auto gh = heh.opp().face();
        if (!gh.is_valid() || visited[gh.idx()] || !crossable(heh.edge().idx())) continue;
        visited[gh.idx()] = true;
        visit(gh.idx(), TriMesh::HalfedgeHandle(heh), components);
        queue.push_back(gh.idx());
      }
    }
    ++components;
  }
  return components;
}

// Connected components of faces (through shared edges); returns the count.
int FaceComponents(const TriMesh& mesh, std::vector<int>* component_of_face);

}  // namespace ipvf

#endif  // IPVF_MESH_TRI_MESH_H_
