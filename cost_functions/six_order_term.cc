#include "cost_functions/six_order_term.h"

namespace ipvf {
namespace {

// Delta, e3 and their derivatives in the two free projections (a, b), c = -a - b:
// with P = a - b, Q = b - c, R = c - a, Delta = P Q R and
//   dDelta/da = Q R + P R - 2 P Q,  dDelta/db = -Q R + 2 P R - P Q,
//   de3/da = b (c - a),             de3/db = a (c - b).
struct OrderTerms {
  double delta, e3, delta_a, delta_b, e3_a, e3_b;
};

OrderTerms Terms(const double* z, double ex, double ey) {
  double x[3];
  SixProjections(z, ex, ey, x);
  const double a = x[0], b = x[1], c = x[2];
  const double p = a - b, q = b - c, r = c - a;
  return {p * q * r,   a * b * c,  q * r + p * r - 2.0 * p * q, -q * r + 2.0 * p * r - p * q,
          b * (c - a), a * (c - b)};
}

}  // namespace

bool SixOrderCost::Evaluate(double const* const* parameters, double* residuals,
                            double** jacobians) const {
  SixOrderResidual(parameters[0], parameters[1], edge_, scale_, residuals);
  if (jacobians == nullptr) return true;
  const OrderTerms f = Terms(parameters[0], edge_.e_f.real(), edge_.e_f.imag());
  const OrderTerms g = Terms(parameters[1], edge_.e_g.real(), edge_.e_g.imag());
  // R = Delta_f e3_g - Delta_g e3_f.
  if (jacobians[0] != nullptr)
    SixJacobianRow(scale_ * (f.delta_a * g.e3 - g.delta * f.e3_a),
                   scale_ * (f.delta_b * g.e3 - g.delta * f.e3_b), edge_.e_f.real(),
                   edge_.e_f.imag(), jacobians[0]);
  if (jacobians[1] != nullptr)
    SixJacobianRow(scale_ * (f.delta * g.e3_a - g.delta_a * f.e3),
                   scale_ * (f.delta * g.e3_b - g.delta_b * f.e3), edge_.e_g.real(),
                   edge_.e_g.imag(), jacobians[1]);
  return true;
}

}  // namespace ipvf
