#include "field/initial_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cost_functions/smoothness_term.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

// Unweighted Eq. 18 energy, from the solver's own residual (reference for smoothness).
double SmoothnessEnergy(const MeshGeometry& g, const FrameField& field) {
  double e = 0.0;
  for (const InteriorEdge& edge : g.interior_edges) {
    double r[4];
    SmoothnessResidual(field.face(edge.f), field.face(edge.g), edge.constants, 1.0, r);
    for (double v : r) e += v * v;
  }
  return e;
}

struct Fixture {
  explicit Fixture(TriMesh m) : mesh(std::move(m)) {
    std::string error;
    EXPECT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error));
    num_components = FaceComponents(mesh, &components);
  }
  TriMesh mesh;
  MeshGeometry geometry;
  std::vector<int> components;
  int num_components = 0;

  // ComputeInitialField on this mesh (constraints rescaled in place); a failure fails the test.
  FrameField Initial(std::vector<FaceConstraint>* constraints, InitialFieldInfo* info) const {
    FrameField field;
    std::string error;
    EXPECT_TRUE(ComputeInitialField(geometry, components, num_components, *constraints, &field,
                                    info, &error))
        << error;
    ScaleConstraints(info->component_scale, components, constraints);
    return field;
  }
};

TEST(InitialFieldTest, NoConstraintsGivesUnitCrossFieldParallelOnAFlatPatch) {
  Fixture fx(test::MakeGridMesh(8, 8, [](double, double) { return 0.0; }));
  std::vector<FaceConstraint> none;
  InitialFieldInfo info;
  const FrameField field = fx.Initial(&none, &info);
  EXPECT_EQ(info.cross_field_components, 1);
  EXPECT_NEAR(field.MeanLength(), 1.0, 1e-12);
  for (int f = 0; f < field.num_faces(); ++f) {
    EXPECT_NEAR(std::abs(field.beta(f) - Complex(0, 1) * field.alpha(f)), 0.0, 1e-12);
    EXPECT_GT(field.orientation(f), 0.0);
  }
  // Flat: a parallel cross field exists, so the smoothest one has (numerically) zero energy.
  EXPECT_LT(SmoothnessEnergy(fx.geometry, field), 1e-12);
}

TEST(InitialFieldTest, CrossFieldIsSmootherThanPerturbedOnesOnACurvedTorus) {
  Fixture fx(test::MakeTorusMesh(2.0, 0.8, 24, 12));
  std::vector<FaceConstraint> none;
  InitialFieldInfo info;
  const FrameField field = fx.Initial(&none, &info);
  const double e0 = SmoothnessEnergy(fx.geometry, field);
  // The eigenvector minimizes the Rayleigh quotient: perturbations with the same mean length
  // cannot have lower energy per squared length.
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 0.05);
  for (int trial = 0; trial < 5; ++trial) {
    FrameField p = field;
    for (int f = 0; f < p.num_faces(); ++f) {
      const Complex a = p.alpha(f) * std::polar(1.0, n(rng));
      p.set(f, a, Complex(0, 1) * a);
    }
    EXPECT_GT(SmoothnessEnergy(fx.geometry, p), e0);
  }
}

TEST(InitialFieldTest, ConstraintsAreMetExactly) {
  Fixture fx(
      test::MakeGridMesh(6, 6, [](double x, double y) { return 0.3 * std::sin(3 * x) * y; }));
  std::vector<FaceConstraint> c(3);
  c[0] = {0, true, Complex(1.0, 0.2), Complex(-0.1, 0.8)};
  c[1] = {40, false, Complex(0.5, 0.7), Complex()};
  c[2] = {71, true, Complex(0.0, 1.1), Complex(-0.9, 0.1)};
  std::vector<FaceConstraint> scaled = c;
  InitialFieldInfo info;
  const FrameField field = fx.Initial(&scaled, &info);
  EXPECT_EQ(info.constrained_components, 1);
  EXPECT_NEAR(field.MeanLength(), 1.0, 1e-12);
  const double s = std::abs(scaled[0].alpha) / std::abs(c[0].alpha);  // one common factor
  for (size_t k = 0; k < c.size(); ++k) {
    EXPECT_NEAR(std::abs(scaled[k].alpha - s * c[k].alpha), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(field.alpha(c[k].face) - scaled[k].alpha), 0.0, 1e-12);
    if (c[k].full) {
      EXPECT_NEAR(std::abs(field.beta(c[k].face) - scaled[k].beta), 0.0, 1e-12);
    }
  }
  for (int f = 0; f < field.num_faces(); ++f) EXPECT_GT(field.orientation(f), 0.0);
}

