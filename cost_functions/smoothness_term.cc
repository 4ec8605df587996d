#include "cost_functions/smoothness_term.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

// Writes the 4x4 Jacobian block of the residual [Re, Im of a (C0 diff); Re, Im of b (C2 diff)]
// with respect to [Re alpha, Im alpha, Re beta, Im beta], given the complex derivatives of
// the two holomorphic residuals. For a holomorphic h(alpha):
//   d(Re h, Im h) / d(Re alpha, Im alpha) = [[Re h', -Im h'], [Im h', Re h']].
void FillHolomorphicBlock(const Complex& da0, const Complex& db0, const Complex& da2,
                          const Complex& db2, double scale, double* jac) {
  const Complex d[2][2] = {{da0, db0}, {da2, db2}};  // [residual pair][alpha or beta]
  for (int pair = 0; pair < 2; ++pair) {
    double* row_re = jac + (2 * pair) * 4;
    double* row_im = jac + (2 * pair + 1) * 4;
    for (int var = 0; var < 2; ++var) {
      const Complex h = scale * d[pair][var];
      row_re[2 * var] = h.real();
      row_re[2 * var + 1] = -h.imag();
      row_im[2 * var] = h.imag();
      row_im[2 * var + 1] = h.real();
    }
  }
}

}  // namespace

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
