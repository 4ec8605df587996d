#include "cost_functions/six_smoothness_term.h"

namespace ipvf {

bool SixSmoothnessCost::Evaluate(double const* const* parameters, double* residuals,
                                 double** jacobians) const {
  SixSmoothnessTerm::Residual(parameters[0], parameters[1], edge_, scale4_, scale0_, residuals);
  if (jacobians == nullptr) return true;
  using Complex = std::complex<double>;
  const Complex t2 = edge_.t_fg * edge_.t_fg, t6 = t2 * t2 * t2;
  for (int side = 0; side < 2; ++side) {
    if (jacobians[side] == nullptr) continue;
    const double* z = parameters[side];
    const Complex a(z[0], z[1]), b(z[2], z[3]);
    // dC4/da = -2 (2a + b), dC4/db = -2 (a + 2b); with p = a b (a + b), C0 = -p^2:
    // dC0/da = -2 p b (2a + b), dC0/db = -2 p a (a + 2b).
    const Complex p = a * b * (a + b);
    Complex da4 = -2.0 * (2.0 * a + b), db4 = -2.0 * (a + 2.0 * b);
    Complex da0 = -2.0 * p * b * (2.0 * a + b), db0 = -2.0 * p * a * (a + 2.0 * b);
    if (side == 0) {  // residual = C_f t^d - C_g
      da4 *= t2;
      db4 *= t2;
      da0 *= t6;
      db0 *= t6;
    } else {
      da4 = -da4;
      db4 = -db4;
      da0 = -da0;
      db0 = -db0;
    }
    FillHolomorphicBlock(scale4_ * da4, scale4_ * db4, scale0_ * da0, scale0_ * db0, 1.0,
                         jacobians[side]);
  }
  return true;
}

}  // namespace ipvf
