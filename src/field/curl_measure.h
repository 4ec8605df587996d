// Geometric curl diagnostics, independent of the solver's energy terms: they work in world
// coordinates from the mesh points and never call cost_functions/.
//
// For an interior edge with unit vector e (3-D) between faces f and g, the order-preserving
// curl is the smallest, over the four cyclic shifts k of (alpha_g, beta_g, -alpha_g, -beta_g)
// (paper Fig. 6), of max(|<alpha_f - v_g[k], e>|, |<beta_f - v_g[k+1], e>|), divided by the
// field's mean length. Zero exactly when the frame field is curl-free with an
// order-preserving matching across that edge (§3.3, Lemma 4.2).
#ifndef IPVF_FIELD_CURL_MEASURE_H_
#define IPVF_FIELD_CURL_MEASURE_H_

#include <vector>

#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct CurlStats {
  double max = 0.0, mean = 0.0;
  int argmax_edge = -1;  // OpenMesh edge index of the worst edge
  // The same over edges that do not join two constrained faces (docs/paper_notes.md item 17:
  // adjacent constraints that disagree leave a floor no curl-free field can go under).
  double max_unconstrained_pairs = 0.0, mean_unconstrained_pairs = 0.0;
  int num_edges = 0;
};

// The order-preserving matching of one edge: the shift k in 0..3 such that alpha_f matches
// v_g[k] and beta_f matches v_g[k+1], v_g = (alpha_g, beta_g, -alpha_g, -beta_g), with the
// smallest curl max(|<alpha_f - v_g[k], e>|, |<beta_f - v_g[k+1], e>|) (written to *curl,
// not normalized). All vectors in world coordinates, e the unit edge vector.
int BestOrderPreservingShift(const Eigen::Vector3d& e, const Eigen::Vector3d& alpha_f,
                             const Eigen::Vector3d& beta_f, const Eigen::Vector3d& alpha_g,
                             const Eigen::Vector3d& beta_g, double* curl);

// The unit 3-D vector of an interior edge, v0 -> v1, from the mesh points.
Eigen::Vector3d EdgeDirection(const TriMesh& mesh, const InteriorEdge& edge);

// Per interior edge (in the order of MeshGeometry::interior_edges), the relative curl.
std::vector<double> OrderPreservingCurl(const TriMesh& mesh, const MeshGeometry& geometry,
                                        const FrameField& field);

// The same for a 6-field (docs/n_polyvectors.md; alpha, beta, gamma = -alpha - beta): per
// interior edge, the smallest over the six cyclic shifts k of max_j |<V_f[j] - V_g[j + k], e>|
// (V = SixFieldVector's counter-clockwise 6-set, j over alpha, -gamma, beta), divided by the
// field's mean |alpha|, |beta|. Zero exactly when the 6-field is curl-free with an
// order-preserving matching across that edge.
std::vector<double> SixFieldCurl(const TriMesh& mesh, const MeshGeometry& geometry,
                                 const FrameField& field);

// `constrained` may be empty (no face constrained).
CurlStats SummarizeCurl(const MeshGeometry& geometry, const std::vector<double>& curl,
                        const std::vector<bool>& constrained);

}  // namespace ipvf

#endif  // IPVF_FIELD_CURL_MEASURE_H_
