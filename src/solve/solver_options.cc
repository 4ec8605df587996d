#include "solve/solver_options.h"

#include <cmath>

#include "ceres/types.h"

namespace ipvf {
namespace {

bool Positive(double v, const char* name, std::string* error) {
  if (std::isfinite(v) && v > 0.0) return true;
  *error = std::string(name) + " must be > 0 (got " + std::to_string(v) + ")";
  return false;
}
bool NonNegative(double v, const char* name, std::string* error) {
  if (std::isfinite(v) && v >= 0.0) return true;
  *error = std::string(name) + " must be >= 0 (got " + std::to_string(v) + ")";
  return false;
}

}  // namespace

bool SolverOptions::IsValid(std::string* error) const {
  if (!NonNegative(w_smooth, "w_smooth", error) || !Positive(w_polycurl, "w_polycurl", error) ||
      !NonNegative(w_polyquotient, "w_polyquotient", error) ||
      !NonNegative(w_barrier, "w_barrier", error) || !Positive(barrier_s, "barrier_s", error) ||
      !Positive(w_constraint, "w_constraint", error) ||
      !Positive(w_regularization, "w_regularization", error) ||
      !Positive(w_regularization_unconstrained, "w_regularization_unconstrained", error) ||
      !Positive(initial_trust_region_radius, "initial_trust_region_radius", error) ||
      !NonNegative(function_tolerance, "function_tolerance", error) ||
      !Positive(cg_tolerance, "cg_tolerance", error))
    return false;
  if (iterations_per_stage < 1) {
    *error = "iterations_per_stage must be >= 1 (got " + std::to_string(iterations_per_stage) + ")";
    return false;
  }
  if (!(smoothness_decay > 0.0 && smoothness_decay <= 1.0)) {
    *error = "smoothness_decay must be in (0, 1] (got " + std::to_string(smoothness_decay) + ")";
    return false;
  }
  if (max_iterations < 0) {
    *error = "max_iterations must be >= 0 (got " + std::to_string(max_iterations) + ")";
    return false;
  }
  if (max_cg_iterations < 0) {
    *error = "max_cg_iterations must be >= 0 (got " + std::to_string(max_cg_iterations) + ")";
    return false;
  }
  if (!(max_step_growth >= 1.0 && max_step_growth <= 1024.0)) {
    *error = "max_step_growth must be in [1, 1024] (1 = off; got " +
             std::to_string(max_step_growth) + ")";
    return false;
  }
  if (num_threads < 0) {
    *error = "num_threads must be >= 0 (0 = all cores; got " + std::to_string(num_threads) + ")";
    return false;
  }
  if (minimizer != "dogleg" && minimizer != "levenberg_marquardt" && minimizer != "gauss_newton") {
    *error =
        "minimizer must be dogleg, levenberg_marquardt or gauss_newton (got '" + minimizer + "')";
    return false;
  }
  if (ordering != "amd" && ordering != "metis") {
    *error = "ordering must be amd or metis (got '" + ordering + "')";
    return false;
  }
  ceres::LinearSolverType linear_type;
  std::string upper = linear_solver;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (!ceres::StringToLinearSolverType(upper, &linear_type) ||
      (linear_type != ceres::SPARSE_NORMAL_CHOLESKY && linear_type != ceres::CGNR &&
       linear_type != ceres::DENSE_QR && linear_type != ceres::DENSE_NORMAL_CHOLESKY)) {
    *error =
        "linear_solver must be sparse_normal_cholesky, cgnr, dense_qr or "
        "dense_normal_cholesky (got '" +
        linear_solver + "')";
    return false;
  }
  if (minimizer == "dogleg" && linear_type == ceres::CGNR) {
    *error =
        "linear_solver=cgnr needs minimizer=levenberg_marquardt (Ceres' dogleg needs an exact "
        "factorization)";
    return false;
  }
  ceres::SparseLinearAlgebraLibraryType sparse_type;
  upper = sparse_linear_algebra_library;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (!ceres::StringToSparseLinearAlgebraLibraryType(upper, &sparse_type) ||
      (sparse_type != ceres::SUITE_SPARSE && sparse_type != ceres::EIGEN_SPARSE &&
       sparse_type != ceres::CX_SPARSE)) {
    *error =
        "sparse_linear_algebra_library must be suite_sparse, eigen_sparse or cx_sparse "
        "(got '" +
        sparse_linear_algebra_library + "')";
    return false;
  }
  // Checked after both values are known to be valid, so a typo is named as a typo.
  if (minimizer == "gauss_newton" && (linear_solver != "sparse_normal_cholesky" ||
                                      sparse_linear_algebra_library != "suite_sparse")) {
    *error =
        "minimizer=gauss_newton factorizes with CHOLMOD itself: it needs "
        "linear_solver=sparse_normal_cholesky and sparse_linear_algebra_library=suite_sparse";
    return false;
  }
  if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(sparse_type)) {
    *error = "sparse_linear_algebra_library " + sparse_linear_algebra_library +
             " is not compiled into this Ceres";
    return false;
  }
  return true;
}

}  // namespace ipvf
