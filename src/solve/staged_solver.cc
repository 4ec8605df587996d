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

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

double MinOrientation(const FrameField& field) {
  double m = INFINITY;
  for (int f = 0; f < field.num_faces(); ++f) m = std::min(m, field.orientation(f));
  return m;
}

}  // namespace

SolveReport StagedSolver::Solve(const MeshGeometry& geometry,
                                const std::vector<FaceConstraint>& constraints, FrameField* field,
                                const StageObserver& observer) const {
  const auto start = std::chrono::steady_clock::now();
  SolveReport report;
  IntegrableFieldProblem problem(geometry, constraints, options_, field);

  ceres::Solver::Options ceres_options;
  ceres_options.minimizer_type = ceres::TRUST_REGION;
  ceres_options.trust_region_strategy_type =
      options_.minimizer == "dogleg" ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  ceres::StringToLinearSolverType(Upper(options_.linear_solver), &ceres_options.linear_solver_type);
  ceres::StringToSparseLinearAlgebraLibraryType(Upper(options_.sparse_linear_algebra_library),
                                                &ceres_options.sparse_linear_algebra_library_type);
  ceres_options.num_threads = options_.num_threads > 0
                                  ? options_.num_threads
                                  : std::max(1u, std::thread::hardware_concurrency());
  ceres_options.initial_trust_region_radius = options_.initial_trust_region_radius;
  ceres_options.max_trust_region_radius = std::max(1e16, options_.initial_trust_region_radius);
  ceres_options.function_tolerance = options_.function_tolerance;
  ceres_options.gradient_tolerance = 1e-16;
  ceres_options.parameter_tolerance = 1e-12;
  // Barrier rejections (Evaluate == false) count as invalid steps; allow a few in a row.
  ceres_options.max_num_consecutive_invalid_steps = 20;
  ceres_options.logging_type = ceres::SILENT;
  ceres_options.minimizer_progress_to_stdout = false;
  if (options_.ordering == "metis") {
    std::vector<int> position;
    std::string metis_error;
    if (!NestedDissectionOrder(geometry, &position, &metis_error)) {
      report.ok = false;
      report.error = metis_error;
      report.termination = "invalid options";
      return report;
    }
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    for (int f = 0; f < field->num_faces(); ++f)
      ordering->AddElementToGroup(field->face(f), position[f]);
    ceres_options.linear_solver_ordering = ordering;
  }
  std::string ceres_error;
  if (!ceres_options.IsValid(&ceres_error)) {
    report.ok = false;
    report.error = "Ceres rejects the solver options: " + ceres_error;
    report.termination = "invalid options";
    return report;
  }

  const bool gauss_newton = options_.minimizer == "gauss_newton";
  std::unique_ptr<GaussNewtonMinimizer> gn;
  if (gauss_newton) {
    gn = std::make_unique<GaussNewtonMinimizer>(&problem.problem(), field, options_);
    std::string gn_error;
    if (!gn->Initialize(&gn_error)) {
      report.ok = false;
      report.error = gn_error;
      report.termination = "invalid options";
      return report;
    }
  }

  double w_s = options_.w_smooth;
  for (int stage = 0; report.total_accepted_steps < options_.max_iterations; ++stage) {
    if (stage > 0) {
      w_s *= options_.smoothness_decay;
      problem.SetSmoothnessWeight(w_s);
      problem.ResetAnchorToCurrentField();
    }
    StageReport s;
    s.stage = stage;
    s.w_smooth = w_s;
    if (!problem.EvaluateEnergies(&s.start)) {
      report.ok = false;
      report.error = "the field has a face with Im(beta conj(alpha)) <= 0 (Eq. 15)";
      report.termination = "infeasible field";
      break;
    }
    const int budget = std::min(options_.iterations_per_stage,
                                options_.max_iterations - report.total_accepted_steps);
    std::string failure;
    if (gauss_newton) {
      const auto t0 = std::chrono::steady_clock::now();
      const GaussNewtonStage g = gn->RunStage(budget);
      s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (stage == 0) {
        s.preprocessor_seconds = gn->setup_seconds();
        s.seconds += gn->setup_seconds();
      }
      problem.EvaluateEnergies(&s.end);
      s.accepted_steps = g.accepted_steps;
      s.ceres_iterations = g.iterations;
      s.ended_by_callback = g.ended_by_budget;
      s.ceres_termination = g.termination;
      s.ceres_initial_cost = g.initial_cost;
      s.ceres_final_cost = g.final_cost;
      s.max_step_ratio = g.max_step_ratio;
      s.jacobian_seconds = g.jacobian_seconds;
      s.residual_seconds = g.residual_seconds;
      s.linear_solver_seconds = g.linear_solver_seconds;
      s.factorizations = g.factorizations;
      s.cg_iterations = g.cg_iterations;
      if (g.failed) failure = "Gauss-Newton failed: " + g.termination;
    } else {
      StageCallback callback(budget);
      ceres_options.callbacks = {&callback};
      ceres_options.max_num_iterations = 10 * budget + 20;
      ceres::Solver::Summary summary;
      ceres::Solve(ceres_options, &problem.problem(), &summary);
      problem.EvaluateEnergies(&s.end);
      s.accepted_steps = callback.accepted();
      s.ceres_iterations = static_cast<int>(summary.iterations.size()) - 1;
      s.ended_by_callback = callback.reached_limit();
      s.ceres_termination = summary.message;
      s.ceres_initial_cost = summary.initial_cost;
      s.ceres_final_cost = summary.final_cost;
      s.max_step_ratio = callback.max_ratio();
      s.seconds = summary.total_time_in_seconds;
      s.jacobian_seconds = summary.jacobian_evaluation_time_in_seconds;
      s.residual_seconds = summary.residual_evaluation_time_in_seconds;
      s.linear_solver_seconds = summary.linear_solver_time_in_seconds;
      s.preprocessor_seconds = summary.preprocessor_time_in_seconds;
      // Carry the trust region radius across stages (each Solve would restart it).
      if (callback.radius() > 0.0) ceres_options.initial_trust_region_radius = callback.radius();
      if (summary.termination_type == ceres::FAILURE) failure = "Ceres failed: " + summary.message;
    }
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
    const bool keep_going = observer ? observer(s, *field) : true;
    if (!keep_going) {
      report.termination = "stopping test met";
      break;
    }
    if (!s.ended_by_callback && s.accepted_steps == 0 && options_.smoothness_decay == 1.0) {
      report.termination = "converged (" + s.ceres_termination + ")";
      break;
    }
    // Nothing left to gain: the smoothness term (the only one the schedule still changes) holds
    // at most 1e-9 of the energy, and either the minimizer converged inside the stage with a
    // relative change of 1e-9 at most, or the stage changed the energy by at most 1e-12 of the
    // run's initial energy (a field that is already integrable approaches zero energy
    // geometrically, so the relative change alone never becomes small).
    const double smoothness = s.end.energy[static_cast<int>(Term::kSmoothness)];
    const double change = s.start.Total() - s.end.Total();
    const double floor = 1e-12 * report.stages.front().start.Total();
    if (smoothness <= std::max(1e-9 * s.end.Total(), floor) &&
        (change <= floor || (!s.ended_by_callback && change <= 1e-9 * s.start.Total()))) {
      report.termination = "converged: the energy no longer decreases and w_s has decayed";
      break;
    }
    if (!s.ended_by_callback && s.accepted_steps == 0 && stage > 0 &&
        report.stages[stage - 1].accepted_steps == 0) {
      report.termination = "converged: two stages in a row without an accepted step";
      break;
    }
  }
  if (report.termination.empty()) report.termination = "max_iterations reached";
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ipvf
