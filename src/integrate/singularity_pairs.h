// Cancelling pairs of opposite singularities closer than a quad edge.
// A +1/4 and a -1/4 singularity a fraction of a quad edge apart cannot both be vertices of a
// quad mesh of that size: rounding puts them on the same or on neighbouring integer points,
// and the map between them folds (demosthenes-low-res at 3000 quads on the smoothed copy: 27
// singularities, 10 of them in such pairs, 7 flips after rounding). Their indices sum to 0, so
// a field without either exists around them: the field is re-solved in a region around each
// pair with the field outside it as boundary values (the smoothness energy of the initial
// field, Eq. 17/18 on the PolyVector coefficients C0 and C2), and the result kept when the pair
// is gone and no singularity appeared in the region. Larger clusters whose indices sum to -1, 0
// or +1 (a +2/4 with two -1/4, or +1/4 -1/4 -1/4) are re-solved the same way, with their index
// moved to one of them along the shortest paths. Same-sign clusters (e.g. the eight -1/4 around
// a screw hole smaller than a quad) are not touched: their indices do not cancel.
#ifndef IPVF_INTEGRATE_SINGULARITY_PAIRS_H_
#define IPVF_INTEGRATE_SINGULARITY_PAIRS_H_

#include <vector>

#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct PairCancellation {
  int close_pairs = 0;  // +1/4 and -1/4 singularities closer than the distance
  int cancelled = 0;    // of those, removed
  int singularities_before = 0, singularities_after = 0;
  double seconds = 0.0;
};

// Cancels the +/- pairs of `field` closer than `distance` (edge-path length) on `mesh`;
// `fixed` faces (constraints) keep their frames. fixed and field have one entry per face.
PairCancellation CancelSingularityPairs(const TriMesh& mesh, const MeshGeometry& geometry,
                                        const std::vector<bool>& fixed, double distance,
                                        FrameField* field);

struct ClusterCancellation {
  // Clusters of singularities closer than the distance (more than a pair, or a pair with another
  // singularity too near for the pairs' region) whose indices sum to -1, 0 or +1, and those
  // made one singularity of that index (or none).
  int close_clusters = 0, cancelled_clusters = 0;
  int singularities_before = 0, singularities_after = 0;
  double seconds = 0.0;
};

// What the pairs leave (run it after CancelSingularityPairs): mixed-sign groups of three or more
// singularities within a quad edge, which rounding puts on one integer point and folds quads
// over (docs/quads.md section 1 has the measurements). Same arguments as CancelSingularityPairs.
ClusterCancellation CancelSingularityClusters(const TriMesh& mesh, const MeshGeometry& geometry,
                                              const std::vector<bool>& fixed, double distance,
                                              FrameField* field);

}  // namespace ipvf

#endif  // IPVF_INTEGRATE_SINGULARITY_PAIRS_H_
