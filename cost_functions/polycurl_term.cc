#include "cost_functions/polycurl_term.h"

namespace ipvf {

bool PolyCurlCost::Evaluate(double const* const* parameters, double* residuals,
                            double** jacobians) const {
  PolyCurlResidual(parameters[0], parameters[1], edge_, scale0_, scale2_, residuals);
  if (jacobians == nullptr) return true;
  for (int side = 0; side < 2; ++side) {
    double* jac = jacobians[side];
    if (jac == nullptr) continue;
    const double* z = parameters[side];
    const std::complex<double>& e = side == 0 ? edge_.e_f : edge_.e_g;
    const double ex = e.real(), ey = e.imag();
    const double x = z[0] * ex + z[1] * ey;
    const double y = z[2] * ex + z[3] * ey;
    const double sign = side == 0 ? 1.0 : -1.0;
    // d(x^2 y^2) = 2 x y^2 dx + 2 x^2 y dy;  d(-(x^2 + y^2)) = -2 x dx - 2 y dy;
    // dx/dz = (ex, ey, 0, 0), dy/dz = (0, 0, ex, ey).
    const double d0x = sign * scale0_ * 2.0 * x * y * y;
    const double d0y = sign * scale0_ * 2.0 * x * x * y;
    const double d2x = -sign * scale2_ * 2.0 * x;
    const double d2y = -sign * scale2_ * 2.0 * y;
    jac[0] = d0x * ex;
    jac[1] = d0x * ey;
    jac[2] = d0y * ex;
    jac[3] = d0y * ey;
    jac[4] = d2x * ex;
    jac[5] = d2x * ey;
    jac[6] = d2y * ex;
    jac[7] = d2y * ey;
  }
  return true;
}

}  // namespace ipvf
