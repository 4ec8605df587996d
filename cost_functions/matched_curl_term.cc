#include "cost_functions/matched_curl_term.h"

namespace ipvf {

bool MatchedCurlCost::Evaluate(double const* const* parameters, double* residuals,
                               double** jacobians) const {
  const int shift = *shift_ & 3;
  const double scale = scale_;
  MatchedCurlResidual(parameters[0], parameters[1], edge_, shift, scale, residuals);
  if (jacobians == nullptr) return true;
  // Residual i = scale (p_f,i - sign_i p_g,j_i), with p = x = <alpha, e> for even indices and
  // y = <beta, e> for odd ones; dx/dz = (ex, ey, 0, 0), dy/dz = (0, 0, ex, ey).
  if (double* jac = jacobians[0]) {
    const double ex = edge_.e_f.real(), ey = edge_.e_f.imag();
    const double row0[4] = {ex, ey, 0.0, 0.0}, row1[4] = {0.0, 0.0, ex, ey};
    for (int c = 0; c < 4; ++c) {
      jac[c] = scale * row0[c];
      jac[4 + c] = scale * row1[c];
    }
  }
  if (double* jac = jacobians[1]) {
    const double ex = edge_.e_g.real(), ey = edge_.e_g.imag();
    for (int i = 0; i < 2; ++i) {
      const int j = (shift + i) & 3;
      const double sign = (j & 2) ? 1.0 : -1.0;  // -(+-1): the g side enters with a minus
      const bool beta = j & 1;
      double* row = jac + 4 * i;
      row[0] = beta ? 0.0 : sign * scale * ex;
      row[1] = beta ? 0.0 : sign * scale * ey;
      row[2] = beta ? sign * scale * ex : 0.0;
      row[3] = beta ? sign * scale * ey : 0.0;
    }
  }
  return true;
}

}  // namespace ipvf
