// A coarser copy of a mesh: OpenMesh's Decimater with quadric error priority (Garland and
// Heckbert 1997, ModQuadricT), refusing collapses that would turn a face normal by more than
// 90 degrees (ModNormalFlippingT) or leave a thinner triangle (ModAspectRatioT). The proxy solve
// (src/pipeline/proxy_solve.h) designs the field on it; benchmarks/mesh_variants writes it for the
// paper's Fig. 8 experiment.
#ifndef IPVF_MESH_MESH_DECIMATION_H_
#define IPVF_MESH_MESH_DECIMATION_H_

#include <cstddef>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace ipvf {

// Feature curves the decimation keeps (OpenMesh's own feature and lock status, which
// DecimaterT's legality test honours): a vertex on a feature edge collapses only along a feature
// edge, so each chain stays a chain of the copy's edges through a subset of its vertices, and a
// locked vertex (a chain's ends and corners) is never removed. Vertices are not moved by a
// collapse, so the copy's chain vertices are the mesh's, at the same positions.
struct KeptFeatures {
  std::vector<bool> edge;    // per OpenMesh edge of the mesh (empty: none)
  std::vector<bool> locked;  // per vertex of the mesh (empty: none)
  // No collapse leaves an edge longer than this (0: no bound). The quadric error alone lets
  // the planar parts of a CAD model decimate into triangles many quads wide.
  double max_edge_length = 0.0;
};

// `mesh` collapsed down to `target_faces` faces, or as close as legal collapses get, and rebuilt
// through the checks every input mesh passes (src/mesh/mesh_validation.h), so vertices and faces
// are renumbered and the copy is a mesh like one read from a file. False (and the check's
// message, naming "the decimated copy") when the copy does not pass. With `keep`, the feature
// edges of the copy (per its OpenMesh edge) go to copy_feature_edge when it is given.
bool DecimateMesh(const TriMesh& mesh, size_t target_faces, TriMesh* out, std::string* error,
                  const KeptFeatures* keep = nullptr,
                  std::vector<bool>* copy_feature_edge = nullptr);

}  // namespace ipvf

#endif  // IPVF_MESH_MESH_DECIMATION_H_
