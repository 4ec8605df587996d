// PolyCurl term P(z_f, z_g) of Eq. 19, the matching-free curl of a frame field across one
// interior edge (Eq. 9-11). With x = Re(alpha conj(e)) = <alpha, e> and y = <beta, e>, the
// curl polynomial (r^2 - x^2)(r^2 - y^2) has the coefficients
//   c0 = x^2 y^2,  c2 = -(x^2 + y^2)                                          (Eq. 11)
// and the two residuals are [scale0 (c0_f - c0_g), scale2 (c2_f - c2_g)].
// Eq. 19 weights Delta c0 by w_p^2 and Delta c2 by w_p in the energy, i.e. scale0 = w_p and
// scale2 = sqrt(w_p) (docs/paper_notes.md item 7; the conversion is in
// src/solve/problem_builder.cc). Each face uses the edge in its own frame: no transport (paper,
// after Eq. 10).
#ifndef IPVF_COST_FUNCTIONS_POLYCURL_TERM_H_
#define IPVF_COST_FUNCTIONS_POLYCURL_TERM_H_

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"
#include "cost_functions/frame_polynomials.h"

namespace ipvf {

template <typename T>
void PolyCurlResidual(const T* z_f, const T* z_g, const EdgeConstants& edge, double scale0,
                      double scale2, T* residual) {
  T p[4];
  EdgeProjections(z_f, z_g, edge, p);
  const T &x_f = p[0], &y_f = p[1], &x_g = p[2], &y_g = p[3];
  residual[0] = scale0 * (x_f * x_f * y_f * y_f - x_g * x_g * y_g * y_g);
  residual[1] = scale2 * ((x_g * x_g + y_g * y_g) - (x_f * x_f + y_f * y_f));
}

struct PolyCurlFunctor {
  PolyCurlFunctor(const EdgeConstants& edge, double scale0, double scale2)
      : edge_(edge), scale0_(scale0), scale2_(scale2) {}
  template <typename T>
  bool operator()(const T* z_f, const T* z_g, T* residual) const {
    PolyCurlResidual(z_f, z_g, edge_, scale0_, scale2_, residual);
    return true;
  }
  static ceres::CostFunction* Create(const EdgeConstants& edge, double scale0, double scale2) {
    return new ceres::AutoDiffCostFunction<PolyCurlFunctor, 2, kFaceBlockSize, kFaceBlockSize>(
        new PolyCurlFunctor(edge, scale0, scale2));
  }
  EdgeConstants edge_;
  double scale0_, scale2_;
};

class PolyCurlCost final : public ceres::SizedCostFunction<2, kFaceBlockSize, kFaceBlockSize> {
 public:
  PolyCurlCost(const EdgeConstants& edge, double scale0, double scale2)
      : edge_(edge), scale0_(scale0), scale2_(scale2) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  EdgeConstants edge_;
  double scale0_, scale2_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_POLYCURL_TERM_H_
