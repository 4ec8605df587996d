// What the 6-field edge terms with two residual scales share (the smoothness and PolyCurl: one
// scale for the C4/c4 residuals, one for C0/c0): the autodiff functor over a Term with
//   static constexpr int kResiduals;
//   template <typename T> static void Residual(z_f, z_g, edge, scale4, scale0, residual);
// and the shell of the hand-coded cost, whose Evaluate each term writes.
#ifndef IPVF_COST_FUNCTIONS_SIX_EDGE_TERM_H_
#define IPVF_COST_FUNCTIONS_SIX_EDGE_TERM_H_

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"

namespace ipvf {

template <typename Term>
struct SixEdgeFunctor {
  SixEdgeFunctor(const EdgeConstants& edge, double scale4, double scale0)
      : edge_(edge), scale4_(scale4), scale0_(scale0) {}
  template <typename T>
  bool operator()(const T* z_f, const T* z_g, T* residual) const {
    Term::Residual(z_f, z_g, edge_, scale4_, scale0_, residual);
    return true;
  }
  static ceres::CostFunction* Create(const EdgeConstants& edge, double scale4, double scale0) {
    return new ceres::AutoDiffCostFunction<SixEdgeFunctor, Term::kResiduals, kFaceBlockSize,
                                           kFaceBlockSize>(
        new SixEdgeFunctor(edge, scale4, scale0));
  }
  EdgeConstants edge_;
  double scale4_, scale0_;
};

template <int kResiduals>
class SixEdgeCost : public ceres::SizedCostFunction<kResiduals, kFaceBlockSize, kFaceBlockSize> {
 public:
  SixEdgeCost(const EdgeConstants& edge, double scale4, double scale0)
      : edge_(edge), scale4_(scale4), scale0_(scale0) {}

 protected:
  EdgeConstants edge_;
  double scale4_, scale0_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_SIX_EDGE_TERM_H_
