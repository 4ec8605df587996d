// Mesh input checks. OpenMesh's importer silently drops faces that repeat a vertex and
// turns faces it cannot add (non-manifold edges or vertices, inconsistent orientation) into
// isolated triangles with duplicated vertices, which would shift face ids and hide the problem.
// So ipvf reads OBJ, OFF and PLY itself into a polygon soup (src/mesh/mesh_io.h), checks and
// repairs it here, and only then builds the OpenMesh mesh, where every add_face must succeed. STL
// goes through OpenMesh's reader with face status requested, and any face it had to "fix" is an
// error.
//
// Each problem is one line naming the file, the problem, a count and a first example. Errors:
// no vertices or faces, NaN/Inf coordinates, out-of-range indices, faces that repeat a vertex,
// zero-area faces, duplicate faces, non-manifold edges and vertices, non-orientable surfaces.
// Repairs (with a warning): polygons are fan-triangulated, unreferenced vertices are dropped,
// inconsistently oriented faces are flipped to agree with their component's majority.
// With MeshRepair::enabled (ipvf --repair), also: faces that repeat a vertex, zero-area faces and
// duplicate faces (all but the first copy) are removed, non-manifold vertices are split (one copy
// of the vertex per fan of faces around it), and components with fewer than
// min_component_faces faces are dropped; each repair is one warning line. Face ids then refer to
// the repaired mesh. Without it these defects stay errors, and their messages name the flag.
// Non-manifold edges and non-orientable surfaces stay errors either way.
#ifndef IPVF_MESH_MESH_VALIDATION_H_
#define IPVF_MESH_MESH_VALIDATION_H_

#include <array>
#include <string>
#include <vector>

#include "mesh/mesh_io.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// Checks the soup and repairs what is safe to repair (see above), then builds `mesh` with faces
// in the soup's order (polygons fan-triangulated in place). `name` prefixes every message.
bool BuildValidatedMesh(const std::string& name, PolygonSoup soup, TriMesh* mesh,
                        std::vector<std::string>* warnings, std::string* error,
                        const MeshRepair& repair = MeshRepair());

}  // namespace ipvf

#endif  // IPVF_MESH_MESH_VALIDATION_H_
