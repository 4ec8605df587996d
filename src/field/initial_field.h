// The initial field z^(0) (paper §5 "To compute the initial guess", after Diamanti et al. 2014).
//
// Per face the frame polynomial z^4 + C2 z^2 + C0 (Eq. 17) is interpolated by minimizing the
// coefficient Dirichlet energy (the smoothness term of Eq. 18 with w_s = 1)
//   sum_e |C0_f t^4 - C0_g|^2 + |C2_f t^2 - C2_g|^2
// subject to the constraints as linear equalities, eliminated by substitution:
//   full constraint (a, b):  C0 = a^2 b^2 and C2 = -(a^2 + b^2) are fixed;
//   partial constraint a:    a is a root, a^4 + C2 a^2 + C0 = 0, so C0 = -a^4 - a^2 C2.
// One sparse Cholesky solve (CHOLMOD). Then per face the roots, alpha and beta ordered so
// that Im(beta conj(alpha)) > 0 (Eq. 15); on a constrained face alpha is the constraint.
//
// A connected component without constraints gets the smoothest cross field (Knöppel et al.
// 2013): the eigenvector of the smallest eigenvalue of the 4-connection Laplacian on
// c = alpha^4 (the C0 part of the energy above), by inverse power iteration with one
// factorization; per face alpha = (c/|c|)^(1/4) (unit length, the eigenvector's direction only)
// and beta = i alpha.
//
// Finally each component is scaled to unit mean length (barrier scale, docs/paper_notes.md item 6),
// and the constraints on it by the same factor, so that z^(0) still meets them exactly.
#ifndef IPVF_FIELD_INITIAL_FIELD_H_
#define IPVF_FIELD_INITIAL_FIELD_H_

#include <complex>
#include <string>
#include <vector>

#include "field/constraints.h"
#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"

namespace ipvf {

struct InitialFieldInfo {
  int constrained_components = 0;
  int cross_field_components = 0;  // solved by the Knöppel eigenvector
  int power_iterations = 0;
  int nudged_faces = 0;     // degenerate roots replaced by a local cross
  int perturbed_faces = 0;  // PerturbField (--init_noise)
  // Per component: the factor the field was scaled by so that its mean vector length is 1
  // (NormalizePerComponent); the constraints must be scaled by it too (ScaleConstraints).
  std::vector<double> component_scale;
  double seconds = 0.0;
};

// The initial field z^(0) (paper §5): the constrained components by linear least squares in
// (C0, C2), the others as the smoothest cross field; normalized per component to mean length 1.
// The constraints are read, not changed: scale them with info->component_scale.
bool ComputeInitialField(const MeshGeometry& geometry, const std::vector<int>& component_of_face,
                         int num_components, const std::vector<FaceConstraint>& constraints,
                         FrameField* field, InitialFieldInfo* info, std::string* error);

// Multiplies every constraint by its component's scale, so that the initial field meets it.
void ScaleConstraints(const std::vector<double>& component_scale,
                      const std::vector<int>& component_of_face,
                      std::vector<FaceConstraint>* constraints);

// Roots of z^4 + C2 z^2 + C0 (Eq. 17) as a frame with Im(beta conj(alpha)) > 0; *nudged when
// the roots are degenerate and replaced by a cross.
void FrameFromCoefficients(std::complex<double> c0, std::complex<double> c2,
                           std::complex<double>* alpha, std::complex<double>* beta, bool* nudged);

// Rescales each component of `field` to unit mean length (|alpha| + |beta|) / 2.
// Returns the factors per component.
std::vector<double> NormalizePerComponent(const std::vector<int>& component_of_face,
                                          int num_components, FrameField* field);

// Makes Im(beta conj(alpha)) > 0 on every face of a given field: flips beta where the order
// is reversed; where alpha and beta are (nearly) parallel, replaces beta by i alpha |beta|/|alpha|.
// Returns the number of faces changed in the second way.
int RepairOrientation(FrameField* field);

// Noise in the initial guess (paper §6 "Robustness to the initial guess", Fig. 10: "we add 50%
// noise to the starting point"): on every face not marked in `keep` (constrained faces keep
// their value), alpha and beta each move by a vector of length fraction * |vector| in a
// uniformly random direction (std::mt19937 seeded with `seed`, so a run is reproducible). A
// draw that would reverse the frame's order (Eq. 15) is drawn again, up to 16 times, then the
// face is left unperturbed. Returns the number of faces perturbed. The paper does not say how
// its noise is distributed; this is our reading of "50%".
int PerturbField(double fraction, unsigned seed, const std::vector<bool>& keep, FrameField* field);

}  // namespace ipvf

#endif  // IPVF_FIELD_INITIAL_FIELD_H_
