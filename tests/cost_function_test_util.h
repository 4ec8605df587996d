// Shared helpers of the energy-term tests (*_term_test.cc): one Evaluate call with NaN-filled
// outputs, the hand-coded == autodiff comparison, the Ceres gradient checker, random points.
#ifndef IPVF_TESTS_COST_FUNCTION_TEST_UTIL_H_
#define IPVF_TESTS_COST_FUNCTION_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/gradient_checker.h"
#include "common/edge_constants.h"

namespace ipvf {
namespace test {

using Complex = std::complex<double>;
using Face = std::array<double, kFaceBlockSize>;

// |a - b| relative to the larger magnitude; the floor lets two tiny values agree.
inline double RelativeError(double a, double b, double floor = 1e-12) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), floor});
}

// One Evaluate call. Block i of the Jacobian is requested iff requested[i]; an empty
// `requested` passes jacobians == nullptr. Outputs start as NaN, so an entry the cost
// function forgot to write fails every comparison.
struct Evaluation {
  bool ok = false;
  std::vector<bool> requested;
  std::vector<double> residuals;
  std::vector<std::vector<double>> jacobians;  // row-major, num_residuals x block size
};

inline Evaluation EvaluateCost(const ceres::CostFunction& cost,
                               const std::vector<const double*>& params,
                               const std::vector<bool>& requested) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  Evaluation eval;
  eval.requested = requested;
  eval.requested.resize(sizes.size(), false);
  eval.residuals.assign(cost.num_residuals(), nan);
  eval.jacobians.resize(sizes.size());
  std::vector<double*> blocks(sizes.size(), nullptr);
  for (size_t i = 0; i < sizes.size(); ++i) {
    eval.jacobians[i].assign(cost.num_residuals() * sizes[i], nan);
    if (eval.requested[i]) blocks[i] = eval.jacobians[i].data();
  }
  eval.ok = cost.Evaluate(params.data(), eval.residuals.data(),
                          requested.empty() ? nullptr : blocks.data());
  return eval;
}

// Residuals and every Jacobian block requested in both evaluations agree to `tolerance`
// (Jacobian entries relative to max(|a|, |b|, jacobian_floor)).
inline void ExpectEvaluationsAgree(const Evaluation& expected, const Evaluation& actual,
                                   double tolerance, double jacobian_floor = 1e-12) {
  ASSERT_EQ(expected.ok, actual.ok);
  if (!expected.ok) return;  // nothing is defined where Evaluate fails
  ASSERT_EQ(expected.residuals.size(), actual.residuals.size());
  for (size_t k = 0; k < expected.residuals.size(); ++k) {
    EXPECT_LE(RelativeError(expected.residuals[k], actual.residuals[k]), tolerance)
        << "residual " << k << ": " << expected.residuals[k] << " vs " << actual.residuals[k];
  }
  for (size_t b = 0; b < expected.jacobians.size(); ++b) {
    if (!expected.requested[b] || !actual.requested[b]) continue;
    const size_t cols = expected.jacobians[b].size() / expected.residuals.size();
    for (size_t k = 0; k < expected.jacobians[b].size(); ++k) {
      EXPECT_LE(RelativeError(expected.jacobians[b][k], actual.jacobians[b][k], jacobian_floor),
                tolerance)
          << "jacobian block " << b << " (" << k / cols << ", " << k % cols
          << "): " << expected.jacobians[b][k] << " vs " << actual.jacobians[b][k];
    }
  }
}

// ceres::GradientChecker (Ridders' finite differences) on `cost`; the log on failure.
inline void ExpectGradientCheckerPasses(const ceres::CostFunction& cost,
                                        const std::vector<const double*>& params,
                                        const ceres::NumericDiffOptions& options = {}) {
  // The typed null pointer picks the Manifold constructor (Ceres 2.1 has two).
  const ceres::GradientChecker checker(
      &cost, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr), options);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(params.data(), 1e-6, &results)) << results.error_log;
}

// The reference (autodiff) and the hand-coded cost give the same residuals and Jacobian
// blocks at `params`, to `tolerance` relative.
inline void ExpectCostsAgree(const ceres::CostFunction& reference,
                             const ceres::CostFunction& actual,
                             const std::vector<const double*>& params, double tolerance) {
  const std::vector<bool> all(params.size(), true);
  const Evaluation expected = EvaluateCost(reference, params, all);
  ASSERT_TRUE(expected.ok);
  ExpectEvaluationsAgree(expected, EvaluateCost(actual, params, all), tolerance);
}

// Requesting any subset of the Jacobian blocks, or none (jacobians == nullptr), gives the full
// evaluation's residuals and requested blocks bit for bit.
inline void ExpectPartialRequestsAgree(const ceres::CostFunction& cost,
                                       const std::vector<const double*>& params) {
  const size_t n = params.size();
  const Evaluation full = EvaluateCost(cost, params, std::vector<bool>(n, true));
  ASSERT_TRUE(full.ok);
  std::vector<std::vector<bool>> masks = {{}};  // {} = jacobians == nullptr
  for (size_t bits = 0; bits + 1 < (size_t{1} << n); ++bits) {
    std::vector<bool> mask(n);
    for (size_t i = 0; i < n; ++i) mask[i] = (bits >> i) & 1;
    masks.push_back(mask);
  }
  for (const std::vector<bool>& mask : masks) {
    SCOPED_TRACE("mask of size " + std::to_string(mask.size()));
    ExpectEvaluationsAgree(full, EvaluateCost(cost, params, mask), 0.0);
  }
}

