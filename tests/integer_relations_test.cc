// Which rounding quantities are free and which follow: fixing the free ones to any
// integers must make every other translation and singular copy an integer, checked on the
// map itself (not on the elimination's bookkeeping).
#include "quad/integer_relations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "field/initial_field.h"
#include "integrate/fixed_value_solver.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

double Fraction(Complex z) {
  return std::abs(z - Complex(std::round(z.real()), std::round(z.imag())));
}

// The smoothest cross field of a polycube slab: singularities at the cube corners, a cut graph
// with branches (genus 0) or handle loops (genus 2).
void ExpectDeterminedOnesFollow(const TriMesh& mesh, double scale) {
  MeshGeometry geometry;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &geometry, &error)) << error;
  std::vector<int> components;
  const int n = FaceComponents(mesh, &components);
  FrameField field;
  InitialFieldInfo info;
  std::vector<FaceConstraint> none;
  ASSERT_TRUE(ComputeInitialField(geometry, components, n, none, /*partial_holds_length=*/false,
                                  &field, &info, &error));
  const SeamlessSystem system(mesh, geometry, field);
  ASSERT_TRUE(system.ok()) << system.result().error;
  const Parameterization& p = system.result().param;
  std::vector<bool> singular(mesh.n_vertices(), false);
  for (int v : system.result().singularities.vertex) singular[v] = true;
  ASSERT_FALSE(system.result().singularities.vertex.empty());
  std::vector<bool> integral(p.uv.size(), false), first(p.uv.size(), false),
      seen(mesh.n_vertices());
  for (size_t c = 0; c < p.uv.size(); ++c) {
    const int v = p.vertex_of[c];
    if (!singular[v]) continue;
    integral[c] = true;
    first[c] = !seen[v];
    seen[v] = true;
  }
  const std::vector<bool> representative(p.seams.size(), true);
  const IntegerRelations relations = ComputeIntegerRelations(p, integral, first, representative);
  EXPECT_GT(relations.relations, 0);
  EXPECT_EQ(relations.unresolved, 0);
  // Free quantities at random integer values (not just the nearest): the determined ones must
  // come out integer anyway.
  FixedValueSolver solver(system, scale);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> offset(-2, 2);
  std::vector<Complex> uv;
  solver.Solve(&uv);
  int free = 0;
  for (size_t c = 0; c < p.uv.size(); ++c)
    if (integral[c] && !relations.copy_determined[c]) {
      const Complex z = uv[c];
      const Complex value(std::round(z.real()) + offset(rng), std::round(z.imag()) + offset(rng));
      ASSERT_NE(solver.Fix({false, static_cast<int>(c)}, value),
                FixedValueSolver::Added::kContradicts);
      ++free;
    }
  solver.Solve(&uv);
  for (size_t i = 0; i < p.seams.size(); ++i)
    if (!relations.translation_determined[i]) {
      const FixedValueSolver::Quantity q{true, static_cast<int>(i)};
      const Complex z = FixedValueSolver::Value(p, uv, q);
      const Complex value(std::round(z.real()) + offset(rng), std::round(z.imag()) + offset(rng));
      if (solver.Fix(q, value) != FixedValueSolver::Added::kContradicts) ++free;
      solver.Solve(&uv);
    }
  EXPECT_GT(free, 0);
  for (size_t c = 0; c < p.uv.size(); ++c)
    if (integral[c]) {
      EXPECT_LT(Fraction(uv[c]), 1e-7) << "singular copy " << c;
    }
  for (size_t i = 0; i < p.seams.size(); ++i)
    for (int j = 0; j < 2; ++j)
      EXPECT_LT(
          Fraction(uv[p.seams[i].g_side[j]] - PowI(p.seams[i].shift) * uv[p.seams[i].f_side[j]]),
          1e-7)
          << "seam edge " << i;
}

TEST(IntegerRelationsTest, Genus0SlabTranslationsFollowTheSingularities) {
  ExpectDeterminedOnesFollow(test::MakeLSlabMesh(3), 2.0);
}

TEST(IntegerRelationsTest, Genus2SlabWithHandleLoops) {
  ExpectDeterminedOnesFollow(test::MakeTwoHoledSlabMesh(3), 2.0);
}

}  // namespace
}  // namespace ipvf
