#include "integrate/matchings.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <string>

#include "field/initial_field.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;

// A flat grid with the cross field alpha^4 = (p - c)^n / |p - c|^n around the center vertex c:
// index n/4 there (n quarter turns), regular elsewhere.
Singularities FlatFieldWithIndex(int n, int* center) {
  const TriMesh mesh = test::MakeGridMesh(10, 10, [](double, double) { return 0.0; });
  MeshGeometry g;
  std::string error;
  EXPECT_TRUE(ComputeMeshGeometry(mesh, &g, &error));
  const Eigen::Vector3d c(0.5, 0.5, 0.0);
  FrameField field(g.num_faces());
  for (const auto& fh : mesh.faces()) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& vh : fh.vertices()) {
      const auto& p = mesh.point(vh);
      centroid += Eigen::Vector3d(p[0], p[1], p[2]) / 3.0;
    }
    const Eigen::Vector3d d = centroid - c;
    const double angle = n * std::atan2(d.y(), d.x()) / 4.0;
    const Complex a = g.ToLocal(fh.idx(), Eigen::Vector3d(std::cos(angle), std::sin(angle), 0));
    field.set(fh.idx(), a, Complex(0, 1) * a);
  }
  *center = 5 * 11 + 5;
  return ComputeSingularities(mesh, g, field, ComputeMatchings(mesh, g, field));
}

TEST(SingularitiesTest, SignOfTheIndexOnAFlatPatch) {
  for (int n : {1, -1, 2}) {
    int center = -1;
    const Singularities s = FlatFieldWithIndex(n, &center);
    ASSERT_EQ(s.vertex.size(), 1u) << "n = " << n;
    EXPECT_EQ(s.vertex[0], center);
    EXPECT_EQ(s.index[0], n);
    EXPECT_EQ(s.inconsistent, 0);
  }
}

// Births and cancellations between two sets of singularities, by vertex and index.
TEST(SingularitiesTest, CompareCountsBirthsAndCancellationsByVertexAndIndex) {
  Singularities before, after;
  before.vertex = {3, 7, 10, 20};
  before.index = {1, -1, 1, 2};
  after.vertex = {3, 8, 10, 21, 30};
  after.index = {1, -1, -1, 2, 1};
  // 3 stays; 7 -> 8 moves (1 gone, 1 born); 10 changes sign (1 gone, 1 born); 20 -> 21 moves;
  // 30 is new.
  const SingularityChange change = CompareSingularities(before, after);
  EXPECT_EQ(change.born, 4);
  EXPECT_EQ(change.gone, 3);
  // The counts always balance: |after| = |before| + born - gone.
  EXPECT_EQ(after.vertex.size(), before.vertex.size() + change.born - change.gone);
  const SingularityChange same = CompareSingularities(after, after);
  EXPECT_EQ(same.born, 0);
  EXPECT_EQ(same.gone, 0);
  const SingularityChange none = CompareSingularities(Singularities(), after);
  EXPECT_EQ(none.born, 5);
  EXPECT_EQ(none.gone, 0);
}

// Poincare-Hopf: on a closed mesh the indices of any frame field sum to chi (4 chi quarter
// turns). Checked on the smoothest cross field of closed meshes of genus 0 to 4.
class PoincareHopfTest : public testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(PoincareHopfTest, IndexSumIsEulerCharacteristic) {
  IPVF_TEST_MESH(path, GetParam().first);
  TriMesh mesh;
  std::string error;
  ASSERT_TRUE(ReadTriMesh(path, &mesh, &error)) << error;
  MeshGeometry g;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &g, &error)) << error;
  std::vector<int> components;
  const int n = FaceComponents(mesh, &components);
  std::vector<FaceConstraint> none;
  FrameField field;
  InitialFieldInfo info;
  ASSERT_TRUE(ComputeInitialField(g, components, n, none, /*partial_holds_length=*/false, &field,
                                  &info, &error))
      << error;
  const Singularities s = ComputeSingularities(mesh, g, field, ComputeMatchings(mesh, g, field));
  const int genus = GetParam().second;
  const int chi = static_cast<int>(mesh.n_vertices()) - static_cast<int>(mesh.n_edges()) +
                  static_cast<int>(mesh.n_faces());
  ASSERT_EQ(chi, 2 - 2 * genus);
  EXPECT_EQ(s.index_sum, 4 * chi);
  EXPECT_EQ(s.inconsistent, 0);
  EXPECT_FALSE(s.vertex.empty());
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, PoincareHopfTest,
                         testing::Values(std::make_pair("bumpy.off", 0),
                                         std::make_pair("torus.obj", 1),
                                         std::make_pair("3holes.off", 3),
                                         std::make_pair("deckel_input.off", 4),
                                         std::make_pair("fertility_tri.obj", 4)),
                         [](const auto& info) {
                           std::string name = info.param.first;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(SingularitiesTest, ProceduralTorusSumsToZero) {
  const TriMesh mesh = test::MakeTorusMesh(2.0, 0.7, 30, 12);
  MeshGeometry g;
  std::string error;
  ASSERT_TRUE(ComputeMeshGeometry(mesh, &g, &error));
  std::vector<int> components;
  const int n = FaceComponents(mesh, &components);
  std::vector<FaceConstraint> none;
  FrameField field;
  InitialFieldInfo info;
  ASSERT_TRUE(ComputeInitialField(g, components, n, none, /*partial_holds_length=*/false, &field,
                                  &info, &error));
  const Singularities s = ComputeSingularities(mesh, g, field, ComputeMatchings(mesh, g, field));
  EXPECT_EQ(s.index_sum, 0);
}

}  // namespace
}  // namespace ipvf