inline Complex RandomUnit(std::mt19937* rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  return std::polar(1.0, angle(*rng));
}

// e_f, e_g random unit complex numbers, t_fg = conj(e_f) e_g as in mesh_geometry.cc.
inline EdgeConstants MakeEdge(Complex e_f, Complex e_g) {
  EdgeConstants edge;
  edge.e_f = e_f;
  edge.e_g = e_g;
  edge.t_fg = std::conj(e_f) * e_g;
  return edge;
}

inline EdgeConstants RandomEdge(std::mt19937* rng) {
  const Complex e_f = RandomUnit(rng);
  return MakeEdge(e_f, RandomUnit(rng));
}

inline Face MakeFace(Complex alpha, Complex beta) {
  return {alpha.real(), alpha.imag(), beta.real(), beta.imag()};
}

inline Complex RandomComplex(std::mt19937* rng, double magnitude = 1.0) {
  std::uniform_real_distribution<double> u(-2.0 * magnitude, 2.0 * magnitude);
  const double re = u(*rng);
  return {re, u(*rng)};
}

inline Face RandomFace(std::mt19937* rng, double magnitude = 1.0) {
  const Complex alpha = RandomComplex(rng, magnitude);
  return MakeFace(alpha, RandomComplex(rng, magnitude));
}

inline Complex Alpha(const Face& z) { return {z[0], z[1]}; }
inline Complex Beta(const Face& z) { return {z[2], z[3]}; }

// x = <v, e> = Re(v conj(e)) (Eq. 8, docs/paper_notes.md item 2).
inline double Project(Complex v, Complex e) { return (v * std::conj(e)).real(); }

// An edge and the two faces' fields: one evaluation point of an edge term.
struct EdgePoint {
  std::string name;
  EdgeConstants edge;
  Face z_f, z_g;
};

// Special configurations where a sign or a missing term would show.
inline std::vector<EdgePoint> TargetedEdgePoints() {
  std::mt19937 rng(7);
  std::vector<EdgePoint> points;
  const auto add = [&](const std::string& name, const EdgeConstants& edge, const Face& z_f,
                       const Face& z_g) {
    points.push_back({name, edge, z_f, z_g});
  };
  EdgeConstants edge = RandomEdge(&rng);
  const Complex i(0.0, 1.0);
  // alpha_f perpendicular to the edge: x_f = 0.
  add("x_f = 0", edge, MakeFace(1.3 * i * edge.e_f, RandomComplex(&rng)), RandomFace(&rng));
  edge = RandomEdge(&rng);
  add("y_f = 0 and x_g = 0", edge, MakeFace(RandomComplex(&rng), -0.7 * i * edge.e_f),
      MakeFace(2.1 * i * edge.e_g, RandomComplex(&rng)));
  edge = RandomEdge(&rng);
  add("x = y = 0 on g", edge, RandomFace(&rng), MakeFace(0.4 * i * edge.e_g, -1.9 * i * edge.e_g));
  edge = RandomEdge(&rng);
  {
    const Complex a_f = RandomComplex(&rng), a_g = RandomComplex(&rng);
    add("beta = i alpha on both faces", edge, MakeFace(a_f, i * a_f), MakeFace(a_g, i * a_g));
    add("alpha == beta on f", edge, MakeFace(a_f, a_f), RandomFace(&rng));
  }
  add("zero field on g", RandomEdge(&rng), RandomFace(&rng), Face{0.0, 0.0, 0.0, 0.0});
  add("axis-aligned edges e_f = 1, e_g = i", MakeEdge(1.0, i), RandomFace(&rng), RandomFace(&rng));
  add("axis-aligned edges e_f = -i, e_g = -1", MakeEdge(-i, -1.0), RandomFace(&rng),
      RandomFace(&rng));
  add("small magnitudes (1e-3)", RandomEdge(&rng), RandomFace(&rng, 1e-3), RandomFace(&rng, 1e-3));
  add("large magnitudes (1e3)", RandomEdge(&rng), RandomFace(&rng, 1e3), RandomFace(&rng, 1e3));
  add("mixed magnitudes (1e-2 on f, 1e2 on g)", RandomEdge(&rng), RandomFace(&rng, 1e-2),
      RandomFace(&rng, 1e2));
  {
    // A curl-free pair: the same projections on both sides (the solution set).
    edge = RandomEdge(&rng);
    const Face z_f = RandomFace(&rng);
    const double x = Project(Alpha(z_f), edge.e_f), y = Project(Beta(z_f), edge.e_f);
    add("curl-free pair", edge, z_f, MakeFace((x + 0.8 * i) * edge.e_g, (y - 1.4 * i) * edge.e_g));
  }
  return points;
}

}  // namespace test
}  // namespace ipvf

#endif  // IPVF_TESTS_COST_FUNCTION_TEST_UTIL_H_
