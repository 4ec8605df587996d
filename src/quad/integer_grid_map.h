// Integer-grid map (paper §6 "Integer rounding", Fig. 12): the seamless
// parameterization of an integrable field, scaled to a global quad size, with every seam
// translation t (psi_g = i^k psi_f + t) and every singular vertex's (u, v) made integer by
// greedy rounding with a re-solve after each batch of fixed values (Bommes et al. 2009, §5).
//
// Departure from Bommes et al.: they fix one variable per re-solve (with a local Gauss-Seidel
// update in between); we fix the batch of the `batch_fraction` of the remaining variables that
// are nearest to an integer, and re-solve the whole Poisson system exactly after every batch,
// so the number of re-solves grows like log(#variables). The system is built and factorized
// once (SeamlessSystem); each re-solve adds the new fixed values as Lagrange rows against the
// kept factor (FixedValueSolver): one triangular solve per new row and per map, instead of a
// whole integration per batch (docs/quads.md section 2).
//
// What is rounded: one copy of every singular vertex first, then one translation per cut
// arc, then the other copies of the singular vertices. Once every singular vertex has an
// integer copy, the translations of the arcs of the cut tree and the other copies follow as
// integers (a leaf arc ending at singularity s has t = (1 - i^k) psi(s); a junction relates
// its arcs' translations with unit coefficients); only the arcs around handles and between
// boundaries are free. Rounding two copies of one vertex first can leave a third quantity at a
// half-integer (t fixed outside (1 - i^k) Z[i]): joint at 3000 quads had 10 such quantities
// and 207 iso-lines lost in the extraction before.
// A batch that adds flipped faces is redone one variable at a time, each rounded to the
// nearest of its four integer neighbours that adds no flip (Bommes et al. round to the
// nearest only and leave flips to the extraction). The authors of the paper used MIQ's
// rounding on their fields and did not ship it.
#ifndef IPVF_QUAD_INTEGER_GRID_MAP_H_
#define IPVF_QUAD_INTEGER_GRID_MAP_H_

#include <string>

#include "field/frame_field.h"
#include "integrate/param_measures.h"
#include "integrate/seamless_integration.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"
#include "quad/detail_sizing.h"
#include "quad/flip_repair.h"
#include "quad/quad_relaxation.h"

