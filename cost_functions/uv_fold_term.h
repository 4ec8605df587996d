// The flip repair of the integer-grid map, one residual block per face:
// the integration's Poisson residual
//   sqrt(A_f) (grad u - alpha~_f, grad v - beta~_f)                        (4 residuals)
// (the same least-squares energy the seamless integration minimizes, paper §3.2), and a fold
// penalty on the face's UV signed area a_f,
//   fold_scale * max(0, min_area - a_f)                                    (1 residual),
// which vanishes once the face has at least min_area and grows as it folds over. The unknowns
// are the UVs of the face's three mesh vertices, psi_v = u + i v of one copy of each; the
// face's corner copies are rotation_j * psi_v + offset_j (the fixed seam transitions of the
// integer-grid map). The penalty is the untangling step of a penalty method: the repair
// raises fold_scale between Solves until no face is folded; Schüller et al. 2013's barrier
// (the paper's Eq. 22 model) needs a fold-free start, which the rounded map does not have.
// Autodiff only: the problems are local (the faces around a few flips).
#ifndef IPVF_COST_FUNCTIONS_UV_FOLD_TERM_H_
#define IPVF_COST_FUNCTIONS_UV_FOLD_TERM_H_

#include <complex>

#include "ceres/autodiff_cost_function.h"

namespace ipvf {

struct UvFaceConstants {
  // Hat-function gradients of the face's corners in its local frame, times sqrt(A_f).
  std::complex<double> gradient[3];
  std::complex<double> rotation[3], offset[3];  // corner copy = rotation psi_v + offset
  std::complex<double> alpha, beta;             // the combed field, times sqrt(A_f)
  double min_area = 0.0;
  const double* fold_scale = nullptr;  // read at every evaluation; changed between Solves
};

inline constexpr int kUvFaceResiduals = 5;

template <typename T>
void UvFaceResidual(const UvFaceConstants& c, const T* const psi[3], T* residual) {
  // Corner copies u_j + i v_j.
  T u[3], v[3];
  for (int j = 0; j < 3; ++j) {
    const double ar = c.rotation[j].real(), ai = c.rotation[j].imag();
    u[j] = ar * psi[j][0] - ai * psi[j][1] + c.offset[j].real();
    v[j] = ai * psi[j][0] + ar * psi[j][1] + c.offset[j].imag();
  }
  T gu[2] = {T(0.0), T(0.0)}, gv[2] = {T(0.0), T(0.0)};
  for (int j = 0; j < 3; ++j) {
    gu[0] += c.gradient[j].real() * u[j];
    gu[1] += c.gradient[j].imag() * u[j];
    gv[0] += c.gradient[j].real() * v[j];
    gv[1] += c.gradient[j].imag() * v[j];
  }
  residual[0] = gu[0] - c.alpha.real();
  residual[1] = gu[1] - c.alpha.imag();
  residual[2] = gv[0] - c.beta.real();
  residual[3] = gv[1] - c.beta.imag();
  const T area = 0.5 * ((u[1] - u[0]) * (v[2] - v[0]) - (v[1] - v[0]) * (u[2] - u[0]));
  const T deficit = T(c.min_area) - area;
  residual[4] = deficit > T(0.0) ? *c.fold_scale * deficit : T(0.0);
}

struct UvFaceFunctor {
  explicit UvFaceFunctor(const UvFaceConstants& constants) : c(constants) {}
  template <typename T>
  bool operator()(const T* psi0, const T* psi1, const T* psi2, T* residual) const {
    const T* const psi[3] = {psi0, psi1, psi2};
    UvFaceResidual(c, psi, residual);
    return true;
  }
  static ceres::CostFunction* Create(const UvFaceConstants& constants) {
    return new ceres::AutoDiffCostFunction<UvFaceFunctor, kUvFaceResiduals, 2, 2, 2>(
        new UvFaceFunctor(constants));
  }
  UvFaceConstants c;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_UV_FOLD_TERM_H_
