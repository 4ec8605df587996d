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
// The constraints are never rescaled here: they keep the lengths PrepareConstraints gave them
// (one global factor for the whole problem, relative lengths as the user gave them), and the
// interpolated field meets them at that length. Components without a constraint that holds a
// length are scaled to unit mean length (ScaleToConstraints: the one rule for a solve's length
// scale, docs/paper_notes.md item 6).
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
  // Per component: the factor ScaleToConstraints multiplied the field by (1 on components with
  // constraints that hold a length, which the interpolation meets at their own length).
  std::vector<double> component_scale;
  double seconds = 0.0;
};

// The initial field z^(0) (paper §5): the constrained components by linear least squares in
// (C0, C2), meeting the constraints at their given length; the others as the smoothest cross
// field; then ScaleToConstraints (`partial_holds_length` is its argument).
bool ComputeInitialField(const MeshGeometry& geometry, const std::vector<int>& component_of_face,
                         int num_components, const std::vector<FaceConstraint>& constraints,
                         bool partial_holds_length, FrameField* field, InitialFieldInfo* info,
                         std::string* error);

// The smoothest 6-field (docs/n_polyvectors.md section 6), with no constraints: on every
// component the regular unit 6-set {±alpha, ±beta, ±gamma}, beta = omega^2 alpha,
// gamma = omega^4 alpha (omega = e^{i pi/3}; alpha + beta + gamma = 0, Im(beta conj(alpha)) > 0),
// whose sixth power c = alpha^6 is the smallest eigenvector of the connection Laplacian with
// t_fg^6 (Knöppel et al. 2013, as the cross field with t^4). The frame field's two vectors are
// alpha and beta. The initial field of `ipvf --n=6` (src/pipeline/design_copy.cc).
// With constraints (their alpha, and beta for full ones, as ComputeInitialField takes them), a
// component that has some gets the regular 6-set whose alpha^6 is the smoothest with the
// constraints' directions fixed (ConstrainedSixField in the .cc), the constrained faces their
// constraints, and then ScaleToConstraints as for frames.
bool SmoothestSixField(const MeshGeometry& geometry, const std::vector<int>& component_of_face,
                       int num_components, FrameField* field, InitialFieldInfo* info,
                       std::string* error, const std::vector<FaceConstraint>& constraints = {},
                       bool partial_holds_length = false);

// The one rule for the length scale a solve starts at (docs/paper_notes.md item 6), applied to
// every field a solve starts from (computed, read with --init_field, carried to a copy). The
// constraints keep their lengths; each connected component of `field` is multiplied by one
// factor, so that
//  - on a component with constraints that hold a length (full ones; partial ones too when
//    `partial_holds_length`, Eq. 23's vector form), the field's vectors there have those
//    constraints' mean length (alpha and beta of a full one, alpha of a partial one); a field
//    interpolated from them already does, and its factor is then exactly 1;
//  - on any other component (no constraints, or only direction-only partial ones, which say
//    nothing about length), the field has unit mean length (|alpha| + |beta|) / 2.
// The barrier's s (Eq. 22) is a squared length in that unit. Returns the factors per component.
std::vector<double> ScaleToConstraints(const std::vector<int>& component_of_face,
                                       int num_components,
                                       const std::vector<FaceConstraint>& constraints,
                                       bool partial_holds_length, FrameField* field);

// Roots of z^4 + C2 z^2 + C0 (Eq. 17) as a frame with Im(beta conj(alpha)) > 0; *nudged when
// the roots are degenerate and replaced by a cross.
void FrameFromCoefficients(std::complex<double> c0, std::complex<double> c2,
                           std::complex<double>* alpha, std::complex<double>* beta, bool* nudged);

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
