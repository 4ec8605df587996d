#include "pipeline/field_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "field/field_io.h"

namespace ipvf {

bool PrepareField(const FieldInputs& inputs, FieldState* state, std::string* error) {
  if (!ReadTriMesh(inputs.mesh_path, &state->mesh, error, &state->warnings)) return false;
  std::string geometry_error;
  if (!ComputeMeshGeometry(state->mesh, &state->geometry, &geometry_error)) {
    *error = inputs.mesh_path + ": " + geometry_error;
    return false;
  }
  state->num_components = FaceComponents(state->mesh, &state->component_of_face);

  std::vector<RawConstraint> raw;
  std::string source;
  if (!inputs.constraints_path.empty() && !inputs.constraints_b_path.empty()) {
    *error = "give either --constraints or --constraints_dmat, not both";
    return false;
  }
  if (!inputs.constraints_path.empty()) {
    if (!ParseConstraintsText(inputs.constraints_path, &raw, error)) return false;
    source = inputs.constraints_path;
  } else if (!inputs.constraints_b_path.empty() && !inputs.constraints_bc_path.empty()) {
    if (!ReadConstraintsDmat(inputs.constraints_b_path, inputs.constraints_bc_path,
                             inputs.constraints_dmat_level, &raw, error))
      return false;
    source = inputs.constraints_bc_path;
  } else if (!inputs.constraints_b_path.empty()) {
    if (!ReadConstraintsDmatTable(inputs.constraints_b_path, state->geometry.num_faces(),
                                  inputs.constraints_dmat_level, &raw, error))
      return false;
    source = inputs.constraints_b_path;
  }
  if (!PrepareConstraints(raw, state->geometry, source, &state->constraints, error)) return false;
  state->constrained.assign(state->geometry.num_faces(), false);
  for (const FaceConstraint& c : state->constraints) state->constrained[c.face] = true;

  if (!inputs.init_field_path.empty()) {
    RawField raw_field;
    const std::string& path = inputs.init_field_path;
    const bool ffield = path.size() > 7 && path.compare(path.size() - 7, 7, ".ffield") == 0;
    if (!(ffield ? ReadFfield(path, &raw_field, error) : ReadRawField(path, &raw_field, error)))
      return false;
    if (!RawFieldToFrameField(raw_field, state->geometry, inputs.init_field_path,
                              &state->initial_field, error))
      return false;
    if (inputs.init_field_convention == "isoline") {
      for (int f = 0; f < state->initial_field.num_faces(); ++f) {
        const std::complex<double> i(0.0, 1.0);
        state->initial_field.set(f, i * state->initial_field.alpha(f),
                                 i * state->initial_field.beta(f));
      }
    }
    state->initial_info.nudged_faces = RepairOrientation(&state->initial_field);
    NormalizePerComponent(state->component_of_face, state->num_components, &state->initial_field);
    state->initial_source = "file";
  } else {
    if (!ComputeInitialField(state->geometry, state->component_of_face, state->num_components,
                             &state->constraints, &state->initial_field, &state->initial_info,
                             error))
      return false;
    state->initial_source = state->constraints.empty() ? "cross field" : "constraints";
  }
  state->initial_diagnostics = Diagnose(*state, state->initial_field);
  return true;
}

FieldDiagnostics Diagnose(const FieldState& state, const FrameField& field) {
  FieldDiagnostics d;
  d.curl = SummarizeCurl(state.geometry, OrderPreservingCurl(state.mesh, state.geometry, field),
                         state.constrained);
  d.terms = ComputeTermMeasures(state.geometry, field);
  d.min_orientation = INFINITY;
  for (int f = 0; f < field.num_faces(); ++f) {
    d.min_orientation = std::min(d.min_orientation, field.orientation(f));
    d.reversed_faces += field.orientation(f) <= 0.0;
  }
  return d;
}

IntegrationSummary IntegrateAndMeasure(const FieldState& state, const FrameField& field,
                                       IntegrationResult* result, ParamMeasures* measures) {
  IntegrationSummary summary;
  *result = IntegrateField(state.mesh, state.geometry, field);
  summary.ok = result->ok;
  summary.seconds = result->seconds;
  summary.topology_seconds = result->topology_seconds;
  summary.elimination_seconds = result->elimination_seconds;
  summary.assembly_seconds = result->assembly_seconds;
  summary.factorization_seconds = result->factorization_seconds;
  summary.singularities = static_cast<int>(result->singularities.vertex.size());
  summary.index_sum = result->singularities.index_sum;
  if (result->ok) {
    const auto t0 = std::chrono::steady_clock::now();
    *measures = MeasureParameterization(state.mesh, state.geometry, result->param);
    summary.measures = *measures;
    summary.measure_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return summary;
}

namespace {

// Paper §5 "Implementation details": no inversions and a small mean Poisson residual.
bool MeetsStoppingTest(const IntegrationSummary& integration, const StoppingTest& stopping) {
  return integration.ok && integration.measures.flipped_faces == 0 &&
         integration.measures.poisson_mean < stopping.poisson_error;
}

}  // namespace

void SolveField(const SolverOptions& options, const StoppingTest& stopping, FieldState* state,
                const std::function<void(const std::string&)>& progress) {
  state->field = state->initial_field;
  state->stage_diagnostics.clear();
  state->stopping_test_met = false;
  StagedSolver solver(options);
  auto observer = [&](const StageReport& s, const FrameField& field) {
    state->stage_diagnostics.push_back(Diagnose(*state, field));
    FieldDiagnostics& d = state->stage_diagnostics.back();
    bool met = false;
    if (stopping.enabled) {
      d.integration = IntegrateAndMeasure(*state, field, &state->integration, &state->measures);
      met = MeetsStoppingTest(d.integration, stopping);
    }
    if (progress) {
      char line[512];
      int n = std::snprintf(line, sizeof(line),
                            "stage %2d  w_s %.3g  steps %d (total %d)  energy %.4e -> %.4e  "
                            "max curl %.2e  %.2fs",
                            s.stage, s.w_smooth, s.accepted_steps, s.total_accepted_steps,
                            s.start.Total(), s.end.Total(), d.curl.max, s.seconds);
      if (stopping.enabled && n > 0 && n < static_cast<int>(sizeof(line)))
        std::snprintf(line + n, sizeof(line) - n, "  | flips %d  Poisson %.2e  sings %d",
                      d.integration.measures.flipped_faces, d.integration.measures.poisson_mean,
                      d.integration.singularities);
      progress(line);
    }
    state->stopping_test_met = met;
    return !met;
  };
  state->solve = solver.Solve(state->geometry, state->constraints, &state->field, observer);
  // The field returned must be the one integrated: integrate again only if the last stage was
  // not (stopping test off, or no stage ran).
  if (!stopping.enabled || state->stage_diagnostics.size() != state->solve.stages.size() ||
      state->solve.stages.empty()) {
    const FrameField& result = state->solve.stages.empty() ? state->initial_field : state->field;
    state->stopping_test_met = MeetsStoppingTest(
        IntegrateAndMeasure(*state, result, &state->integration, &state->measures), stopping);
  }
}

}  // namespace ipvf

namespace ipvf {

bool ComputeIntegerGrid(const IntegerGridOptions& options, FieldState* state, std::string* error) {
  const FrameField& field = state->solve.stages.empty() ? state->initial_field : state->field;
  // state->integration is the integration of this field (SolveField leaves it there).
  state->integer_grid =
      ComputeIntegerGridMap(state->mesh, state->geometry, field, options,
                            state->integration.ok ? &state->integration : nullptr);
  state->has_integer_grid = state->integer_grid.ok;
  if (!state->integer_grid.ok) {
    *error = state->integer_grid.error;
    return false;
  }
  state->quad_report = ExtractQuads(state->mesh, state->integer_grid.rounded.param, &state->quads);
  // The flip check is greedy too: on some meshes it ends with more defects than rounding to
  // the nearest integer (3holes at quad size 4: 60 non-quad faces with it at commit 7cbfde8,
  // 13 without it at af3b03b). When the quad mesh has defects away from the boundary, round
  // again without it and keep the quad mesh with fewer defects; the seconds count both.
  if (options.avoid_flips && state->quad_report.Defects(/*interior_only=*/true) > 0) {
    IntegerGridOptions nearest = options;
    nearest.avoid_flips = false;
    IntegerGridMap other =
        ComputeIntegerGridMap(state->mesh, state->geometry, field, nearest,
                              state->integration.ok ? &state->integration : nullptr);
    if (other.ok) {
      QuadMesh quads;
      const QuadExtractionReport report = ExtractQuads(state->mesh, other.rounded.param, &quads);
      const double seconds = state->integer_grid.seconds + other.seconds;
      const int solves = state->integer_grid.solves + other.solves;
      if (report.Defects() < state->quad_report.Defects()) {
        state->integer_grid = std::move(other);
        state->quads = std::move(quads);
        state->quad_report = report;
      }
      state->integer_grid.seconds = seconds;
      state->integer_grid.solves = solves;
      state->integer_grid.roundings = 2;
    }
  }
  return true;
}

}  // namespace ipvf
