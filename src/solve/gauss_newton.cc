#include "solve/gauss_newton.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace ipvf {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr double kArmijo = 1e-4;
constexpr int kMaxBacktracks = 40;  // t down to 2^-40

// Marks the stage failed (a numerical failure) with `message`; false, to end it.
bool Fail(const std::string& message, MinimizerStage* s) {
  s->failed = true;
  s->termination = message;
  return false;
}

}  // namespace

GaussNewtonMinimizer::GaussNewtonMinimizer(ceres::Problem* problem, FrameField* field,
                                           const SolverOptions& options)
    : field_(field), options_(options), normal_(problem, field, options.ordering) {}

bool GaussNewtonMinimizer::Initialize(std::string* error) {
  const double t0 = Now();
  const bool ok = normal_.Initialize(error);
  step_.assign(normal_.num_unknowns(), 0.0);
  setup_seconds_ = Now() - t0;
  return ok;
}

bool GaussNewtonMinimizer::Linearize(Eigen::SparseMatrix<double>* normal_upper,
                                     Eigen::VectorXd* gradient, double* cost) {
  if (!normal_.Evaluate(/*with_normal_equations=*/true, cost)) return false;
  *normal_upper = normal_.UpperTriangle();
  *gradient = Eigen::Map<const Eigen::VectorXd>(normal_.gradient().data(), normal_.num_unknowns());
  return true;
}

MinimizerStage GaussNewtonMinimizer::RunStage(int budget) {
  const double stage_start = Now();
  MinimizerStage s;
  s.factorizations = 0;
  Iteration it;
  const double t0 = Now();
  if (!normal_.Evaluate(/*with_normal_equations=*/true, &it.cost)) {
    Fail("the cost cannot be evaluated at the stage's start", &s);
  } else {
    s.jacobian_seconds += Now() - t0;
    s.initial_cost = s.final_cost = it.cost;
    while (s.accepted_steps < budget && Iterate(&it, &s)) {
    }
    if (s.accepted_steps >= budget) {
      s.ended_by_budget = true;
      s.termination = "stage budget reached";
    }
  }
  s.seconds = Now() - stage_start;
  return s;
}

bool GaussNewtonMinimizer::Iterate(Iteration* it, MinimizerStage* s) {
  ++s->iterations;
  // A step by CG with the reused factor first; if it is not a descent direction or the line
  // search finds no acceptable point along it, the same iteration retries with an exact step.
  it->exact = !options_.reuse_factorization;
  it->accepted = false;
  for (;;) {
    if (!ComputeStep(it, s)) return false;
    if (it->slope < 0.0) LineSearch(it, s);
    if (it->accepted || it->exact) break;
    it->exact = true;
  }
  if (StageEnds(*it, s)) return false;
  AcceptStep(it, s);
  return true;
}

bool GaussNewtonMinimizer::ComputeStep(Iteration* it, MinimizerStage* s) {
  const double t0 = Now();
  int cg = 0;
  const bool by_cg = !it->exact && normal_.SolveByCg(options_.cg_tolerance,
                                                     options_.max_cg_iterations, &step_, &cg);
  s->cg_iterations += cg;
  if (!by_cg) {
    it->exact = true;
    std::string error;
    if (!normal_.SolveByFactorization(&step_, &error)) return Fail(error, s);
    ++s->factorizations;
  }
  s->linear_solver_seconds += Now() - t0;
  const std::vector<double>& g = normal_.gradient();
  it->slope = std::inner_product(g.begin(), g.end(), step_.begin(), 0.0);
  // NaN or Inf in J^T J or g: stop with the field of the last accepted step.
  if (!std::isfinite(it->slope))
    return Fail("the Gauss-Newton step is not finite (NaN or Inf in the Jacobian)", s);
  return true;
}

void GaussNewtonMinimizer::LineSearch(Iteration* it, MinimizerStage* s) {
  saved_ = field_->data();
  const double t0 = Now();
  it->accepted = Backtrack(it, s);
  if (it->accepted && it->t == 1.0 && options_.max_step_growth > 1.0) GrowStep(it, s);
  s->residual_seconds += Now() - t0;
  if (!it->accepted) field_->data() = saved_;
}

// t = 1, 1/2, 1/4, ... until the cost at x + t d is finite and satisfies Armijo's condition.
bool GaussNewtonMinimizer::Backtrack(Iteration* it, MinimizerStage* s) {
  it->t = 1.0;
  for (int k = 0; k <= kMaxBacktracks; ++k, it->t *= 0.5) {
    MoveTo(it->t);
    if (normal_.Evaluate(/*with_normal_equations=*/false, &it->trial_cost) &&
        it->trial_cost <= it->cost + kArmijo * it->t * it->slope)
      return true;
    ++s->backtracks;
  }
  return false;
}

// The full step was accepted at once: go further, t = 2, 4, ... up to max_step_growth, while
// the cost keeps falling.
void GaussNewtonMinimizer::GrowStep(Iteration* it, MinimizerStage* s) {
  double best_t = 1.0, best_cost = it->trial_cost;
  for (double t = 2.0; t <= options_.max_step_growth; t *= 2.0) {
    MoveTo(t);
    double cost = 0.0;
    if (!normal_.Evaluate(/*with_normal_equations=*/false, &cost) || !(cost < best_cost)) break;
    best_t = t;
    best_cost = cost;
  }
  if (best_t != 1.0) ++s->grown_steps;
  it->t = best_t;
  it->trial_cost = best_cost;
  MoveTo(it->t);
}

bool GaussNewtonMinimizer::StageEnds(const Iteration& it, MinimizerStage* s) {
  if (!(it.slope < 0.0)) {
    s->termination = "converged: the Gauss-Newton step is not a descent direction (g^T d = " +
                     std::to_string(it.slope) + ")";
    return true;
  }
  if (!it.accepted) {
    s->termination = "line search failed: no step along the Gauss-Newton direction lowers the cost";
    return true;
  }
  if (it.cost - it.trial_cost <= options_.function_tolerance * it.cost) {
    field_->data() = saved_;  // as Ceres' function tolerance: the negligible step is not taken
    s->termination = "converged: relative cost change below function_tolerance";
    return true;
  }
  return false;
}

void GaussNewtonMinimizer::AcceptStep(Iteration* it, MinimizerStage* s) {
  const double decrease = it->cost - it->trial_cost;
  // The Gauss-Newton model predicts a decrease of -t (1 - t/2) g^T d along t d.
  // (A grown step, t > 1, is compared with the model's decrease at t = 1.)
  const double tm = std::min(it->t, 1.0);
  const double predicted = -tm * (1.0 - 0.5 * tm) * it->slope;
  s->max_step_ratio = std::max(s->max_step_ratio, decrease / predicted);
  ++s->accepted_steps;
  const double t0 = Now();
  normal_.Evaluate(/*with_normal_equations=*/true, &it->cost);
  s->jacobian_seconds += Now() - t0;
  s->final_cost = it->cost;
}

void GaussNewtonMinimizer::MoveTo(double t) {
  std::vector<double>& x = field_->data();
  for (size_t c = 0; c < x.size(); ++c) x[c] = saved_[c] + t * step_[c];
}

}  // namespace ipvf
