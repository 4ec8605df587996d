// Matched curl M(z_f, z_g) across one interior edge: the curl of the frame field under a fixed
// order-preserving matching (paper §3.2, Fig. 6; the curl of Eq. 6 and 8 with the pairing
// chosen). With V = (alpha, beta, -alpha, -beta) and the shift k of the edge (f -> g), the
// two residuals are
//   scale * (<alpha_f, e> - <V_g[k], e>),  scale * (<beta_f, e> - <V_g[k + 1], e>),
// linear in the field. Zero exactly when the field is curl-free across the edge with that
// matching, the geometric fact the stopping test measures (field/curl_measure.h).
//
// DEPARTURE FROM THE PAPER: the paper's energy (Eq. 16) has no such term. PolyCurl (Eq. 19) is
// matching-free, so that singularities can move, and PolyQuotient (Eq. 21) is what rules out a
// matching that reverses the frame. Where the two vectors project almost equally on an edge
// (x ~ y, so the quotient q = x/y ~ 1 and q - 1/q ~ 0) PolyQuotient hardly sees the reversed
// pairing that PolyCurl is content with, and the order-preserving curl stalls there: on koala
// with 20 curvature frames at 0.07 of the field length on the edges around one singular vertex
// for hundreds of iterations (benchmarks/README.md, "Where koala's worst edges are" and "The
// matched curl and the strict test by default"). Late in a run, when the matchings have settled,
// this term with the matchings of the stage start (recomputed between stages; the objective of
// one Solve stays fixed) finishes the job: --w_matched_curl, SolverOptions::w_matched_curl
// (src/solve/solver_options.h; when it comes on: src/pipeline/solve_field.cc,
// FieldSolve::BetweenStages).
#ifndef IPVF_COST_FUNCTIONS_MATCHED_CURL_TERM_H_
#define IPVF_COST_FUNCTIONS_MATCHED_CURL_TERM_H_

#include <algorithm>
#include <cmath>

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"
#include "cost_functions/frame_polynomials.h"

namespace ipvf {

// <V_g[j], e> from the projections x = <alpha, e> and y = <beta, e>.
template <typename T>
T MatchedProjection(const T& x, const T& y, int j) {
  const T v = (j & 1) ? y : x;
  return (j & 2) ? -v : v;
}

// `shift` in 0..3.
template <typename T>
void MatchedCurlResidual(const T* z_f, const T* z_g, const EdgeConstants& edge, int shift,
                         double scale, T* residual) {
  T p[4];
  EdgeProjections(z_f, z_g, edge, p);
  const T &x_f = p[0], &y_f = p[1], &x_g = p[2], &y_g = p[3];
  residual[0] = scale * (x_f - MatchedProjection(x_g, y_g, shift & 3));
  residual[1] = scale * (y_f - MatchedProjection(x_g, y_g, (shift + 1) & 3));
}

// The shift k with the smallest max(|<alpha_f - V_g[k], e>|, |<beta_f - V_g[k+1], e>|), the
// choice of field/curl_measure.h's BestOrderPreservingShift, here in the faces' local frames.
inline int MatchedCurlShift(const double* z_f, const double* z_g, const EdgeConstants& edge) {
  int best = 0;
  double best_curl = INFINITY;
  for (int k = 0; k < 4; ++k) {
    double r[2];
    MatchedCurlResidual(z_f, z_g, edge, k, 1.0, r);
    const double curl = std::max(std::fabs(r[0]), std::fabs(r[1]));
    if (curl < best_curl) best = k, best_curl = curl;
  }
  return best;
}

// The cost functions read the shift through a pointer into the problem, which changes it
// between Solves only (IntegrableFieldProblem::SetMatchedCurl); the term is switched on and off
// by its blocks' loss (a ScaledLoss of 1 or 0), so that a minimizer may skip it while it is off.
struct MatchedCurlFunctor {
  MatchedCurlFunctor(const EdgeConstants& edge, const int* shift, double scale)
      : edge_(edge), shift_(shift), scale_(scale) {}
  template <typename T>
  bool operator()(const T* z_f, const T* z_g, T* residual) const {
    MatchedCurlResidual(z_f, z_g, edge_, *shift_ & 3, scale_, residual);
    return true;
  }
  static ceres::CostFunction* Create(const EdgeConstants& edge, const int* shift, double scale) {
    return new ceres::AutoDiffCostFunction<MatchedCurlFunctor, 2, kFaceBlockSize, kFaceBlockSize>(
        new MatchedCurlFunctor(edge, shift, scale));
  }
  EdgeConstants edge_;
  const int* shift_;
  double scale_;
};

class MatchedCurlCost final : public ceres::SizedCostFunction<2, kFaceBlockSize, kFaceBlockSize> {
 public:
  MatchedCurlCost(const EdgeConstants& edge, const int* shift, double scale)
      : edge_(edge), shift_(shift), scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  EdgeConstants edge_;
  const int* shift_;
  double scale_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_MATCHED_CURL_TERM_H_
