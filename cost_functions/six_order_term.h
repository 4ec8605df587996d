// The order-preservation term of 6-fields (docs/n_polyvectors.md section 3, Lemma 6: the 6-set
// analogue of PolyQuotient, Eq. 12-14 and 20-21 with the sign of docs/paper_notes.md item 1).
// With the curl at zero, the matchings PolyCurl admits are the 12 symmetries of the hexagon;
// the residual
//   scale * (Delta_f e3_g - Delta_g e3_f)   (SixOrderInvariants; = e3_f e3_g (rho_f - rho_g))
// vanishes for the 6 rotations and is 2 Delta_f e3_f (up to sign) for the 6 reflections.
// Division-free like Eq. 21; degree 3 in each face's vectors. The note's scale is
// sqrt(w_q) / l^4 (a length^2).
#ifndef IPVF_COST_FUNCTIONS_SIX_ORDER_TERM_H_
#define IPVF_COST_FUNCTIONS_SIX_ORDER_TERM_H_

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"
#include "cost_functions/six_polynomials.h"

namespace ipvf {

template <typename T>
void SixOrderResidual(const T* z_f, const T* z_g, const EdgeConstants& edge, double scale,
                      T* residual) {
  T x_f[3], x_g[3], delta_f, e3_f, delta_g, e3_g;
  SixProjections(z_f, edge.e_f.real(), edge.e_f.imag(), x_f);
  SixProjections(z_g, edge.e_g.real(), edge.e_g.imag(), x_g);
  SixOrderInvariants(x_f, &delta_f, &e3_f);
  SixOrderInvariants(x_g, &delta_g, &e3_g);
  residual[0] = scale * (delta_f * e3_g - delta_g * e3_f);
}

struct SixOrderFunctor {
  SixOrderFunctor(const EdgeConstants& edge, double scale) : edge_(edge), scale_(scale) {}
  template <typename T>
  bool operator()(const T* z_f, const T* z_g, T* residual) const {
    SixOrderResidual(z_f, z_g, edge_, scale_, residual);
    return true;
  }
  static ceres::CostFunction* Create(const EdgeConstants& edge, double scale) {
    return new ceres::AutoDiffCostFunction<SixOrderFunctor, 1, kFaceBlockSize, kFaceBlockSize>(
        new SixOrderFunctor(edge, scale));
  }
  EdgeConstants edge_;
  double scale_;
};

class SixOrderCost final : public ceres::SizedCostFunction<1, kFaceBlockSize, kFaceBlockSize> {
 public:
  SixOrderCost(const EdgeConstants& edge, double scale) : edge_(edge), scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  EdgeConstants edge_;
  double scale_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_SIX_ORDER_TERM_H_
