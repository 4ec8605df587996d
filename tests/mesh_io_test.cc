// ipvf's PLY reader (src/mesh/mesh_io.h; the OBJ/OFF error cases are in mesh_validation_test):
// the same mesh as ASCII, binary little endian and binary big endian, with the extra properties
// and elements real files carry (normals, colors, MeshLab's per-corner texcoord list, an edge
// element), gives the same polygon soup, and ReadTriMesh keeps every face of such a file (OpenMesh
// 9's PLY reader, which ipvf used before, read 1 of 2 faces of a file with a texcoord list).
#include "mesh/mesh_io.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace ipvf {
namespace {

const std::vector<std::array<double, 3>> kPoints = {
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, -0.25}, {0.5, 1.5, 1}};
const std::vector<std::vector<int>> kPolygons = {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}};

// The header of the test mesh: float x y z, then normals and a color nobody asks for; faces with
// uchar/int indices and a texcoord list; an edge element in between.
std::string Header(const std::string& format) {
  return "ply\nformat " + format +
         " 1.0\ncomment made by mesh_io_test\nelement vertex 5\nproperty float32 x\n"
         "property float y\nproperty float z\nproperty float nx\nproperty float ny\n"
         "property float nz\nproperty uchar red\nelement edge 1\nproperty int vertex1\n"
         "property int vertex2\nelement face 3\nproperty list uint8 int32 vertex_indices\n"
         "property list uchar float texcoord\nproperty int flags\nend_header\n";
}

std::string Ascii() {
  std::string s = Header("ascii");
  for (const auto& p : kPoints)
    s += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) +
         " 0 0 1 255\n";
  s += "0 1\n";
  for (const auto& f : kPolygons) {
    s += "3";
    for (int v : f) s += " " + std::to_string(v);
    s += " 6 0.1 0.2 0.3 0.4 0.5 0.6 7\r\n";  // a CRLF line too
  }
  return s;
}

template <typename T>
void Put(std::string* out, T value, bool big_endian) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // this machine is little endian (checked below)
  if (big_endian)
    for (size_t k = sizeof(T); k-- > 0;) out->push_back(static_cast<char>(bytes[k]));
  else
    for (size_t k = 0; k < sizeof(T); ++k) out->push_back(static_cast<char>(bytes[k]));
}

std::string Binary(bool big_endian) {
  std::string s = Header(big_endian ? "binary_big_endian" : "binary_little_endian");
  for (const auto& p : kPoints) {
    for (double x : p) Put<float>(&s, static_cast<float>(x), big_endian);
    for (float n : {0.0f, 0.0f, 1.0f}) Put<float>(&s, n, big_endian);
    Put<uint8_t>(&s, 255, big_endian);
  }
  Put<int32_t>(&s, 0, big_endian);
  Put<int32_t>(&s, 1, big_endian);
  for (const auto& f : kPolygons) {
    Put<uint8_t>(&s, 3, big_endian);
    for (int v : f) Put<int32_t>(&s, v, big_endian);
    Put<uint8_t>(&s, 6, big_endian);
    for (int k = 0; k < 6; ++k) Put<float>(&s, 0.1f * k, big_endian);
    Put<int32_t>(&s, 7, big_endian);
  }
  return s;
}

std::string Write(const std::string& name, const std::string& content) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

void ExpectTheTestMesh(const PolygonSoup& soup) {
  ASSERT_EQ(soup.points.size(), kPoints.size());
  for (size_t v = 0; v < kPoints.size(); ++v)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(soup.points[v][d], kPoints[v][d]) << v;
  EXPECT_EQ(soup.polygons, kPolygons);
}

