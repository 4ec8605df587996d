#include "pipeline/field_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "field/curvature_constraints.h"
#include "field/field_io.h"
#include "field/field_transfer.h"
#include "field/strokes.h"
#include "field/strokes_io.h"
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
void BuildDesignMesh(const MeshInput& input, double length, double factor, DesignMesh* design) {
  const auto start = std::chrono::steady_clock::now();
  design->length = length;
  design->factor = factor;
  design->active = true;
  double t = factor * length * length;
  for (int attempt = 0; attempt < 8 && t > 0.0; ++attempt, t *= 0.5) {
    std::string error;
    if (!ImplicitSmoothing(input.mesh, t, &design->mesh, &error) ||
        !ComputeMeshGeometry(design->mesh, &design->geometry, &error)) {
      ++design->halvings;
      continue;
    }
    design->min_area_ratio = INFINITY;
    for (int f = 0; f < input.geometry.num_faces(); ++f) {
      design->min_area_ratio = std::min(
          design->min_area_ratio, design->geometry.face_area[f] / input.geometry.face_area[f]);
      design->folded_faces += input.geometry.face_n[f].dot(design->geometry.face_n[f]) < 0.0;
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
// features, curvature; appended to result->raw and counted in result->sources (features in
// result->feature_counts).
bool AddGeneratedConstraints(const FieldInputs& inputs, const MeshInput& input,
                             ConstraintSet* result, std::string* error) {
  ConstraintSources& sources = result->sources;
  std::vector<RawConstraint>* raw = &result->raw;
  const int num_faces = input.geometry.num_faces();
  if (!inputs.strokes_path.empty()) {
    std::vector<Stroke> strokes;
    std::vector<RawConstraint> along;
    if (!ReadStrokes(inputs.strokes_path, input.mesh, &strokes, error) ||
        !StrokeConstraints(input.mesh, input.geometry, strokes, &along, error))
      return false;
    sources.strokes_overlapping = AppendOnFreeFaces(along, num_faces, raw, &sources.strokes);
  }
  if (inputs.features.sharp_angle_deg > 0.0 || inputs.features.boundary) {
    FeatureOptions options = inputs.features;
    // With quads, curves are followed at the quad scale: half a quad edge (QuadEdgeLength).
    if (inputs.quad_size > 0.0 || inputs.target_quads > 0)
      options.window = 0.5 * QuadEdgeLength(inputs, input.geometry);
    result->features = DetectFeatures(input.mesh, input.geometry, options);
    result->feature_counts = AddFeatureConstraints(input.mesh, result->features, raw);
    result->warnings = FeatureWarnings(result->features, options);
  }
  if (inputs.curvature_fraction > 0.0) {
    std::vector<RawConstraint> principal;
    if (!CurvatureConstraints(input.mesh, input.geometry, inputs.curvature_fraction,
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
// copy): the file's field carried there, or ComputeInitialField under `constraints`. Either is
// at the constraints' length scale (ScaleToConstraints); the constraints are not changed.
bool InitialFieldOn(const FieldInputs& inputs, const MeshInput& input, const FrameField& file_field,
                    const DesignMesh* design, const std::vector<FaceConstraint>& constraints,
                    FrameField* field, InitialFieldInfo* info, std::string* error) {
  const bool copy = design != nullptr && design->t > 0.0;
  *info = InitialFieldInfo();
  if (!inputs.init_field_path.empty()) {
    *field = copy ? FaceTransfer(input.mesh, input.geometry, design->mesh, design->geometry)
                        .Gradients(file_field)
                  : file_field;
    info->nudged_faces = RepairOrientation(field);
    info->component_scale = ScaleToConstraints(input.component_of_face, input.num_components,
                                               constraints, inputs.partial_holds_length, field);
    return true;
  }
  return ComputeInitialField(copy ? design->geometry : input.geometry, input.component_of_face,
                             input.num_components, constraints, inputs.partial_holds_length, field,
                             info, error);
}

// The quad-scale design: the smoothing factors to try (auto: the smallest of 0, 1/4, 1/2, 1
// whose initial field has no two singularities closer than half a quad edge, else the one with
// the fewest such), each with its copy, the constraints carried to it, its initial field and
// the close +/- pairs cancelled. Sets result->design, solve_constraints, field and info.
bool DesignAtQuadScale(const FieldInputs& inputs, const MeshInput& input,
                       const ConstraintSet& constraints, const FrameField& file_field,
                       InitialFieldResult* result, std::string* error) {
  const double length = QuadEdgeLength(inputs, input.geometry);
  std::vector<double> factors = {inputs.design_smoothing};
  if (inputs.design_smoothing < 0.0) factors = {0.0, 0.25, 0.5, 1.0};
  int best_close = -1;
  int on_mesh = -1;  // singularities of the initial field on the mesh itself, once known
  for (double factor : factors) {
    DesignMesh design;
    BuildDesignMesh(input, length, factor, &design);
    design.cancel_pairs = inputs.cancel_pairs;
    const bool copy = design.t > 0.0;
    std::vector<FaceConstraint> on_design;
    if (copy) {
      const FaceTransfer to_copy(input.mesh, input.geometry, design.mesh, design.geometry);
      std::vector<RawConstraint> carried = constraints.raw;
      for (RawConstraint& c : carried) {
        c.a = to_copy.Tangent(c.face, c.a);
        if (c.full) c.b = to_copy.Tangent(c.face, c.b);
      }
      if (!PrepareConstraints(carried, design.geometry, constraints.source, &on_design, error))
        return false;
    } else {
      on_design = constraints.constraints;
    }
    FrameField field;
    InitialFieldInfo info;
    if (!InitialFieldOn(inputs, input, file_field, &design, on_design, &field, &info, error))
      return false;
    const TriMesh& m = copy ? design.mesh : input.mesh;
    const MeshGeometry& g = copy ? design.geometry : input.geometry;
    if (inputs.cancel_pairs) {
      // Opposite singularities closer than a quad edge cannot both be quad vertices.
      design.pairs = CancelSingularityPairs(m, g, constraints.constrained, length, &field);
      design.singularities_on_copy = design.pairs.singularities_after;
    } else {
      design.singularities_on_copy = CountSingularities(m, g, field);
    }
    // Without a copy this is the initial field on the mesh itself: its count before any
    // cancellation is the one the report gives as the mesh's (not computed again below).
    if (!copy)
      on_mesh =
          inputs.cancel_pairs ? design.pairs.singularities_before : design.singularities_on_copy;
    const int close = CloseSingularities(m, g, field, input.mesh, 0.5 * length);
    design.ladder = result->design.ladder;
    design.ladder.push_back({factor, design.t, design.singularities_on_copy, close});
    const bool better = best_close < 0 || close < best_close;
    if (better) {
      best_close = close;
      result->design = std::move(design);
      result->solve_constraints = std::move(on_design);
      result->field = std::move(field);
      result->info = info;
    } else {
      result->design.ladder = design.ladder;
    }
    if (best_close == 0) break;
  }
  if (result->design.halvings >= 8)
    result->warnings.push_back(
        "the mesh smoothed for the quad scale has degenerate faces; the field is designed on "
        "the mesh itself");
  // Singularities of the initial field on the mesh itself, before any of the design.
  if (on_mesh >= 0) {
    result->design.singularities_on_mesh = on_mesh;
  } else {
    FrameField field;
    InitialFieldInfo info;
    std::string ignored;
    if (InitialFieldOn(inputs, input, file_field, nullptr, constraints.constraints, &field, &info,
                       &ignored))
      result->design.singularities_on_mesh = CountSingularities(input.mesh, input.geometry, field);
  }
  return true;
}

}  // namespace

bool ReadMeshInput(const FieldInputs& inputs, MeshInput* input, std::string* error) {
  if (!ReadTriMesh(inputs.mesh_path, &input->mesh, error, &input->warnings, inputs.repair))
    return false;
  std::string geometry_error;
  if (!ComputeMeshGeometry(input->mesh, &input->geometry, &geometry_error)) {
    *error = inputs.mesh_path + ": " + geometry_error;
    return false;
  }
  input->num_components = FaceComponents(input->mesh, &input->component_of_face);
  return true;
}

bool GatherConstraints(const FieldInputs& inputs, const MeshInput& input, ConstraintSet* result,
                       std::string* error) {
  if (!ReadUserConstraints(inputs, input.geometry, &result->raw, &result->source, error))
    return false;
  result->sources.user = static_cast<int>(result->raw.size());
  const bool generated = !inputs.strokes_path.empty() || inputs.features.sharp_angle_deg > 0.0 ||
                         inputs.features.boundary || inputs.curvature_fraction > 0.0;
  if (generated) {
    // The user's are checked first, so that a bad file is named as such.
    std::vector<FaceConstraint> user;
    if (!PrepareConstraints(result->raw, input.geometry, result->source, &user, error))
      return false;
    if (result->source.empty()) result->source = "generated constraints";
    if (!AddGeneratedConstraints(inputs, input, result, error)) return false;
  }
  if (!PrepareConstraints(result->raw, input.geometry, result->source, &result->constraints, error))
    return false;
  if (generated) result->generated = result->raw;
  result->constrained.assign(input.geometry.num_faces(), false);
  for (const FaceConstraint& c : result->constraints) result->constrained[c.face] = true;
  return true;
}

bool DesignInitialField(const FieldInputs& inputs, const MeshInput& input,
                        const ConstraintSet& constraints, InitialFieldResult* result,
                        std::string* error) {
  FrameField file_field;
  if (!ReadFieldFile(inputs, input.geometry, &file_field, error)) return false;
  const bool quads = inputs.quad_size > 0.0 || inputs.target_quads > 0;
  if (!quads || (inputs.design_smoothing == 0.0 && !inputs.cancel_pairs)) {
    // The field stage on the mesh itself, as without quads.
    result->solve_constraints = constraints.constraints;
    if (!InitialFieldOn(inputs, input, file_field, nullptr, result->solve_constraints,
                        &result->field, &result->info, error))
      return false;
  } else if (!DesignAtQuadScale(inputs, input, constraints, file_field, result, error)) {
    return false;
  }
  if (inputs.init_noise > 0.0)
    result->info.perturbed_faces = PerturbField(inputs.init_noise, inputs.init_noise_seed,
                                                constraints.constrained, &result->field);
  result->source = !inputs.init_field_path.empty()     ? "file"
                   : result->solve_constraints.empty() ? "cross field"
                                                       : "constraints";
  result->diagnostics = Diagnose(DomainOf(input, constraints, *result), result->field);
  return true;
}

bool PrepareField(const FieldInputs& inputs, FieldRun* run, std::string* error) {
  return ReadMeshInput(inputs, &run->input, error) &&
         GatherConstraints(inputs, run->input, &run->constraints, error) &&
         DesignInitialField(inputs, run->input, run->constraints, &run->initial, error);
}

std::vector<std::string> PrepareWarnings(const FieldRun& run) {
  std::vector<std::string> warnings = run.input.warnings;
  for (const auto* more : {&run.constraints.warnings, &run.initial.warnings})
    warnings.insert(warnings.end(), more->begin(), more->end());
  return warnings;
}

SolveDomain DomainOf(const MeshInput& input, const ConstraintSet& constraints,
                     const InitialFieldResult& initial) {
  const bool copy = initial.has_copy();
  return {copy ? initial.design.mesh : input.mesh, copy ? initial.design.geometry : input.geometry,
          initial.solve_constraints, constraints.constrained};
}

namespace {

FieldDiagnostics DiagnoseOn(const TriMesh& mesh, const MeshGeometry& geometry,
                            const std::vector<bool>& constrained, const FrameField& field) {
  FieldDiagnostics d;
  d.curl = SummarizeCurl(geometry, OrderPreservingCurl(mesh, geometry, field), constrained);
  d.terms = ComputeTermMeasures(geometry, field);
  d.length = FieldLengthStats(field, constrained);
  d.min_orientation = INFINITY;
  for (int f = 0; f < field.num_faces(); ++f) {
    d.min_orientation = std::min(d.min_orientation, field.orientation(f));
    d.reversed_faces += field.orientation(f) <= 0.0;
  }
  return d;
}

}  // namespace

FieldDiagnostics Diagnose(const SolveDomain& domain, const FrameField& field) {
  return DiagnoseOn(domain.mesh, domain.geometry, domain.constrained, field);
}

IntegrationSummary IntegrateAndMeasure(const SolveDomain& domain, const FrameField& field,
                                       IntegrationResult* result, ParamMeasures* measures) {
  IntegrationSummary summary;
  *result = IntegrateField(domain.mesh, domain.geometry, field);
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
    *measures = MeasureParameterization(domain.mesh, domain.geometry, result->param);
    summary.measures = *measures;
    summary.measure_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return summary;
}

namespace {

// Paper §5 "Implementation details": no inversions and a small mean Poisson residual.
bool MeetsPaperTest(const IntegrationSummary& integration, const StoppingTest& stopping) {
  return integration.ok && integration.measures.flipped_faces == 0 &&
         integration.measures.poisson_mean < stopping.poisson_error;
}
// With --stop_curl, also a curl-free field on every edge (constrained pairs left out).
bool MeetsStoppingTest(const IntegrationSummary& integration, const CurlStats& curl,
                       const StoppingTest& stopping) {
  return MeetsPaperTest(integration, stopping) &&
         (stopping.curl_max <= 0.0 || curl.max_unconstrained_pairs < stopping.curl_max);
}

}  // namespace

SolveResult SolveField(const SolverOptions& options, const StoppingTest& stopping,
                       const SolveDomain& domain, const InitialFieldResult& initial,
                       const std::function<void(const std::string&)>& progress,
                       const FrameField* start) {
  const FrameField& first = start ? *start : initial.field;
  SolveResult result;
  result.field = first;
  result.stop_curl = stopping.curl_max;
  StagedSolver solver(options);
  // The matched curl (SolverOptions::w_matched_curl) is switched on once the matchings have
  // settled: a stage ended with no flipped face (unless matched_curl_flip_free is false) and the
  // same singularity count as the stage before, `matched_curl_settle` times in a row; or the
  // paper's test holds (and --stop_curl does not, or the run would have ended).
  const bool matched_curl = options.w_matched_curl > 0.0 && stopping.enabled;
  int settled_stages = 0, last_singularities = -1;
  bool paper_test_met = false;
  // The singularities of the stage before (of the starting field before the first stage), for
  // the births and cancellations of each stage.
  Singularities previous;
  if (stopping.enabled)
    previous = ComputeSingularities(domain.mesh, domain.geometry, first,
                                    ComputeMatchings(domain.mesh, domain.geometry, first));
  auto observer = [&](const StageReport& s, const FrameField& field) {
    result.stage_diagnostics.push_back(Diagnose(domain, field));
    FieldDiagnostics& d = result.stage_diagnostics.back();
    bool met = false;
    if (stopping.enabled) {
      d.integration = IntegrateAndMeasure(domain, field, &result.integration, &result.measures);
      if (d.integration.ok) {
        const SingularityChange change =
            CompareSingularities(previous, result.integration.singularities);
        d.integration.singularities_born = change.born;
        d.integration.singularities_gone = change.gone;
        previous = result.integration.singularities;
      }
      met = MeetsStoppingTest(d.integration, d.curl, stopping);
      const bool flip_free = d.integration.ok && d.integration.measures.flipped_faces == 0;
      paper_test_met = MeetsPaperTest(d.integration, stopping);
      settled_stages = (flip_free || !options.matched_curl_flip_free) &&
                               d.integration.singularities == last_singularities
                           ? settled_stages + 1
                           : 0;
      last_singularities = d.integration.singularities;
    }
    if (progress) {
      char line[512];
      int n = std::snprintf(line, sizeof(line),
                            "stage %2d  w_s %.3g  steps %d (total %d)  energy %.4e -> %.4e  "
                            "max curl %.2e  %.2fs",
                            s.stage, s.w_smooth, s.accepted_steps, s.total_accepted_steps,
                            s.start.Total(), s.end.Total(), d.curl.max, s.seconds);
      if (stopping.enabled && n > 0 && n < static_cast<int>(sizeof(line)))
        std::snprintf(line + n, sizeof(line) - n, "  | flips %d  Poisson %.2e  sings %d (+%d -%d)",
                      d.integration.measures.flipped_faces, d.integration.measures.poisson_mean,
                      d.integration.singularities, d.integration.singularities_born,
                      d.integration.singularities_gone);
      progress(line);
    }
    result.stopping_test_met = met;
    return !met;
  };
  // Quad-scale design: the solve's smoothness term brings back close +/- pairs cancelled in
  // the initial field; they are cancelled again between stages.
  StageEditor editor;
  const bool cancel_pairs = initial.design.active && initial.design.cancel_pairs;
  if (cancel_pairs || matched_curl)
    editor = [&](int next_stage, FrameField* field, StageControl* control) {
      if (cancel_pairs)
        result.pair_cancellations +=
            CancelSingularityPairs(domain.mesh, domain.geometry, domain.constrained,
                                   initial.design.length, field)
                .cancelled;
      if (matched_curl && !control->matched_curl &&
          (paper_test_met || settled_stages >= options.matched_curl_settle)) {
        control->matched_curl = true;
        result.matched_curl_stage = next_stage;
      }
    };
  result.report =
      solver.Solve(domain.geometry, domain.constraints, &result.field, observer, editor);
  // The returned field is the starting one when no stage ran.
  if (result.report.stages.empty()) result.field = first;
  // The field returned must be the one integrated: integrate again only if the last stage was
  // not (stopping test off, or no stage ran).
  if (!stopping.enabled || result.stage_diagnostics.size() != result.report.stages.size() ||
      result.report.stages.empty()) {
    const IntegrationSummary integration =
        IntegrateAndMeasure(domain, result.field, &result.integration, &result.measures);
    result.stopping_test_met =
        MeetsStoppingTest(integration, Diagnose(domain, result.field).curl, stopping);
  }
  return result;
}

QuadResult ComputeQuads(const IntegerGridOptions& grid_options, const MeshInput& input,
                        const Features& features, const SolveDomain& domain,
                        const FrameField& field,
                        const std::function<void(const std::string&)>& progress,
                        const QuadPlacement& placement) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  QuadResult result;
  result.ran = true;
  // Rounded where the field was solved; the quad size is in the mesh's lengths, and the quads
  // are traced on the mesh (same faces, same UVs).
  IntegerGridOptions options = grid_options;
  if (!(options.mean_edge_length > 0.0)) options.mean_edge_length = input.geometry.mean_edge_length;
  for (const FeatureChain& chain : features.chains) options.aligned_chains.push_back(chain.edges);
  if (!(options.surface_area > 0.0))
    for (double a : input.geometry.face_area) options.surface_area += a;
  // Where the quads end: on input.mesh, or placed on placement.surface.
  const bool placed = placement.design != nullptr && placement.surface != nullptr;
  const TriMesh& mesh = placed ? *placement.surface : input.mesh;
  const int input_euler = static_cast<int>(mesh.n_vertices()) - static_cast<int>(mesh.n_edges()) +
                          static_cast<int>(mesh.n_faces());
  // One rounding and the quad mesh it gives, finished as it would be written: traced, placed,
  // relaxed and checked (QuadDefects). The kept one is the first with the fewest defects in
  // the written mesh, then in the tracing away from the boundary (a coarser scale has fewer
  // boundary polygons on an open mesh, which is no reason to take it), then in all: the
  // tracing's own count (QuadExtractionReport::Defects) includes what its clean-up removed
  // before writing (dangling lines, pillows, digons). Each rounding gets what is left of the
  // safety cap as its own.
  int solves = 0, roundings = 0;
  auto attempt = [&](const IntegerGridOptions& o) {
    IntegerGridOptions capped = o;
    if (o.time_limit_s > 0.0) capped.time_limit_s = std::max(o.time_limit_s - elapsed(), 1e-9);
    IntegerGridMap grid = ComputeIntegerGridMap(domain.mesh, domain.geometry, field, capped);
    solves += grid.solves;
    ++roundings;
    result.time_limit_hit |= grid.time_limit_hit;
    if (!grid.ok) return grid.error;
    QuadMesh quads;
    const QuadExtractionReport report = ExtractQuads(input.mesh, grid.rounded.param, &quads);
    QuadProjectionReport projection;
    if (placed) projection = ProjectQuadsOnto(*placement.design, *placement.surface, &quads);
    const QuadRelaxReport relax = RelaxQuads(mesh, features.feature_edge, options.relax, &quads);
    const QuadDefects defects = MeasureQuadDefects(quads, input_euler);
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof(line),
                    "quads: rounding %d (%s, scale x%.2f): %d quads, %d defects in the written "
                    "mesh (%d in the tracing, %d away from the boundary), %.2fs",
                    roundings, o.avoid_flips ? "flip check" : "nearest", o.scale_factor,
                    report.quads, defects.Count(), report.Defects(),
                    report.Defects(/*interior_only=*/true), elapsed());
      progress(line);
    }
    const auto key = [](const QuadDefects& d, const QuadExtractionReport& r) {
      return std::make_tuple(d.Count(), r.Defects(/*interior_only=*/true), r.Defects());
    };
    if (!result.ok || key(defects, report) < key(result.defects, result.report)) {
      result.ok = true;
      result.grid = std::move(grid);
      result.quads = std::move(quads);
      result.report = report;
      result.projection = projection;
      result.relax = relax;
      result.defects = defects;
    }
    return std::string();
  };
  result.error = attempt(options);
  if (!result.ok) return result;
  // While the written quad mesh has defects, round again, at most options.max_retries times (a
  // count, never a clock: the same quads on every machine):
  //  - first to the nearest integers, without the flip check, which is greedy too and on some
  //    meshes ends with more defects than the nearest rounding (benchmarks/README.md);
  //  - then at a scale 2% or 4% off the one asked for (at most 8% more or fewer quads; the
  //    count is approximate anyway), which rounds every quantity from another fraction and
  //    often folds less (ours: the paper, §6 "Integer rounding", applies Bommes et al. 2009's
  //    rounding once), in the order of the distance from the asked scale.
  // The safety cap (options.time_limit_s, from the quad stage's start) stops the retries too,
  // and says so (time_limit_hit).
  std::vector<IntegerGridOptions> retries;
  if (options.avoid_flips) {
    IntegerGridOptions nearest = options;
    nearest.avoid_flips = false;
    retries.push_back(nearest);
  }
  for (double factor : {1.02, 0.98, 1.04, 0.96}) {
    IntegerGridOptions other = options;
    other.scale_factor = factor;
    retries.push_back(other);
  }
  for (size_t k = 0; k < retries.size() && static_cast<int>(k) < options.max_retries; ++k) {
    if (result.defects.Count() == 0) break;
    if (options.time_limit_s > 0.0 && elapsed() >= options.time_limit_s) {
      result.time_limit_hit = true;
      break;
    }
    attempt(retries[k]);
  }
  // Everything of the stage but the kept tracing and relaxation (QuadExtractionReport::seconds,
  // QuadRelaxReport::seconds), which report.json gives apart.
  result.grid.seconds = elapsed() - result.report.seconds - result.relax.seconds;
  result.grid.solves = solves;
  result.grid.roundings = roundings;
  if (progress) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "quads: %s%d relaxation sweeps (%.2fs), mean corner-angle deviation %.2f deg",
                  placed ? "placed on the mesh, " : "", result.relax.sweeps, result.relax.seconds,
                  result.relax.angle_deviation_after);
    progress(line);
  }
  return result;
}

FrameField InitialFieldOnMesh(const MeshInput& input, const InitialFieldResult& initial) {
  if (!initial.has_copy()) return initial.field;
  return FaceTransfer(initial.design.mesh, initial.design.geometry, input.mesh, input.geometry)
      .Gradients(initial.field);
}

const TriMesh& ResultsMesh(const FieldRun& run) {
  return run.quads_on_proxy ? run.proxy.mesh : run.input.mesh;
}

const MeshGeometry& ResultsGeometry(const FieldRun& run) {
  return run.quads_on_proxy ? run.proxy.geometry : run.input.geometry;
}

MeshResults ResultsOnMesh(const FieldRun& run) {
  const MeshInput& input = run.input;
  MeshResults r;
  if (run.quads_on_proxy) {
    r.on_proxy = true;
    r.field = run.solve.field;
    r.integration = run.solve.integration;
    r.measures = run.solve.measures;
    if (run.quad.ok) r.grid = run.quad.grid;
    r.diagnostics = DiagnoseOn(run.proxy.mesh, run.proxy.geometry, {}, r.field);
    return r;
  }
  r.field = run.solve.field;
  r.integration = run.solve.integration;
  r.measures = run.solve.measures;
  if (run.quad.ok) r.grid = run.quad.grid;
  if (run.initial.has_copy()) {
    const FaceTransfer back(run.initial.design.mesh, run.initial.design.geometry, input.mesh,
                            input.geometry);
    r.field = back.Gradients(r.field);
    if (r.integration.ok) {
      r.integration.param.combed = back.Gradients(r.integration.param.combed);
      r.measures = MeasureParameterization(input.mesh, input.geometry, r.integration.param);
    }
    if (run.quad.ok) {
      r.grid.seamless.param.combed = back.Gradients(r.grid.seamless.param.combed);
      r.grid.rounded.param.combed = back.Gradients(r.grid.rounded.param.combed);
      r.grid.seamless_measures =
          MeasureParameterization(input.mesh, input.geometry, r.grid.seamless.param);
      r.grid.rounded_measures =
          MeasureParameterization(input.mesh, input.geometry, r.grid.rounded.param);
    }
  }
  r.diagnostics = DiagnoseOn(input.mesh, input.geometry, run.constraints.constrained, r.field);
  return r;
}

}  // namespace ipvf
