// param.ply and quads.ply (src/util/ply_format.h): read back by a strict parser of the header
// and the per-corner texture coordinates here, and by ipvf's own .ply input reader
// (src/mesh/mesh_io.h, which shares no code with the writer); a run on the sample writes both,
// equal to param.obj and quads.obj.
#include "util/ply_format.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "integrate/param_io.h"
#include "mesh/mesh_io.h"
#include "mesh/tri_mesh.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

namespace fs = std::filesystem;

// An ASCII PLY file as this parser sees it: the header's element/property lines, and the data.
struct ParsedPly {
  std::vector<std::string> header;  // the lines between "format" and "end_header", comments out
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;
  std::vector<std::vector<float>> texcoords;  // per face, 2 per corner; empty without texcoord
};

ParsedPly ParsePly(const std::string& path) {
  ParsedPly ply;
  std::ifstream in(path);
  std::string line;
  EXPECT_TRUE(std::getline(in, line) && line == "ply") << path;
  EXPECT_TRUE(std::getline(in, line) && line == "format ascii 1.0") << path;
  size_t num_vertices = 0, num_faces = 0;
  bool texcoord = false;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("comment", 0) == 0) continue;
    ply.header.push_back(line);
    std::istringstream ls(line);
    std::string kind, name;
    ls >> kind;
    if (kind == "element") {
      size_t n = 0;
      ls >> name >> n;
      (name == "vertex" ? num_vertices : num_faces) = n;
    }
    if (line == "property list uchar float texcoord") texcoord = true;
  }
  EXPECT_EQ(line, "end_header");
  for (size_t i = 0; i < num_vertices && std::getline(in, line); ++i) {
    std::istringstream ls(line);
    Eigen::Vector3d p;
    EXPECT_TRUE(ls >> p.x() >> p.y() >> p.z()) << line;
    ply.vertices.push_back(p);
  }
  for (size_t i = 0; i < num_faces && std::getline(in, line); ++i) {
    std::istringstream ls(line);
    int n = 0;
    ls >> n;
    std::vector<int>& face = ply.faces.emplace_back(n);
    for (int& v : face) ls >> v;
    if (texcoord) {
      int m = 0;
      ls >> m;
      EXPECT_EQ(m, 2 * n) << line;
      std::vector<float>& t = ply.texcoords.emplace_back(m);
      for (float& x : t) ls >> x;
    }
    EXPECT_FALSE(ls.fail()) << line;
    std::string rest;
    EXPECT_FALSE(ls >> rest) << "extra numbers: " << line;
  }
  EXPECT_EQ(ply.vertices.size(), num_vertices);
  EXPECT_EQ(ply.faces.size(), num_faces);
  EXPECT_FALSE(std::getline(in, line)) << "data after the last face: " << line;
  return ply;
}

std::vector<std::string> HeaderWithTexcoords(size_t num_vertices, size_t num_faces) {
  return {"element vertex " + std::to_string(num_vertices),
          "property double x",
          "property double y",
          "property double z",
          "element face " + std::to_string(num_faces),
          "property list uchar int vertex_indices",
          "property list uchar float texcoord"};
}

PlyMesh TwoTriangles() {
  PlyMesh m;
  m.comment = "two triangles";
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.1}, {0, 1, 1.0 / 3.0}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  // A seam between the two faces: vertex 0 and 2 have different (u, v) on each side.
  m.corner_uv = {{{0, 0}, {1, 0}, {1, 1}}, {{5, 0}, {6, 1}, {5.25, 1.125}}};
  return m;
}

TEST(PlyFormatTest, PerCornerTexcoordsReadBack) {
  const std::string path = testing::TempDir() + "/two_triangles.ply";
  const PlyMesh m = TwoTriangles();
  std::ofstream(path) << FormatPly(m);
  const ParsedPly ply = ParsePly(path);
  EXPECT_EQ(ply.header, HeaderWithTexcoords(4, 2));
  ASSERT_EQ(ply.faces, m.faces);
  for (size_t v = 0; v < m.vertices.size(); ++v) EXPECT_EQ(ply.vertices[v], m.vertices[v]);
  for (size_t f = 0; f < m.faces.size(); ++f)
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(ply.texcoords[f][2 * j], static_cast<float>(m.corner_uv[f][j].x()));
      EXPECT_EQ(ply.texcoords[f][2 * j + 1], static_cast<float>(m.corner_uv[f][j].y()));
    }

  // ipvf's .ply input reader takes the file, texture coordinates and all.
  TriMesh mesh;
  std::string error;
  ASSERT_TRUE(ReadTriMesh(path, &mesh, &error)) << error;
  ASSERT_EQ(mesh.n_vertices(), 4u);
  ASSERT_EQ(mesh.n_faces(), 2u);
  for (const auto& vh : mesh.vertices())
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.point(vh)[k], m.vertices[vh.idx()][k]);
}

