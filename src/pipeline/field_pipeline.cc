#include "pipeline/field_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "field/curvature_constraints.h"
#include "field/field_io.h"
#include "field/field_transfer.h"
#include "field/strokes.h"
#include "integrate/singularity_pairs.h"
#include "mesh/mesh_smoothing.h"

namespace ipvf {

namespace {

// The quad edge length L asked for: sqrt(area / target_quads), or quad_size mean edge lengths.
double QuadEdgeLength(const FieldInputs& inputs, const MeshGeometry& geometry) {
  if (inputs.target_quads <= 0) return inputs.quad_size * geometry.mean_edge_length;
  double area = 0.0;
  for (double a : geometry.face_area) area += a;
  return std::sqrt(area / static_cast<double>(inputs.target_quads));
}

// Builds the design copy (DesignMesh) for quad edge length `length` and smoothing factor
// `factor` (factor 0: the mesh itself, no copy); halves the smoothing time while the copy has
// faces too degenerate for a frame (up to 8 times), and falls back to the mesh itself after
// that (design->halvings says so).
void BuildDesignMesh(const FieldState& state, double length, double factor, DesignMesh* design) {
  const auto start = std::chrono::steady_clock::now();
  design->length = length;
  design->factor = factor;
  design->active = true;
  double t = factor * length * length;
  for (int attempt = 0; attempt < 8 && t > 0.0; ++attempt, t *= 0.5) {
    std::string error;
    if (!ImplicitSmoothing(state.mesh, t, &design->mesh, &error) ||
        !ComputeMeshGeometry(design->mesh, &design->geometry, &error)) {
      ++design->halvings;
      continue;
    }
    design->min_area_ratio = INFINITY;
    for (int f = 0; f < state.geometry.num_faces(); ++f) {
      design->min_area_ratio = std::min(
          design->min_area_ratio, design->geometry.face_area[f] / state.geometry.face_area[f]);
      design->folded_faces += state.geometry.face_n[f].dot(design->geometry.face_n[f]) < 0.0;
    }
    design->t = t;
    break;
  }
  design->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int CountSingularities(const TriMesh& mesh, const MeshGeometry& geometry, const FrameField& field) {
  return static_cast<int>(
      ComputeSingularities(mesh, geometry, field, ComputeMatchings(mesh, geometry, field))
          .vertex.size());
}

// Singular vertices of `field` (on `mesh`, `geometry`) with another one closer than `distance`
// (straight-line, between the points of `input`, the mesh with the same vertices).
int CloseSingularities(const TriMesh& mesh, const MeshGeometry& geometry, const FrameField& field,
                       const TriMesh& input, double distance) {
  const Singularities s =
      ComputeSingularities(mesh, geometry, field, ComputeMatchings(mesh, geometry, field));
  int close = 0;
  for (size_t i = 0; i < s.vertex.size(); ++i)
    for (size_t j = 0; j < s.vertex.size(); ++j)
      if (i != j && (input.point(input.vertex_handle(s.vertex[i])) -
                     input.point(input.vertex_handle(s.vertex[j])))
                            .norm() < distance) {
        ++close;
        break;
      }
  return close;
}

// The user's constraints (text or DMAT) as read, and the file they came from.
bool ReadUserConstraints(const FieldInputs& inputs, const MeshGeometry& geometry,
                         std::vector<RawConstraint>* raw, std::string* source, std::string* error) {
  if (!inputs.constraints_path.empty() && !inputs.constraints_b_path.empty()) {
    *error = "give either --constraints or --constraints_dmat, not both";
    return false;
  }
  if (!inputs.constraints_path.empty()) {
    if (!ParseConstraintsText(inputs.constraints_path, raw, error)) return false;
    *source = inputs.constraints_path;
  } else if (!inputs.constraints_b_path.empty() && !inputs.constraints_bc_path.empty()) {
    if (!ReadConstraintsDmat(inputs.constraints_b_path, inputs.constraints_bc_path,
                             inputs.constraints_dmat_level, raw, error))
      return false;
    *source = inputs.constraints_bc_path;
  } else if (!inputs.constraints_b_path.empty()) {
    if (!ReadConstraintsDmatTable(inputs.constraints_b_path, geometry.num_faces(),
                                  inputs.constraints_dmat_level, raw, error))
      return false;
    *source = inputs.constraints_b_path;
  }
  return true;
}

// Appends `more` to `raw`, skipping the faces already constrained; returns how many were
// skipped and counts the added ones in `added`.
int AppendOnFreeFaces(const std::vector<RawConstraint>& more, int num_faces,
                      std::vector<RawConstraint>* raw, int* added) {
  std::vector<bool> taken(num_faces, false);
  for (const RawConstraint& c : *raw) taken[c.face] = true;
  int skipped = 0;
  for (const RawConstraint& c : more) {
    if (taken[c.face]) {
      ++skipped;
      continue;
    }
    taken[c.face] = true;
    raw->push_back(c);
    ++*added;
  }
  return skipped;
}

// Constraints from the other sources, in order (an earlier one wins on a face): strokes,
// features, curvature; counted in state->constraint_sources (features in
// state->feature_constraints).
bool AddGeneratedConstraints(const FieldInputs& inputs, FieldState* state,
                             std::vector<RawConstraint>* raw, std::string* error) {
  ConstraintSources& sources = state->constraint_sources;
  const int num_faces = state->geometry.num_faces();
  if (!inputs.strokes_path.empty()) {
    std::vector<Stroke> strokes;
    std::vector<RawConstraint> along;
    if (!ReadStrokes(inputs.strokes_path, state->mesh, &strokes, error) ||
        !StrokeConstraints(state->mesh, state->geometry, strokes, &along, error))
      return false;
    sources.strokes_overlapping = AppendOnFreeFaces(along, num_faces, raw, &sources.strokes);
  }
  if (inputs.features.sharp_angle_deg > 0.0 || inputs.features.boundary) {
    FeatureOptions options = inputs.features;
    // With quads, curves are followed at the quad scale: half a quad edge (QuadEdgeLength).
    if (inputs.quad_size > 0.0 || inputs.target_quads > 0)
      options.window = 0.5 * QuadEdgeLength(inputs, state->geometry);
    state->features = DetectFeatures(state->mesh, state->geometry, options);
    state->feature_constraints = AddFeatureConstraints(state->mesh, state->features, raw);
  }
  if (inputs.curvature_fraction > 0.0) {
    std::vector<RawConstraint> principal;
    if (!CurvatureConstraints(state->mesh, state->geometry, inputs.curvature_fraction,
                              inputs.curvature_min_anisotropy, &principal, error,
                              &sources.curvature_eligible))
      return false;
    sources.curvature_overlapping =
        AppendOnFreeFaces(principal, num_faces, raw, &sources.curvature);
  }
  return true;
}

// The field of --init_field, in the mesh's frames (an empty field without the flag).
bool ReadFieldFile(const FieldInputs& inputs, const MeshGeometry& geometry, FrameField* field,
                   std::string* error) {
  if (inputs.init_field_path.empty()) return true;
  RawField raw_field;
  const std::string& path = inputs.init_field_path;
  const bool ffield = path.size() > 7 && path.compare(path.size() - 7, 7, ".ffield") == 0;
  if (!(ffield ? ReadFfield(path, &raw_field, error) : ReadRawField(path, &raw_field, error)))
    return false;
  if (!RawFieldToFrameField(raw_field, geometry, path, field, error)) return false;
  if (inputs.init_field_convention == "isoline") {
    for (int f = 0; f < field->num_faces(); ++f) {
      const std::complex<double> i(0.0, 1.0);
      field->set(f, i * field->alpha(f), i * field->beta(f));
    }
  }
  return true;
}

// The initial field on a design (the copy, or the mesh itself when design is null or has no
// copy): the file's field carried there, or ComputeInitialField under `constraints`.
bool InitialFieldOn(const FieldInputs& inputs, const FieldState& state,
                    const FrameField& file_field, const DesignMesh* design, FrameField* field,
                    InitialFieldInfo* info, std::vector<FaceConstraint>* constraints,
                    std::string* error) {
  const bool copy = design != nullptr && design->t > 0.0;
  *info = InitialFieldInfo();
  if (!inputs.init_field_path.empty()) {
    *field = copy ? FaceTransfer(state.mesh, state.geometry, design->mesh, design->geometry)
                        .Gradients(file_field)
                  : file_field;
    info->nudged_faces = RepairOrientation(field);
    NormalizePerComponent(state.component_of_face, state.num_components, field);
    return true;
  }
  if (!ComputeInitialField(copy ? design->geometry : state.geometry, state.component_of_face,
                           state.num_components, *constraints, field, info, error))
    return false;
  // The solve's constraints at the field's scale, so that z^(0) meets them exactly.
  ScaleConstraints(info->component_scale, state.component_of_face, constraints);
  return true;
}

// The quad-scale design: the smoothing factors to try (auto: the smallest of 0, 1/4, 1/2, 1
// whose initial field has no two singularities closer than half a quad edge, else the one with
// the fewest such), each with its copy, the constraints carried to it, its initial field and
// the close +/- pairs cancelled. Sets state->design, initial_field and initial_info.
bool DesignAtQuadScale(const FieldInputs& inputs, const std::vector<RawConstraint>& raw,
                       const std::string& source, const FrameField& file_field, FieldState* state,
                       std::string* error) {
  const double length = QuadEdgeLength(inputs, state->geometry);
  std::vector<double> factors = {inputs.design_smoothing};
  if (inputs.design_smoothing < 0.0) factors = {0.0, 0.25, 0.5, 1.0};
  int best_close = -1;
  int on_mesh = -1;  // singularities of the initial field on the mesh itself, once known
  for (double factor : factors) {
    DesignMesh design;
    BuildDesignMesh(*state, length, factor, &design);
    design.cancel_pairs = inputs.cancel_pairs;
    const bool copy = design.t > 0.0;
    if (copy) {
      const FaceTransfer to_copy(state->mesh, state->geometry, design.mesh, design.geometry);
      std::vector<RawConstraint> carried = raw;
      for (RawConstraint& c : carried) {
        c.a = to_copy.Tangent(c.face, c.a);
        if (c.full) c.b = to_copy.Tangent(c.face, c.b);
      }
      if (!PrepareConstraints(carried, design.geometry, source, &design.constraints, error))
        return false;
    } else {
      design.constraints = state->constraints;
    }
    FrameField field;
    InitialFieldInfo info;
    if (!InitialFieldOn(inputs, *state, file_field, &design, &field, &info, &design.constraints,
                        error))
      return false;
    const TriMesh& m = copy ? design.mesh : state->mesh;
    const MeshGeometry& g = copy ? design.geometry : state->geometry;
    if (inputs.cancel_pairs) {
      // Opposite singularities closer than a quad edge cannot both be quad vertices.
      design.pairs = CancelSingularityPairs(m, g, state->constrained, length, &field);
      design.singularities_on_copy = design.pairs.singularities_after;
    } else {
      design.singularities_on_copy = CountSingularities(m, g, field);
    }
    // Without a copy this is the initial field on the mesh itself: its count before any
    // cancellation is the one the report gives as the mesh's (not computed again below).
    if (!copy)
      on_mesh =
          inputs.cancel_pairs ? design.pairs.singularities_before : design.singularities_on_copy;
    const int close = CloseSingularities(m, g, field, state->mesh, 0.5 * length);
    design.ladder = state->design.ladder;
    design.ladder.push_back({factor, design.t, design.singularities_on_copy, close});
    const bool better = best_close < 0 || close < best_close;
    if (better) {
      best_close = close;
      state->design = std::move(design);
      state->initial_field = std::move(field);
      state->initial_info = info;
    } else {
      state->design.ladder = design.ladder;
    }
    if (best_close == 0) break;
  }
  if (state->design.halvings >= 8)
    state->warnings.push_back(
        "the mesh smoothed for the quad scale has degenerate faces; the field is designed on "
        "the mesh itself");
  // Singularities of the initial field on the mesh itself, before any of the design.
  if (on_mesh >= 0) {
    state->design.singularities_on_mesh = on_mesh;
  } else {
    FrameField field;
    InitialFieldInfo info;
    std::vector<FaceConstraint> constraints = state->constraints;
    std::string ignored;
    if (InitialFieldOn(inputs, *state, file_field, nullptr, &field, &info, &constraints, &ignored))
      state->design.singularities_on_mesh = CountSingularities(state->mesh, state->geometry, field);
  }
  return true;
}

}  // namespace

bool PrepareField(const FieldInputs& inputs, FieldState* state, std::string* error) {
  if (!ReadTriMesh(inputs.mesh_path, &state->mesh, error, &state->warnings, inputs.repair))
    return false;
  std::string geometry_error;
  if (!ComputeMeshGeometry(state->mesh, &state->geometry, &geometry_error)) {
    *error = inputs.mesh_path + ": " + geometry_error;
    return false;
  }
  state->num_components = FaceComponents(state->mesh, &state->component_of_face);

  std::vector<RawConstraint> raw;
  std::string source;
  if (!ReadUserConstraints(inputs, state->geometry, &raw, &source, error)) return false;
  state->constraint_sources.user = static_cast<int>(raw.size());
  const bool generated = !inputs.strokes_path.empty() || inputs.features.sharp_angle_deg > 0.0 ||
                         inputs.features.boundary || inputs.curvature_fraction > 0.0;
  if (generated) {
    // The user's are checked first, so that a bad file is named as such.
    std::vector<FaceConstraint> user;
    if (!PrepareConstraints(raw, state->geometry, source, &user, error)) return false;
    if (source.empty()) source = "generated constraints";
    if (!AddGeneratedConstraints(inputs, state, &raw, error)) return false;
  }
  if (!PrepareConstraints(raw, state->geometry, source, &state->constraints, error)) return false;
  if (generated) state->generated_constraints = raw;
  state->constrained.assign(state->geometry.num_faces(), false);
  for (const FaceConstraint& c : state->constraints) state->constrained[c.face] = true;

  FrameField file_field;
  if (!ReadFieldFile(inputs, state->geometry, &file_field, error)) return false;
  const bool quads = inputs.quad_size > 0.0 || inputs.target_quads > 0;
  if (!quads || (inputs.design_smoothing == 0.0 && !inputs.cancel_pairs)) {
    // The field stage on the mesh itself, as without quads.
    if (!InitialFieldOn(inputs, *state, file_field, nullptr, &state->initial_field,
                        &state->initial_info, &state->constraints, error))
      return false;
  } else if (!DesignAtQuadScale(inputs, raw, source, file_field, state, error)) {
    return false;
  }
  if (inputs.init_noise > 0.0)
    state->initial_info.perturbed_faces = PerturbField(inputs.init_noise, inputs.init_noise_seed,
                                                       state->constrained, &state->initial_field);
  state->initial_source = !inputs.init_field_path.empty()      ? "file"
                          : state->solve_constraints().empty() ? "cross field"
                                                               : "constraints";
  state->initial_diagnostics = Diagnose(*state, state->initial_field);
  return true;
}

FieldDiagnostics Diagnose(const FieldState& state, const FrameField& field) {
  FieldDiagnostics d;
  const MeshGeometry& geometry = state.solve_geometry();
  d.curl = SummarizeCurl(geometry, OrderPreservingCurl(state.solve_mesh(), geometry, field),
                         state.constrained);
  d.terms = ComputeTermMeasures(geometry, field);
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
  *result = IntegrateField(state.solve_mesh(), state.solve_geometry(), field);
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
    *measures = MeasureParameterization(state.solve_mesh(), state.solve_geometry(), result->param);
    summary.measures = *measures;
    summary.measure_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return summary;
}

namespace {

// Paper §5 "Implementation details": no inversions and a small mean Poisson residual; with
// --stop_curl, also a curl-free field on every edge (constrained pairs left out).
bool MeetsStoppingTest(const IntegrationSummary& integration, const CurlStats& curl,
                       const StoppingTest& stopping) {
  return integration.ok && integration.measures.flipped_faces == 0 &&
         integration.measures.poisson_mean < stopping.poisson_error &&
         (stopping.curl_max <= 0.0 || curl.max_unconstrained_pairs < stopping.curl_max);
}

}  // namespace

void SolveField(const SolverOptions& options, const StoppingTest& stopping, FieldState* state,
                const std::function<void(const std::string&)>& progress) {
  state->field = state->initial_field;
  state->stage_diagnostics.clear();
  state->stopping_test_met = false;
  state->stop_curl = stopping.curl_max;
  StagedSolver solver(options);
  auto observer = [&](const StageReport& s, const FrameField& field) {
    state->stage_diagnostics.push_back(Diagnose(*state, field));
    FieldDiagnostics& d = state->stage_diagnostics.back();
    bool met = false;
    if (stopping.enabled) {
      d.integration = IntegrateAndMeasure(*state, field, &state->integration, &state->measures);
      met = MeetsStoppingTest(d.integration, d.curl, stopping);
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
  // Quad-scale design: the solve's smoothness term brings back close +/- pairs cancelled in
  // the initial field; they are cancelled again between stages.
  StageEditor editor;
  if (state->design.active && state->design.cancel_pairs)
    editor = [state](int, FrameField* field) {
      const PairCancellation c =
          CancelSingularityPairs(state->solve_mesh(), state->solve_geometry(), state->constrained,
                                 state->design.length, field);
      state->design.stage_cancellations += c.cancelled;
    };
  state->solve = solver.Solve(state->solve_geometry(), state->solve_constraints(), &state->field,
                              observer, editor);
  // The field returned must be the one integrated: integrate again only if the last stage was
  // not (stopping test off, or no stage ran).
  if (!stopping.enabled || state->stage_diagnostics.size() != state->solve.stages.size() ||
      state->solve.stages.empty()) {
    const FrameField& result = state->solve.stages.empty() ? state->initial_field : state->field;
    const IntegrationSummary integration =
        IntegrateAndMeasure(*state, result, &state->integration, &state->measures);
    state->stopping_test_met =
        MeetsStoppingTest(integration, Diagnose(*state, result).curl, stopping);
  }
}

}  // namespace ipvf

namespace ipvf {

bool ComputeIntegerGrid(const IntegerGridOptions& grid_options, FieldState* state,
                        std::string* error) {
  const FrameField& field = state->solve.stages.empty() ? state->initial_field : state->field;
  // Rounded where the field was solved; the quad size is in the mesh's lengths, and the quads
  // are traced on the mesh (same faces, same UVs).
  IntegerGridOptions options = grid_options;
  options.mean_edge_length = state->geometry.mean_edge_length;
  for (const FeatureChain& chain : state->features.chains)
    options.aligned_chains.push_back(chain.edges);
  options.surface_area = 0.0;
  for (double a : state->geometry.face_area) options.surface_area += a;
  const TriMesh& mesh = state->solve_mesh();
  const MeshGeometry& geometry = state->solve_geometry();
  state->integer_grid = ComputeIntegerGridMap(mesh, geometry, field, options);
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
    IntegerGridMap other = ComputeIntegerGridMap(mesh, geometry, field, nearest);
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
  state->quad_relax =
      RelaxQuads(state->mesh, state->features.feature_edge, options.relax, &state->quads);
  return true;
}

}  // namespace ipvf

namespace ipvf {

FrameField InitialFieldOnMesh(const FieldState& state) {
  if (!state.has_copy() || state.design.transferred) return state.initial_field;
  return FaceTransfer(state.design.mesh, state.design.geometry, state.mesh, state.geometry)
      .Gradients(state.initial_field);
}

void FinishOnMesh(FieldState* state) {
  if (state->has_copy() && !state->design.transferred) {
    const FaceTransfer back(state->design.mesh, state->design.geometry, state->mesh,
                            state->geometry);
    state->initial_field = back.Gradients(state->initial_field);
    if (!state->solve.stages.empty()) state->field = back.Gradients(state->field);
    if (state->integration.ok) {
      state->integration.param.combed = back.Gradients(state->integration.param.combed);
      state->measures =
          MeasureParameterization(state->mesh, state->geometry, state->integration.param);
    }
    if (state->has_integer_grid) {
      IntegerGridMap& g = state->integer_grid;
      g.seamless.param.combed = back.Gradients(g.seamless.param.combed);
      g.rounded.param.combed = back.Gradients(g.rounded.param.combed);
      g.seamless_measures = MeasureParameterization(state->mesh, state->geometry, g.seamless.param);
      g.rounded_measures = MeasureParameterization(state->mesh, state->geometry, g.rounded.param);
    }
    state->design.transferred = true;
  }
  const FrameField& field = state->solve.stages.empty() ? state->initial_field : state->field;
  FieldDiagnostics& d = state->result_on_mesh;
  d = FieldDiagnostics();
  d.curl = SummarizeCurl(state->geometry, OrderPreservingCurl(state->mesh, state->geometry, field),
                         state->constrained);
  d.terms = ComputeTermMeasures(state->geometry, field);
  d.min_orientation = INFINITY;
  for (int f = 0; f < field.num_faces(); ++f) {
    d.min_orientation = std::min(d.min_orientation, field.orientation(f));
    d.reversed_faces += field.orientation(f) <= 0.0;
  }
}

}  // namespace ipvf