namespace ipvf {

struct IntegerGridOptions {
  // The quad edge length, in mean edge lengths of the mesh; or, when target_quads > 0, the
  // scale that gives about that many quads (UV area / 1).
  double quad_size = 4.0;
  long target_quads = 0;
  // Multiplies the scale chosen from quad_size or target_quads (1: as asked; the pipeline's
  // retries at a nearby scale, ComputeQuads).
  double scale_factor = 1.0;
  // How many times the pipeline may round again, to the nearest integers and then at nearby
  // scales, and last with finer quads around the defects (`sizing`), while the quad mesh has
  // defects (ComputeQuads; at most 6 are defined); 0: none. A count, so that every machine
  // gives the same quads.
  int max_retries = 6;
  double batch_fraction = 0.125;  // in (0, 1]; 1 fixes everything after one solve
  // Redo a batch that adds flipped faces one variable at a time, each at the nearest of its
  // four integer neighbours that adds no flip; false: always the nearest (Bommes et al.).
  bool avoid_flips = true;
  // Safety cap of the rounding (seconds, <= 0: none; the pipeline's --quad_time_limit_s): past
  // it, the quantities not yet rounded are rounded to the nearest integers in one batch,
  // without the flip check or further passes, and time_limit_hit says so. A run that hits it
  // is reported as cut short (src/pipeline/run_pipeline.h), never taken as a normal result.
  double time_limit_s = 0.0;
  // The lengths quad_size refers to, when not the rounded mesh's own (the pipeline rounds on
  // the quad-scale design copy, but the quad size is in the input mesh's mean edge lengths):
  // mean edge length and surface area, 0 = those of `geometry`.
  double mean_edge_length = 0.0, surface_area = 0.0;
  // Unfold what rounding folded over (flip_repair.h), keeping every integer quantity.
  bool repair_flips = true;
  // Feature curves the quads must follow: per chain its mesh edges
  // (OpenMesh edge indices). Each edge becomes an iso-line of the map (u or v constant along
  // it, whichever the field gives there; skipped where the field is more than 25 degrees off
  // the edge), and each chain's iso-value is rounded to an integer with the other quantities,
  // so that the quad mesh has edges along the chain.
  std::vector<std::vector<int>> aligned_chains;
  // The last retry's finer quads around the defects (detail_sizing.h; ComputeQuads).
  DetailSizingOptions sizing;
  // After extraction (the pipeline's ComputeIntegerGrid): the quads' corners squared over the
  // surface (quad_relaxation.h; sweeps = 0 keeps the map's own positions).
  QuadRelaxOptions relax;
};

struct IntegerGridMap {
  bool ok = false;
  std::string error;
  double scale = 0.0;             // multiplies the field: one UV unit = one quad edge
  double quads_per_length = 0.0;  // grid lines per unit of 3D length (1 / quad edge length)
  IntegrationResult seamless;     // scaled, before rounding
  IntegrationResult rounded;      // the integer-grid map
  ParamMeasures seamless_measures, rounded_measures;
  int integer_translations = 0;  // seam arcs (one translation each) made integer
  int integer_vertices = 0;      // cut-mesh copies of singular vertices made integer
  int solves = 0;                // maps computed (each one triangular solve with the kept factor)
  int constraint_rows = 0;       // real Lagrange rows of the final map (2 per independent value)
  bool time_limit_hit = false;
  int integer_relations = 0, unresolved_relations = 0;  // integer_relations.h
  // Feature alignment: edges made iso-lines, edges skipped (field off the edge), edges
  // contradicted by the others (not imposed), chains whose iso-values were rounded, and their
  // pieces (one iso-value each: AddAlignments in the .cc says where a chain is cut).
  int aligned_edges = 0, unaligned_edges = 0, unaligned_edges_contradicted = 0;
  int integer_chains = 0, integer_chain_pieces = 0;
  // The flip repair after rounding (rounded_measures are after it).
  FlipRepairReport flip_repair;
  bool avoid_flips = true;  // the options' value this map was rounded with
  // Roundings run for it (the pipeline's ComputeQuads tries the nearest rounding, then nearby
  // scales, when the flip check leaves defects; `solves` and `seconds` then count them all).
  int roundings = 1;
  double scale_factor = 1.0;  // the options' value this map was rounded with
  // Set by the pipeline's ComputeQuads when this map is its last retry's (detail_sizing.h): the
  // faces where the field was scaled up before the map, and the largest factor.
  int finer_faces = 0;
  double finer_max_factor = 1.0;
  int passes = 0;  // extra greedy passes run because quantities were left non-integer
  // Quantities rounded to another of the four integer points around them than the nearest,
  // because the nearest added flipped faces.
  int alternative_roundings = 0;
  // Quantities left non-integer because earlier fixes made an integer value impossible:
  // a singular vertex at the end of a seam arc with rotation i^k satisfies
  // psi = i^k psi + t, so psi is in Z[i] only if t is in (1 - i^k) Z[i] (the Gaussian
  // integers with an even coordinate sum for k = 1, 3); when the other arcs at a cut-graph
  // junction have fixed t first, psi can end at a half-integer point. The rounding then runs
  // again (up to 4 passes) with the quantities left non-integer fixed first, and keeps the
  // best pass; it does not search further.
  int not_integer = 0;
  // Largest distance of a rounded quantity from the nearest integer point after the last
  // solve (0 up to round-off when the map is an integer-grid map).
  double max_integer_residual = 0.0;
  // Fig. 12: per face corner, |(u, v) after - (u, v) before| in quad edges, mean and max,
  // after removing the mean change of each connected component (a translated grid is the
  // same grid).
  double corner_change_mean = 0.0, corner_change_max = 0.0;
  double seconds = 0.0;
};

IntegerGridMap ComputeIntegerGridMap(const TriMesh& mesh, const MeshGeometry& geometry,
                                     const FrameField& field, const IntegerGridOptions& options);

}  // namespace ipvf

#endif  // IPVF_QUAD_INTEGER_GRID_MAP_H_
