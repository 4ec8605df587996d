// The mesh type: an OpenMesh halfedge triangle mesh with double-precision points.
#ifndef IPVF_MESH_TRI_MESH_H_
#define IPVF_MESH_TRI_MESH_H_

#include <OpenMesh/Core/IO/MeshIO.hh>  // must precede the mesh headers
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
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
bool ReadTriMesh(const std::string& path, TriMesh* mesh, std::string* error,
                 std::vector<std::string>* warnings = nullptr);

// Connected components of faces (through shared edges); returns the count.
int FaceComponents(const TriMesh& mesh, std::vector<int>* component_of_face);

}  // namespace ipvf

#endif  // IPVF_MESH_TRI_MESH_H_
