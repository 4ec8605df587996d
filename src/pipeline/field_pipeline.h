// The field stage of the pipeline as one call sequence the tools share:
// mesh -> constraints -> initial field -> staged solve, with per-stage diagnostics.
#ifndef IPVF_PIPELINE_FIELD_PIPELINE_H_
#define IPVF_PIPELINE_FIELD_PIPELINE_H_

#include <functional>
#include <string>
#include <vector>

#include "field/constraints.h"
#include "field/curl_measure.h"
#include "field/frame_field.h"
#include "field/initial_field.h"
#include "integrate/param_measures.h"
#include "integrate/seamless_integration.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"
#include "quad/integer_grid_map.h"
#include "quad/quad_extraction.h"
#include "solve/problem_builder.h"
#include "solve/staged_solver.h"

namespace ipvf {

struct FieldInputs {
  std::string mesh_path;
  std::string constraints_path;    // text format; empty = none
  std::string constraints_b_path;  // DMAT pair; empty = none
  std::string constraints_bc_path;
  int constraints_dmat_level = 2;  // 2 full frames, 1 first vector only
  std::string init_field_path;     // .rawfield; empty = computed initial field
  // "gradient": the file holds gradient vectors (as ipvf writes them); "isoline": it holds
  // iso-line directions like constraints, rotated by pi/2 on reading.
  std::string init_field_convention = "gradient";
};

// The paper's stopping test (§5 "Implementation details"): integrate the field and stop when the
// parameterization has no flipped face and its mean Poisson error is below the threshold.
struct StoppingTest {
  bool enabled = true;
  double poisson_error = 1e-3;  // the paper's; it also reports 5e-3 as "no visible misalignment"
};

struct IntegrationSummary {
  bool ok = false;
  int singularities = 0, index_sum = 0;
  ParamMeasures measures;
  double seconds = 0.0;  // IntegrateField; the split below, then the measures
  double topology_seconds = 0.0, elimination_seconds = 0.0, assembly_seconds = 0.0,
         factorization_seconds = 0.0, measure_seconds = 0.0;
};

struct FieldDiagnostics {
  CurlStats curl;
  TermMeasures terms;
  double min_orientation = 0.0;
  int reversed_faces = 0;          // Im(beta conj(alpha)) <= 0
  IntegrationSummary integration;  // when the stage was integrated
};

struct FieldState {
  TriMesh mesh;
  std::vector<std::string> warnings;  // input repairs (one line each), also in report.json
  MeshGeometry geometry;
  std::vector<int> component_of_face;
  int num_components = 0;
  std::vector<FaceConstraint> constraints;
  std::vector<bool> constrained;  // per face
  FrameField initial_field, field;
  InitialFieldInfo initial_info;
  std::string initial_source;  // "constraints", "cross field", "file"
  FieldDiagnostics initial_diagnostics;
  std::vector<FieldDiagnostics> stage_diagnostics;
  SolveReport solve;
  // The integration of the returned field (the last stage's, or the initial field's).
  IntegrationResult integration;
  ParamMeasures measures;
  bool stopping_test_met = false;
  // The integer-grid map of the returned field (ComputeIntegerGrid; quad issue), when asked.
  bool has_integer_grid = false;
  IntegerGridMap integer_grid;
  // The quad mesh extracted from it (ComputeIntegerGrid does both).
  QuadMesh quads;
  QuadExtractionReport quad_report;
};

// Reads and validates every input and computes the initial field. On failure: false and one
// line naming the file and the problem.
bool PrepareField(const FieldInputs& inputs, FieldState* state, std::string* error);

FieldDiagnostics Diagnose(const FieldState& state, const FrameField& field);

// The integer-grid map of the returned field (the last stage's, or the initial field's) into
// state->integer_grid, and the quad mesh extracted from it into state->quads; false with a
// message when the map fails. With options.avoid_flips, a quad mesh with defects away from
// the boundary makes it round a second time to the nearest integers and keep the quad mesh
// with fewer defects (IntegerGridMap::roundings, avoid_flips say which).
bool ComputeIntegerGrid(const IntegerGridOptions& options, FieldState* state, std::string* error);

// Runs the staged solver from state->initial_field, integrating after every stage for the
// stopping test; `progress` gets one line per stage. Leaves the integration of the returned
// field in state->integration.
void SolveField(const SolverOptions& options, const StoppingTest& stopping, FieldState* state,
                const std::function<void(const std::string&)>& progress);

// Integrates `field` and measures the result.
IntegrationSummary IntegrateAndMeasure(const FieldState& state, const FrameField& field,
                                       IntegrationResult* result, ParamMeasures* measures);

}  // namespace ipvf

#endif  // IPVF_PIPELINE_FIELD_PIPELINE_H_
