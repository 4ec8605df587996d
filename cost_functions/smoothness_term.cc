#include "cost_functions/smoothness_term.h"

namespace ipvf {

using Complex = std::complex<double>;

SmoothnessCost::SmoothnessCost(const EdgeConstants& edge, double scale)
    : edge_(edge), scale_(scale), t2_(edge.t_fg * edge.t_fg), t4_(t2_ * t2_) {}

bool SmoothnessCost::Evaluate(double const* const* parameters, double* residuals,
                              double** jacobians) const {
  SmoothnessResidual(parameters[0], parameters[1], edge_, scale_, residuals);
  if (jacobians == nullptr) return true;
  for (int side = 0; side < 2; ++side) {
    if (jacobians[side] == nullptr) continue;
    const double* z = parameters[side];
    const Complex alpha(z[0], z[1]), beta(z[2], z[3]);
    // Eq. 17: dC0/dalpha = 2 alpha beta^2, dC0/dbeta = 2 alpha^2 beta,
    //         dC2/dalpha = -2 alpha,       dC2/dbeta = -2 beta.
    Complex da0 = 2.0 * alpha * beta * beta, db0 = 2.0 * alpha * alpha * beta;
    Complex da2 = -2.0 * alpha, db2 = -2.0 * beta;
    if (side == 0) {  // residual = C_f t^k - C_g
      da0 *= t4_;
      db0 *= t4_;
      da2 *= t2_;
      db2 *= t2_;
    } else {
      da0 = -da0;
      db0 = -db0;
      da2 = -da2;
      db2 = -db2;
    }
    FillHolomorphicBlock(da0, db0, da2, db2, scale_, jacobians[side]);
  }
  return true;
}

}  // namespace ipvf
