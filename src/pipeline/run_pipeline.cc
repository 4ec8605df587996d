#include "pipeline/run_pipeline.h"

#include <chrono>
#include <cmath>

#include "pipeline/proxy_solve.h"
#include "util/string_format.h"

namespace ipvf {
namespace {

// The lines before the solve: the mesh and the initial field, and the quad-scale design.
void ReportStart(const FieldRun& run, const PipelineHooks& hooks) {
  if (!hooks.progress) return;
  const InitialFieldResult& initial = run.initial;
  hooks.progress(Format("%zu constraints, initial field from %s (%.2fs), max curl %.2e",
                        run.constraints.constraints.size(), initial.source.c_str(),
                        initial.info.seconds, initial.diagnostics.curl.max));
  const DesignMesh& design = initial.design;
  if (design.active)
    hooks.progress(Format(
        "field designed for quad edge %.3g on %s (smoothing factor %g, %zu tried): %d "
        "singularities of the initial field on the mesh, %d designed (%d of %d close +/- pairs "
        "cancelled)",
        design.length, initial.has_copy() ? "a smoothed copy of the mesh" : "the mesh itself",
        design.factor, design.ladder.size(), design.singularities_on_mesh,
        design.singularities_on_copy, design.pairs.cancelled, design.pairs.close_pairs));
}

// The proxy stage (with quads), then the solve on the mesh from its field or from the initial
// field.
void Solve(const PipelineOptions& options, const PipelineHooks& hooks, FieldRun* run) {
  const SolveDomain domain = DomainOf(run->input, run->constraints, run->initial);
  if (options.quads() && !options.quads_on_proxy && !domain.constraints.empty()) {
    // The mesh's solve from a proxy's field under constraints was measured far slower than from
    // the mesh's own initial field (docs/quads.md section 1b): with the quads on the mesh, a run
    // with constraints solves there as before.
    run->proxy.skipped =
        "--quads_on_proxy=false with constraints: the solve is on the mesh from its initial field";
  } else if (options.quads()) {
    run->proxy = SolveOnProxy(options.proxy, options.solver, options.stopping, options.inputs,
                              run->input, run->constraints, domain, run->initial, hooks.progress);
  }
  if (!run->proxy.skipped.empty() && hooks.progress)
    hooks.progress("no proxy: " + run->proxy.skipped);
  if (!run->proxy.used) {
    run->solve = SolveField(options.solver, options.stopping, domain, run->initial, hooks.progress);
    return;
  }
  const ProxyResult& proxy = run->proxy;
  // The proxy's line, then what comes after it.
  const std::string line = Format(
      "proxy: %zu faces (%.2fs), %d iterations in %.2fs, %s; %d singularities (initial field %d)",
      proxy.mesh.n_faces(), proxy.decimation_seconds, proxy.solve.report.total_accepted_steps,
      proxy.seconds, proxy.solve.stopping_test_met ? "stopping test met" : "stopping test not met",
      proxy.singularities_proxy, proxy.singularities_initial);
  const Features& kept = proxy.features;
  const std::string curves =
      kept.chains.empty()
          ? std::string()
          : Format("; feature curves kept: %zu chains, length %.4g of the mesh's %.4g",
                   kept.chains.size(), kept.length, run->constraints.features.length);
  if (options.quads_on_proxy) {
    // The proxy's field is the run's: no solve on the mesh.
    run->quads_on_proxy = true;
    run->solve = proxy.solve;
    if (hooks.progress)
      hooks.progress(line + curves + "; the quads are made on it and placed on the mesh");
    return;
  }
  if (hooks.progress)
    hooks.progress(line + curves +
                   Format("; the mesh's solve starts at w_s %.3g with %d singularities",
                          proxy.w_smooth_next, proxy.singularities_warm_start));
  run->solve = SolveField(OptionsOnMesh(proxy, options.solver), options.stopping, domain,
                          run->initial, hooks.progress, &run->proxy.warm_start);
}

}  // namespace

PipelineOptions EffectiveOptions(const PipelineOptions& options) {
  PipelineOptions o = options;
  // A regular unit 6-set has Im(beta conj(alpha)) = sin 120 deg where a unit frame has 1: the
  // barrier starts at the same fraction of it (docs/n_polyvectors.md section 4).
  if (o.solver.n == 6 && !o.given.barrier_s) o.solver.barrier_s = 0.5 * std::sqrt(3.0) / 2.0;
  if (o.quads()) {
    if (!o.given.barrier_s) o.solver.barrier_s = o.quad_mode.barrier_s;
    if (!o.given.stop_curl) o.stopping.curl_max = o.quad_mode.stop_curl;
    if (!o.given.w_matched_curl) o.solver.w_matched_curl = o.quad_mode.w_matched_curl;
  }
  o.inputs.n = o.solver.n;
  o.grid.quad_size = o.inputs.quad_size;
  o.grid.target_quads = o.inputs.target_quads;
  o.grid.time_limit_s = o.quad_time_limit_s;
  o.inputs.partial_holds_length = o.solver.partial_constraints == PartialConstraint::kVector;
  return o;
}

bool RunPipeline(const PipelineOptions& given, const PipelineHooks& caller_hooks, FieldRun* run,
                 std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  // Every progress line starts with the time since the start of the run, so that a long run
  // shows where it is (the clock is only printed, never used to decide anything).
  PipelineHooks hooks = caller_hooks;
  if (caller_hooks.progress)
    hooks.progress = [&](const std::string& line) {
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      caller_hooks.progress(Format("[%.1fs] ", seconds) + line);
    };
  const PipelineOptions options = EffectiveOptions(given);
  if (!options.solver.IsValid(error)) {
    *error = "--" + *error;
    return false;
  }
  // Stages 1-3 (PrepareField), with a line after reading the mesh: on a large mesh reading and
  // checking it takes seconds.
  if (!ReadMeshInput(options.inputs, &run->input, error)) return false;
  if (hooks.progress)
    hooks.progress(Format("read %s: %zu vertices, %zu faces, %d component(s)",
                          options.inputs.mesh_path.c_str(), run->input.mesh.n_vertices(),
                          run->input.mesh.n_faces(), run->input.num_components));
  if (!GatherConstraints(options.inputs, run->input, &run->constraints, error) ||
      !DesignInitialField(options.inputs, run->input, run->constraints, &run->initial, error))
    return false;
  if (hooks.warning)
    for (const std::string& w : PrepareWarnings(*run)) hooks.warning(w);
  if (hooks.prepared && !hooks.prepared(*run, error)) return false;
  ReportStart(*run, hooks);
  Solve(options, hooks, run);
  if (options.quads() && run->solve.integration.ok) {
    // The quad size is in the input's mean edge lengths, and the quads are counted on its area,
    // wherever the map is made.
    IntegerGridOptions grid = options.grid;
    grid.mean_edge_length = run->input.geometry.mean_edge_length;
    grid.surface_area = 0.0;
    for (double a : run->input.geometry.face_area) grid.surface_area += a;
    if (run->quads_on_proxy) {
      MeshInput proxy;
      proxy.mesh = run->proxy.mesh;
      proxy.geometry = run->proxy.geometry;
      proxy.num_components = FaceComponents(proxy.mesh, &proxy.component_of_face);
      const SolveDomain on_proxy{proxy.mesh, proxy.geometry, run->proxy.constraints,
                                 run->proxy.constrained};
      const SolveDomain design = DomainOf(run->input, run->constraints, run->initial);
      run->quad =
          ComputeQuads(grid, proxy, run->proxy.features, on_proxy, run->solve.field, hooks.progress,
                       {&design.mesh, &run->input.mesh, &run->constraints.features.feature_edge});
    } else {
      run->quad = ComputeQuads(grid, run->input, run->constraints.features,
                               DomainOf(run->input, run->constraints, run->initial),
                               run->solve.field, hooks.progress);
    }
    if (!run->quad.ok && hooks.warning) hooks.warning(run->quad.error);
    if (run->quad.time_limit_hit && hooks.warning)
      hooks.warning(
          Format("the quad stage hit --quad_time_limit_s=%g and was cut short: the "
                 "quads are not what an uncapped run gives",
                 options.quad_time_limit_s));
  }
  run->on_mesh = ResultsOnMesh(*run);
  return true;
}

const char* ExitCodeName(int code) {
  switch (static_cast<ExitCode>(code)) {
    case ExitCode::kSuccess:
      return "ok";
    case ExitCode::kBadInput:
      return "bad input";
    case ExitCode::kSolverFault:
      return "solver fault";
    case ExitCode::kStoppingTestNotMet:
      return "not converged";
    case ExitCode::kTimeLimit:
      return "time limit";
    case ExitCode::kQuadDefects:
      return "quad defects";
  }
  return "failed";
}

RunOutcome Outcome(const FieldRun& run) {
  const SolveResult& solve = run.solve;
  if (!solve.report.ok) return {ExitCode::kSolverFault, solve.report.error};
  if (!solve.integration.ok)
    return {ExitCode::kSolverFault, "the integration failed: " + solve.integration.error};
  if (!solve.stopping_test_met)
    return {ExitCode::kStoppingTestNotMet, "the stopping test was not met"};
  const QuadResult& quad = run.quad;
  if (!quad.ran) return {};
  if (quad.time_limit_hit)
    return {ExitCode::kTimeLimit, "the quad stage hit --quad_time_limit_s and was cut short"};
  if (!quad.ok) return {ExitCode::kQuadDefects, "no quads: " + quad.error};
  const QuadDefects& d = quad.defects;
  if (d.Count() > 0)
    return {ExitCode::kQuadDefects, Format("the quad mesh has %d defects (report.json "
                                           "quads.defects)",
                                           d.Count())};
  return {};
}

}  // namespace ipvf
