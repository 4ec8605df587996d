// Constraint and regularization term C of Eq. 23, per face:
//   constrained face: w_cn ||z_f - z_f^cn||^2,   free face: w_r ||z_f - z_f^prev||^2.
// One residual block covers kCount consecutive entries of z_f starting at `offset`
// (offset 0, count 2 = alpha only; offset 2, count 2 = beta only; offset 0, count 4 = both),
// so a partial constraint fixes only alpha (paper §5 after Eq. 23) and leaves beta to the
// regularization. The target is read through a pointer: the staged solver moves the anchor
// z_prev to the current field between stages (never inside one Solve).
#ifndef IPVF_COST_FUNCTIONS_CLOSENESS_TERM_H_
#define IPVF_COST_FUNCTIONS_CLOSENESS_TERM_H_

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "common/edge_constants.h"

namespace ipvf {

template <typename T>
void ClosenessResidual(const T* z, const double* target, int offset, int count, double scale,
                       T* residual) {
  for (int i = 0; i < count; ++i) residual[i] = scale * (z[offset + i] - target[i]);
}

template <int kCount>
struct ClosenessFunctor {
  ClosenessFunctor(const double* target, int offset, double scale)
      : target_(target), offset_(offset), scale_(scale) {}
  template <typename T>
  bool operator()(const T* z, T* residual) const {
    ClosenessResidual(z, target_, offset_, kCount, scale_, residual);
    return true;
  }
  static ceres::CostFunction* Create(const double* target, int offset, double scale) {
    return new ceres::AutoDiffCostFunction<ClosenessFunctor, kCount, kFaceBlockSize>(
        new ClosenessFunctor(target, offset, scale));
  }
  const double* target_;  // kCount values, not owned
  int offset_;
  double scale_;
};

template <int kCount>
class ClosenessCost final : public ceres::SizedCostFunction<kCount, kFaceBlockSize> {
 public:
  // `target` points at kCount values that outlive the cost function (not owned).
  ClosenessCost(const double* target, int offset, double scale)
      : target_(target), offset_(offset), scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    ClosenessResidual(parameters[0], target_, offset_, kCount, scale_, residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    double* j = jacobians[0];
    for (int i = 0; i < kCount * kFaceBlockSize; ++i) j[i] = 0.0;
    for (int i = 0; i < kCount; ++i) j[i * kFaceBlockSize + offset_ + i] = scale_;
    return true;
  }

 private:
  const double* target_;
  int offset_;
  double scale_;
};

// A direction-only partial constraint (DEPARTURE FROM THE PAPER, the default,
// --partial_constraints=direction; `vector` is Eq. 23): Eq. 23 pulls alpha to the constraint
// vector, its length as well as its direction (the authors' code does the same). One residual
// instead,
//   r = scale * (alpha x d) = scale * (alpha_re d_im - alpha_im d_re),  d = alpha_cn / |alpha_cn|,
// zero for every alpha parallel to the constraint (either sign: a cross field's line), so
// alpha's length is left to the regularization and to curl-freeness. Why: a curl-free field
// along a long curve over a curved surface needs its length to vary along the curve, which a
// fixed-length constraint forbids (benchmarks/README.md, the paper's experiments).
template <typename T>
void DirectionResidual(const T* z, const double* direction, double scale, T* residual) {
  residual[0] = scale * (z[0] * direction[1] - z[1] * direction[0]);
}

struct DirectionFunctor {
  DirectionFunctor(double d_re, double d_im, double scale)
      : direction_{d_re, d_im}, scale_(scale) {}
  template <typename T>
  bool operator()(const T* z, T* residual) const {
    DirectionResidual(z, direction_, scale_, residual);
    return true;
  }
  static ceres::CostFunction* Create(double d_re, double d_im, double scale) {
    return new ceres::AutoDiffCostFunction<DirectionFunctor, 1, kFaceBlockSize>(
        new DirectionFunctor(d_re, d_im, scale));
  }
  double direction_[2];  // unit
  double scale_;
};

class DirectionCost final : public ceres::SizedCostFunction<1, kFaceBlockSize> {
 public:
  // (d_re, d_im): the constraint's unit direction.
  DirectionCost(double d_re, double d_im, double scale) : direction_{d_re, d_im}, scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    DirectionResidual(parameters[0], direction_, scale_, residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    double* j = jacobians[0];
    j[0] = scale_ * direction_[1];
    j[1] = -scale_ * direction_[0];
    for (int i = 2; i < kFaceBlockSize; ++i) j[i] = 0.0;
    return true;
  }

 private:
  double direction_[2];
  double scale_;
};

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_CLOSENESS_TERM_H_
