// The pipeline as stages the tools share, each a function from its inputs to its own result:
//   ReadMeshInput       inputs -> MeshInput (mesh, geometry, components)
//   GatherConstraints   MeshInput -> ConstraintSet (the user's file, strokes, features, curvature)
//   DesignInitialField  MeshInput, ConstraintSet -> InitialFieldResult (quad-scale design copy,
//                       the constraints the solve takes, the initial field)
//   SolveField          SolveDomain, InitialFieldResult -> SolveResult (stages, stopping test)
//   ComputeQuads        SolveDomain, field -> QuadResult (integer-grid map, quads, relaxation)
//   ResultsOnMesh       all of the above -> MeshResults (a design copy's results on the mesh)
// A file each in src/pipeline/ (prepare_inputs, design_copy, solve_field, quad_stage,
// mesh_results); RunPipeline (run_pipeline.h) runs them in order.
// FieldRun holds them all for the report, the output files and the pictures; no stage writes
// another's result.
#ifndef IPVF_PIPELINE_FIELD_PIPELINE_H_
#define IPVF_PIPELINE_FIELD_PIPELINE_H_

#include <functional>
#include <string>
#include <vector>

#include "field/constraints.h"
#include "field/curl_measure.h"
#include "field/feature_constraints.h"
#include "field/frame_field.h"
#include "field/initial_field.h"
#include "integrate/param_measures.h"
#include "integrate/seamless_integration.h"
#include "integrate/singularity_pairs.h"
#include "mesh/features.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"
#include "quad/integer_grid_map.h"
#include "quad/quad_defects.h"
#include "quad/quad_extraction.h"
#include "quad/quad_projection.h"
#include "solve/problem_builder.h"
#include "solve/staged_solver.h"