TEST(InitialFieldTest, InterpolatesTheCoefficientsHarmonically) {
  // Two full constraints with the same frame on a flat patch: the interpolant is that frame
  // everywhere (the coefficient field is parallel, zero energy).
  Fixture fx(test::MakeGridMesh(5, 5, [](double, double) { return 0.0; }));
  const Complex a(1.0, 0.0), b(0.3, 0.9);
  std::vector<FaceConstraint> c = {{0, true, a, b}, {49, true, a, b}};
  // Express in each face's frame: the two faces' frames differ, so transport a world frame.
  for (FaceConstraint& fc : c) {
    fc.alpha = fx.geometry.ToLocal(fc.face, Eigen::Vector3d(1, 0, 0));
    fc.beta = fx.geometry.ToLocal(fc.face, Eigen::Vector3d(0.3, 0.9, 0));
    if (std::imag(fc.beta * std::conj(fc.alpha)) < 0) fc.beta = -fc.beta;
  }
  InitialFieldInfo info;
  const FrameField field = fx.Initial(&c, &info);
  EXPECT_LT(SmoothnessEnergy(fx.geometry, field), 1e-12);
}

TEST(InitialFieldTest, RepairOrientationFlipsAndNudges) {
  FrameField field(3);
  field.set(0, Complex(1, 0), Complex(0, -1));   // reversed: flip beta
  field.set(1, Complex(1, 0), Complex(2, 0));    // parallel: nudge
  field.set(2, Complex(1, 0), Complex(0.2, 1));  // fine
  EXPECT_EQ(RepairOrientation(&field), 1);
  for (int f = 0; f < 3; ++f) EXPECT_GT(field.orientation(f), 0.0);
  EXPECT_NEAR(std::abs(field.beta(0) - Complex(0, 1)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(field.beta(1)), 2.0, 1e-15);
}

TEST(PerturbFieldTest, MovesEachFreeVectorByTheFractionOfItsLengthReproducibly) {
  const int n = 500;
  FrameField field(n), again(n);
  for (int f = 0; f < n; ++f) {
    const Complex a = std::polar(1.0 + f % 3, 0.01 * f);
    field.set(f, a, Complex(0.0, 1.0) * a * 0.5);
    again.set(f, field.alpha(f), field.beta(f));
  }
  const FrameField before = field;
  std::vector<bool> keep(n, false);
  keep[7] = keep[123] = true;
  EXPECT_EQ(PerturbField(0.5, 42, keep, &field), n - 2);
  EXPECT_EQ(PerturbField(0.5, 42, keep, &again), n - 2);
  EXPECT_EQ(field.data(), again.data());  // same seed, same field
  double mean_turn = 0.0;
  for (int f = 0; f < n; ++f) {
    if (keep[f]) {
      EXPECT_EQ(field.alpha(f), before.alpha(f));
      EXPECT_EQ(field.beta(f), before.beta(f));
      continue;
    }
    EXPECT_NEAR(std::abs(field.alpha(f) - before.alpha(f)), 0.5 * std::abs(before.alpha(f)), 1e-12);
    EXPECT_NEAR(std::abs(field.beta(f) - before.beta(f)), 0.5 * std::abs(before.beta(f)), 1e-12);
    EXPECT_GT(field.orientation(f), 0.0);
    mean_turn += std::abs(std::arg(field.alpha(f) / before.alpha(f)));
  }
  // Directions uniform: alpha turns by atan2(0.5 sin t, 1 + 0.5 cos t), 0.328 rad on average.
  mean_turn /= n - 2;
  EXPECT_NEAR(mean_turn, 0.328, 0.03);
  FrameField other = before;
  PerturbField(0.5, 43, keep, &other);
  EXPECT_NE(other.data(), field.data());
}

}  // namespace
}  // namespace ipvf