TEST(MeshIoTest, AsciiAndBothBinaryByteOrdersGiveTheSameMesh) {
  const uint16_t one = 1;
  unsigned char low;
  std::memcpy(&low, &one, 1);
  ASSERT_EQ(low, 1) << "the binary writer here assumes a little-endian machine";
  for (const auto& [name, content] :
       {std::pair<std::string, std::string>{"mesh_ascii.ply", Ascii()},
        {"mesh_le.ply", Binary(false)},
        {"mesh_be.ply", Binary(true)}}) {
    SCOPED_TRACE(name);
    PolygonSoup soup;
    std::string error;
    ASSERT_TRUE(ReadPly(Write(name, content), &soup, &error)) << error;
    ExpectTheTestMesh(soup);
  }
  // ASCII keeps line numbers for the validation's messages: the header has 19 lines.
  PolygonSoup soup;
  std::string error;
  ASSERT_TRUE(ReadPly(Write("mesh_ascii.ply", Ascii()), &soup, &error));
  EXPECT_EQ(soup.point_line[0], 20);
  EXPECT_EQ(soup.polygon_line[2], 28);
}

TEST(MeshIoTest, ReadTriMeshKeepsEveryFaceOfAFileWithCornerTexcoords) {
  // ReadTriMesh reads .ply with ReadPly; OpenMesh 9's reader read 1 of 2 such faces.
  TriMesh mesh;
  std::string error;
  ASSERT_TRUE(ReadTriMesh(Write("texcoords.ply", Ascii()), &mesh, &error)) << error;
  EXPECT_EQ(mesh.n_faces(), 3u);
  EXPECT_EQ(mesh.n_vertices(), 5u);
}

TEST(MeshIoTest, MalformedFilesGiveOneLine) {
  struct Case {
    std::string content, message;
  };
  const std::string ascii = Ascii();
  const std::string binary = Binary(false);
  const std::vector<Case> cases = {
      {"OFF\n", ": not a PLY file (the first line is not 'ply')"},
      {"ply\nformat ascii 2.0\n", ":2: PLY header: expected 'format <type> 1.0'"},
      {"ply\nformat utf8 1.0\n", ":2: PLY header: unknown format 'utf8'"},
      {"ply\nformat ascii 1.0\nelement vertex 3\n",
       ":3: PLY header: the file ends before 'end_header'"},
      {"ply\nformat ascii 1.0\nproperty float x\n",
       ":3: PLY header: a property before any element"},
      {"ply\nformat ascii 1.0\nelement vertex -2\n",
       ":3: PLY header: expected 'element <name> <count>'"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\n",
       ":4: PLY header: expected 'property <type> <name>' or 'property list <integer type> "
       "<type> <name>'"},
      {"ply\nformat ascii 1.0\nend_header\n", ": PLY: no vertex element"},
      {"ply\nend_header\n", ":2: PLY header: no 'format' line"},
      {ascii.substr(0, ascii.size() - 20), ": PLY: the file ends after 2 of 3 face items"},
      {std::string(ascii).replace(ascii.rfind("0.6"), 3, "0.6x"),
       ":28: PLY face 2: unparsable number '0.6x'"},
      {binary.substr(0, binary.size() - 3), ": PLY: the file ends after 2 of 3 face items"},
      {std::string(ascii).replace(ascii.find("property list uint8 int32 vertex_indices"), 40,
                                  "property list uint8 int32 vertex_indexes"),
       ": PLY: the face element has no integer list 'vertex_indices'"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string path = Write("bad_" + std::to_string(i) + ".ply", cases[i].content);
    PolygonSoup soup;
    std::string error;
    EXPECT_FALSE(ReadPly(path, &soup, &error)) << i;
    EXPECT_EQ(error, path + cases[i].message) << i;  // ": what" or ":line: what"
  }
  // A list length that no file of this size can hold is refused before allocating.
  std::string huge = Header("binary_little_endian");
  huge.replace(huge.find("list uint8 int32"), 16, "list int32 int32");
  PolygonSoup soup;
  std::string error;
  std::string body = binary.substr(Header("binary_little_endian").size(), 5 * 25 + 8);
  Put<int32_t>(&body, 1 << 30, false);
  EXPECT_FALSE(ReadPly(Write("huge_list.ply", huge + body), &soup, &error));
  EXPECT_NE(error.find("a list of 1073741824 values"), std::string::npos) << error;
}

}  // namespace
}  // namespace ipvf
