// The whole run of the ipvf tool as one library call: the stages of field_pipeline.h in their
// order (read and prepare; the proxy solve with quads; the staged solve with its stopping test;
// the integer-grid map and the quads; the results on the mesh), with quad mode's defaults and
// every budget decided here. The tool maps its flags to PipelineOptions and calls RunPipeline;
// the end-to-end tests call it with default PipelineOptions, so what users run is what is tested.
//
// Deterministic: the same inputs and options give the same FieldRun, whatever the number of
// threads or the machine's load. No decision depends on a clock: the quad stage's retries are
// bounded by counts (IntegerGridOptions::max_retries). The one clock in the run is the safety
// cap quad_time_limit_s: when it fires, the run says so (QuadResult::time_limit_hit, a warning,
// ExitCode::kTimeLimit), and only then can the output differ from an uncapped run's.
#ifndef IPVF_PIPELINE_RUN_PIPELINE_H_
#define IPVF_PIPELINE_RUN_PIPELINE_H_

#include <functional>
#include <string>

#include "pipeline/field_pipeline.h"
#include "solve/solver_options.h"

namespace ipvf {

// With quad_size or target_quads, options the user did not give take quad mode's own values
// (DEPARTURES, measured in benchmarks/README.md "How the quad-mode defaults were chosen"):
//  - barrier s = 0.7 (paper Fig. 11: "s close to 1 ... particularly useful for
//    quadrangulation"; squarer quads);
//  - the paper's stopping test and energy: no strict curl test (stop_curl = 0) and no matched
//    curl (w_matched_curl = 0), as the quad figures were measured.
struct QuadModeDefaults {
  double barrier_s = 0.7;
  double stop_curl = 0.0;
  double w_matched_curl = 0.0;
};

// Everything a run needs. Each default here is the ipvf tool's default (its flags take their
// defaults from these structs).
struct PipelineOptions {
  FieldInputs inputs;
  SolverOptions solver;
  StoppingTest stopping;
  ProxyOptions proxy;       // with quads
  IntegerGridOptions grid;  // with quads; quad_size and target_quads are taken from `inputs`
  // Which of the options that quad mode sets the user gave explicitly (they keep their values).
  struct Given {
    bool barrier_s = false, stop_curl = false, w_matched_curl = false;
  } given;
  QuadModeDefaults quad_mode;
  // Safety cap of the quad stage (rounding, retries), seconds; <= 0: none. Not a budget: when
  // it fires, the run is reported as cut short (ExitCode::kTimeLimit).
  double quad_time_limit_s = 300.0;
  // With a proxy (ProxyOptions): the integer-grid map and the quads are made on the proxy from
  // its own solved field, and the quad vertices are placed on the input's surface
  // (ProjectQuadsOnto) and relaxed there; param.obj, igm.obj and field.rawfield are then the
  // proxy's (report.json "results_mesh"). false: the proxy's field starts a solve on the mesh,
  // and the map and the quads are the mesh's (benchmarks/README.md, "Quads made on the proxy").
  bool quads_on_proxy = true;

  bool quads() const { return inputs.quad_size > 0.0 || inputs.target_quads > 0; }
};

// `options` as the run uses them: quad mode's defaults applied to what was not given, the grid's
// size and the time cap taken from the inputs, the partial-constraint mode passed to the field's
// scale (FieldInputs::partial_holds_length).
PipelineOptions EffectiveOptions(const PipelineOptions& options);

// What the caller hears during a run; each may be empty.
struct PipelineHooks {
  // One line per step: the start, the design, the proxy's and the mesh's stages, the quad stage.
  std::function<void(const std::string&)> progress;
  // The warnings of the preparation (PrepareWarnings) and of the quad stage, as they arise.
  std::function<void(const std::string&)> warning;
  // Called once the mesh, the constraints and the initial field are ready (stages 1-3), before
  // the solve; false with *error stops the run there (RunPipeline then returns false).
  std::function<bool(const FieldRun&, std::string* error)> prepared;
};

// Runs every stage into *run with EffectiveOptions(options). False only for bad input (a file,
// a constraint, an option) or a `prepared` hook that failed: *error is one line naming it. A
// failed solve or quad stage returns true with the failure in *run (Outcome says which).
bool RunPipeline(const PipelineOptions& options, const PipelineHooks& hooks, FieldRun* run,
                 std::string* error);

// The process exit codes of the ipvf tool. When several apply, the smallest non-zero one.
enum class ExitCode {
  kSuccess = 0,
  kBadInput = 1,            // a file, constraint or flag is wrong: nothing written
  kSolverFault = 2,         // the solve or the integration failed numerically
  kStoppingTestNotMet = 3,  // the run ended without meeting the stopping test
  kTimeLimit = 4,           // the quad stage hit quad_time_limit_s and was cut short
  kQuadDefects = 5,         // the quad stage failed, or its mesh has defects (QuadDefects)
};

// The status word of an exit code, for batch summaries: "ok", "bad input", "solver fault",
// "not converged", "time limit", "quad defects"; "failed" for any other code.
const char* ExitCodeName(int code);

struct RunOutcome {
  ExitCode code = ExitCode::kSuccess;
  std::string reason;  // one line for the code (empty on success)
};
// The outcome of a finished run (RunPipeline returned true).
RunOutcome Outcome(const FieldRun& run);

}  // namespace ipvf

#endif  // IPVF_PIPELINE_RUN_PIPELINE_H_
