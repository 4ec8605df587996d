// PolyCurl for 6-fields (docs/n_polyvectors.md section 2; the paper's Eq. 9-11 and 19 with
// n = 6): across one interior edge, the two residuals
//   [scale4 (c4_f - c4_g), scale0 (c0_f - c0_g)]
// of the curl polynomial's non-vanishing, non-redundant coefficients (SixCurlCoefficients; c2
// follows from c4). Eq. 19 weights the coefficient of degree 2m in the projections by w_p^m; the
// note's scales are scale4 = sqrt(w_p) (m = 1) and scale0 = w_p^{3/2} / l^4 (m = 3, l the length
// unit), so that each residual is a length^2.
#ifndef IPVF_COST_FUNCTIONS_SIX_POLYCURL_TERM_H_
#define IPVF_COST_FUNCTIONS_SIX_POLYCURL_TERM_H_

#include "common/edge_constants.h"
#include "cost_functions/six_edge_term.h"
#include "cost_functions/six_polynomials.h"

namespace ipvf {

// The residual math, written once (autodiff and the hand-coded cost).
struct SixPolyCurlTerm {
  static constexpr int kResiduals = 2;
  template <typename T>
  static void Residual(const T* z_f, const T* z_g, const EdgeConstants& edge, double scale4,
                       double scale0, T* residual) {
    T x_f[3], x_g[3], c4_f, c0_f, c4_g, c0_g;
    SixProjections(z_f, edge.e_f.real(), edge.e_f.imag(), x_f);
    SixProjections(z_g, edge.e_g.real(), edge.e_g.imag(), x_g);
    SixCurlCoefficients(x_f, &c4_f, &c0_f);
    SixCurlCoefficients(x_g, &c4_g, &c0_g);
    residual[0] = scale4 * (c4_f - c4_g);
    residual[1] = scale0 * (c0_f - c0_g);
  }
};

// Autodiff reference (tests).
using SixPolyCurlFunctor = SixEdgeFunctor<SixPolyCurlTerm>;

class SixPolyCurlCost final : public SixEdgeCost<2> {
 public:
  using SixEdgeCost::SixEdgeCost;
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_SIX_POLYCURL_TERM_H_
