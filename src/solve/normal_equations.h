// The Gauss-Newton normal equations (J^T J) d = -g, g = J^T r, of a ceres::Problem whose
// parameter blocks are the faces of a FrameField (§5 "Optimization": the linear system of every
// Gauss-Newton iteration), assembled straight from the problem's cost functions and solved with
// CHOLMOD. The minimizer that uses them is src/solve/gauss_newton.h.
//
// Structure, built once: the problem's sparsity never changes during a run, so the structure of
// J (which faces each residual block touches, and each pair of faces that share a block), the
// fixed CSC pattern of J^T J's upper triangle and CHOLMOD's symbolic analysis are built by
// Initialize; every Evaluate then fills the same pattern in place. Ceres' own solvers instead
// redo their preprocessing, the symbolic analysis included, on every ceres::Solve.
//
// Exact solve: a Cholesky factorization of J^T J. If J^T J is not numerically positive
// definite, mu I is added (mu = 1e-8 * max diag, grown 100x per retry); ipvf's regularization
// term keeps J^T J >= w_r I (Eq. 23), so this is a safety net only.
//
// Factorization reuse: SolveByCg solves by conjugate gradients on J^T J d = -g, preconditioned
// with the last Cholesky factor (two triangular solves per CG iteration, much cheaper than a
// factorization: benchmarks/README.md, factorization_floor). It fails when CG does not reach
// |residual| <= tolerance |g| within the iteration limit; the caller then factorizes afresh.
//
// Loss functions: ipvf uses only ScaledLoss (rho(s) = a s), for which Ceres' correction is an
// exact scaling of residual and Jacobian by sqrt(a); losses with rho'' != 0 are rejected.
#ifndef IPVF_SOLVE_NORMAL_EQUATIONS_H_
#define IPVF_SOLVE_NORMAL_EQUATIONS_H_

#include <memory>
#include <string>
#include <vector>

#include "Eigen/SparseCore"
#include "ceres/problem.h"
#include "field/frame_field.h"
#include "solve/solver_options.h"

namespace ipvf {

class NormalEquations {
 public:
  // `problem` holds the residual blocks on the 4-blocks of `field`; both must outlive this.
  // `ordering` is CHOLMOD's fill-reducing order (AMD, or METIS on the face graph).
  NormalEquations(ceres::Problem* problem, FrameField* field, Ordering ordering);
  ~NormalEquations();
  NormalEquations(const NormalEquations&) = delete;
  NormalEquations& operator=(const NormalEquations&) = delete;

  // Builds the structure of J, the pattern of J^T J and CHOLMOD's symbolic analysis. False with
  // a message if the problem cannot be handled (a loss with rho'' != 0, a parameter block
  // outside `field`).
  bool Initialize(std::string* error);
  // 4 x the number of faces: the length of g and of a step.
  int num_unknowns() const;

  // Evaluates the cost 1/2 sum r^2 at the field's current value, and with
  // `with_normal_equations` also g and J^T J. False if some block cannot be evaluated (the
  // barrier's x <= 0) or the cost is not finite.
  bool Evaluate(bool with_normal_equations, double* cost);
  // g = J^T r of the last Evaluate with the normal equations.
  const std::vector<double>& gradient() const;
  // The upper triangle of J^T J of the last Evaluate with the normal equations (for tests).
  Eigen::SparseMatrix<double> UpperTriangle() const;

  // d = -(J^T J + mu I)^{-1} g by a fresh factorization, kept for SolveByCg; false with a
  // message on a factorization failure.
  bool SolveByFactorization(std::vector<double>* step, std::string* error);
  // d ~= -(J^T J)^{-1} g by conjugate gradients preconditioned with the last factorization, up
  // to `max_iterations` of them (counted in *iterations); false if there is no factor or CG
  // does not reach |J^T J d + g| <= tolerance |g|.
  bool SolveByCg(double tolerance, int max_iterations, std::vector<double>* step, int* iterations);
  // Frees the numerical factor, keeping the symbolic analysis: SolveByCg fails until the next
  // SolveByFactorization.
  void ReleaseFactor();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ipvf

#endif  // IPVF_SOLVE_NORMAL_EQUATIONS_H_
