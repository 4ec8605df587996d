#include "solve/solver_options.h"

#include <cmath>
#include <utility>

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

// One table per enum: value, flag spelling.
template <typename E, size_t N>
const char* NameIn(const std::pair<E, const char*> (&table)[N], E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return "?";
}

template <typename E, size_t N>
bool ParseIn(const std::pair<E, const char*> (&table)[N], const char* flag, const std::string& name,
             E* out, std::string* error) {
  std::string choices;
  for (size_t i = 0; i < N; ++i) {
    if (name == table[i].second) {
      *out = table[i].first;
      return true;
    }
    choices += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(table[i].second);
  }
  *error = std::string(flag) + " must be " + choices + " (got '" + name + "')";
  return false;
}

constexpr std::pair<Minimizer, const char*> kMinimizers[] = {
    {Minimizer::kDogleg, "dogleg"},
    {Minimizer::kLevenbergMarquardt, "levenberg_marquardt"},
    {Minimizer::kGaussNewton, "gauss_newton"}};
constexpr std::pair<LinearSolver, const char*> kLinearSolvers[] = {
    {LinearSolver::kSparseNormalCholesky, "sparse_normal_cholesky"},
    {LinearSolver::kCgnr, "cgnr"},
    {LinearSolver::kDenseQr, "dense_qr"},
    {LinearSolver::kDenseNormalCholesky, "dense_normal_cholesky"}};
constexpr std::pair<SparseLibrary, const char*> kSparseLibraries[] = {
    {SparseLibrary::kSuiteSparse, "suite_sparse"},
    {SparseLibrary::kEigenSparse, "eigen_sparse"},
    {SparseLibrary::kCxSparse, "cx_sparse"}};
constexpr std::pair<Ordering, const char*> kOrderings[] = {{Ordering::kAmd, "amd"},
                                                           {Ordering::kMetis, "metis"}};
constexpr std::pair<PartialConstraint, const char*> kPartialConstraints[] = {
    {PartialConstraint::kVector, "vector"}, {PartialConstraint::kDirection, "direction"}};

}  // namespace

const char* Name(Minimizer m) { return NameIn(kMinimizers, m); }
const char* Name(LinearSolver s) { return NameIn(kLinearSolvers, s); }
const char* Name(SparseLibrary l) { return NameIn(kSparseLibraries, l); }
const char* Name(Ordering o) { return NameIn(kOrderings, o); }
const char* Name(PartialConstraint p) { return NameIn(kPartialConstraints, p); }
bool Parse(const std::string& name, Minimizer* out, std::string* error) {
  return ParseIn(kMinimizers, "minimizer", name, out, error);
}
bool Parse(const std::string& name, LinearSolver* out, std::string* error) {
  return ParseIn(kLinearSolvers, "linear_solver", name, out, error);
}
bool Parse(const std::string& name, SparseLibrary* out, std::string* error) {
  return ParseIn(kSparseLibraries, "sparse_linear_algebra_library", name, out, error);
}
bool Parse(const std::string& name, Ordering* out, std::string* error) {
  return ParseIn(kOrderings, "ordering", name, out, error);
}
bool Parse(const std::string& name, PartialConstraint* out, std::string* error) {
  return ParseIn(kPartialConstraints, "partial_constraints", name, out, error);
}

ceres::LinearSolverType CeresType(LinearSolver s) {
  switch (s) {
    case LinearSolver::kSparseNormalCholesky:
      return ceres::SPARSE_NORMAL_CHOLESKY;
    case LinearSolver::kCgnr:
      return ceres::CGNR;
    case LinearSolver::kDenseQr:
      return ceres::DENSE_QR;
    case LinearSolver::kDenseNormalCholesky:
      return ceres::DENSE_NORMAL_CHOLESKY;
  }
  return ceres::SPARSE_NORMAL_CHOLESKY;
}

ceres::SparseLinearAlgebraLibraryType CeresType(SparseLibrary l) {
  switch (l) {
    case SparseLibrary::kSuiteSparse:
      return ceres::SUITE_SPARSE;
    case SparseLibrary::kEigenSparse:
      return ceres::EIGEN_SPARSE;
    case SparseLibrary::kCxSparse:
      return ceres::CX_SPARSE;
  }
  return ceres::SUITE_SPARSE;
}

bool SolverOptions::IsValid(std::string* error) const {
  if (!NonNegative(w_smooth, "w_smooth", error) || !Positive(w_polycurl, "w_polycurl", error) ||
      !NonNegative(w_polyquotient, "w_polyquotient", error) ||
      !NonNegative(w_barrier, "w_barrier", error) || !Positive(barrier_s, "barrier_s", error) ||
      !Positive(w_constraint, "w_constraint", error) ||
      !NonNegative(w_matched_curl, "w_matched_curl", error) ||
      !Positive(w_regularization, "w_regularization", error) ||
      !Positive(w_regularization_unconstrained, "w_regularization_unconstrained", error) ||
      !Positive(initial_trust_region_radius, "initial_trust_region_radius", error) ||
      !NonNegative(function_tolerance, "function_tolerance", error) ||
      !Positive(cg_tolerance, "cg_tolerance", error))
    return false;
  if (n != 4 && n != 6) {
    *error = "n must be 4 or 6 (got " + std::to_string(n) + ")";
    return false;
  }
  if (matched_curl_settle < 0) {
    *error = "matched_curl_settle must be >= 0 (got " + std::to_string(matched_curl_settle) + ")";
    return false;
  }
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
  if (minimizer == Minimizer::kDogleg && linear_solver == LinearSolver::kCgnr) {
    *error =
        "linear_solver=cgnr needs minimizer=levenberg_marquardt (Ceres' dogleg needs an exact "
        "factorization)";
    return false;
  }
  if (minimizer == Minimizer::kGaussNewton &&
      (linear_solver != LinearSolver::kSparseNormalCholesky ||
       sparse_linear_algebra_library != SparseLibrary::kSuiteSparse)) {
    *error =
        "minimizer=gauss_newton factorizes with CHOLMOD itself: it needs "
        "linear_solver=sparse_normal_cholesky and sparse_linear_algebra_library=suite_sparse";
    return false;
  }
  if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(CeresType(sparse_linear_algebra_library))) {
    *error = std::string("sparse_linear_algebra_library ") + Name(sparse_linear_algebra_library) +
             " is not compiled into this Ceres";
    return false;
  }
  return true;
}

}  // namespace ipvf