namespace ipvf {

struct FieldInputs {
  // The field's symmetry (--n): 4, frames; 6, 6-fields (docs/n_polyvectors.md; field-only runs,
  // constraints from a file only, for now). Set from SolverOptions::n (EffectiveOptions).
  int n = 4;
  std::string mesh_path;
  MeshRepair repair;               // --repair: what may be changed in a defective mesh
  std::string constraints_path;    // text format; empty = none
  std::string constraints_b_path;  // DMAT pair; empty = none
  std::string constraints_bc_path;
  int constraints_dmat_level = 2;  // 2 full frames, 1 first vector only
  std::string init_field_path;     // .rawfield; empty = computed initial field
  // "gradient": the file holds gradient vectors (as ipvf writes them); "isoline": it holds
  // iso-line directions like constraints, rotated by pi/2 on reading.
  std::string init_field_convention = "gradient";
  // Quads at a size: with quad_size > 0 (in mean edge lengths) or
  // target_quads > 0, the field is designed for that scale (DesignMesh) on a copy of the mesh
  // smoothed with t = design_smoothing * L^2, L the quad edge length; design_smoothing < 0:
  // chosen per mesh (DesignMesh::ladder); 0: on the mesh itself (with cancel_pairs = false:
  // exactly as without quads).
  double quad_size = 0.0;
  long target_quads = 0;
  double design_smoothing = -1.0;
  // On the design copy, cancel +/- singularity pairs closer than a quad edge in the initial
  // field and between solver stages (src/integrate/singularity_pairs.h).
  bool cancel_pairs = true;
  // Feature curves (sharp edges, boundaries) the field follows (constraints on the faces next
  // to them, src/field/feature_constraints.h) and, with quads, the quad edges follow.
  FeatureOptions features;
  // Strokes drawn on the surface (src/field/strokes.h): partial constraints along them.
  std::string strokes_path;
  // Curvature constraints (src/field/curvature_constraints.h, paper Fig. 8): full frames along
  // the principal directions on this fraction of the most anisotropic faces (0: none).
  double curvature_fraction = 0.0;
  double curvature_min_anisotropy = 0.5;
  // Noise in the initial guess (paper Fig. 10; PerturbField in src/field/initial_field.h): a
  // fraction of each free face's vector lengths, seeded; 0 none.
  double init_noise = 0.0;
  unsigned init_noise_seed = 1;
  // Whether a partial constraint holds a length, for the field's scale (ScaleToConstraints):
  // true when the solve holds it as a vector (SolverOptions::partial_constraints == kVector, set
  // from the same flag); false for the direction-only default.
  bool partial_holds_length = false;
};

// Where the constraints came from: per source, how many faces it
// constrained, and how many of its faces another source had taken first (the order is the
// user's file, strokes, sharp edges and boundaries, curvature; an earlier one wins).
struct ConstraintSources {
  int user = 0;
  int strokes = 0, strokes_overlapping = 0;
  int curvature = 0, curvature_overlapping = 0, curvature_eligible = 0;
};

// The paper's stopping test (§5 "Implementation details"): integrate the field and stop when the
// parameterization has no flipped face and its mean Poisson error is below the threshold.
struct StoppingTest {
  bool enabled = true;
  double poisson_error = 1e-3;  // the paper's; it also reports 5e-3 as "no visible misalignment"
  // Strict test (DEPARTURE FROM THE PAPER, the default; README departure 11): also the largest
  // relative order-preserving curl, edges between two constrained faces left out (report:
  // curl_max_excluding_constrained_pairs), below this; 0: off (the paper's test alone,
  // configs/paper.flags and quad mode, QuadModeDefaults).
  double curl_max = 1e-3;
};

struct IntegrationSummary {
  bool ok = false;
  int singularities = 0, index_sum = 0;
  // In a solve's stage: the singularities born and gone since the stage before (the starting
  // field's before the first; CompareSingularities). -1 outside a solve.
  int singularities_born = -1, singularities_gone = -1;
  ParamMeasures measures;
  double seconds = 0.0;  // IntegrateField; the split below, then the measures
  double topology_seconds = 0.0, elimination_seconds = 0.0, assembly_seconds = 0.0,
         factorization_seconds = 0.0, measure_seconds = 0.0;
};

struct FieldDiagnostics {
  CurlStats curl;
  TermMeasures terms;
  bool has_terms = true;  // false for a 6-field: `terms` are the frame terms' (not written)
  LengthStats length;
  double min_orientation = 0.0;
  int reversed_faces = 0;          // Im(beta conj(alpha)) <= 0
  IntegrationSummary integration;  // when the stage was integrated
};

// The quad-scale design. Singularities closer together than a quad edge
// cannot all become vertices of a quad mesh; on scanned or detailed meshes the smoothest field
// puts them one to a few triangles apart (demosthenes-low-res: 133, median nearest-neighbour
// distance 0.46 quad edges at quad size 2). With quads asked for, the whole field stage
// (initial field, solve, integration, rounding) runs on a copy of the mesh smoothed at the
// quad scale (src/mesh/mesh_smoothing.h), with the same faces, so that detail finer than a
// quad no longer shapes the field; the results come back to the mesh exactly
// (src/field/field_transfer.h: curl-free stays curl-free, the UVs are the same). Designing
// only the initial field on the smoothed copy is not enough: the solve on the mesh brings the
// singularities back (demosthenes: 21 on the smoothed copy, 76 after one stage, 127 at the
// end).
struct DesignMesh {
  bool active = false;  // the field is designed for the quad scale
  bool cancel_pairs = true;
  double length = 0.0;  // the quad edge length L it is designed for (world units)
  double t = 0.0;       // smoothing time, a squared length (factor * L^2); 0: no copy
  double factor = 0.0;  // the smoothing factor chosen
  // Every factor tried: its t, the initial field's singularities and how many of them have
  // another closer than L / 2 (the choice: the first with none, else the fewest).
  struct Rung {
    double factor = 0.0, t = 0.0;
    int singularities = 0, close = 0;
  };
  std::vector<Rung> ladder;
  TriMesh mesh;
  MeshGeometry geometry;
  int folded_faces = 0;         // faces whose normal turned by more than 90 degrees
  double min_area_ratio = 0.0;  // smallest face area on the copy / on the mesh
  int halvings = 0;             // times t was halved because the copy had degenerate faces
  // Singularities of the initial field on the mesh (before) and on the copy (after).
  int singularities_on_mesh = 0, singularities_on_copy = 0;
  // +/- pairs closer than a quad edge in the copy's initial field, and how many were cancelled
  // (src/integrate/singularity_pairs.h); singularities_on_copy is after that.
  PairCancellation pairs;
  ClusterCancellation clusters;  // on the chosen copy, after its pairs
  double seconds = 0.0;
};

// Stage 1: the mesh as read and validated (repaired with --repair), its geometry and its
// connected components.
struct MeshInput {
  TriMesh mesh;
  std::vector<std::string> warnings;  // input repairs (one line each), also in report.json
  MeshGeometry geometry;
  std::vector<int> component_of_face;
  int num_components = 0;
};

// Stage 2: the constraints of every source on the mesh, as given (not yet at the field's
// scale).
struct ConstraintSet {
  std::vector<RawConstraint> raw;  // every source in order, as read or generated
  std::string source;              // the file errors name
  std::vector<FaceConstraint> constraints;
  // With strokes, features or curvature constraints: all constraints as the solve uses them
  // (every source, the text format's convention), written to constraints.txt; else empty.
  std::vector<RawConstraint> generated;
  std::vector<bool> constrained;  // per face
  ConstraintSources sources;
  Features features;  // the feature curves followed
  FeatureConstraintCounts feature_counts;
  std::vector<std::string> warnings;  // about the features (FeatureWarnings; also in report.json)
};

// Stage 3: where the field stage runs (the design copy when there is one, else the mesh), the
// constraints the solve takes there (at the length PrepareConstraints gave them, on the mesh or
// carried to the copy; never rescaled), and the initial field at their length scale
// (ScaleToConstraints).
struct InitialFieldResult {
  DesignMesh design;
  std::vector<FaceConstraint> solve_constraints;
  FrameField field;  // on the solve mesh
  InitialFieldInfo info;
  std::string source;  // "constraints", "cross field", "file"
  FieldDiagnostics diagnostics;
  std::vector<std::string> warnings;  // about the design (also in report.json)
  int n = 4;                          // FieldInputs::n: the field is a 6-field when 6

