#include "field/curvature_constraints.h"
#include "field/strokes.h"
#include "field/strokes_io.h"
#include "pipeline/field_pipeline.h"

namespace ipvf {

namespace {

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
    const bool quads = inputs.quad_size > 0.0 || inputs.target_quads > 0;
    const double quad_edge = quads ? QuadEdgeLength(inputs, input.geometry) : 0.0;
    if (quads) options.window = 0.5 * quad_edge;
    result->features = DetectFeatures(input.mesh, input.geometry, options);
    result->feature_counts = AddFeatureConstraints(input.mesh, result->features, raw);
    result->warnings = FeatureWarnings(result->features, options);
    if (options.boundary && quads) {
      const std::string holes = SmallHoleWarning(input.mesh, quad_edge);
      if (!holes.empty()) result->warnings.push_back(holes);
    }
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

}  // namespace ipvf
