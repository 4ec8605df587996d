// PolyQuotient term Q(z_f, z_g) of Eq. 20-21: with the curl PolyCurl at zero, it admits only
// the four order-preserving matchings (Lemma 4.2). With x = <alpha, e>, y = <beta, e> and the
// curl quotient q = x / y (Eq. 12), the quotient polynomial (r - q)(r + 1/q) of Eq. 13 is
// r^2 + (1/q - q) r - 1. DEPARTURE FROM THE PRINTED PAPER: Eq. 13/14/20/21 print the
// coefficient as q + 1/q; the correct one is 1/q - q (docs/paper_notes.md item 1: an admissible
// cyclic shift maps q to -1/q, which keeps q - 1/q and flips q + 1/q, so "+" would penalize valid
// matchings; both public implementations use "-"). Multiplying by the common denominator
// x_f y_f x_g y_g gives the division-free residual
//   scale * [ (x_f^2 - y_f^2) x_g y_g - (x_g^2 - y_g^2) x_f y_f ].
#ifndef IPVF_COST_FUNCTIONS_POLYQUOTIENT_TERM_H_
#define IPVF_COST_FUNCTIONS_POLYQUOTIENT_TERM_H_

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"
#include "cost_functions/frame_polynomials.h"

namespace ipvf {

template <typename T>
void PolyQuotientResidual(const T* z_f, const T* z_g, const EdgeConstants& edge, double scale,
                          T* residual) {
  T p[4];
  EdgeProjections(z_f, z_g, edge, p);
  const T &x_f = p[0], &y_f = p[1], &x_g = p[2], &y_g = p[3];
  residual[0] = scale * ((x_f * x_f - y_f * y_f) * x_g * y_g - (x_g * x_g - y_g * y_g) * x_f * y_f);
}

struct PolyQuotientFunctor {
  PolyQuotientFunctor(const EdgeConstants& edge, double scale) : edge_(edge), scale_(scale) {}
  template <typename T>
  bool operator()(const T* z_f, const T* z_g, T* residual) const {
    PolyQuotientResidual(z_f, z_g, edge_, scale_, residual);
    return true;
  }
  static ceres::CostFunction* Create(const EdgeConstants& edge, double scale) {
    return new ceres::AutoDiffCostFunction<PolyQuotientFunctor, 1, kFaceBlockSize, kFaceBlockSize>(
        new PolyQuotientFunctor(edge, scale));
  }
  EdgeConstants edge_;
  double scale_;
};

class PolyQuotientCost final : public ceres::SizedCostFunction<1, kFaceBlockSize, kFaceBlockSize> {
 public:
  PolyQuotientCost(const EdgeConstants& edge, double scale) : edge_(edge), scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  EdgeConstants edge_;
  double scale_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_POLYQUOTIENT_TERM_H_
