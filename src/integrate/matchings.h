// Matchings and singularities of a frame field (paper §3.2 "Matchings and curl-free sets",
// "Inconsistencies and singularities"; Fig. 6).
//
// A frame's vectors in order are V_f = (alpha_f, beta_f, -alpha_f, -beta_f). Across an interior
// edge f -> g the order-preserving matching with shift k pairs V_f[j] with V_g[j + k mod 4];
// ipvf picks, per edge, the k with the smallest curl (field/curl_measure.h).
#ifndef IPVF_INTEGRATE_MATCHINGS_H_
#define IPVF_INTEGRATE_MATCHINGS_H_

#include <vector>

#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct Matchings {
  std::vector<int> shift;           // per interior edge (MeshGeometry order), f -> g
  std::vector<double> curl;         // per interior edge, not normalized
  std::vector<int> interior_index;  // per OpenMesh edge: index into interior_edges, or -1
};

Matchings ComputeMatchings(const TriMesh& mesh, const MeshGeometry& geometry,
                           const FrameField& field);

struct Singularities {
  std::vector<int> vertex;  // singular vertices, increasing
  std::vector<int> index;   // their indices in quarter turns (+1 = +1/4)
  int index_sum = 0;        // in quarter turns; 4 * chi on a closed mesh (Poincare-Hopf)
  int inconsistent = 0;     // vertices where the composed matching disagrees with the index
};

// For every interior vertex: the composition of the matchings around its one-ring (ccw) and
// the index = (sum over the ring of the field's rotation against the Levi-Civita transport,
// over all four vectors, + 4 * angle defect) / 2 pi. Non-zero index means singular. Boundary
// vertices have an open ring and are never singular (the cut always reaches the boundary).
Singularities ComputeSingularities(const TriMesh& mesh, const MeshGeometry& geometry,
                                   const FrameField& field, const Matchings& matchings);

// How the singularities changed from one field to the next (e.g. between two stages of a
// solve): `born` vertices are singular in `after` but not singular with the same index in
// `before`, `gone` the other way round. A singularity that moves to a neighbouring vertex counts
// once in each; a +/- pair created counts 2 born.
struct SingularityChange {
  int born = 0, gone = 0;
};
SingularityChange CompareSingularities(const Singularities& before, const Singularities& after);

// V_f[j] as a local complex number.
inline std::complex<double> FrameVector(const FrameField& field, int f, int j) {
  const std::complex<double> v = (j & 1) ? field.beta(f) : field.alpha(f);
  return (j & 2) ? -v : v;
}

// The matchings of a 6-field (SmoothestSixField's, or any with alpha + beta + gamma = 0): per
// interior edge f -> g, the shift k in 0..5 of the cyclic 6-set (SixFieldVector,
// field/frame_field.h) that moves f's vectors, transported, least: V_f[j] ~ V_g[j + k mod 6].
// `curl` is left 0: the pipeline measures a 6-field's curl with SixFieldCurl
// (field/curl_measure.h), which does not depend on these matchings.
Matchings ComputeSixFieldMatchings(const TriMesh& mesh, const MeshGeometry& geometry,
                                   const FrameField& field);

// The singularities of a 6-field: the ring walk of ComputeSingularities with the six vectors and
// these matchings; indices are in sixths of a turn (+1 = +1/6), 6 chi in all on a closed mesh.
Singularities ComputeSixFieldSingularities(const TriMesh& mesh, const MeshGeometry& geometry,
                                           const FrameField& field, const Matchings& matchings);
// The same with ComputeSixFieldMatchings.
Singularities ComputeSixFieldSingularities(const TriMesh& mesh, const MeshGeometry& geometry,
                                           const FrameField& field);

}  // namespace ipvf

#endif  // IPVF_INTEGRATE_MATCHINGS_H_
