#include "cost_functions/six_polycurl_term.h"

namespace ipvf {

bool SixPolyCurlCost::Evaluate(double const* const* parameters, double* residuals,
                               double** jacobians) const {
  SixPolyCurlTerm::Residual(parameters[0], parameters[1], edge_, scale4_, scale0_, residuals);
  if (jacobians == nullptr) return true;
  for (int side = 0; side < 2; ++side) {
    double* jac = jacobians[side];
    if (jac == nullptr) continue;
    const std::complex<double>& e = side == 0 ? edge_.e_f : edge_.e_g;
    const double ex = e.real(), ey = e.imag();
    double x[3];
    SixProjections(parameters[side], ex, ey, x);
    const double a = x[0], b = x[1], c = x[2], e3 = a * b * c;
    const double sign = side == 0 ? 1.0 : -1.0;
    // With c = -a - b: dc4/da = -2 (a - c), dc4/db = -2 (b - c); de3/da = b (c - a),
    // de3/db = a (c - b), dc0 = -2 e3 de3.
    const double d4a = sign * scale4_ * -2.0 * (a - c);
    const double d4b = sign * scale4_ * -2.0 * (b - c);
    const double d0a = sign * scale0_ * -2.0 * e3 * b * (c - a);
    const double d0b = sign * scale0_ * -2.0 * e3 * a * (c - b);
    SixJacobianRow(d4a, d4b, ex, ey, jac);
    SixJacobianRow(d0a, d0b, ex, ey, jac + kFaceBlockSize);
  }
  return true;
}

}  // namespace ipvf
