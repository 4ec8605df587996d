// Fields between two meshes of the same surface with different faces (the mesh and a decimated
// copy of it: the proxy solve, src/pipeline/proxy_solve.h). Unlike FaceTransfer
// (src/field/field_transfer.h, same faces) this is not exact: a face takes the vectors of the
// closest face of the other mesh to its centroid, projected to its own plane, so curl-free on
// one mesh is only close to curl-free on the other. The proxy solve uses it for a starting
// point, never for a result.
#ifndef IPVF_FIELD_FIELD_RESAMPLE_H_
#define IPVF_FIELD_FIELD_RESAMPLE_H_

#include <vector>

#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"
#include "mesh/triangle_grid.h"

namespace ipvf {

// Per face of `to`, the face of `from` (searched in `from_grid`) closest to its centroid.
std::vector<int> ClosestFaces(const TriangleGrid& from_grid, const TriMesh& to);

// `field` (on the mesh of `from`) on the faces of `to`: face f takes face closest[f]'s vectors
// in world coordinates, projected to f's plane. The order Im(beta conj(alpha)) > 0 is restored
// where the projection reversed it (RepairOrientation); *repaired counts those faces.
FrameField ResampleField(const MeshGeometry& from, const FrameField& field, const MeshGeometry& to,
                         const std::vector<int>& closest, int* repaired);

}  // namespace ipvf

#endif  // IPVF_FIELD_FIELD_RESAMPLE_H_
