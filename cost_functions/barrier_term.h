// Geometric-order barrier B of Eq. 22, one residual per face:
//   r = scale * phi_s(x),  x = Im(beta conj(alpha))   (left side of Eq. 15),
// with the cubic-spline barrier of Schüller et al. 2013 (paper §5):
//   phi_s(x) = inf          for x <= 0,
//            = 1/b_s(x) - 1 for 0 < x < s,   b_s(x) = x^3/s^3 - 3x^2/s^2 + 3x/s,
//            = 0            for x >= s.
// phi_s is C^1 at s (b_s(s) = 1, b_s'(s) = 0). Where x <= 0 the residual is undefined and
// Evaluate returns false, so Ceres rejects the step that got there (ceres/cost_function.h).
// phi_s acts on the raw x = |alpha||beta| sin(theta), as in the authors' code, so s is measured
// in squared field length: in units of the constraints' mean length, or of the unit cross field
// where there are none (docs/paper_notes.md item 6).
#ifndef IPVF_COST_FUNCTIONS_BARRIER_TERM_H_
#define IPVF_COST_FUNCTIONS_BARRIER_TERM_H_

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"
#include "cost_functions/frame_polynomials.h"

namespace ipvf {

// Returns false where the barrier is infinite (x <= 0).
template <typename T>
bool BarrierResidual(const T* z, double s, double scale, T* residual) {
  const T x = FrameOrientation(z);
  if (!(x > T(0.0))) return false;
  if (x >= T(s)) {
    residual[0] = T(0.0);
    return true;
  }
  const T u = x / s;
  const T b = u * (u * u - 3.0 * u + 3.0);
  // 1/b - 1 = (1 - b)/b and 1 - b_s = (1 - u)^3: this form has no cancellation near s.
  const T one_minus_u = 1.0 - u;
  residual[0] = scale * (one_minus_u * one_minus_u * one_minus_u / b);
  return true;
}

struct BarrierFunctor {
  BarrierFunctor(double s, double scale) : s_(s), scale_(scale) {}
  template <typename T>
  bool operator()(const T* z, T* residual) const {
    return BarrierResidual(z, s_, scale_, residual);
  }
  static ceres::CostFunction* Create(double s, double scale) {
    return new ceres::AutoDiffCostFunction<BarrierFunctor, 1, kFaceBlockSize>(
        new BarrierFunctor(s, scale));
  }
  double s_, scale_;
};

class BarrierCost final : public ceres::SizedCostFunction<1, kFaceBlockSize> {
 public:
  BarrierCost(double s, double scale) : s_(s), scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double s_, scale_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_BARRIER_TERM_H_
