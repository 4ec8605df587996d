#include "field/field_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "test_meshes.h"

namespace ipvf {
namespace {

std::string WriteTemp(const std::string& name, const std::string& content) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

class FieldIoTest : public testing::Test {
 protected:
  void SetUp() override {
    mesh_ = test::MakeGridMesh(3, 2, [](double x, double y) { return 0.2 * x * x - 0.1 * y; });
    std::string error;
    ASSERT_TRUE(ComputeMeshGeometry(mesh_, &geometry_, &error));
    field_ = FrameField(geometry_.num_faces());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int f = 0; f < geometry_.num_faces(); ++f) {
      const std::complex<double> a(u(rng), u(rng));
      field_.set(f, a, a * std::complex<double>(0.2, 0.9 + 0.1 * u(rng)));
    }
  }
  TriMesh mesh_;
  MeshGeometry geometry_;
  FrameField field_;
};

TEST_F(FieldIoTest, RawFieldRoundTrip) {
  const std::string path = WriteTemp("round.rawfield", FormatRawField(field_, geometry_));
  RawField raw;
  std::string error;
  ASSERT_TRUE(ReadRawField(path, &raw, &error)) << error;
  EXPECT_EQ(raw.n, 4);
  FrameField back;
  ASSERT_TRUE(RawFieldToFrameField(raw, geometry_, path, &back, &error)) << error;
  for (int f = 0; f < field_.num_faces(); ++f) {
    EXPECT_NEAR(std::abs(back.alpha(f) - field_.alpha(f)), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(back.beta(f) - field_.beta(f)), 0.0, 1e-14);
  }
}

TEST_F(FieldIoTest, RoundTripOfLongAndShortVectors) {
  // |beta| cos(angle) > |alpha|: by dot product, -beta looks more opposite to alpha than
  // -alpha does (ipvf once failed to read its own field of horsers.off for this).
  FrameField field(geometry_.num_faces());
  for (int f = 0; f < geometry_.num_faces(); ++f) {
    const std::complex<double> a = std::polar(0.5, 0.3 * f);
    field.set(f, f % 2 ? a : a * 1.7, a * std::complex<double>(f % 2 ? 1.5 : 0.2, 0.8));
  }
  const std::string path = WriteTemp("long_short.rawfield", FormatRawField(field, geometry_));
  RawField raw;
  FrameField back;
  std::string error;
  ASSERT_TRUE(ReadRawField(path, &raw, &error)) << error;
  ASSERT_TRUE(RawFieldToFrameField(raw, geometry_, path, &back, &error)) << error;
  for (int f = 0; f < field.num_faces(); ++f) {
    EXPECT_NEAR(std::abs(back.alpha(f) - field.alpha(f)), 0.0, 1e-14) << f;
    EXPECT_NEAR(std::abs(back.beta(f) - field.beta(f)), 0.0, 1e-14) << f;
  }
}

TEST_F(FieldIoTest, UnorderedVectorsGiveTheSameFrameUpToItsSymmetry) {
  // Shuffle the 4 vectors per face: the frame {a, b, -a, -b} must be recovered as a set with
  // counter-clockwise order.
  RawField raw;
  raw.n = 4;
  std::mt19937 rng(3);
  for (int f = 0; f < field_.num_faces(); ++f) {
    const Eigen::Vector3d a = geometry_.ToWorld(f, field_.alpha(f));
    const Eigen::Vector3d b = geometry_.ToWorld(f, field_.beta(f));
    std::vector<Eigen::Vector3d> v = {a, b, -a, -b};
    std::shuffle(v.begin(), v.end(), rng);
    raw.vectors.push_back(v);
  }
  FrameField back;
  std::string error;
  ASSERT_TRUE(RawFieldToFrameField(raw, geometry_, "x", &back, &error)) << error;
  for (int f = 0; f < field_.num_faces(); ++f) {
    EXPECT_GT(back.orientation(f), 0.0);
    const std::complex<double> a = field_.alpha(f), b = field_.beta(f);
    const std::complex<double> cyc[4][2] = {{a, b}, {b, -a}, {-a, -b}, {-b, a}};
    double best = 1e9;
    for (auto& c : cyc)
      best = std::min(best, std::abs(back.alpha(f) - c[0]) + std::abs(back.beta(f) - c[1]));
    EXPECT_LT(best, 1e-13);
  }
}

// A 6-field (docs/n_polyvectors.md) goes out as Directional's N = 6 and comes back as the same
// alpha and beta; shuffled, as one of the six rotations of its cyclic set (alpha = V_j, beta =
// V_j+2); a raw 6-field whose three line fields do not sum to zero is refused, naming the face.
TEST_F(FieldIoTest, SixFieldRoundTrip) {
  const std::string text = FormatSixRawField(field_, geometry_);
  EXPECT_EQ(text.substr(0, text.find('\n')), "6 " + std::to_string(field_.num_faces()));
  const std::string path = WriteTemp("six.rawfield", text);
  RawField raw;
  std::string error;
  ASSERT_TRUE(ReadRawField(path, &raw, &error)) << error;
  ASSERT_EQ(raw.n, 6);
  FrameField back;
  ASSERT_TRUE(RawFieldToSixField(raw, geometry_, path, &back, &error)) << error;
  for (int f = 0; f < field_.num_faces(); ++f) {
    EXPECT_NEAR(std::abs(back.alpha(f) - field_.alpha(f)), 0.0, 1e-14) << f;
    EXPECT_NEAR(std::abs(back.beta(f) - field_.beta(f)), 0.0, 1e-14) << f;
  }

  std::mt19937 rng(5);
  RawField shuffled = raw;
  for (auto& v : shuffled.vectors) std::shuffle(v.begin(), v.end(), rng);
  ASSERT_TRUE(RawFieldToSixField(shuffled, geometry_, path, &back, &error)) << error;
  for (int f = 0; f < field_.num_faces(); ++f) {
    double best = 1e9;
    for (int j = 0; j < 6; ++j)
      best = std::min(best, std::abs(back.alpha(f) - SixFieldVector(field_, f, j)) +
                                std::abs(back.beta(f) - SixFieldVector(field_, f, (j + 2) % 6)));
    EXPECT_LT(best, 1e-13) << f;
  }

  RawField bent = raw;
  bent.vectors[3][1] *= 1.01;  // -gamma of face 3 longer: alpha + beta + gamma != 0
  bent.vectors[3][4] *= 1.01;
  EXPECT_FALSE(RawFieldToSixField(bent, geometry_, path, &back, &error));
  EXPECT_NE(error.find(path + ":5: face 3 is not a 6-field"), std::string::npos) << error;

  const std::string four = WriteTemp("four.rawfield", FormatRawField(field_, geometry_));
  ASSERT_TRUE(ReadRawField(four, &raw, &error)) << error;
  EXPECT_FALSE(RawFieldToSixField(raw, geometry_, four, &back, &error));
  EXPECT_NE(error.find("N = 4"), std::string::npos) << error;
}

TEST_F(FieldIoTest, RawFieldErrorsNameFileAndLine) {
  RawField raw;
  std::string error;
  EXPECT_FALSE(ReadRawField(WriteTemp("t.rawfield", "4 2\n1 2 3 4 5 6 7 8 9 10 11 12\n1 2 x\n"),
                            &raw, &error));
  EXPECT_NE(error.find("t.rawfield:3"), std::string::npos) << error;
  EXPECT_NE(error.find("'x' is not a number"), std::string::npos) << error;
  EXPECT_FALSE(ReadRawField(WriteTemp("t2.rawfield", "4 2\n1 2 3\n"), &raw, &error));
  EXPECT_NE(error.find("announces 2 faces of 4 vectors, more than the file's 10 bytes"),
            std::string::npos)
      << error;
  EXPECT_FALSE(ReadRawField(WriteTemp("t2b.rawfield", "1 2\n1 2 3 4 5\n"), &raw, &error));
  EXPECT_NE(error.find("ends early"), std::string::npos) << error;
  // A corrupt face count is refused before anything is allocated (found by fuzzing).
  EXPECT_FALSE(ReadRawField(WriteTemp("t2c.rawfield", "64 2000000000\n1 2 3\n"), &raw, &error));
  EXPECT_NE(error.find("announces 2000000000 faces"), std::string::npos) << error;
  // Wrong face count for this mesh.
  ASSERT_TRUE(ReadRawField(WriteTemp("t3.rawfield", "2 1\n1 0 0 0 1 0\n"), &raw, &error));
  FrameField back;
  EXPECT_FALSE(RawFieldToFrameField(raw, geometry_, "t3.rawfield", &back, &error));
  EXPECT_NE(error.find("has 1 faces, the mesh has"), std::string::npos) << error;
}

TEST(FfieldTest, ReadsTheBenchmarkFormat) {
  RawField raw;
  std::string error;
  const std::string path =
      WriteTemp("m.ffield",
                "# frame field\ntarget_frame\n2\nk1 k2 k1v_x k1v_y k1v_z k2v_x "
                "k2v_y k2v_z\n0.1 0.2 1 0 0 0 1 0\n0.3 0.4 0 1 0 -1 0 0\n");
  ASSERT_TRUE(ReadFfield(path, &raw, &error)) << error;
  EXPECT_EQ(raw.n, 2);
  ASSERT_EQ(raw.vectors.size(), 2u);
  EXPECT_EQ(raw.vectors[1][1], Eigen::Vector3d(-1, 0, 0));
  EXPECT_FALSE(
      ReadFfield(WriteTemp("t.ffield", "# x\n2\nheader\n0.1 0.2 1 0 0 0 1 0\n"), &raw, &error));
  EXPECT_NE(error.find("ends early"), std::string::npos) << error;
  EXPECT_FALSE(ReadFfield(WriteTemp("u.ffield", "# x\nzz\n"), &raw, &error));
  EXPECT_NE(error.find("u.ffield:2: expected the face count"), std::string::npos) << error;
}

TEST(DmatTest, AsciiIsColumnMajor) {
  Eigen::MatrixXd m;
  std::string error;
  ASSERT_TRUE(ReadDmat(WriteTemp("a.dmat", "2 3\n1\n2\n3\n4\n5\n6\n"), &m, &error)) << error;
  ASSERT_EQ(m.rows(), 3);
  ASSERT_EQ(m.cols(), 2);
  EXPECT_EQ(m(0, 0), 1);
  EXPECT_EQ(m(2, 0), 3);
  EXPECT_EQ(m(0, 1), 4);
  EXPECT_EQ(m(2, 1), 6);
}

TEST(DmatTest, Binary) {
  std::string content = "0 0\n2 2\n";
  const double values[4] = {1.5, -2.0, 3.25, 4.0};
  content.append(reinterpret_cast<const char*>(values), sizeof(values));
  Eigen::MatrixXd m;
  std::string error;
  ASSERT_TRUE(ReadDmat(WriteTemp("b.dmat", content), &m, &error)) << error;
  EXPECT_EQ(m(1, 0), -2.0);
  EXPECT_EQ(m(0, 1), 3.25);
}

TEST(DmatTest, TruncatedAndBadHeader) {
  Eigen::MatrixXd m;
  std::string error;
  EXPECT_FALSE(ReadDmat(WriteTemp("c.dmat", "1 3\n1\n2\n"), &m, &error));
  EXPECT_NE(error.find("ends early"), std::string::npos) << error;
  EXPECT_FALSE(ReadDmat(WriteTemp("d.dmat", "one two\n"), &m, &error));
  EXPECT_NE(error.find("d.dmat:1: bad DMAT header"), std::string::npos) << error;
}

TEST(DmatTest, ReadsTheAuthorsTutorialConstraints) {
  IPVF_TEST_MESH(b, "inspired_mesh_510_b.dmat");
  Eigen::MatrixXd m;
  std::string error;
  ASSERT_TRUE(ReadDmat(b, &m, &error)) << error;
  EXPECT_EQ(m.rows(), 42);
  EXPECT_EQ(m.cols(), 1);
}

}  // namespace
}  // namespace ipvf
