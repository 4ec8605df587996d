// Mesh input validation: every defective file in tests/data/bad gets one line naming
// the file, the problem, a count and a first example; safe repairs are made with a warning.
#include "mesh/mesh_validation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mesh/tri_mesh.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

std::string Bad(const std::string& name) {
  return std::string(IPVF_SOURCE_DIR) + "/tests/data/bad/" + name;
}

// A test case's name from its file name ("zero_area.obj" -> "zero_area_obj").
template <typename Case>
std::string FileTestName(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.file;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

struct ErrorCase {
  const char* file;
  const char* message;  // the whole message after "<path>: "
};

class MeshErrorTest : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(MeshErrorTest, IsOneLineNamingFileAndProblem) {
  const ErrorCase& c = GetParam();
  TriMesh mesh;
  std::string error;
  std::vector<std::string> warnings;
  EXPECT_FALSE(ReadTriMesh(Bad(c.file), &mesh, &error, &warnings));
  EXPECT_EQ(error, Bad(c.file) + c.message);  // ": what" or ":line: what"
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    BadMeshes, MeshErrorTest,
    ::testing::Values(
        ErrorCase{"missing.obj", ": no such file"},
        ErrorCase{"mesh.xyz",
                  ": unknown mesh extension '.xyz' (expected .obj, .off, .ply or .stl)"},
        ErrorCase{"empty.obj", ": the mesh has no faces"},
        ErrorCase{"nan_coordinate.obj", ": vertex 1 (line 2) has a NaN or Inf coordinate"},
        ErrorCase{"nonmanifold_edge.obj",
                  ": 1 non-manifold edges (first: vertices 0-1); ipvf needs a 2-manifold mesh"},
        ErrorCase{"nonmanifold_vertex.obj",
                  ": 1 non-manifold vertices (first: vertex 0 (line 1)); ipvf needs a 2-manifold "
                  "mesh; --repair splits them"},
        ErrorCase{"zero_area.obj",
                  ": 1 zero-area faces (first: face 0 (line 5)); --repair removes them"},
        ErrorCase{"huge_coordinates.obj",
                  ": the bounding box diagonal is 1.41e+160; ipvf needs it between 1e-50 and 1e50 "
                  "(rescale the mesh)"},
        ErrorCase{"repeated_vertex.obj",
                  ": 1 degenerate faces that repeat a vertex (first: face 1 (line 5)); --repair "
                  "removes them"},
        ErrorCase{"duplicate_face.obj",
                  ": 1 duplicate faces (first: face 0 (line 5) and face 2 (line 7)); --repair "
                  "removes them"},
        ErrorCase{"index_out_of_range.obj", ":4: face index 7 is out of range (3 vertices so far)"},
        ErrorCase{"unparsable_index.obj", ":4: unparsable face index 'x'"},
        ErrorCase{"short_vertex.obj", ":1: a vertex needs 3 numbers"},
        ErrorCase{"truncated.off", ":5: the file ends after 3 of 4 vertices"},
        ErrorCase{"index_out_of_range.ply",
                  ":13: PLY face 0: vertex index 3 is out of range (3 vertices)"},
        ErrorCase{"truncated.ply", ": PLY: the file ends after 1 of 2 face items"},
        ErrorCase{"no_z.ply", ": PLY: the vertex element has no x, y and z properties"},
        ErrorCase{"moebius.obj",
                  ": the mesh is not orientable (first conflict at the edge between vertices 2-3, "
                  "face 2 (line 20))"}),
    FileTestName<ErrorCase>);

TEST(MeshRepairTest, PolygonsAreTriangulatedInPlaceWithAWarning) {
  TriMesh mesh;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(ReadTriMesh(Bad("quads.obj"), &mesh, &error, &warnings)) << error;
  EXPECT_EQ(mesh.n_faces(), 4u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("triangulated 2 faces with more than 3 vertices"), std::string::npos);
  // Face 0 and 1 come from the first quad (vertices 0-3), faces 2 and 3 from the second.
  for (int f = 0; f < 2; ++f)
    for (const auto& vh : mesh.fv_range(mesh.face_handle(f))) EXPECT_LE(vh.idx(), 3);
}

TEST(MeshRepairTest, UnreferencedVerticesAreDropped) {
  TriMesh mesh;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(ReadTriMesh(Bad("unreferenced_vertex.obj"), &mesh, &error, &warnings)) << error;
  EXPECT_EQ(mesh.n_vertices(), 4u);
  EXPECT_EQ(mesh.n_faces(), 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("dropped 1 unreferenced vertices"), std::string::npos);
}

TEST(MeshRepairTest, InconsistentOrientationIsRepairedToTheMajority) {
  TriMesh mesh;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(ReadTriMesh(Bad("inconsistent_orientation.obj"), &mesh, &error, &warnings)) << error;
  ASSERT_EQ(mesh.n_faces(), 3u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("re-oriented 1 faces"), std::string::npos);
  // All three normals now agree (the mesh is planar: z = 0).
  mesh.request_face_normals();
  mesh.update_face_normals();
  for (const auto& fh : mesh.faces()) EXPECT_GT(mesh.normal(fh)[2], 0.5);
}

TEST(MeshRepairTest, ValidMeshesGiveNoWarning) {
  TriMesh mesh;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(ReadTriMesh(std::string(IPVF_SOURCE_DIR) + "/data/inspired_mesh.obj", &mesh, &error,
                          &warnings));
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(mesh.n_faces(), 4288u);
}

// --repair: each defect of tests/data/bad that it covers gives a mesh, one warning line per repair
// and the face-id note; tiny components are kept here (min_component_faces 0).
struct RepairCase {
  const char* file;
  size_t faces, vertices;
  const char* warning;  // the repair's line after "<path>: --repair: "
};

class MeshRepairFlagTest : public ::testing::TestWithParam<RepairCase> {};

TEST_P(MeshRepairFlagTest, RepairsWithOneLineEach) {
  const RepairCase& c = GetParam();
  MeshRepair repair;
  repair.enabled = true;
  repair.min_component_faces = 0;
  TriMesh mesh;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(ReadTriMesh(Bad(c.file), &mesh, &error, &warnings, repair)) << error;
  EXPECT_EQ(mesh.n_faces(), c.faces);
  EXPECT_EQ(mesh.n_vertices(), c.vertices);
  ASSERT_FALSE(warnings.empty());
  EXPECT_EQ(warnings[0], Bad(c.file) + ": --repair: " + c.warning);
  for (const std::string& w : warnings) EXPECT_EQ(w.find('\n'), std::string::npos) << w;
}

INSTANTIATE_TEST_SUITE_P(
    BadMeshes, MeshRepairFlagTest,
    ::testing::Values(
        RepairCase{"zero_area.obj", 1, 3, "removed 1 zero-area faces (first: face 0 (line 5))"},
        RepairCase{"repeated_vertex.obj", 1, 3,
                   "removed 1 faces that repeat a vertex (first: input face 1 (line 5))"},
        RepairCase{"duplicate_face.obj", 2, 4,
                   "removed 1 duplicate faces (first: face 2 (line 7), a copy of face 0 (line "
                   "5))"},
        // Two triangles touching at vertex 0: vertex 0 gets a second copy.
        RepairCase{"nonmanifold_vertex.obj", 2, 6,
                   "split 1 non-manifold vertices into 2 (first: vertex 0 (line 1))"}),
    FileTestName<RepairCase>);

TEST(MeshRepairFlagTest, SmallComponentsAreDroppedAndEdgesStayErrors) {
  // A 4 x 4 grid (32 faces) and, far away, a lone triangle and a zero-area face.
  TriMesh grid = test::MakeGridMesh(4, 4, [](double, double) { return 0.0; });
  std::string obj;
  for (const auto& vh : grid.vertices()) {
    const auto& p = grid.point(vh);
    obj += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) +
           "\n";
  }
  for (const auto& fh : grid.faces()) {
    obj += "f";
    for (const auto& vh : fh.vertices()) obj += " " + std::to_string(vh.idx() + 1);
    obj += "\n";
  }
  const int n = static_cast<int>(grid.n_vertices());
  obj += "v 10 10 0\nv 11 10 0\nv 10 11 0\nv 12 10 0\n";
  obj += "f " + std::to_string(n + 1) + " " + std::to_string(n + 2) + " " + std::to_string(n + 3) +
         "\nf " + std::to_string(n + 1) + " " + std::to_string(n + 2) + " " +
         std::to_string(n + 4) + "\n";
  const std::string path = ::testing::TempDir() + "/grid_and_crumbs.obj";
  std::ofstream(path) << obj;
  MeshRepair repair;
  repair.enabled = true;  // default min_component_faces (10)
  TriMesh mesh;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(ReadTriMesh(path, &mesh, &error, &warnings, repair)) << error;
  EXPECT_EQ(mesh.n_faces(), grid.n_faces());
  EXPECT_EQ(mesh.n_vertices(), grid.n_vertices());
  std::string all;
  for (const std::string& w : warnings) all += w + "\n";
  EXPECT_NE(all.find("removed 1 zero-area faces"), std::string::npos) << all;
  EXPECT_NE(all.find("dropped 1 components with fewer than 10 faces (1 faces)"), std::string::npos)
      << all;
  EXPECT_NE(all.find("refer to the repaired mesh (32 faces, 2 removed)"), std::string::npos) << all;
  // Without --repair the first defect is an error that names the flag.
  EXPECT_FALSE(ReadTriMesh(path, &mesh, &error, &warnings));
  EXPECT_NE(error.find("--repair removes them"), std::string::npos) << error;
  // Non-manifold edges are not repaired.
  EXPECT_FALSE(ReadTriMesh(Bad("nonmanifold_edge.obj"), &mesh, &error, &warnings, repair));
  EXPECT_NE(error.find("non-manifold edges"), std::string::npos) << error;
}

