// The mesh type: an OpenMesh halfedge triangle mesh with double-precision points.
#ifndef IPVF_MESH_TRI_MESH_H_
#define IPVF_MESH_TRI_MESH_H_

#include <OpenMesh/Core/IO/MeshIO.hh>  // must precede the mesh headers
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <string>

namespace ipvf {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// Reads OBJ, OFF, PLY or STL. Faces keep the file's order (face i = i-th face, 0-based).
// On failure returns false and a one-line message naming the file and the problem.
bool ReadTriMesh(const std::string& path, TriMesh* mesh, std::string* error);

// Connected components of faces (through shared edges); returns the count.
int FaceComponents(const TriMesh& mesh, std::vector<int>* component_of_face);

}  // namespace ipvf

#endif  // IPVF_MESH_TRI_MESH_H_