  bool has_copy() const { return design.active && design.t > 0.0; }
};

// The mesh the field stage runs on and what it needs of the stages before: a view, valid while
// the MeshInput, ConstraintSet and InitialFieldResult it was made from live.
struct SolveDomain {
  const TriMesh& mesh;
  const MeshGeometry& geometry;
  const std::vector<FaceConstraint>& constraints;  // at the field's scale
  const std::vector<bool>& constrained;            // per face
  int n = 4;                                       // InitialFieldResult::n
};
SolveDomain DomainOf(const MeshInput& input, const ConstraintSet& constraints,
                     const InitialFieldResult& initial);

// Stage 4: the staged solve from the initial field.
struct SolveResult {
  FrameField field;  // the returned field: the last stage's, or the initial field
  std::vector<FieldDiagnostics> stage_diagnostics;
  SolveReport report;
  // The integration of the returned field, and its measures.
  IntegrationResult integration;
  ParamMeasures measures;
  bool stopping_test_met = false;
  double stop_curl = 0.0;  // StoppingTest::curl_max of the run (0: the paper's test alone)
  // Quad-scale design: pairs and clusters cancelled again between stages.
  int pair_cancellations = 0;
  // The first stage with the matched-curl term on (SolverOptions::w_matched_curl), or -1.
  int matched_curl_stage = -1;
};

// Stage 4a, before the solve with quads (src/pipeline/proxy_solve.h): the solve on a decimated
// copy whose field the solve on the mesh starts from.
struct ProxyOptions {
  // Faces of the proxy per quad asked for (0: no proxy), and at least this many: the proxy
  // must carry the shape as well as the quads (fertility_tri at 1000 quads on a proxy of 4,000
  // faces: holes in the quad mesh, 6 boundary edges; on 6,000: none).
  double faces_per_quad = 3.0;
  long min_faces = 8000;
};

struct ProxyResult {
  bool used = false;    // the solve on the mesh starts from the proxy's field
  std::string skipped;  // why there is no proxy (empty when used or not asked for)
  long target_faces = 0;
  TriMesh mesh;
  MeshGeometry geometry;
  // With feature curves followed: the proxy's (the mesh's chains that its decimation kept) and
  // the constraints along them; else none.
  Features features;
  std::vector<FaceConstraint> constraints;
  std::vector<bool> constrained;  // per proxy face
  SolveResult solve;              // on the proxy (from the solve mesh's initial field, resampled)
  FrameField warm_start;          // the proxy's field resampled to the solve mesh
  double w_smooth_next = 0.0;     // the smoothness weight the solve on the mesh starts at
  // Singular vertices of the solve mesh's initial field, of the proxy's solved field, and of the
  // warm start on the solve mesh.
  int singularities_initial = 0, singularities_proxy = 0, singularities_warm_start = 0;
  int repaired_faces = 0;  // of the warm start, whose order Im(beta conj(alpha)) was restored
  // seconds: all of it, the solve included (also when it failed and the proxy is not used).
  double decimation_seconds = 0.0, seconds = 0.0;
};

// Stage 5: the integer-grid map of the returned field and the quad mesh extracted from it (on
// the mesh: same faces, same UVs), relaxed.
struct QuadResult {
  bool ran = false;  // the quad stage was run (quads asked for, and a parameterization to round)
  bool ok = false;   // the map exists (grid.ok); else error says why
  std::string error;
  IntegerGridMap grid;
  QuadMesh quads;
  QuadExtractionReport report;
  QuadRelaxReport relax;
  QuadProjectionReport projection;  // with quads made on the proxy: onto the input
  QuadDefects defects;              // of the written quads (after the relaxation)
  bool time_limit_hit = false;      // the safety cap cut a rounding or the retries short
};

// Stage 6: the returned field, the integration and the integer-grid map in the mesh's frames and
// measured on the mesh (the UVs are the same; the fields go by the gradient transfer); a copy
// of the stage results when the field stage ran on the mesh itself.
struct MeshResults {
  // The quads were made on the proxy (FieldRun::quads_on_proxy): every result below is the
  // proxy's, on its faces (ResultsMesh), and only the quads are on the input.
  bool on_proxy = false;
  FrameField field;
  IntegrationResult integration;
  ParamMeasures measures;
  IntegerGridMap grid;           // when QuadResult::ok
  FieldDiagnostics diagnostics;  // of `field`, on the mesh
};

// Every stage's result: what the report, the output files and the pictures read.
struct FieldRun {
  // With a proxy, the field, the integer-grid map and the quads were made on the proxy, and the
  // quads put on the input's surface (PipelineOptions::quads_on_proxy): `solve` is then the
  // proxy's own solve, and there was no solve on the mesh.
  bool quads_on_proxy = false;
  MeshInput input;
  ConstraintSet constraints;
  InitialFieldResult initial;
  ProxyResult proxy;  // with --quad_size / --target_quads and a mesh finer than the quads
  SolveResult solve;
  QuadResult quad;  // with --quad_size / --target_quads
  MeshResults on_mesh;
};

// Stages 1-3. On failure: false and one line naming the file and the problem.
bool ReadMeshInput(const FieldInputs& inputs, MeshInput* input, std::string* error);
bool GatherConstraints(const FieldInputs& inputs, const MeshInput& input, ConstraintSet* result,
                       std::string* error);
bool DesignInitialField(const FieldInputs& inputs, const MeshInput& input,
                        const ConstraintSet& constraints, InitialFieldResult* result,
                        std::string* error);
// Stages 1-3 into run->input, run->constraints and run->initial.
bool PrepareField(const FieldInputs& inputs, FieldRun* run, std::string* error);
// The quad edge length asked for (--target_quads or --quad_size; 0 without quads):
// sqrt(area / target_quads), or quad_size mean edge lengths.
double QuadEdgeLength(const FieldInputs& inputs, const MeshGeometry& geometry);
// The same rule from the numbers (the quad stage's, on its rounding options).
double QuadEdgeLength(long target_quads, double quad_size, double mean_edge_length,
                      double surface_area);
// The warnings of stages 1-3, in order: input repairs, features, the design (for stderr and
// report.json).
std::vector<std::string> PrepareWarnings(const FieldRun& run);

// Diagnostics of a field of the solve (on the design copy when there is one); DiagnoseOn, of a
// field on any mesh (constrained: the faces left out of the curl summary, or empty).
FieldDiagnostics Diagnose(const SolveDomain& domain, const FrameField& field);
// n = 6: a 6-field's curl (SixFieldCurl), and no term measures (ComputeTermMeasures measures the
// frame terms; has_terms is false and report.json leaves them out).
FieldDiagnostics DiagnoseOn(const TriMesh& mesh, const MeshGeometry& geometry,
                            const std::vector<bool>& constrained, const FrameField& field,
                            int n = 4);

// Integrates `field` and measures the result.
IntegrationSummary IntegrateAndMeasure(const SolveDomain& domain, const FrameField& field,
                                       IntegrationResult* result, ParamMeasures* measures);

// Stage 4: the staged solver from initial.field (or from `start`, the proxy's field on the
// solve mesh, src/pipeline/proxy_solve.h), integrating after every stage for the stopping test;
// `progress` gets one line per stage.
SolveResult SolveField(const SolverOptions& options, const StoppingTest& stopping,
                       const SolveDomain& domain, const InitialFieldResult& initial,
                       const std::function<void(const std::string&)>& progress,
                       const FrameField* start = nullptr);

// Stage 5: the integer-grid map of `field` (where it was solved) and the quad mesh extracted
// from it on input.mesh, placed (with a `placement`), relaxed and checked. While the written
// quad mesh has defects (QuadDefects) it rounds again, at most options.max_retries times: to
// the nearest integers (with options.avoid_flips), then at scales 2% and 4% off the one asked
// for; it keeps the first quad mesh with the fewest defects, then the fewest in the tracing away
// from the boundary, then in all (IntegerGridMap::roundings, avoid_flips, scale_factor say
// which). options.time_limit_s caps the whole stage (time_limit_hit). `progress` (may be empty)
// gets a line per rounding. The quad size is in options.mean_edge_length and area
// options.surface_area when set, else input's. With a `placement` (quads made on the proxy),
// the quads are traced on input.mesh and placed on placement.surface through placement.design
// (ProjectQuadsOnto), where they are relaxed and checked; `features` are then input.mesh's
// (the proxy's chains, for the rounding and the projection) and placement.feature_edge the
// surface's (for the projection and the relaxation).
struct QuadPlacement {
  const TriMesh* design = nullptr;                  // the mesh the proxy was decimated from
  const TriMesh* surface = nullptr;                 // the input (same faces as `design`)
  const std::vector<bool>* feature_edge = nullptr;  // per edge of surface; null: none
};
QuadResult ComputeQuads(const IntegerGridOptions& options, const MeshInput& input,
                        const Features& features, const SolveDomain& domain,
                        const FrameField& field,
                        const std::function<void(const std::string&)>& progress = nullptr,
                        const QuadPlacement& placement = QuadPlacement());

// The initial field in the mesh's frames.
FrameField InitialFieldOnMesh(const MeshInput& input, const InitialFieldResult& initial);

// Stage 6 (run->quad may be empty).
MeshResults ResultsOnMesh(const FieldRun& run);

// The mesh and geometry that run.on_mesh's field, parameterization and integer-grid map are on:
// the input's, or the proxy's when the quads were made there.
const TriMesh& ResultsMesh(const FieldRun& run);
const MeshGeometry& ResultsGeometry(const FieldRun& run);

}  // namespace ipvf

#endif  // IPVF_PIPELINE_FIELD_PIPELINE_H_
