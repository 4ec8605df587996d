// Quad relaxation after extraction. The extracted
// quad vertices sit exactly on the integer points of the map, so every quad corner inherits the
// parameterization's shear: the integrable field is not orthogonal where curl-freeness needs it
// not to be (paper §5, the barrier of Eq. 22 only bounds the angle), and the rounding moves the
// map near singularities. The relaxation moves each interior vertex over the input surface to
// square its corners, without changing the quad mesh's connectivity. It descends on the sum over
// all corners of cos^2(corner angle) (0 at a right angle, growing with |angle - 90 deg|, no
// trigonometry), one vertex at a time (Gauss-Seidel sweeps; a move changes only the corners
// next to the vertex, so it is kept only if it lowers their sum, and the total cannot rise):
//
//  - the step is Newton's on that sum as a function of v's offset in the tangent plane at v
//    (gradient and 2x2 Hessian from central differences; steepest descent where the Hessian is
//    not positive definite), at most a third of the mean edge, backtracked. The angle-based
//    target of Zhou and Shimada 2000 (v rotated about each neighbour onto the bisector of the
//    angle there) was tried first and dropped: alone it drifts on a curved surface, and as a
//    first trial under the descent test it slows the convergence (docs/quads.md section 5);
//  - every trial is projected to the closest point of the input triangle mesh, searched
//    locally around the triangle the vertex was on (a walk over the one-ring faces of its
//    corners), so a vertex never jumps to another sheet of a thin part;
//  - and kept only if the smallest scaled Jacobian of the faces around v (against the surface
//    normal under each corner and against the face's own normal) does not fall below
//    min(its value before, min_scaled_jacobian): relaxation never folds a quad and never makes
//    the worst corner there worse than it was, unless it stays above the threshold.
//
// Fixed: boundary vertices, vertices on the feature curves the quads follow (they stay on the
// curve), and vertices whose faces do not close a fan around them (next to a defect).
// Not in the paper: §6 ("Integer rounding") rounds the map with Bommes et al. 2009 and says no
// more about the quads. The relaxation is ours (docs/quads.md section 5), with
// --quad_relax_sweeps=0 as the way back to the map's own positions.
#ifndef IPVF_QUAD_QUAD_RELAXATION_H_
#define IPVF_QUAD_QUAD_RELAXATION_H_

#include <vector>

#include "mesh/tri_mesh.h"
#include "quad/quad_extraction.h"

namespace ipvf {

struct QuadRelaxOptions {
  int sweeps = 100;  // at most this many passes over the free vertices (0: the map's positions)
  // Stop when a sweep lowers the sum of cos^2(corner angle) by less than this fraction of it.
  double min_sweep_decrease = 2e-3;
  // A move may lower the smallest scaled Jacobian of the faces around a vertex only while it
  // stays at or above this value.
  double min_scaled_jacobian = 0.5;
};

struct QuadRelaxReport {
  int sweeps = 0;
  int free_vertices = 0, fixed_vertices = 0;
  long accepted_moves = 0, rejected_moves = 0;
  // Over the quads' corners: mean |corner angle - 90 deg|, and the smallest scaled Jacobian
  // ((e1 x e2) . n / |e1||e2|, the smaller with n the input surface's normal under the corner
  // and with n the quad's Newell normal), before and after (measured here, independently of
  // benchmarks/quad_quality).
  double angle_deviation_before = 0.0, angle_deviation_after = 0.0;
  double min_scaled_jacobian_before = 0.0, min_scaled_jacobian_after = 0.0;
  double seconds = 0.0;
};

// Moves quads->vertices in place (connectivity unchanged). `quads->mesh_face` must hold each
// vertex's triangle of `mesh` (ExtractQuads fills it) and is updated. feature_edge: per
// OpenMesh edge of `mesh`, whether it lies on a followed feature curve (empty: none).
QuadRelaxReport RelaxQuads(const TriMesh& mesh, const std::vector<bool>& feature_edge,
                           const QuadRelaxOptions& options, QuadMesh* quads);

// Whether quad vertex v lies on a followed feature curve of `mesh` (the relaxation keeps it
// there): made at an input vertex with a feature edge, or on a feature edge of its triangle
// (quads.mesh_face; distance to the edge's line ~ 0).
bool OnFeatureCurve(const TriMesh& mesh, const std::vector<bool>& feature_edge,
                    const QuadMesh& quads, size_t v);

}  // namespace ipvf

#endif  // IPVF_QUAD_QUAD_RELAXATION_H_
