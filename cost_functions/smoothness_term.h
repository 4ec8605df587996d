// Smoothness term S(z_f, z_g) of Eq. 18: the Dirichlet energy of the frame polynomial's
// coefficients across one interior edge (Diamanti et al. 2014),
//   S = w_s |C0_f t_fg^4 - C0_g|^2 + w_s |C2_f t_fg^2 - C2_g|^2   (C0 by t^4, C2 by t^2),
// as 4 residuals [Re, Im of the C0 difference, Re, Im of the C2 difference], times `scale`.
#ifndef IPVF_COST_FUNCTIONS_SMOOTHNESS_TERM_H_
#define IPVF_COST_FUNCTIONS_SMOOTHNESS_TERM_H_

#include <complex>

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"
#include "cost_functions/frame_polynomials.h"

namespace ipvf {

// The residual math, written once (used by both cost functions below).
template <typename T>
void SmoothnessResidual(const T* z_f, const T* z_g, const EdgeConstants& edge, double scale,
                        T* residual) {
  T c0_f[2], c2_f[2], c0_g[2], c2_g[2];
  FrameCoefficients(z_f, c0_f, c2_f);
  FrameCoefficients(z_g, c0_g, c2_g);
  const std::complex<double> t2 = edge.t_fg * edge.t_fg;
  const std::complex<double> t4 = t2 * t2;
  const T t4_re(t4.real()), t4_im(t4.imag()), t2_re(t2.real()), t2_im(t2.imag());
  T c0_t_re, c0_t_im, c2_t_re, c2_t_im;
  ComplexMul(c0_f[0], c0_f[1], t4_re, t4_im, &c0_t_re, &c0_t_im);
  ComplexMul(c2_f[0], c2_f[1], t2_re, t2_im, &c2_t_re, &c2_t_im);
  residual[0] = scale * (c0_t_re - c0_g[0]);
  residual[1] = scale * (c0_t_im - c0_g[1]);
  residual[2] = scale * (c2_t_re - c2_g[0]);
  residual[3] = scale * (c2_t_im - c2_g[1]);
}

// Autodiff reference (tests; also selectable with --hand_coded_jacobians=false).
struct SmoothnessFunctor {
  SmoothnessFunctor(const EdgeConstants& edge, double scale) : edge_(edge), scale_(scale) {}
  template <typename T>
  bool operator()(const T* z_f, const T* z_g, T* residual) const {
    SmoothnessResidual(z_f, z_g, edge_, scale_, residual);
    return true;
  }
  static ceres::CostFunction* Create(const EdgeConstants& edge, double scale) {
    return new ceres::AutoDiffCostFunction<SmoothnessFunctor, 4, kFaceBlockSize, kFaceBlockSize>(
        new SmoothnessFunctor(edge, scale));
  }
  EdgeConstants edge_;
  double scale_;
};

// Hand-coded Jacobian (the fast path).
class SmoothnessCost final : public ceres::SizedCostFunction<4, kFaceBlockSize, kFaceBlockSize> {
 public:
  SmoothnessCost(const EdgeConstants& edge, double scale);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  EdgeConstants edge_;
  double scale_;
  std::complex<double> t2_, t4_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_SMOOTHNESS_TERM_H_
