// The paper's own minimizer (§5 "Optimization"): Gauss-Newton steps with a backtracking line
// search, written on ipvf's residual blocks and CHOLMOD (src/solve/normal_equations.h) instead
// of Ceres' trust-region loop.
//
// Why it exists next to Ceres: every ceres::Solve redoes its preprocessing, the symbolic
// analysis of J^T J included. The problem's sparsity never changes during a run, so here the
// structure of J and CHOLMOD's symbolic analysis are built once; every iteration evaluates the
// cost functions of the same ceres::Problem (so the terms, weights and the stage schedule are
// shared with the Ceres path). The objective is still never changed inside a stage.
//
// Step: d solves (J^T J) d = -J^T r (NormalEquations::SolveByFactorization). Line search:
// t = 1, 1/2, 1/4, ... until the cost is finite (the barrier of Eq. 22 is infinite at
// Im(beta conj(alpha)) <= 0) and satisfies Armijo's condition
// cost(x + t d) <= cost(x) + 1e-4 t g^T d; with options.max_step_growth > 1, a full step accepted
// at once is followed by t = 2, 4, ... while the cost keeps falling. Departure
// (docs/paper_notes.md item 13): the paper accepts any decrease and keeps the doubled step for
// the next iteration; here every iteration starts again at t = 1. A stage ends after `budget`
// accepted steps, or when an accepted step would lower the cost by at most
// function_tolerance * cost (the step is not taken: the same rule as Ceres' function tolerance),
// or when the line search fails.
//
// Factorization reuse (options.reuse_factorization): the step is first sought by conjugate
// gradients preconditioned with the last Cholesky factor (NormalEquations::SolveByCg); only
// when CG does not reach |residual| <= cg_tolerance |g| within max_cg_iterations is J^T J
// factorized afresh. The steps are then inexact Gauss-Newton steps (relative accuracy
// cg_tolerance); the line search and the stage rules are unchanged. If an inexact step is not a
// descent direction or the line search finds no acceptable point along it, the iteration
// retries with an exact step.
#ifndef IPVF_SOLVE_GAUSS_NEWTON_H_
#define IPVF_SOLVE_GAUSS_NEWTON_H_

#include <string>
#include <vector>

#include "Eigen/SparseCore"
#include "ceres/problem.h"
#include "field/frame_field.h"
#include "solve/normal_equations.h"
#include "solve/solver_options.h"

namespace ipvf {

// What one stage of a minimizer did: Gauss-Newton's RunStage fills it, and so does the staged
// solver from Ceres' Solver::Summary, so that StageReport is filled in one place.
struct MinimizerStage {
  int accepted_steps = 0;
  int iterations = 0;       // steps tried, including ones that were not accepted
  int backtracks = 0;       // Gauss-Newton: halvings of t over the stage
  int grown_steps = 0;      // Gauss-Newton: accepted steps with t > 1 (max_step_growth)
  int factorizations = -1;  // Gauss-Newton: Cholesky factorizations of J^T J (-1: Ceres)
  int cg_iterations = 0;    // Gauss-Newton: preconditioned CG iterations (factorization reuse)
  double initial_cost = 0.0, final_cost = 0.0;  // 1/2 sum r^2, as Ceres reports it
  double max_step_ratio = 0.0;  // largest actual / model-predicted decrease of an accepted step
  bool ended_by_budget = false;
  bool failed = false;  // a numerical failure (message in `termination`)
  std::string termination;
  double seconds = 0.0, jacobian_seconds = 0.0, residual_seconds = 0.0, linear_solver_seconds = 0.0,
         preprocessor_seconds = 0.0;
};

class GaussNewtonMinimizer {
 public:
  // `problem` holds the residual blocks on the 4-blocks of `field`; both must outlive this.
  GaussNewtonMinimizer(ceres::Problem* problem, FrameField* field, const SolverOptions& options);
  GaussNewtonMinimizer(const GaussNewtonMinimizer&) = delete;
  GaussNewtonMinimizer& operator=(const GaussNewtonMinimizer&) = delete;

  // Builds the structure of J and runs CHOLMOD's symbolic analysis. False with a message if the
  // problem cannot be handled (a loss with rho'' != 0, a parameter block outside `field`).
  bool Initialize(std::string* error);
  double setup_seconds() const { return setup_seconds_; }
  // Up to `budget` accepted steps on the problem's current objective; moves `field`.
  MinimizerStage RunStage(int budget);
  // Frees the numerical factor, keeping the symbolic analysis: the next step factorizes again.
  void ReleaseFactor() { normal_.ReleaseFactor(); }
  // The normal equations at the field's current value as the minimizer forms them (for tests):
  // the upper triangle of J^T J, g = J^T r, and the cost 1/2 sum r^2. False where the cost
  // cannot be evaluated. After Initialize only.
  bool Linearize(Eigen::SparseMatrix<double>* normal_upper, Eigen::VectorXd* gradient,
                 double* cost);

 private:
  // What the steps of one iteration share; `cost` carries over to the next iteration.
  struct Iteration {
    double cost = 0.0;        // at the current field x
    bool exact = false;       // the step d (step_) is from a fresh factorization, not from CG
    double slope = 0.0;       // g^T d
    double t = 1.0;           // the step length: the last one tried, or the accepted one
    double trial_cost = 0.0;  // cost(x + t d) of the accepted t
    bool accepted = false;    // the line search found an acceptable t
  };

  // One iteration: a step, the line search along it (which moves x to x + t d), the stage's end
  // tests, and the accepted step's new normal equations. False when the stage ends (the reason
  // in s->termination).
  bool Iterate(Iteration* it, MinimizerStage* s);
  // The step d into step_ and its slope: by CG with the reused factor unless it->exact (a CG
  // failure makes it exact), else by a fresh factorization. False on a numerical failure.
  bool ComputeStep(Iteration* it, MinimizerStage* s);
  // Backtracking from t = 1, then the step growth; x is x + t d if a t is accepted, else x.
  void LineSearch(Iteration* it, MinimizerStage* s);
  bool Backtrack(Iteration* it, MinimizerStage* s);
  void GrowStep(Iteration* it, MinimizerStage* s);
  // True (with the reason) when the stage ends after this iteration's line search.
  bool StageEnds(const Iteration& it, MinimizerStage* s);
  // Counts the accepted step and evaluates the normal equations at the new x.
  void AcceptStep(Iteration* it, MinimizerStage* s);
  // x = saved_ + t d.
  void MoveTo(double t);

  FrameField* field_;
  SolverOptions options_;
  NormalEquations normal_;
  std::vector<double> step_;   // d
  std::vector<double> saved_;  // x at the start of the line search
  double setup_seconds_ = 0.0;
};

}  // namespace ipvf

#endif  // IPVF_SOLVE_GAUSS_NEWTON_H_
