// Options of the integrable-field solve. Weights are the paper's (Eq. 16-23), as in the flag
// files; src/solve/problem_builder.cc converts them to residual scale in one place.
#ifndef IPVF_SOLVE_SOLVER_OPTIONS_H_
#define IPVF_SOLVE_SOLVER_OPTIONS_H_

#include <string>

#include "ceres/types.h"

namespace ipvf {

// The solver choices, parsed once from their flag spellings (Parse* below) and used as enums.
enum class Minimizer {
  kGaussNewton,        // "gauss_newton": the paper's Gauss-Newton, src/solve/gauss_newton.h
  kDogleg,             // "dogleg": Ceres' trust region
  kLevenbergMarquardt  // "levenberg_marquardt": Ceres' trust region
};
enum class LinearSolver {  // Ceres' paths only; gauss_newton needs kSparseNormalCholesky
  kSparseNormalCholesky,   // "sparse_normal_cholesky"
  kCgnr,                   // "cgnr"
  kDenseQr,                // "dense_qr"
  kDenseNormalCholesky     // "dense_normal_cholesky"
};
enum class SparseLibrary { kSuiteSparse, kEigenSparse, kCxSparse };  // "suite_sparse", ...
enum class Ordering { kAmd, kMetis };                                // "amd", "metis"
// What a partial constraint holds (Eq. 23): "vector", alpha pulled to the constraint vector
// (the paper and the authors' code); "direction", only alpha's direction (closeness_term.h).
enum class PartialConstraint { kVector, kDirection };

// The flag spelling of each choice.
const char* Name(Minimizer m);
const char* Name(LinearSolver s);
const char* Name(SparseLibrary l);
const char* Name(Ordering o);
const char* Name(PartialConstraint p);
// From the flag spelling; false with "<flag> must be a, b or c (got 'x')".
bool Parse(const std::string& name, Minimizer* out, std::string* error);
bool Parse(const std::string& name, LinearSolver* out, std::string* error);
bool Parse(const std::string& name, SparseLibrary* out, std::string* error);
bool Parse(const std::string& name, Ordering* out, std::string* error);
bool Parse(const std::string& name, PartialConstraint* out, std::string* error);
// Ceres' enum of a choice (the Ceres path).
ceres::LinearSolverType CeresType(LinearSolver s);
ceres::SparseLinearAlgebraLibraryType CeresType(SparseLibrary l);

struct SolverOptions {
  // The field's symmetry: 4, a frame field (the paper); 6, a 6-field (alpha, beta, gamma =
  // -alpha - beta in the same 4-blocks; docs/n_polyvectors.md): the edge terms are then the
  // 6-field smoothness, PolyCurl and order terms (cost_functions/six_*), and the matched curl is
  // not in the problem (it is defined for frames only).
  int n = 4;

