// The staged Gauss-Newton solve of paper §5.
//
// Ceres requires the objective to stay the same inside one Solve: if a callback changed w_s
// mid-solve, the next step would come from the old Jacobian and its acceptance ratio would
// compare costs of two different objectives (the ratios right after a halving are far from 1;
// docs/measurements.md). So the run is a sequence of stages on one Problem: an
// IterationCallback ends a stage after `iterations_per_stage` accepted steps; between stages
// w_s *= smoothness_decay (paper: halved every 5 iterations) and the regularization anchor
// z_prev of Eq. 23 moves to the current field; then Solve runs again.
//
// DEPARTURE FROM THE AUTHORS' CODE (docs/paper_notes.md item 11): there the regularization pulls to
// the previous *iterate*, which changes the objective every iteration; here the anchor moves only
// between stages, so each Solve minimizes one fixed objective.
// Minimizer (§5 "Optimization"): the default is the paper's own Gauss-Newton with a backtracking
// line search (src/solve/gauss_newton.h, on CHOLMOD with one symbolic analysis per run and the
// factorization reused as a CG preconditioner). Ceres' trust region (dogleg or LM, with a large
// initial radius, so that its steps are Gauss-Newton steps where the model is good) is the
// alternative for solver comparisons; it re-runs its preprocessing at every stage.
#ifndef IPVF_SOLVE_STAGED_SOLVER_H_
#define IPVF_SOLVE_STAGED_SOLVER_H_

#include <functional>
#include <string>
#include <vector>

#include "field/constraints.h"
#include "field/frame_field.h"
#include "mesh/mesh_geometry.h"
#include "solve/problem_builder.h"
#include "solve/solver_options.h"

namespace ipvf {

struct StageReport {
  int stage = 0;
  double w_smooth = 0.0;
  int accepted_steps = 0;
  int ceres_iterations = 0;                                 // including rejected steps
  int total_accepted_steps = 0;                             // over all stages so far
  TermEnergies start, end;                                  // with this stage's weights
  double ceres_initial_cost = 0.0, ceres_final_cost = 0.0;  // Ceres' own 1/2 sum r^2
  std::string ceres_termination;                            // Ceres' message
  bool ended_by_callback = false;  // true: the stage's step budget; false: Ceres stopped
  double max_step_ratio = 0.0;     // largest accepted relative_decrease (rho) in the stage
  double seconds = 0.0, jacobian_seconds = 0.0, residual_seconds = 0.0, linear_solver_seconds = 0.0;
  double preprocessor_seconds = 0.0;  // Ceres' per-Solve setup (program, symbolic analysis)
  int factorizations = -1;            // gauss_newton only (-1: Ceres, which does not report them)
  int cg_iterations = 0;  // gauss_newton only: CG iterations with a reused factorization
  int backtracks = 0, grown_steps = 0;  // gauss_newton only: halvings of t; steps with t > 1
  double min_orientation = 0.0;         // min over faces of Im(beta conj(alpha)) at the stage's end
  bool matched_curl = false;            // the matched-curl term was on in this stage
};

struct SolveReport {
  std::vector<StageReport> stages;
  int total_accepted_steps = 0;
  double seconds = 0.0;
  std::string termination;  // why the run ended
  bool ok = true;           // false: a numerical failure (message in `error`)
  std::string error;
};

// Called after every stage (progress lines, diagnostics). Returning false stops the run
// (the hook for the stopping test of the integration stage).
using StageObserver = std::function<bool(const StageReport&, const FrameField&)>;
// What the pipeline may switch between stages, besides the field.
struct StageControl {
  // The matched-curl term (SolverOptions::w_matched_curl > 0 only): on from the next stage,
  // with that stage's matchings (recomputed before every stage while it is on).
  bool matched_curl = false;
};
// Called between stages, after the observer and before the next stage's weights and anchor
// are set: may change the field (the next stage starts from it and anchors to it) and the
// control, never the objective of a running stage. The pipeline's quad-scale design cancels
// close singularity pairs there; strict runs switch the matched curl on there.
using StageEditor = std::function<void(int next_stage, FrameField*, StageControl*)>;

class StagedSolver {
 public:
  explicit StagedSolver(const SolverOptions& options) : options_(options) {}
  // Optimizes `field` in place from its current value (the initial field). Every face must
  // have Im(beta conj(alpha)) > 0 on entry.
  SolveReport Solve(const MeshGeometry& geometry, const std::vector<FaceConstraint>& constraints,
                    FrameField* field, const StageObserver& observer = nullptr,
                    const StageEditor& editor = nullptr) const;

 private:
  SolverOptions options_;
};

}  // namespace ipvf

#endif  // IPVF_SOLVE_STAGED_SOLVER_H_
