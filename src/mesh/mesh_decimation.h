// A coarser copy of a mesh: OpenMesh's Decimater with quadric error priority (Garland and
// Heckbert 1997, ModQuadricT), refusing collapses that would turn a face normal by more than
// 90 degrees (ModNormalFlippingT) or leave a thinner triangle (ModAspectRatioT). The proxy solve
// (src/pipeline/proxy_solve.h) designs the field on it; benchmarks/mesh_variants writes it for the
// paper's Fig. 8 experiment.
#ifndef IPVF_MESH_MESH_DECIMATION_H_
#define IPVF_MESH_MESH_DECIMATION_H_

#include <cstddef>
#include <string>

#include "mesh/tri_mesh.h"

namespace ipvf {

// `mesh` collapsed down to `target_faces` faces, or as close as legal collapses get, and rebuilt
// through the checks every input mesh passes (src/mesh/mesh_validation.h), so vertices and faces
// are renumbered and the copy is a mesh like one read from a file. False (and the check's
// message, naming "the decimated copy") when the copy does not pass.
bool DecimateMesh(const TriMesh& mesh, size_t target_faces, TriMesh* out, std::string* error);

}  // namespace ipvf

#endif  // IPVF_MESH_MESH_DECIMATION_H_
