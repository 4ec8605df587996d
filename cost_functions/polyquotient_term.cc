#include "cost_functions/polyquotient_term.h"

namespace ipvf {

bool PolyQuotientCost::Evaluate(double const* const* parameters, double* residuals,
                                double** jacobians) const {
  PolyQuotientResidual(parameters[0], parameters[1], edge_, scale_, residuals);
  if (jacobians == nullptr) return true;
  const double* zf = parameters[0];
  const double* zg = parameters[1];
  const double efx = edge_.e_f.real(), efy = edge_.e_f.imag();
  const double egx = edge_.e_g.real(), egy = edge_.e_g.imag();
  const double xf = zf[0] * efx + zf[1] * efy, yf = zf[2] * efx + zf[3] * efy;
  const double xg = zg[0] * egx + zg[1] * egy, yg = zg[2] * egx + zg[3] * egy;
  const double df = xf * xf - yf * yf, dg = xg * xg - yg * yg;
  // r = s [ (xf^2 - yf^2) xg yg - (xg^2 - yg^2) xf yf ]
  if (jacobians[0] != nullptr) {
    const double dxf = scale_ * (2.0 * xf * xg * yg - dg * yf);
    const double dyf = scale_ * (-2.0 * yf * xg * yg - dg * xf);
    double* j = jacobians[0];
    j[0] = dxf * efx;
    j[1] = dxf * efy;
    j[2] = dyf * efx;
    j[3] = dyf * efy;
  }
  if (jacobians[1] != nullptr) {
    const double dxg = scale_ * (df * yg - 2.0 * xg * xf * yf);
    const double dyg = scale_ * (df * xg + 2.0 * yg * xf * yf);
    double* j = jacobians[1];
    j[0] = dxg * egx;
    j[1] = dxg * egy;
    j[2] = dyg * egx;
    j[3] = dyg * egy;
  }
  return true;
}

}  // namespace ipvf