TEST(MeshErrorEndToEndTest, RepairFlagRunsOnADefectiveMesh) {
  const std::string out = ::testing::TempDir() + "/ipvf_repair_out";
  std::filesystem::remove_all(out);
  std::string output;
  EXPECT_EQ(
      test::RunCommand(IPVF_BINARY,
                       "--mesh=" + Bad("zero_area.obj") +
                           " --repair --repair_min_component_faces=0 --quiet --output_dir=" + out,
                       &output),
      0)
      << output;
  EXPECT_NE(output.find("warning: " + Bad("zero_area.obj") + ": --repair: removed 1 zero-area"),
            std::string::npos)
      << output;
  EXPECT_TRUE(std::filesystem::exists(out + "/param.obj"));
}

TEST(MeshErrorEndToEndTest, ExitsWithOneAndWritesNothing) {
  const std::string out = ::testing::TempDir() + "/ipvf_bad_mesh_out";
  std::filesystem::remove_all(out);
  std::string output;
  const int code = test::RunCommand(
      IPVF_BINARY, "--mesh=" + Bad("nonmanifold_edge.obj") + " --output_dir=" + out, &output);
  EXPECT_EQ(code, 1);
  EXPECT_EQ(output, "ipvf: " + Bad("nonmanifold_edge.obj") +
                        ": 1 non-manifold edges (first: vertices 0-1); ipvf needs a 2-manifold "
                        "mesh\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace ipvf
