#include <algorithm>
#include <chrono>
#include <cmath>

#include "field/field_io.h"
#include "field/field_transfer.h"
#include "integrate/singularity_pairs.h"
#include "mesh/mesh_smoothing.h"
#include "pipeline/field_pipeline.h"

namespace ipvf {

namespace {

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
  if (inputs.n == 6)  // no file (ipvf's --n checks): the smoothest 6-field, constrained or not
    return SmoothestSixField(copy ? design->geometry : input.geometry, input.component_of_face,
                             input.num_components, field, info, error, constraints,
                             inputs.partial_holds_length);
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
      // Pairs only: the clusters are the chosen copy's (below), so that cancelling them does not
      // stop the ladder at a less smoothed copy with more singularities (measured in
      // docs/quads.md section 1).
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
  if (inputs.cancel_pairs) {
    // The clusters of singularities closer than a quad edge that the pairs leave.
    DesignMesh& design = result->design;
    const bool copy = design.t > 0.0;
    design.clusters = CancelSingularityClusters(copy ? design.mesh : input.mesh,
                                                copy ? design.geometry : input.geometry,
                                                constraints.constrained, length, &result->field);
    design.singularities_on_copy = design.clusters.singularities_after;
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

double QuadEdgeLength(long target_quads, double quad_size, double mean_edge_length,
                      double surface_area) {
  if (target_quads <= 0) return quad_size * mean_edge_length;
  return std::sqrt(surface_area / static_cast<double>(target_quads));
}

double QuadEdgeLength(const FieldInputs& inputs, const MeshGeometry& geometry) {
  double area = 0.0;
  if (inputs.target_quads > 0)
    for (double a : geometry.face_area) area += a;
  return QuadEdgeLength(inputs.target_quads, inputs.quad_size, geometry.mean_edge_length, area);
}

bool DesignInitialField(const FieldInputs& inputs, const MeshInput& input,
                        const ConstraintSet& constraints, InitialFieldResult* result,
                        std::string* error) {
  result->n = inputs.n;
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
  result->source = !inputs.init_field_path.empty()                      ? "file"
                   : inputs.n == 6 && result->solve_constraints.empty() ? "smoothest 6-field"
                   : inputs.n == 6                                      ? "6-field constraints"
                   : result->solve_constraints.empty()                  ? "cross field"
                                                                        : "constraints";
  result->diagnostics = Diagnose(DomainOf(input, constraints, *result), result->field);
  return true;
}

FrameField InitialFieldOnMesh(const MeshInput& input, const InitialFieldResult& initial) {
  if (!initial.has_copy()) return initial.field;
  return FaceTransfer(initial.design.mesh, initial.design.geometry, input.mesh, input.geometry)
      .Gradients(initial.field);
}

}  // namespace ipvf
