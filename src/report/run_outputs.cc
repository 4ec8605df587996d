#include "report/run_outputs.h"

#include <cstdio>

#include "field/constraints.h"
#include "field/field_io.h"
#include "integrate/param_io.h"
#include "quad/quad_extraction.h"
#include "report/report.h"
#include "util/atomic_file.h"
#include "util/string_format.h"

namespace ipvf {
namespace {

// ", rounded 3 times, the nearest one at 1.04 x the scale kept", or nothing after one rounding.
std::string KeptRounding(const IntegerGridMap& g) {
  if (g.roundings <= 1) return "";
  std::string kept = Format(", rounded %d times, the %s one", g.roundings,
                            g.avoid_flips ? "flip-checked" : "nearest");
  if (g.scale_factor != 1.0) kept += Format(" at %.2f x the scale", g.scale_factor);
  return kept + " kept";
}

}  // namespace

bool WriteInitialField(const MeshInput& input, const InitialFieldResult& initial,
                       const std::string& dir, std::string* error) {
  const FrameField field = InitialFieldOnMesh(input, initial);
  return WriteFileAtomically(dir + "/initial_field.rawfield",
                             initial.n == 6 ? FormatSixRawField(field, input.geometry)
                                            : FormatRawField(field, input.geometry),
                             error);
}

bool WriteRunOutputs(const FieldInputs& inputs, const FieldRun& run, const OutputOptions& options,
                     const std::map<std::string, std::string>& flags, double seconds,
                     const std::string& dir, std::vector<std::string>* names, std::string* error) {
  names->clear();
  auto write = [&](const char* name, const std::string& content) {
    if (!WriteFileAtomically(dir + "/" + name, content, error)) return false;
    names->push_back(name);
    return true;
  };
  const FrameField& result = run.on_mesh.field;
  const bool six = run.initial.n == 6;  // Directional's N = 6 (docs/n_polyvectors.md)
  if (!write("field.rawfield", six ? FormatSixRawField(result, ResultsGeometry(run))
                                   : FormatRawField(result, ResultsGeometry(run))))
    return false;
  const IntegrationResult& integration = run.on_mesh.integration;
  if (integration.ok &&
      !(write("param.obj", FormatParamObj(ResultsMesh(run), integration.param)) &&
        (!options.write_ply ||
         write("param.ply", FormatParamPly(ResultsMesh(run), integration.param))) &&
        write("singularities.sings", FormatSings(integration.singularities, run.initial.n)) &&
        write("seams.txt", FormatSeams(ResultsMesh(run), integration.cut))))
    return false;
  if (run.quad.ok &&
      !(write("igm.obj", FormatParamObj(ResultsMesh(run), run.on_mesh.grid.rounded.param)) &&
        write("quads.obj", FormatQuadObj(run.quad.quads)) &&
        (!options.write_ply || write("quads.ply", FormatQuadPly(run.quad.quads)))))
    return false;
  if (!run.constraints.generated.empty() &&
      !write("constraints.txt", FormatConstraintsText(run.constraints.generated)))
    return false;
  std::string run_flags;
  for (const auto& [name, value] : flags) run_flags += "--" + name + "=" + value + "\n";
  return write("run.flags", run_flags) &&
         write("report.json", BuildReportJson(inputs, run, flags, seconds));
}

std::vector<SummaryLine> RunSummaryLines(const FieldRun& run, double seconds,
                                         double quad_time_limit_s) {
  std::vector<SummaryLine> lines;
  auto out = [&](const std::string& text) { lines.push_back({false, text}); };
  const FieldDiagnostics& d = run.solve.stage_diagnostics.empty()
                                  ? run.initial.diagnostics
                                  : run.solve.stage_diagnostics.back();
  const ParamMeasures& m = run.on_mesh.measures;
  const IntegrationResult& integration = run.on_mesh.integration;
  const std::string on_proxy =
      run.quads_on_proxy ? std::string(" on the proxy")
      : run.proxy.used
          ? Format(" (and %d on the proxy)", run.proxy.solve.report.total_accepted_steps)
          : std::string();
  out(Format("%s after %d iterations%s in %.2fs (%s)",
             !run.solve.report.ok          ? "FAILED"
             : run.solve.stopping_test_met ? "done"
                                           : "NOT CONVERGED",
             run.solve.report.total_accepted_steps, on_proxy.c_str(), seconds,
             run.solve.report.termination.c_str()));
  out(Format("max curl %.2e -> %.2e, reversed frames %d", run.initial.diagnostics.curl.max,
             d.curl.max, d.reversed_faces));
  if (integration.ok)
    out(
        Format("parameterization: %d flipped faces, Poisson error mean %.2e max %.2e, seam "
               "mismatch %.1e, %zu singularities, cut length %.3g",
               m.flipped_faces, m.poisson_mean, m.poisson_max, m.seam_mismatch,
               integration.singularities.vertex.size(), integration.cut.length));
  else
    lines.push_back({true, integration.error});
  if (!run.quad.ok) return lines;
  const IntegerGridMap& g = run.on_mesh.grid;
  out(
      Format("integer-grid map: %.3g quads per unit length, %d translations and %d singular copies "
             "rounded in %d solves (%.2fs, %d left non-integer%s); corner change mean %.3f max "
             "%.3f quads; flipped faces %d -> %d (%d before the repair)",
             g.quads_per_length, g.integer_translations, g.integer_vertices, g.solves, g.seconds,
             g.not_integer, KeptRounding(g).c_str(), g.corner_change_mean, g.corner_change_max,
             g.seamless_measures.flipped_faces, g.rounded_measures.flipped_faces,
             g.flip_repair.flips_before));
  if (run.quad.time_limit_hit)
    lines.push_back(
        {true, Format("the quad stage hit --quad_time_limit_s=%g and was cut short (what was "
                      "left of the rounding was rounded to the nearest integers at once, or the "
                      "retries stopped): not the quads an uncapped run gives",
                      quad_time_limit_s)});
  const QuadExtractionReport& q = run.quad.report;
  out(
      Format("quads: %d quads, %d vertices (%d irregular interior, %d on the boundary), %d "
             "non-quad faces (%d at the boundary; written: %d polygons, %d split into %d quads; "
             "not written: %d digons collapsed, %d degenerate, %d unclosed), %d walks split "
             "where they touch, %d pillows dropped, %d open, %d unmatched and %d dangling "
             "iso-lines, %d non-manifold edges; the holes they leave: %d filled with %d quads, "
             "%d left (%d edges): %s (%.2fs)",
             q.quads, q.vertices, q.irregular_vertices, q.boundary_vertices, q.non_quad_faces,
             q.non_quad_boundary_faces, q.polygons, q.split_polygons, q.split_quads,
             q.collapsed_digons, q.degenerate_faces, q.unclosed_faces, q.pinched_walks, q.pillows,
             q.open_lines, q.unmatched_lines, q.dangling_lines, q.non_manifold_edges,
             q.holes_filled, q.hole_quads, q.holes_left, q.holes_left_edges,
             q.IsPureQuadMesh() ? "a pure quad mesh" : "NOT a pure quad mesh", q.seconds));
  const QuadRelaxReport& r = run.quad.relax;
  if (r.sweeps > 0)
    out(
        Format("relaxation: %d sweeps over %d free vertices (%d fixed): mean corner-angle "
               "deviation %.2f -> %.2f deg, smallest scaled Jacobian %.3f -> %.3f (%.2fs)",
               r.sweeps, r.free_vertices, r.fixed_vertices, r.angle_deviation_before,
               r.angle_deviation_after, r.min_scaled_jacobian_before, r.min_scaled_jacobian_after,
               r.seconds));
  const QuadDefects& defects = run.quad.defects;
  if (defects.Count() > 0) {
    // The first few places, so that a user can look; report.json has them all.
    std::string at;
    for (size_t k = 0; k < defects.where.size() && k < 3; ++k)
      at += Format("%s %s at (%.4g, %.4g, %.4g)", k ? "," : "", Name(defects.where[k].kind),
                   defects.where[k].position.x(), defects.where[k].position.y(),
                   defects.where[k].position.z());
    const std::string topology =
        defects.empty ? "no face at all; "
        : defects.TopologyMatches()
            ? ""
            : Format("Euler characteristic %d against the input's %d; ",
                     defects.euler_characteristic, defects.input_euler_characteristic);
    lines.push_back(
        {true, Format("the quad mesh has defects: %s%d hole edges, %d non-quad faces away from "
                      "the boundary, %d non-manifold edges, %d inverted quads (smallest scaled "
                      "Jacobian %.3f)%s%s%s",
                      topology.c_str(), defects.hole_edges, defects.interior_polygons,
                      defects.non_manifold_edges, defects.inverted_quads,
                      defects.min_scaled_jacobian, at.empty() ? "" : ":", at.c_str(),
                      defects.where.size() > 3 ? ", ... (report.json quads.defects)" : "")});
  }
  return lines;
}

}  // namespace ipvf
