// Smoothness of 6-fields (docs/n_polyvectors.md section 1; the paper's Eq. 17-18 with n = 6):
// the Dirichlet energy of the 6-PolyVector's coefficients across one interior edge, each
// coefficient of degree d in the roots transported by t_fg^d,
//   [Re, Im of scale4 (C4_f t^2 - C4_g), Re, Im of scale0 (C0_f t^6 - C0_g)]   (SixCoefficients).
// DEPARTURE from Eq. 18: C2 is left out; C2 = C4^2 / 4, so its difference vanishes with C4's.
// The note's scales: scale4 = sqrt(w_s), scale0 = sqrt(w_s) / l^4 (l the length unit).
#ifndef IPVF_COST_FUNCTIONS_SIX_SMOOTHNESS_TERM_H_
#define IPVF_COST_FUNCTIONS_SIX_SMOOTHNESS_TERM_H_

#include <complex>

#include "common/edge_constants.h"
#include "cost_functions/six_edge_term.h"
#include "cost_functions/six_polynomials.h"

namespace ipvf {

// The residual math, written once (autodiff and the hand-coded cost).
struct SixSmoothnessTerm {
  static constexpr int kResiduals = 4;
  template <typename T>
  static void Residual(const T* z_f, const T* z_g, const EdgeConstants& edge, double scale4,
                       double scale0, T* residual) {
    T c4_f[2], c0_f[2], c4_g[2], c0_g[2];
    SixCoefficients(z_f, c4_f, c0_f);
    SixCoefficients(z_g, c4_g, c0_g);
    const std::complex<double> t2 = edge.t_fg * edge.t_fg, t6 = t2 * t2 * t2;
    T c4_t_re, c4_t_im, c0_t_re, c0_t_im;
    ComplexMul(c4_f[0], c4_f[1], T(t2.real()), T(t2.imag()), &c4_t_re, &c4_t_im);
    ComplexMul(c0_f[0], c0_f[1], T(t6.real()), T(t6.imag()), &c0_t_re, &c0_t_im);
    residual[0] = scale4 * (c4_t_re - c4_g[0]);
    residual[1] = scale4 * (c4_t_im - c4_g[1]);
    residual[2] = scale0 * (c0_t_re - c0_g[0]);
    residual[3] = scale0 * (c0_t_im - c0_g[1]);
  }
};

// Autodiff reference (tests).
using SixSmoothnessFunctor = SixEdgeFunctor<SixSmoothnessTerm>;

class SixSmoothnessCost final : public SixEdgeCost<4> {
 public:
  using SixEdgeCost::SixEdgeCost;
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_SIX_SMOOTHNESS_TERM_H_
