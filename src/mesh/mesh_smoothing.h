// A smoothed copy of a mesh with the same connectivity (quad-scale field design): one step of
// implicit mean-curvature flow with the original cotangent Laplacian (Desbrun et al. 1999),
//   (M + t L) X = M X0,
// M the barycentric vertex areas, L the cotangent Laplacian (positive semi-definite), t a
// squared length. A surface oscillation of wavelength lambda is damped by 1 / (1 + t (2 pi /
// lambda)^2): detail much finer than sqrt(t) goes, shapes much larger than it stay, shrunk a
// little (a sphere of radius R by 1 / (1 + 2 t / R^2)). Boundaries are free (natural boundary
// conditions): an open boundary moves inwards too.
#ifndef IPVF_MESH_MESH_SMOOTHING_H_
#define IPVF_MESH_MESH_SMOOTHING_H_

#include <string>

#include "mesh/tri_mesh.h"

namespace ipvf {

// Writes the smoothed copy into *smoothed (a copy of `mesh` with moved points; t <= 0 or NaN:
// an unchanged copy). False with a message when the solve fails.
bool ImplicitSmoothing(const TriMesh& mesh, double t, TriMesh* smoothed, std::string* error);

}  // namespace ipvf

#endif  // IPVF_MESH_MESH_SMOOTHING_H_
