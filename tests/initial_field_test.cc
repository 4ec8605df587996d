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

  // ComputeInitialField on this mesh; a failure fails the test.
  FrameField Initial(const std::vector<FaceConstraint>* constraints, InitialFieldInfo* info,
                     bool partial_holds_length = false) const {
    FrameField field;
    std::string error;
    EXPECT_TRUE(ComputeInitialField(geometry, components, num_components, *constraints,
                                    partial_holds_length, &field, info, &error))
        << error;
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

TEST(InitialFieldTest, ConstraintsAreMetExactlyAtTheirOwnLength) {
  Fixture fx(
      test::MakeGridMesh(6, 6, [](double x, double y) { return 0.3 * std::sin(3 * x) * y; }));
  std::vector<FaceConstraint> c(3);
  c[0] = {0, true, Complex(1.0, 0.2), Complex(-0.1, 0.8)};
  c[1] = {40, false, Complex(0.5, 0.7), Complex()};
  c[2] = {71, true, Complex(0.0, 1.1), Complex(-0.9, 0.1)};
  const std::vector<FaceConstraint> given = c;
  InitialFieldInfo info;
  const FrameField field = fx.Initial(&c, &info, /*partial_holds_length=*/true);
  EXPECT_EQ(info.constrained_components, 1);
  ASSERT_EQ(info.component_scale.size(), 1u);
  EXPECT_EQ(info.component_scale[0], 1.0);  // the field is not rescaled away from them
  for (size_t k = 0; k < c.size(); ++k) {
    EXPECT_EQ(field.alpha(c[k].face), given[k].alpha);
    if (c[k].full) {
      EXPECT_EQ(field.beta(c[k].face), given[k].beta);
    }
  }
  for (int f = 0; f < field.num_faces(); ++f) EXPECT_GT(field.orientation(f), 0.0);
  // The full constraints alone hold the scale as well: the same field.
  InitialFieldInfo full_only;
  const FrameField same = fx.Initial(&c, &full_only, /*partial_holds_length=*/false);
  EXPECT_EQ(full_only.component_scale[0], 1.0);
  EXPECT_EQ(same.data(), field.data());
}

// Direction-only partial constraints say nothing about length: the field is at unit mean
// length, with the constrained direction kept.
TEST(InitialFieldTest, DirectionOnlyPartialConstraintsLeaveTheFieldAtUnitMeanLength) {
  Fixture fx(
      test::MakeGridMesh(6, 6, [](double x, double y) { return 0.3 * std::sin(3 * x) * y; }));
  const std::vector<FaceConstraint> c = {{3, false, Complex(0.5, 0.7), Complex()},
                                         {50, false, Complex(-0.2, 0.9), Complex()}};
  InitialFieldInfo info;
  const FrameField field = fx.Initial(&c, &info, /*partial_holds_length=*/false);
  EXPECT_NEAR(field.MeanLength(), 1.0, 1e-12);
  for (const FaceConstraint& fc : c)
    EXPECT_NEAR(std::arg(field.alpha(fc.face) / fc.alpha), 0.0, 1e-12);
  // Held as vectors (Eq. 23), the same constraints are met at their length.
  const FrameField vector = fx.Initial(&c, &info, /*partial_holds_length=*/true);
  for (const FaceConstraint& fc : c) EXPECT_EQ(vector.alpha(fc.face), fc.alpha);
}

// A field from elsewhere (--init_field) is brought to the constraints' length on a component
// with constraints, and to unit mean length on a component without.
TEST(ScaleToConstraintsTest, ConstrainedComponentsTakeTheConstraintsLengthOthersUnitMean) {
  const int n = 6;
  FrameField field(n);
  for (int f = 0; f < n; ++f) field.set(f, Complex(3.0 + f, 0.0), Complex(0.0, 2.0 + f));
  const std::vector<int> component = {0, 0, 0, 1, 1, 1};
  // Component 0: a full constraint on face 1 (lengths 1 and 2) and a partial one on face 2
  // (length 3); component 1 has none.
  const std::vector<FaceConstraint> c = {{1, true, Complex(1.0, 0.0), Complex(0.0, 2.0)},
                                         {2, false, Complex(0.0, 3.0), Complex()}};
  const FrameField before = field;
  FrameField direction_only = field;
  const std::vector<double> scale =
      ScaleToConstraints(component, 2, c, /*partial_holds_length=*/true, &field);
  ASSERT_EQ(scale.size(), 2u);
  // Component 0: the constrained vectors have lengths 4 + 3 (face 1) and 5 (face 2's alpha).
  EXPECT_NEAR(scale[0], (1.0 + 2.0 + 3.0) / (4.0 + 3.0 + 5.0), 1e-15);
  // Component 1: mean length (6 + 5 + 7 + 6 + 8 + 7) / 6 = 6.5 becomes 1.
  EXPECT_NEAR(scale[1], 1.0 / 6.5, 1e-15);
  for (int f = 0; f < n; ++f) {
    EXPECT_NEAR(std::abs(field.alpha(f) - scale[component[f]] * before.alpha(f)), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(field.beta(f) - scale[component[f]] * before.beta(f)), 0.0, 1e-14);
  }
  double mean = 0.0;
  for (int f = 3; f < n; ++f) mean += std::abs(field.alpha(f)) + std::abs(field.beta(f));
  EXPECT_NEAR(mean / 6.0, 1.0, 1e-14);
  // With direction-only partial constraints only face 1's full constraint holds a length.
  const std::vector<double> full_only =
      ScaleToConstraints(component, 2, c, /*partial_holds_length=*/false, &direction_only);
  EXPECT_NEAR(full_only[0], (1.0 + 2.0) / (4.0 + 3.0), 1e-15);
  EXPECT_NEAR(full_only[1], scale[1], 1e-15);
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
