// Curvature constraints (paper §6 "Robustness to input mesh quality", Fig. 8):
// full-frame constraints along the principal curvature directions on the most anisotropic faces.
//
// Per face, the principal curvatures k1 >= k2 and directions d1, d2 come from
// EstimateFaceCurvatures (src/mesh/curvature.h, Rusinkiewicz 2004, default options). The
// anisotropy is
//   A_f = |k1 - k2| / (|k1| + |k2|)   in [0, 1]:
// 0 at umbilics (spheres), 1 where one curvature vanishes (cylinders) and, note, on every
// hyperbolic face (k1 > 0 > k2, e.g. the inner half of a torus), where |k1 - k2| = |k1| + |k2|
// exactly. A_f is compared at a resolution of 1e-12 (rounded to an integer multiple), so that
// values apart only by rounding (a cylinder's k2 is +-1e-16, not 0) tie and go by face id: the
// choice does not depend on the last bits of the arithmetic.
// A face is eligible when A_f > min_anisotropy and its curvature is not negligible:
//   |k1| + |k2| > kNegligibleCurvature / mean edge length,
// i.e. the normal turns by more than 1e-3 rad (0.06 degrees) over a mean edge length; flat faces,
// whose directions are rounding noise, never get a constraint.
//
// Of the eligible faces, the N = max(1, round(fraction * #F)) with the largest A_f are taken
// (#F all the mesh's faces, round half up: fraction 0.1 of 1000 faces is 100), fewer when fewer
// are eligible; order: A_f descending, ties by face id ascending, which is also the output order.
// No spreading: neighbouring faces are taken together when they are the most anisotropic (the
// paper's Fig. 8 shows a handful of scattered crosses; its selection rule is not given).
//
// Each constraint is full, in the iso-line convention of RawConstraint (src/field/constraints.h):
// a = d1 (the direction of maximal curvature), b = d2 (minimal), unit vectors, world coordinates
// in the face plane; PrepareConstraints rotates them to gradients as for any user constraint.
// "Maximal" is the signed maximum: where the surface bends towards its normal (k2 <= k1 <= 0), a is
// the direction of the smaller |k|. The frame {a, b, -a, -b} is the same set either way; the order
// only decides which of u, v follows which direction.
#ifndef IPVF_FIELD_CURVATURE_CONSTRAINTS_H_
#define IPVF_FIELD_CURVATURE_CONSTRAINTS_H_

#include <string>
#include <vector>

#include "field/constraints.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// Below this times 1 / mean edge length, |k1| + |k2| counts as flat.
inline constexpr double kNegligibleCurvature = 1e-3;
// Anisotropies are ranked rounded to a multiple of this.
inline constexpr double kAnisotropyResolution = 1e-12;

// Writes the constraints into *out (replacing its contents); out->size() is the number taken, and
// *num_eligible (when given) the number of faces that passed both thresholds. False with a message
// when fraction is not in (0, 1] (NaN included), min_anisotropy not in [0, 1), or the curvature
// estimate fails. `geometry` must be ComputeMeshGeometry(mesh).
bool CurvatureConstraints(const TriMesh& mesh, const MeshGeometry& geometry, double fraction,
                          double min_anisotropy, std::vector<RawConstraint>* out,
                          std::string* error, int* num_eligible = nullptr);

}  // namespace ipvf

#endif  // IPVF_FIELD_CURVATURE_CONSTRAINTS_H_
