#include "solve/staged_solver.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>

#include "ceres/iteration_callback.h"
#include "ceres/ordered_groups.h"
#include "ceres/solver.h"
#include "solve/gauss_newton.h"
#include "solve/metis_ordering.h"

namespace ipvf {
namespace {

// Ends a Solve after `limit` accepted steps; records rho and the trust-region radius.
class StageCallback : public ceres::IterationCallback {
 public:
  explicit StageCallback(int limit) : limit_(limit) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    radius_ = summary.trust_region_radius;
    if (summary.iteration == 0) return ceres::SOLVER_CONTINUE;
    if (summary.step_is_successful) {
      ++accepted_;
      max_ratio_ = std::max(max_ratio_, summary.relative_decrease);
    }
    if (accepted_ >= limit_) {
      reached_limit_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  int accepted() const { return accepted_; }
  bool reached_limit() const { return reached_limit_; }
  double radius() const { return radius_; }
  double max_ratio() const { return max_ratio_; }

 private:
  int limit_;
  int accepted_ = 0;
  bool reached_limit_ = false;
  double radius_ = 0.0;
  double max_ratio_ = 0.0;
};

double MinOrientation(const FrameField& field) {
  double m = INFINITY;
  for (int f = 0; f < field.num_faces(); ++f) m = std::min(m, field.orientation(f));
  return m;
}

// Ceres' trust-region options from ours; with ordering=metis, the METIS order of the faces as
// one ordering group per face. On failure fills *error.
void MakeCeresOptions(const SolverOptions& o, const MeshGeometry& geometry, FrameField* field,
                      ceres::Solver::Options* ceres_options, std::string* error) {
  ceres::Solver::Options& c = *ceres_options;
  c.minimizer_type = ceres::TRUST_REGION;
  c.trust_region_strategy_type =
      o.minimizer == Minimizer::kDogleg ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  c.linear_solver_type = CeresType(o.linear_solver);
  c.sparse_linear_algebra_library_type = CeresType(o.sparse_linear_algebra_library);
  c.num_threads =
      o.num_threads > 0 ? o.num_threads : std::max(1u, std::thread::hardware_concurrency());
  c.initial_trust_region_radius = o.initial_trust_region_radius;
  c.max_trust_region_radius = std::max(1e16, o.initial_trust_region_radius);
  c.function_tolerance = o.function_tolerance;
  c.gradient_tolerance = 1e-16;
  c.parameter_tolerance = 1e-12;
  // Barrier rejections (Evaluate == false) count as invalid steps; allow a few in a row.
  c.max_num_consecutive_invalid_steps = 20;
  c.logging_type = ceres::SILENT;
  c.minimizer_progress_to_stdout = false;
  if (o.ordering == Ordering::kMetis) {
    std::vector<int> position;
    if (!NestedDissectionOrder(geometry, &position, error)) return;
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    for (int f = 0; f < field->num_faces(); ++f)
      ordering->AddElementToGroup(field->face(f), position[f]);
    c.linear_solver_ordering = ordering;
  }
  std::string ceres_error;
  if (!c.IsValid(&ceres_error)) *error = "Ceres rejects the solver options: " + ceres_error;
}

// One stage with Ceres: Solve until the callback has seen `budget` accepted steps. Carries the
// trust-region radius into the options for the next stage (each Solve would restart it).
MinimizerStage RunCeresStage(int budget, ceres::Problem* problem,
                             ceres::Solver::Options* ceres_options) {
  StageCallback callback(budget);
  ceres_options->callbacks = {&callback};
  ceres_options->max_num_iterations = 10 * budget + 20;
  ceres::Solver::Summary summary;
  ceres::Solve(*ceres_options, problem, &summary);
  ceres_options->callbacks.clear();
  MinimizerStage m;
  m.accepted_steps = callback.accepted();
  m.iterations = static_cast<int>(summary.iterations.size()) - 1;
  m.ended_by_budget = callback.reached_limit();
  m.termination = summary.message;
  m.failed = summary.termination_type == ceres::FAILURE;
  m.initial_cost = summary.initial_cost;
  m.final_cost = summary.final_cost;
  m.max_step_ratio = callback.max_ratio();
  m.seconds = summary.total_time_in_seconds;
  m.jacobian_seconds = summary.jacobian_evaluation_time_in_seconds;
  m.residual_seconds = summary.residual_evaluation_time_in_seconds;
  m.linear_solver_seconds = summary.linear_solver_time_in_seconds;
  m.preprocessor_seconds = summary.preprocessor_time_in_seconds;
  if (callback.radius() > 0.0) ceres_options->initial_trust_region_radius = callback.radius();
  return m;
}

}  // namespace

namespace {

// A stage's counts and times from its minimizer.
void CopyMinimizerCounts(const MinimizerStage& m, StageReport* s) {
  s->accepted_steps = m.accepted_steps;
  s->ceres_iterations = m.iterations;
  s->ended_by_callback = m.ended_by_budget;
  s->ceres_termination = m.termination;
  s->ceres_initial_cost = m.initial_cost;
  s->ceres_final_cost = m.final_cost;
  s->max_step_ratio = m.max_step_ratio;
  s->seconds = m.seconds;
  s->jacobian_seconds = m.jacobian_seconds;
  s->residual_seconds = m.residual_seconds;
  s->linear_solver_seconds = m.linear_solver_seconds;
  s->preprocessor_seconds = m.preprocessor_seconds;
  s->factorizations = m.factorizations;
  s->cg_iterations = m.cg_iterations;
  s->backtracks = m.backtracks;
  s->grown_steps = m.grown_steps;
}

// Why the run has converged after the last of `stages`, or "" to go on. Nothing left to gain:
// the smoothness term (the only one the schedule still changes) holds at most 1e-9 of the
// energy, and either the minimizer converged inside the stage with a relative change of 1e-9 at
// most, or the stage changed the energy by at most 1e-12 of the run's initial energy (a field
// that is already integrable approaches zero energy geometrically, so the relative change alone
// never becomes small). Or two stages in a row without an accepted step.
std::string ConvergedAfter(const std::vector<StageReport>& stages) {
  const StageReport& s = stages.back();
  const double smoothness = s.end.energy[static_cast<int>(Term::kSmoothness)];
  const double change = s.start.Total() - s.end.Total();
  const double floor = 1e-12 * stages.front().start.Total();
  if (smoothness <= std::max(1e-9 * s.end.Total(), floor) &&
      (change <= floor || (!s.ended_by_callback && change <= 1e-9 * s.start.Total())))
    return "converged: the energy no longer decreases and w_s has decayed";
  if (!s.ended_by_callback && s.accepted_steps == 0 && stages.size() > 1 &&
      stages[stages.size() - 2].accepted_steps == 0)
    return "converged: two stages in a row without an accepted step";
  return "";
}

}  // namespace

SolveReport StagedSolver::Solve(const MeshGeometry& geometry,
                                const std::vector<FaceConstraint>& constraints, FrameField* field,
                                const StageObserver& observer, const StageEditor& editor) const {
  const auto start = std::chrono::steady_clock::now();
  SolveReport report;
  IntegrableFieldProblem problem(geometry, constraints, options_, field);

  // One minimizer for the run: Gauss-Newton (set up once: structure and symbolic analysis), or
  // Ceres' trust region (its options, and the METIS ordering when asked for).
  const bool gauss_newton = options_.minimizer == Minimizer::kGaussNewton;
  std::unique_ptr<GaussNewtonMinimizer> gn;
  ceres::Solver::Options ceres_options;
  std::string setup_error;
  if (gauss_newton) {
    gn = std::make_unique<GaussNewtonMinimizer>(&problem.problem(), field, options_);
    gn->Initialize(&setup_error);
  } else {
    MakeCeresOptions(options_, geometry, field, &ceres_options, &setup_error);
  }
  if (!setup_error.empty()) {
    report.ok = false;
    report.error = setup_error;
    report.termination = "invalid options";
    return report;
  }

  double w_s = options_.w_smooth;
  StageControl control;
  for (int stage = 0; report.total_accepted_steps < options_.max_iterations; ++stage) {
    if (stage > 0) {
      if (editor) editor(stage, field, &control);
      w_s *= options_.smoothness_decay;
      problem.SetSmoothnessWeight(w_s);
      problem.ResetAnchorToCurrentField();
      if (control.matched_curl || problem.matched_curl_on())
        problem.SetMatchedCurl(control.matched_curl);
    }
    StageReport s;
    s.stage = stage;
    s.w_smooth = w_s;
    s.matched_curl = problem.matched_curl_on();
    if (!problem.EvaluateEnergies(&s.start)) {
      // The barrier (Eq. 15) is infinite on reversed frames; any other non-finite residual
      // comes from NaN or Inf in the data (field or geometry).
      report.ok = false;
      if (MinOrientation(*field) <= 0.0) {
        report.error = "the field has a face with Im(beta conj(alpha)) <= 0 (Eq. 15)";
        report.termination = "infeasible field";
      } else {
        report.error = "the energy is not finite (NaN or Inf in a residual) at stage " +
                       std::to_string(stage) + "; the field is left as it was";
        report.termination = "numerical failure";
      }
      break;
    }
    const int budget = std::min(options_.iterations_per_stage,
                                options_.max_iterations - report.total_accepted_steps);
    MinimizerStage m;
    if (gauss_newton) {
      m = gn->RunStage(budget);
      if (stage == 0) {
        m.preprocessor_seconds = gn->setup_seconds();
        m.seconds += gn->setup_seconds();
      }
    } else {
      m = RunCeresStage(budget, &problem.problem(), &ceres_options);
    }
    problem.EvaluateEnergies(&s.end);
    CopyMinimizerCounts(m, &s);
    const std::string failure =
        m.failed ? (gauss_newton ? "Gauss-Newton failed: " : "Ceres failed: ") + m.termination
                 : std::string();
    s.min_orientation = MinOrientation(*field);
    report.total_accepted_steps += s.accepted_steps;
    s.total_accepted_steps = report.total_accepted_steps;
    report.stages.push_back(s);

    if (!failure.empty()) {
      report.ok = false;
      report.error = failure;
      report.termination = "numerical failure";
      break;
    }
    if (gauss_newton && options_.release_factor_between_stages) gn->ReleaseFactor();
    const bool keep_going = observer ? observer(s, *field) : true;
    if (!keep_going) {
      report.termination = "stopping test met";
      break;
    }
    if (!s.ended_by_callback && s.accepted_steps == 0 && options_.smoothness_decay == 1.0) {
      report.termination = "converged (" + s.ceres_termination + ")";
      break;
    }
    report.termination = ConvergedAfter(report.stages);
    if (!report.termination.empty()) break;
  }
  if (report.termination.empty()) report.termination = "max_iterations reached";
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ipvf
