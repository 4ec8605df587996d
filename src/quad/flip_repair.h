// Flip repair after rounding. Rounding moves singular vertices and seam
// translations to integers and re-solves the least-squares map, which does not know about
// orientation: next to a rounded singularity a few triangles can fold over (horsers at quad
// size 1 before the flip check, 129110__sf at 1000 quads: 182). The repair moves the UVs of
// the vertices around the folded faces, with every integer quantity kept (singular vertices
// stay where they are, every seam transition psi_g = i^k psi_f + t keeps its integer t), and
// minimizes the integration's Poisson energy plus a fold penalty (cost_functions/
// uv_fold_term.h) with Ceres, raising the penalty until no face there is folded, and widening
// the region when that is not enough. What it cannot unfold (e.g. a face between two
// singularities rounded to the same integer point) is left and counted.
// Departure from the paper: §6 "Integer rounding" applies Bommes et al. 2009's rounding and
// reports the inversions it introduces (Fig. 12); it does not repair them. The repair is ours,
// so that a quad mesh comes out (docs/quads.md section 3).
#ifndef IPVF_QUAD_FLIP_REPAIR_H_
#define IPVF_QUAD_FLIP_REPAIR_H_

#include <vector>

#include "integrate/seamless_integration.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

struct FlipRepairOptions {
  int rounds = 4;  // region widenings
  int rings = 2;   // vertex rings around the folded faces in the first round (+1 per round)
  // A face counts as unfolded when its UV area is at least this fraction of the area the
  // field gives it (A_f Im(beta~ conj(alpha~))).
  double min_area_fraction = 0.05;
};

struct FlipRepairReport {
  int flips_before = 0, flips_after = 0;
  int rounds = 0;          // regions solved
  int moved_vertices = 0;  // mesh vertices whose UVs changed (largest region)
  double seconds = 0.0;
};

// Repairs `param` in place. fixed_vertex: per mesh vertex, whether its UVs must stay (the
// singular vertices). The mesh and geometry are the ones the map was computed on.
FlipRepairReport RepairFlips(const TriMesh& mesh, const MeshGeometry& geometry,
                             const std::vector<bool>& fixed_vertex,
                             const FlipRepairOptions& options, Parameterization* param);

}  // namespace ipvf

#endif  // IPVF_QUAD_FLIP_REPAIR_H_
