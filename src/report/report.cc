#include "report/report.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <vector>

#include "pipeline/run_pipeline.h"

namespace ipvf {
namespace {

using nlohmann::json;

json Energies(const TermEnergies& e) {
  json j;
  for (int t = 0; t < kNumTerms; ++t) j[TermName(static_cast<Term>(t))] = e.energy[t];
  j["total"] = e.Total();
  return j;
}

json Integration(const IntegrationSummary& i) {
  return json{{"ok", i.ok},
              {"flipped_faces", i.measures.flipped_faces},
              {"poisson_mean", i.measures.poisson_mean},
              {"poisson_max", i.measures.poisson_max},
              {"seam_mismatch", i.measures.seam_mismatch},
              {"singularities", i.singularities},
              {"singularities_born", i.singularities_born},
              {"singularities_gone", i.singularities_gone},
              {"seconds", i.seconds},
              {"seconds_split",
               {{"topology", i.topology_seconds},
                {"elimination", i.elimination_seconds},
                {"assembly", i.assembly_seconds},
                {"factorization", i.factorization_seconds},
                {"measures", i.measure_seconds}}}};
}

json Diagnostics(const FieldDiagnostics& d) {
  json j{{"curl_max", d.curl.max},
         {"curl_mean", d.curl.mean},
         {"curl_argmax_edge", d.curl.argmax_edge},
         {"curl_max_excluding_constrained_pairs", d.curl.max_unconstrained_pairs},
         {"curl_mean_excluding_constrained_pairs", d.curl.mean_unconstrained_pairs},
         {"polycurl_max", d.terms.polycurl_max},
         {"polycurl_mean", d.terms.polycurl_mean},
         {"polyquotient_max", d.terms.polyquotient_max},
         {"polyquotient_mean", d.terms.polyquotient_mean},
         {"min_orientation", d.min_orientation},
         {"reversed_faces", d.reversed_faces},
         {"length_mean", d.length.mean},
         {"length_constrained_mean", d.length.constrained_mean},
         {"length_cv", d.length.cv}};
  if (!d.has_terms)  // a 6-field: the frame terms' measures do not apply
    for (const char* key :
         {"polycurl_max", "polycurl_mean", "polyquotient_max", "polyquotient_mean"})
      j.erase(key);
  return j;
}

json Inputs(const FieldInputs& inputs) {
  return {{"mesh", inputs.mesh_path},
          {"constraints", inputs.constraints_path},
          {"constraints_dmat", inputs.constraints_bc_path.empty()
                                   ? inputs.constraints_b_path
                                   : inputs.constraints_b_path + "," + inputs.constraints_bc_path},
          {"init_field", inputs.init_field_path}};
}

json Constraints(const FieldRun& run) {
  int full = 0;
  for (const FaceConstraint& c : run.constraints.constraints) full += c.full;
  const ConstraintSources& src = run.constraints.sources;
  return {
      {"faces", run.constraints.constraints.size()},
      {"full", full},
      {"partial", static_cast<int>(run.constraints.constraints.size()) - full},
      {"sources",
       {{"user", src.user},
        {"strokes", src.strokes},
        {"strokes_on_faces_taken_earlier", src.strokes_overlapping},
        {"features", run.constraints.feature_counts.partial + run.constraints.feature_counts.full},
        {"curvature", src.curvature},
        {"curvature_eligible", src.curvature_eligible},
        {"curvature_on_faces_taken_earlier", src.curvature_overlapping}}}};
}

json FeaturesJson(const FieldRun& run) {
  const Features& f = run.constraints.features;
  return {{"sharp_edges", f.sharp_edges},
          {"boundary_edges", f.boundary_edges},
          {"chains", f.chains.size()},
          {"corners", f.corners},
          {"ignored_chains", f.ignored_chains},
          {"ignored_edges", f.ignored_edges},
          {"length", f.length},
          {"partial_constraints", run.constraints.feature_counts.partial},
          {"full_constraints", run.constraints.feature_counts.full},
          {"faces_with_an_earlier_constraint", run.constraints.feature_counts.user_kept}};
}

json InitialField(const FieldRun& run) {
  return {{"source", run.initial.source},
          {"seconds", run.initial.info.seconds},
          {"cross_field_components", run.initial.info.cross_field_components},
          {"power_iterations", run.initial.info.power_iterations},
          {"nudged_faces", run.initial.info.nudged_faces},
          {"perturbed_faces", run.initial.info.perturbed_faces},
          {"diagnostics", Diagnostics(run.initial.diagnostics)}};
}

json Stages(const FieldRun& run) {
  json stages = json::array();
  for (size_t i = 0; i < run.solve.report.stages.size(); ++i) {
    const StageReport& s = run.solve.report.stages[i];
    json js = {{"stage", s.stage},
               {"w_smooth", s.w_smooth},
               {"matched_curl", s.matched_curl},
               {"accepted_steps", s.accepted_steps},
               {"ceres_iterations", s.ceres_iterations},
               {"total_accepted_steps", s.total_accepted_steps},
               {"energy_start", Energies(s.start)},
               {"energy_end", Energies(s.end)},
               {"ended_by", s.ended_by_callback ? "stage step budget" : "minimizer"},
               {"ceres_message", s.ceres_termination},
               {"max_step_ratio", s.max_step_ratio},
               {"seconds", s.seconds},
               {"jacobian_seconds", s.jacobian_seconds},
               {"residual_seconds", s.residual_seconds},
               {"linear_solver_seconds", s.linear_solver_seconds},
               {"preprocessor_seconds", s.preprocessor_seconds}};
    if (s.factorizations >= 0) {
      js["factorizations"] = s.factorizations;
      js["cg_iterations"] = s.cg_iterations;
      js["backtracks"] = s.backtracks;
      js["grown_steps"] = s.grown_steps;
    }
    if (i < run.solve.stage_diagnostics.size()) {
      js["diagnostics"] = Diagnostics(run.solve.stage_diagnostics[i]);
      const IntegrationSummary& in = run.solve.stage_diagnostics[i].integration;
      if (in.ok) js["integration"] = Integration(in);
    }
    stages.push_back(js);
  }
  return stages;
}

// The solve as a whole: the stages' times and counts summed, the final diagnostics.
json Result(const FieldRun& run, double total_seconds) {
  const FieldDiagnostics final_d = run.solve.stage_diagnostics.empty()
                                       ? run.initial.diagnostics
                                       : run.solve.stage_diagnostics.back();
  double jac = 0, lin = 0, res = 0, pre = 0;
  int factorizations = 0, cg_iterations = 0;
  bool counted = false;
  for (const StageReport& s : run.solve.report.stages) {
    if (s.factorizations >= 0) {
      counted = true;
      factorizations += s.factorizations;
      cg_iterations += s.cg_iterations;
    }
    pre += s.preprocessor_seconds;
    jac += s.jacobian_seconds;
    lin += s.linear_solver_seconds;
    res += s.residual_seconds;
  }
  // Singularities born and gone over all stages (the stopping test's integrations).
  int born = 0, gone = 0;
  for (const FieldDiagnostics& d : run.solve.stage_diagnostics) {
    born += std::max(0, d.integration.singularities_born);
    gone += std::max(0, d.integration.singularities_gone);
  }
  const int steps = run.solve.report.total_accepted_steps;
  json r = {
      {"ok", run.solve.report.ok},
      {"error", run.solve.report.error},
      {"termination", run.solve.report.termination},
      {"iterations", steps},
      {"stages", run.solve.report.stages.size()},
      {"solve_seconds", run.solve.report.seconds},
      // The whole field solve: the proxy's (everything it does) and the mesh's.
      // (With the quads made on the proxy, `solve` is the proxy's own: counted once.)
      {"field_seconds", run.proxy.seconds + (run.quads_on_proxy ? 0.0 : run.solve.report.seconds)},
      {"jacobian_seconds", jac},
      {"residual_seconds", res},
      {"linear_solver_seconds", lin},
      {"preprocessor_seconds", pre},
      {"seconds_per_iteration", steps > 0 ? run.solve.report.seconds / steps : 0.0},
      {"total_seconds", total_seconds},
      {"singularities_born", born},
      {"singularities_gone", gone},
      {"curl_max_reduction",
       final_d.curl.max > 0 ? run.initial.diagnostics.curl.max / final_d.curl.max : 0.0},
      {"diagnostics", Diagnostics(final_d)}};
  if (counted) {
    r["factorizations"] = factorizations;
    r["cg_iterations"] = cg_iterations;
  }
  return r;
}

json FinalIntegration(const FieldRun& run) {
  const IntegrationResult& ir = run.on_mesh.integration;
  const ParamMeasures& m = run.on_mesh.measures;
  return {{"ok", ir.ok},
          {"error", ir.error},
          {"flipped_faces", m.flipped_faces},
          {"first_flipped_face", m.first_flipped_face},
          {"poisson_mean", m.poisson_mean},
          {"poisson_max", m.poisson_max},
          {"seam_mismatch", m.seam_mismatch},
          {"seam_mismatch_relative", m.seam_mismatch_relative},
          {"singularities", ir.singularities.vertex.size()},
          // Indices are in 1/n turns (n = 4 frames, 6 six-fields); the sum in quarter turns is
          // 4 chi on a closed mesh either way.
          {"singularity_index_sum_quarter_turns", ir.singularities.index_sum * 4 / ir.param.n},
          {"singularity_index_sum", ir.singularities.index_sum / static_cast<double>(ir.param.n)},
          {"inconsistent_vertices", ir.singularities.inconsistent},
          {"seam_edges", ir.cut.num_seam_edges},
          {"cut_length", ir.cut.length},
          {"cut_mesh_euler_characteristic", ir.param.cut_mesh_euler},
          {"comb_mismatches", ir.param.comb_mismatches},
          {"seconds", ir.seconds}};
}

// The integer-grid map: scale, what was rounded, and Fig. 12's measure.
json IntegerGrid(const IntegerGridMap& g) {
  return {{"scale", g.scale},
          {"quads_per_length", g.quads_per_length},
          {"integer_translations", g.integer_translations},
          {"integer_vertices", g.integer_vertices},
          {"solves", g.solves},
          {"not_integer", g.not_integer},
          {"extra_passes", g.passes},
          {"alternative_roundings", g.alternative_roundings},
          {"flip_check", g.avoid_flips},
          {"roundings", g.roundings},
          {"scale_factor", g.scale_factor},
          {"finer_faces", g.finer_faces},
          {"finer_max_factor", g.finer_max_factor},
          {"max_integer_residual", g.max_integer_residual},
          {"corner_change_mean", g.corner_change_mean},
          {"corner_change_max", g.corner_change_max},
          {"flipped_faces_before", g.seamless_measures.flipped_faces},
          {"flipped_faces_after", g.rounded_measures.flipped_faces},
          {"poisson_mean_after", g.rounded_measures.poisson_mean},
          {"poisson_max_after", g.rounded_measures.poisson_max},
          {"seam_mismatch_after", g.rounded_measures.seam_mismatch},
          {"constraint_rows", g.constraint_rows},
          {"integer_relations", g.integer_relations},
          {"unresolved_relations", g.unresolved_relations},
          {"time_limit_hit", g.time_limit_hit},
          {"aligned_edges", g.aligned_edges},
          {"unaligned_edges", g.unaligned_edges},
          {"alignment_contradicted", g.unaligned_edges_contradicted},
          {"integer_chains", g.integer_chains},
          {"integer_chain_pieces", g.integer_chain_pieces},
          {"flip_repair",
           {{"flips_before", g.flip_repair.flips_before},
            {"flips_after", g.flip_repair.flips_after},
            {"rounds", g.flip_repair.rounds},
            {"moved_vertices", g.flip_repair.moved_vertices},
            {"seconds", g.flip_repair.seconds}}},
          {"seconds", g.seconds}};
}

// The corners squared after extraction (src/quad/quad_relaxation.h); the angle and scaled
// Jacobian figures are over the quads' corners, measured by the relaxation itself.
json RelaxationJson(const QuadRelaxReport& r) {
  return {{"sweeps", r.sweeps},
          {"free_vertices", r.free_vertices},
          {"fixed_vertices", r.fixed_vertices},
          {"accepted_moves", r.accepted_moves},
          {"rejected_moves", r.rejected_moves},
          {"angle_deviation_mean_before", r.angle_deviation_before},
          {"angle_deviation_mean_after", r.angle_deviation_after},
          {"min_scaled_jacobian_before", r.min_scaled_jacobian_before},
          {"min_scaled_jacobian_after", r.min_scaled_jacobian_after},
          {"seconds", r.seconds}};
}

json QuadsJson(const FieldRun& run) {
  const IntegerGridMap& g = run.on_mesh.grid;
  const QuadExtractionReport& q = run.quad.report;
  int singular_valence_mismatch = 0;  // quad vertices on singularities with valence != 4 - index
  for (size_t k = 0; k < g.rounded.singularities.vertex.size(); ++k) {
    const int v = g.rounded.singularities.vertex[k], index = g.rounded.singularities.index[k];
    bool found = false;
    for (size_t i = 0; i < run.quad.quads.mesh_vertex.size(); ++i)
      if (run.quad.quads.mesh_vertex[i] == v) {
        found = true;
        singular_valence_mismatch += run.quad.quads.valence[i] != 4 - index;
      }
    singular_valence_mismatch += !found;
  }
  const QuadDefects& d = run.quad.defects;
  json where = json::array();
  for (const QuadDefect& w : d.where) {
    json one = {{"kind", Name(w.kind)},
                {"position", {w.position.x(), w.position.y(), w.position.z()}}};
    if (w.kind == QuadDefect::Kind::kInvertedQuad) one["scaled_jacobian"] = w.scaled_jacobian;
    where.push_back(one);
  }
  const QuadProjectionReport& p = run.quad.projection;
  return {{"ok", true},
          {"time_limit_hit", run.quad.time_limit_hit},
          {"made_on", run.quads_on_proxy ? "proxy" : "input"},
          {"projection",
           {{"vertices", p.vertices},
            {"boundary_vertices", p.boundary_vertices},
            {"feature_vertices", p.feature_vertices},
            {"max_distance", p.max_distance},
            {"mean_distance", p.mean_distance},
            {"inverted_by_projection", p.inverted_by_projection},
            {"seconds", p.seconds}}},
          {"defects",
           {{"count", d.Count()},
            {"hole_edges", d.hole_edges},
            {"interior_polygons", d.interior_polygons},
            {"boundary_polygons", d.boundary_polygons},
            {"non_manifold_edges", d.non_manifold_edges},
            {"inverted_quads", d.inverted_quads},
            {"min_scaled_jacobian", d.min_scaled_jacobian},
            {"empty", d.empty},
            {"euler_characteristic", d.euler_characteristic},
            {"input_euler_characteristic", d.input_euler_characteristic},
            {"where", where}}},
          {"pure_quad_mesh", q.IsPureQuadMesh()},
          {"vertices", q.vertices},
          {"quads", q.quads},
          {"non_quad_faces", q.non_quad_faces},
          {"non_quad_boundary_faces", q.non_quad_boundary_faces},
          {"polygons", q.polygons},
          {"degenerate_faces", q.degenerate_faces},
          {"unclosed_faces", q.unclosed_faces},
          {"open_lines", q.open_lines},
          {"unmatched_lines", q.unmatched_lines},
          {"non_manifold_edges", q.non_manifold_edges},
          {"irregular_vertices", q.irregular_vertices},
          {"boundary_vertices", q.boundary_vertices},
          {"boundary_crossings", q.boundary_crossings},
          {"boundary_loops_without_vertices", q.boundary_loops_without_vertices},
          {"split_polygons", q.split_polygons},
          {"split_quads", q.split_quads},
          {"dangling_lines", q.dangling_lines},
          {"collapsed_digons", q.collapsed_digons},
          {"pinched_walks", q.pinched_walks},
          {"pillows", q.pillows},
          {"holes_filled", q.holes_filled},
          {"hole_quads", q.hole_quads},
          {"holes_left", q.holes_left},
          {"holes_left_edges", q.holes_left_edges},
          {"singularities", g.rounded.singularities.vertex.size()},
          {"singular_valence_mismatch", singular_valence_mismatch},
          {"seconds", q.seconds},
          {"relaxation", RelaxationJson(run.quad.relax)}};
}

// The quad-scale design: the field stage ran on a smoothed copy; the
// stages' diagnostics are measured there, result_on_mesh on the mesh.
json QuadScaleDesign(const FieldRun& run) {
  const DesignMesh& d = run.initial.design;
  json ladder = json::array();
  for (const DesignMesh::Rung& r : d.ladder)
    ladder.push_back({{"smoothing_factor", r.factor},
                      {"smoothing_t", r.t},
                      {"singularities", r.singularities},
                      {"closer_than_half_a_quad", r.close}});
  return {{"active", d.active},
          {"quad_edge_length", d.length},
          {"smoothing_factor", d.factor},
          {"copy", d.t > 0.0},
          {"smoothing_t", d.t},
          {"halvings", d.halvings},
          {"folded_faces", d.folded_faces},
          {"min_area_ratio", d.min_area_ratio},
          {"singularities_initial_on_mesh", d.singularities_on_mesh},
          {"singularities_initial_on_copy", d.singularities_on_copy},
          {"close_opposite_pairs", d.pairs.close_pairs},
          {"cancelled_pairs", d.pairs.cancelled},
          {"close_clusters", d.clusters.close_clusters},
          {"cancelled_clusters", d.clusters.cancelled_clusters},
          {"cancelled_between_stages", run.solve.pair_cancellations},
          {"singularities_result", run.on_mesh.integration.singularities.vertex.size()},
          {"seconds", d.seconds},
          {"tried", ladder}};
}

// The proxy solve (src/pipeline/proxy_solve.h): the decimated copy the solve on the mesh
// started from; "stages" and "result" are of the solve on the mesh.
json ProxyJson(const FieldRun& run) {
  const ProxyResult& p = run.proxy;
  json j = {{"used", p.used}, {"skipped", p.skipped}, {"target_faces", p.target_faces}};
  if (!p.used) return j;
  const SolveResult& s = p.solve;
  j.update({{"faces", p.mesh.n_faces()},
            {"vertices", p.mesh.n_vertices()},
            {"iterations", s.report.total_accepted_steps},
            {"stages", s.report.stages.size()},
            {"stopping_test_met", s.stopping_test_met},
            {"flipped_faces", s.measures.flipped_faces},
            {"poisson_mean", s.measures.poisson_mean},
            {"w_smooth_handed_on", p.w_smooth_next},
            {"singularities_initial_field", p.singularities_initial},
            {"singularities_proxy", p.singularities_proxy},
            {"singularities_start_on_mesh", p.singularities_warm_start},
            {"repaired_faces", p.repaired_faces},
            {"feature_chains", p.features.chains.size()},
            {"feature_length", p.features.length},
            {"constraints", p.constraints.size()},
            {"decimation_seconds", p.decimation_seconds},
            {"solve_seconds", s.report.seconds},
            {"seconds", p.seconds}});
  return j;
}

// Per connected component: faces, flips, Poisson error, singularities. A component
// is one piece of the surface; the solve treats all at once (their terms do not interact).
json Components(const FieldRun& run) {
  const IntegrationResult& ir = run.on_mesh.integration;
  const ParamMeasures& m = run.on_mesh.measures;
  const int nc = run.input.num_components;
  std::vector<int> faces(nc, 0), flips(nc, 0), singular(nc, 0), index_sum(nc, 0);
  std::vector<double> mean(nc, 0.0), max(nc, 0.0);
  for (size_t f = 0; f < run.input.component_of_face.size(); ++f) {
    const int c = run.input.component_of_face[f];
    ++faces[c];
    flips[c] += m.face_flipped[f] ? 1 : 0;
    mean[c] += m.face_poisson_error[f];
    max[c] = std::max(max[c], m.face_poisson_error[f]);
  }
  for (size_t k = 0; k < ir.singularities.vertex.size(); ++k) {
    const auto vh = run.input.mesh.vertex_handle(ir.singularities.vertex[k]);
    for (const auto& fh : run.input.mesh.vf_range(vh)) {
      const int c = run.input.component_of_face[fh.idx()];
      ++singular[c];
      index_sum[c] += ir.singularities.index[k];
      break;
    }
  }
  json components = json::array();
  for (int c = 0; c < nc; ++c)
    components.push_back({{"faces", faces[c]},
                          {"flipped_faces", flips[c]},
                          {"poisson_mean", faces[c] > 0 ? mean[c] / faces[c] : 0.0},
                          {"poisson_max", max[c]},
                          {"singularities", singular[c]},
                          {"singularity_index_sum", index_sum[c] / 4.0}});
  return components;
}

json StoppingTestJson(const FieldRun& run) {
  json t = {
      {"met", run.solve.stopping_test_met},
      {"ended_by", !run.solve.stopping_test_met ? run.solve.report.termination
                   : run.solve.stop_curl > 0.0  ? "stopping test (no flips, Poisson error, curl)"
                                                : "stopping test (no flips, Poisson error)"}};
  if (run.solve.stop_curl > 0.0) t["curl_max"] = run.solve.stop_curl;
  if (run.solve.matched_curl_stage >= 0)
    t["matched_curl_from_stage"] = run.solve.matched_curl_stage;
  return t;
}

}  // namespace

std::string BuildReportJson(const FieldInputs& inputs, const FieldRun& run,
                            const std::map<std::string, std::string>& flags, double total_seconds) {
  json j;
  j["ipvf_version"] = "0.1.0";
  j["n"] = run.initial.n;  // the field's symmetry: 4 frames, 6 six-fields (--n)
  j["inputs"] = Inputs(inputs);
  j["mesh"] = {{"vertices", run.input.mesh.n_vertices()},
               {"faces", run.input.mesh.n_faces()},
               {"interior_edges", run.input.geometry.interior_edges.size()},
               {"components", run.input.num_components}};
  j["warnings"] = PrepareWarnings(run);
  j["constraints"] = Constraints(run);
  if (run.constraints.features.sharp_edges + run.constraints.features.boundary_edges > 0)
    j["features"] = FeaturesJson(run);
  j["flags"] = flags;
  j["initial_field"] = InitialField(run);
  j["stages"] = Stages(run);
  j["result"] = Result(run, total_seconds);
  j["integration"] = FinalIntegration(run);
  if (run.quad.ok) {
    j["integer_grid"] = IntegerGrid(run.on_mesh.grid);
    j["quads"] = QuadsJson(run);
  } else if (run.quad.ran) {
    j["quads"] = {
        {"ok", false}, {"error", run.quad.error}, {"time_limit_hit", run.quad.time_limit_hit}};
  }
  if (run.proxy.used || !run.proxy.skipped.empty()) j["proxy"] = ProxyJson(run);
  if (run.initial.design.active) {
    j["quad_scale_design"] = QuadScaleDesign(run);
    j["result_on_mesh"] = Diagnostics(run.on_mesh.diagnostics);
  }
  if (run.on_mesh.integration.ok && !run.quads_on_proxy &&
      run.on_mesh.measures.face_poisson_error.size() == run.input.component_of_face.size())
    j["components"] = Components(run);
  j["stopping_test"] = StoppingTestJson(run);
  // The mesh that field.rawfield, param.obj, igm.obj, singularities.sings, seams.txt and the
  // integration and integer_grid sections refer to.
  const TriMesh& results = ResultsMesh(run);
  j["results_mesh"] = {{"mesh", run.quads_on_proxy ? "proxy" : "input"},
                       {"vertices", results.n_vertices()},
                       {"faces", results.n_faces()}};
  const RunOutcome outcome = Outcome(run);
  j["outcome"] = {{"exit_code", static_cast<int>(outcome.code)}, {"reason", outcome.reason}};
  return j.dump(2) + "\n";
}

}  // namespace ipvf
