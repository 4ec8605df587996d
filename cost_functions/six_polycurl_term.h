// PolyCurl for 6-fields (docs/n_polyvectors.md section 2; the paper's Eq. 9-11 and 19 with
// n = 6): across one interior edge, the two residuals
//   [scale4 (c4_f - c4_g), scale0 (c0_f - c0_g)]
// of the curl polynomial's non-vanishing, non-redundant coefficients (SixCurlCoefficients; c2
// follows from c4). Eq. 19 weights the coefficient of degree 2m in the projections by w_p^m; the
// note's scales are scale4 = sqrt(w_p) (m = 1) and scale0 = w_p^{3/2} / l^4 (m = 3, l the length
// unit), so that each residual is a length^2.
#ifndef IPVF_COST_FUNCTIONS_SIX_POLYCURL_TERM_H_
#define IPVF_COST_FUNCTIONS_SIX_POLYCURL_TERM_H_

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"
#include "cost_functions/six_polynomials.h"

namespace ipvf {

template <typename T>
void SixPolyCurlResidual(const T* z_f, const T* z_g, const EdgeConstants& edge, double scale4,
                         double scale0, T* residual) {
  T x_f[3], x_g[3], c4_f, c0_f, c4_g, c0_g;
  SixProjections(z_f, edge.e_f.real(), edge.e_f.imag(), x_f);
  SixProjections(z_g, edge.e_g.real(), edge.e_g.imag(), x_g);
  SixCurlCoefficients(x_f, &c4_f, &c0_f);
  SixCurlCoefficients(x_g, &c4_g, &c0_g);
  residual[0] = scale4 * (c4_f - c4_g);
  residual[1] = scale0 * (c0_f - c0_g);
}

struct SixPolyCurlFunctor {
  SixPolyCurlFunctor(const EdgeConstants& edge, double scale4, double scale0)
      : edge_(edge), scale4_(scale4), scale0_(scale0) {}
  template <typename T>
  bool operator()(const T* z_f, const T* z_g, T* residual) const {
    SixPolyCurlResidual(z_f, z_g, edge_, scale4_, scale0_, residual);
    return true;
  }
  static ceres::CostFunction* Create(const EdgeConstants& edge, double scale4, double scale0) {
    return new ceres::AutoDiffCostFunction<SixPolyCurlFunctor, 2, kFaceBlockSize, kFaceBlockSize>(
        new SixPolyCurlFunctor(edge, scale4, scale0));
  }
  EdgeConstants edge_;
  double scale4_, scale0_;
};

class SixPolyCurlCost final : public ceres::SizedCostFunction<2, kFaceBlockSize, kFaceBlockSize> {
 public:
  SixPolyCurlCost(const EdgeConstants& edge, double scale4, double scale0)
      : edge_(edge), scale4_(scale4), scale0_(scale0) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  EdgeConstants edge_;
  double scale4_, scale0_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_SIX_POLYCURL_TERM_H_