  // ---- Energy weights (paper §5 "Parameters"; defaults are the paper's) ----
  double w_smooth = 1.0;           // w_s, Eq. 18 (initial value; decays by stage)
  double w_polycurl = 10.0;        // w_p, Eq. 19: Delta c0 weighted w_p^2, Delta c2 w_p
  double w_polyquotient = 10.0;    // w_q, Eq. 21
  double w_barrier = 0.001;        // w_b, Eq. 22
  double barrier_s = 0.5;          // s, Eq. 22: where the barrier starts to act
  double w_constraint = 10.0;      // w_cn, Eq. 23
  double w_regularization = 1e-3;  // w_r, Eq. 23 (some face constrained)
  // w_r when nothing is constrained. DEPARTURE FROM THE PAPER (§5: w_r = 1): with the field at
  // unit length, w_r = 1 holds the proximal step of Eq. 23 so tightly that the curl barely falls
  // (benchmarks/README.md, "Core acceptance"); 1e-5 against 1e-3 meets the same stopping test
  // with 0 flips on the 20 shared meshes in about half the time, with as many or fewer
  // singularities on 19 of 20, at a larger Poisson error on some (benchmarks/README.md,
  // "`ipvf_batch` over the shared meshes"). configs/paper.flags keeps 1.
  double w_regularization_unconstrained = 1e-5;
  // kDirection (default; DEPARTURE FROM THE PAPER): a partial constraint holds alpha's
  // direction only (w_cn) and alpha's length is regularized like a free face's (w_r);
  // kVector: Eq. 23 as printed (configs/paper.flags). Measured in benchmarks/README.md.
  PartialConstraint partial_constraints = PartialConstraint::kDirection;
  // w_m of the matched curl (cost_functions/matched_curl_term.h; a departure from the paper,
  // 0 = not in the problem at all: configs/paper.flags and quad mode; with the strict test,
  // StoppingTest::curl_max). It is 0
  // in the energy until the pipeline switches it on (src/pipeline/field_pipeline.h, SolveField):
  // with the stopping test on, once a stage ends with no flipped face and the singularity count has
  // not changed over the last `matched_curl_settle` stages, or the paper's test holds and only
  // --stop_curl does not. With matched_curl_flip_free false, stages with flipped faces count
  // towards the settling too: the term comes on earlier where flips stay long (koala with 20
  // curvature frames: 70 iterations and 78 singularities against 110 and 177), but on some meshes
  // with more singularities (horsers 48 against 44; benchmarks/README.md).
  double w_matched_curl = 10.0;
  int matched_curl_settle = 2;
  bool matched_curl_flip_free = true;

  // ---- Schedule (paper §5 "smoothness dampening") ----
  int iterations_per_stage = 5;   // accepted steps per Solve
  double smoothness_decay = 0.5;  // w_s *= decay between stages (paper: halved)
  int max_iterations = 500;  // accepted steps in total (the stopping test usually ends a run first)

  // ---- Ceres ----
  // dogleg | levenberg_marquardt (Ceres' trust region) | gauss_newton (the paper's Gauss-Newton
  // with backtracking line search on CHOLMOD, src/solve/gauss_newton.h)
  Minimizer minimizer = Minimizer::kGaussNewton;
  LinearSolver linear_solver = LinearSolver::kSparseNormalCholesky;
  SparseLibrary sparse_linear_algebra_library = SparseLibrary::kSuiteSparse;
  // Fill-reducing order of the normal matrix: "amd" (Ceres' default) or "metis" (nested
  // dissection of the face graph, one Ceres ordering group per face).
  Ordering ordering = Ordering::kAmd;
  double initial_trust_region_radius = 1e8;  // large: Gauss-Newton steps
  int num_threads = 0;                       // 0 = all cores
  bool hand_coded_jacobians = true;          // false: autodiff (slower, same values)
  double function_tolerance = 1e-10;         // Ceres' relative cost-change test
  // minimizer=gauss_newton only: reuse the last factorization as a CG preconditioner
  // (src/solve/gauss_newton.h), refactorizing when CG needs more than max_cg_iterations.
  // Defaults measured on inspired_mesh and fertility_tri (benchmarks/README.md).
  bool reuse_factorization = true;
  int max_cg_iterations = 10;
  double cg_tolerance = 1e-2;
  // minimizer=gauss_newton only: when the full step t = 1 is accepted at once, also try t = 2,
  // 4, ... up to this factor and keep the lowest cost (the authors' code doubles without a cap,
  // docs/paper_notes.md item 13). 1 = off: backtracking from t = 1 only.
  double max_step_growth = 1.0;
  // minimizer=gauss_newton only: free the numerical factor of J^T J before each stage's
  // stopping test (its integration then does not hold the Poisson factor on top of it); the
  // next stage's first step is then an exact Gauss-Newton step (a new factorization) instead of
  // CG preconditioned with the old factor, so the iterates differ slightly. Off by default
  // (benchmarks/README.md, "Peak memory").
  bool release_factor_between_stages = false;

  // Checks ranges and names; on failure writes one line naming the option and the range.
  bool IsValid(std::string* error) const;
};

}  // namespace ipvf

#endif  // IPVF_SOLVE_SOLVER_OPTIONS_H_