TEST(PlyFormatTest, PolygonsWithoutTexcoords) {
  PlyMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}, {1.5, 2, 0}};
  m.faces = {{0, 1, 4, 5}, {1, 2, 3, 6, 4}};
  const std::string path = testing::TempDir() + "/polygons.ply";
  std::ofstream(path) << FormatPly(m);
  const ParsedPly ply = ParsePly(path);
  EXPECT_EQ(ply.header.size(), 6u);  // no texcoord property
  EXPECT_EQ(ply.faces, m.faces);
  EXPECT_TRUE(ply.texcoords.empty());
}

TEST(PlyFormatTest, RunWritesPlyCopiesOfParamAndQuads) {
  const std::string src = IPVF_SOURCE_DIR;
  const std::string out = testing::TempDir() + "/ply_run";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(test::RunCommand(IPVF_BINARY,
                             "--mesh=" + src + "/data/inspired_mesh.obj --constraints=" + src +
                                 "/data/inspired_mesh.constraints --flagfile=" + src +
                                 "/configs/paper.flags --quiet --quad_size=3 --output_dir=" + out,
                             &log),
            0)
      << log;
  EXPECT_NE(log.find("param.ply"), std::string::npos) << log;  // named in the results line

  ParamObj obj;
  std::string error;
  ASSERT_TRUE(ReadParamObj(out + "/param.obj", &obj, &error)) << error;
  const ParsedPly param = ParsePly(out + "/param.ply");
  EXPECT_EQ(param.header, HeaderWithTexcoords(obj.vertices.size(), obj.faces.size()));
  ASSERT_EQ(param.vertices.size(), obj.vertices.size());
  ASSERT_EQ(param.faces.size(), obj.faces.size());
  for (size_t v = 0; v < obj.vertices.size(); ++v) EXPECT_EQ(param.vertices[v], obj.vertices[v]);
  int seam_corners = 0;
  for (size_t f = 0; f < obj.faces.size(); ++f) {
    ASSERT_EQ(param.faces[f].size(), 3u);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(param.faces[f][j], obj.faces[f][j]);
      EXPECT_EQ(param.texcoords[f][2 * j], static_cast<float>(obj.corner_uv[f][j].x()));
      EXPECT_EQ(param.texcoords[f][2 * j + 1], static_cast<float>(obj.corner_uv[f][j].y()));
    }
  }
  // The seams survive: some vertex has two different (u, v) in its faces.
  std::vector<std::vector<float>> first_uv(obj.vertices.size());
  for (size_t f = 0; f < obj.faces.size(); ++f)
    for (int j = 0; j < 3; ++j) {
      std::vector<float>& uv = first_uv[param.faces[f][j]];
      const std::vector<float> here = {param.texcoords[f][2 * j], param.texcoords[f][2 * j + 1]};
      if (uv.empty()) uv = here;
      seam_corners += uv != here;
    }
  EXPECT_GT(seam_corners, 0);

  PolygonSoup quads_obj;  // quads.obj through the project's OBJ parser
  ASSERT_TRUE(ReadObj(out + "/quads.obj", &quads_obj, &error)) << error;
  const ParsedPly quads = ParsePly(out + "/quads.ply");
  EXPECT_EQ(quads.vertices.size(), quads_obj.points.size());
  EXPECT_EQ(quads.faces, quads_obj.polygons);
  EXPECT_GT(quads_obj.polygons.size(), 100u);

  fs::remove_all(out + "_noply");
  // Exit code 3 (the stopping test not met after 5 iterations): outputs written all the same.
  EXPECT_EQ(test::RunCommand(IPVF_BINARY,
                             "--mesh=" + src +
                                 "/data/inspired_mesh.obj --quiet --max_iterations=5 "
                                 "--nowrite_ply --output_dir=" +
                                 out + "_noply",
                             &log),
            3)
      << log;
  EXPECT_TRUE(fs::exists(out + "_noply/param.obj"));
  EXPECT_FALSE(fs::exists(out + "_noply/param.ply"));
}

}  // namespace
}  // namespace ipvf
