#include "field/constraints.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_meshes.h"

namespace ipvf {
namespace {

class ConstraintsTest : public testing::Test {
 protected:
  void SetUp() override {
    mesh_ = test::MakeGridMesh(2, 2, [](double x, double y) { return 0.0; });
    std::string error;
    ASSERT_TRUE(ComputeMeshGeometry(mesh_, &geometry_, &error));
  }
  std::string Write(const std::string& content) {
    // One folder per test: ctest runs the tests of this fixture in parallel processes.
    const std::string dir = testing::TempDir() + "/constraints_" +
                            testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/c.constraints";
    std::ofstream(path) << content;
    return path;
  }
  bool Prepare(const std::string& content, std::vector<FaceConstraint>* out, std::string* error) {
    std::vector<RawConstraint> raw;
    const std::string path = Write(content);
    if (!ParseConstraintsText(path, &raw, error)) return false;
    return PrepareConstraints(raw, geometry_, path, out, error);
  }
  TriMesh mesh_;
  MeshGeometry geometry_;
};

TEST_F(ConstraintsTest, ParsesPartialAndFullWithComments) {
  std::vector<FaceConstraint> c;
  std::string error;
  ASSERT_TRUE(Prepare("# header\n0 1 0 0   # partial\n\n3 1 0 0 0 1 0\n", &c, &error)) << error;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FALSE(c[0].full);
  EXPECT_TRUE(c[1].full);
  EXPECT_EQ(c[1].face, 3);
}

TEST_F(ConstraintsTest, RotatesByQuarterTurnToGradientConvention) {
  // Iso-line direction +x in the plane z = 0 (normal +z): the gradient is +y (paper §5 Note).
  std::vector<FaceConstraint> c;
  std::string error;
  ASSERT_TRUE(Prepare("1 2 0 0\n", &c, &error)) << error;
  const Eigen::Vector3d world = geometry_.ToWorld(1, c[0].alpha);
  EXPECT_NEAR(
      world.normalized().dot(Eigen::Vector3d(0, 1, 0)) * (geometry_.face_n[1].z() > 0 ? 1 : -1),
      1.0, 1e-12);
  EXPECT_NEAR(std::abs(c[0].alpha), 1.0, 1e-12);  // unit mean length
}

TEST_F(ConstraintsTest, FullConstraintIsOrderedCounterClockwise) {
  std::vector<FaceConstraint> c;
  std::string error;
  ASSERT_TRUE(Prepare("0 1 0 0 0 -1 0\n2 1 0 0 0 1 0\n", &c, &error)) << error;
  for (const FaceConstraint& fc : c) EXPECT_GT(std::imag(fc.beta * std::conj(fc.alpha)), 0.0);
}

TEST_F(ConstraintsTest, ProjectsToTheFacePlane) {
  std::vector<FaceConstraint> c;
  std::string error;
  ASSERT_TRUE(Prepare("0 1 0 5\n", &c, &error)) << error;
  EXPECT_NEAR(std::abs(c[0].alpha), 1.0, 1e-12);
}

TEST_F(ConstraintsTest, ErrorsNameFileLineAndProblem) {
  std::vector<FaceConstraint> c;
  std::string error;
  EXPECT_FALSE(Prepare("0 1 0\n", &c, &error));
  EXPECT_NE(error.find("c.constraints:1: expected"), std::string::npos) << error;
  EXPECT_FALSE(Prepare("0 1 0 0\n99 1 0 0\n", &c, &error));
  EXPECT_NE(error.find(":2: face id 99 is out of range"), std::string::npos) << error;
  EXPECT_FALSE(Prepare("0 1 0 0\n0 0 1 0\n", &c, &error));
  EXPECT_NE(error.find("constrained twice"), std::string::npos) << error;
  EXPECT_FALSE(Prepare("0 0 0 1\n", &c, &error));
  EXPECT_NE(error.find("along the face normal"), std::string::npos) << error;
  EXPECT_FALSE(Prepare("0 0 0 0\n", &c, &error));
  EXPECT_NE(error.find("zero length"), std::string::npos) << error;
  EXPECT_FALSE(Prepare("0 1 0 0 2 0 0\n", &c, &error));
  EXPECT_NE(error.find("parallel"), std::string::npos) << error;
  EXPECT_FALSE(Prepare("0 1 0 nan\n", &c, &error));
  EXPECT_FALSE(Prepare("1.5 1 0 0\n", &c, &error));
  EXPECT_NE(error.find("not a non-negative integer"), std::string::npos) << error;
  EXPECT_FALSE(Prepare("0 1 0 zz\n", &c, &error));
  EXPECT_NE(error.find("'zz' is not a number"), std::string::npos) << error;
}

TEST(ConstraintsDmatTest, TutorialPairReadsAtBothLevels) {
  IPVF_TEST_MESH(b, "inspired_mesh_510_b.dmat");
  IPVF_TEST_MESH(bc, "inspired_mesh_510_bc.dmat");
  std::vector<RawConstraint> raw;
  std::string error;
  ASSERT_TRUE(ReadConstraintsDmat(b, bc, 2, &raw, &error)) << error;
  ASSERT_EQ(raw.size(), 42u);
  EXPECT_TRUE(raw[0].full);
  ASSERT_TRUE(ReadConstraintsDmat(b, bc, 1, &raw, &error)) << error;
  EXPECT_FALSE(raw[0].full);
  // Swapped files: wrong shape, clear message.
  EXPECT_FALSE(ReadConstraintsDmat(bc, b, 2, &raw, &error));
  EXPECT_NE(error.find("expected #b by 1 face ids"), std::string::npos) << error;
}

}  // namespace
}  // namespace ipvf

