#include "cost_functions/barrier_term.h"

namespace ipvf {

bool BarrierCost::Evaluate(double const* const* parameters, double* residuals,
                           double** jacobians) const {
  const double* z = parameters[0];
  if (!BarrierResidual(z, s_, scale_, residuals)) return false;
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  double* j = jacobians[0];
  const double x = FrameOrientation(z);
  double dphi_dx = 0.0;
  if (x < s_) {
    const double u = x / s_;
    const double b = u * (u * u - 3.0 * u + 3.0);
    const double db_dx = 3.0 * (u - 1.0) * (u - 1.0) / s_;  // b_s'(x) = 3(x/s - 1)^2 / s
    dphi_dx = -scale_ * db_dx / (b * b);
  }
  // x = z3 z0 - z2 z1  =>  dx/dz = (z3, -z2, -z1, z0).
  j[0] = dphi_dx * z[3];
  j[1] = -dphi_dx * z[2];
  j[2] = -dphi_dx * z[1];
  j[3] = dphi_dx * z[0];
  return true;
}

}  // namespace ipvf