namespace ipvf {
namespace {

TEST(ConstraintsDmatTableTest, IdTableAndPerFaceFlags) {
  const std::string path = testing::TempDir() + "/table.dmat";
  // 2 rows x 7 columns, column-major: ids 3, 5; a = (1,0,0), (0,1,0); b = (0,1,0), (1,0,0).
  std::ofstream(path) << "7 2\n3\n5\n1\n0\n0\n1\n0\n0\n0\n1\n1\n0\n0\n0\n";
  std::vector<RawConstraint> raw;
  std::string error;
  ASSERT_TRUE(ReadConstraintsDmatTable(path, 100, 2, &raw, &error)) << error;
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_EQ(raw[1].face, 5);
  EXPECT_EQ(raw[1].a, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(raw[1].b, Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(raw[0].full);
  // The same matrix read against a 2-face mesh is not a flag table (ids are not 0/1).
  ASSERT_TRUE(ReadConstraintsDmatTable(path, 2, 1, &raw, &error)) << error;
  EXPECT_EQ(raw[0].face, 3);
  EXPECT_FALSE(raw[0].full);
}

TEST(ConstraintsDmatTableTest, SharedPerFaceTable) {
  IPVF_TEST_MESH(path, "inspired_mesh.dmat");
  std::vector<RawConstraint> raw;
  std::string error;
  ASSERT_TRUE(ReadConstraintsDmatTable(path, 4288, 2, &raw, &error)) << error;
  EXPECT_EQ(raw.size(), 84u);  // the faces flagged 1, as inspired_mesh_b.dmat lists
}

TEST_F(ConstraintsTest, WrittenConstraintsReadBackEqual) {
  std::vector<RawConstraint> raw(2);
  raw[0].face = 3;
  raw[0].a = Eigen::Vector3d(0.1, -2.0 / 3.0, 1e-17);
  raw[1].face = 0;
  raw[1].full = true;
  raw[1].a = Eigen::Vector3d(1.0, 0.0, 0.0);
  raw[1].b = Eigen::Vector3d(M_PI, -1e300, 0.0);
  std::vector<RawConstraint> back;
  std::string error;
  ASSERT_TRUE(ParseConstraintsText(Write(FormatConstraintsText(raw)), &back, &error)) << error;
  ASSERT_EQ(back.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(back[k].face, raw[k].face);
    EXPECT_EQ(back[k].full, raw[k].full);
    EXPECT_EQ(back[k].a, raw[k].a);  // %.17g: bit-exact
    if (raw[k].full) {
      EXPECT_EQ(back[k].b, raw[k].b);
    }
  }
}

}  // namespace
}  // namespace ipvf
