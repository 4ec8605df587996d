// Quads at the size the user asks for, and the quads.obj face accounting: the field designed at the
// quad scale on a mesh with finer detail, the rounding time limit, and every counted face either
// written or counted as not written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/field_pipeline.h"
#include "pipeline/run_pipeline.h"
#include "quad_test_util.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

namespace fs = std::filesystem;

std::string WriteMesh(const TriMesh& mesh, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name + ".obj";
  EXPECT_TRUE(OpenMesh::IO::write_mesh(mesh, path, OpenMesh::IO::Options::Default, 17));
  return path;
}

// The pipeline as `ipvf --target_quads=N --design_smoothing=F` runs it.
void RunQuadPipeline(const std::string& path, long target_quads, double design_smoothing,
                     FieldRun* run) {
  test::RunAsTheTool(path, target_quads, run, [&](PipelineOptions* options) {
    options->inputs.design_smoothing = design_smoothing;
  });
}

using test::EulerCharacteristic;

TEST(QuadPipelineTest, DetailFinerThanTheQuadsGivesAPureQuadMesh) {
  // A sphere with bumps of wavelength 0.31 (five triangles across, 8% of the radius) asked for
  // 100 quads (a quad edge of about 0.35): on the mesh itself the smoothest field has 268
  // singularities (measured); designed at the quad scale it has the sphere's 8, none closer
  // than a quad edge.
  const TriMesh bumpy = test::MakeBumpySphereMesh(4, 0.08, 20.0);
  const std::string path = WriteMesh(bumpy, "ipvf_bumpy_sphere");
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(RunQuadPipeline(path, 100, 0.25, &run));
  const DesignMesh& d = run.initial.design;
  ASSERT_TRUE(d.active);
  const Singularities& s = run.on_mesh.integration.singularities;
  std::printf(
      "bumpy sphere: %d singularities of the initial field on the mesh, %d on the copy, "
      "%zu after the solve; %d quads\n",
      d.singularities_on_mesh, d.singularities_on_copy, s.vertex.size(), run.quad.report.quads);
  EXPECT_GT(d.singularities_on_mesh, static_cast<int>(s.vertex.size()));
  EXPECT_EQ(s.index_sum, 8);  // Poincare-Hopf on the sphere, in quarter turns
  for (size_t i = 0; i < s.vertex.size(); ++i)
    for (size_t j = i + 1; j < s.vertex.size(); ++j) {
      const auto p = bumpy.point(bumpy.vertex_handle(s.vertex[i]));
      const auto q = bumpy.point(bumpy.vertex_handle(s.vertex[j]));
      EXPECT_GE((p - q).norm(), d.length) << s.vertex[i] << " " << s.vertex[j];
    }
  const QuadExtractionReport& r = run.quad.report;
  EXPECT_TRUE(r.IsPureQuadMesh()) << r.non_quad_faces << " non-quad faces, "
                                  << run.on_mesh.grid.rounded_measures.flipped_faces << " flips";
  EXPECT_EQ(EulerCharacteristic(run.quad.quads), 2);
  EXPECT_NEAR(r.quads, 100, 30);
  // The relaxation squared the corners, folded nothing, and left every vertex on the surface
  // (the mesh as read back from the OBJ file).
  const QuadRelaxReport& relax = run.quad.relax;
  EXPECT_GT(relax.sweeps, 0);
  EXPECT_LT(relax.angle_deviation_after, 0.8 * relax.angle_deviation_before);
  EXPECT_GT(relax.min_scaled_jacobian_after, 0.0);
  for (const Eigen::Vector3d& p : run.quad.quads.vertices)
    EXPECT_LT((test::NearestPointOnMesh(run.input.mesh, p) - p).norm(), 1e-9);
  // The field and the map are the mesh's: the same UVs, measured on the mesh.
  EXPECT_EQ(run.on_mesh.measures.flipped_faces, 0);
  EXPECT_LT(run.on_mesh.measures.poisson_mean, 5e-3);
}

// Counts of the faces written to quads.obj, by corner count.
std::map<size_t, int> WrittenFaces(const QuadMesh& q) {
  std::map<size_t, int> sizes;
  for (const auto& f : q.faces) ++sizes[f.size()];
  return sizes;
}

// Every face the report counts is written (quads and polygons) or counted as not written
// (degenerate, unclosed), and the quads written into the holes those leave are counted too; on
// a closed input the written mesh's boundary edges are exactly the edges of the holes left.
void ExpectFacesAccountedFor(const QuadExtractionReport& r, const QuadMesh& q, bool closed) {
  const std::map<size_t, int> sizes = WrittenFaces(q);
  int polygons = 0;
  for (const auto& [n, count] : sizes)
    if (n != 4) polygons += count;
  EXPECT_EQ(sizes.count(4) ? sizes.at(4) : 0, r.quads + r.hole_quads + r.split_quads);
  EXPECT_EQ(polygons, r.polygons);
  EXPECT_EQ(r.non_quad_faces, r.polygons + r.split_polygons + r.collapsed_digons +
                                  r.degenerate_faces + r.unclosed_faces);
  EXPECT_EQ(static_cast<int>(q.faces.size()), r.quads + r.polygons + r.hole_quads + r.split_quads);
  EXPECT_LE(r.split_polygons, r.split_quads);
  // Every vertex written is on a written face.
  std::vector<bool> on_face(q.vertices.size(), false);
  for (const auto& f : q.faces)
    for (int v : f) on_face[v] = true;
  EXPECT_EQ(std::count(on_face.begin(), on_face.end(), false), 0);
  EXPECT_EQ(static_cast<int>(q.vertices.size()), r.vertices);
  EXPECT_LE(r.holes_filled, r.hole_quads);
  if (!closed) return;
  std::map<std::pair<int, int>, int> edges;
  for (const auto& f : q.faces)
    for (size_t i = 0; i < f.size(); ++i) ++edges[std::minmax(f[i], f[(i + 1) % f.size()])];
  int boundary = 0;
  for (const auto& [e, count] : edges) boundary += count == 1;
  EXPECT_EQ(boundary, r.holes_left_edges);
  // A walk stays unclosed only at a lost or unmatched iso-line.
  if (r.unclosed_faces > 0) {
    EXPECT_GT(r.open_lines + r.unmatched_lines, 0);
  }
}

TEST(QuadPipelineTest, EveryCountedFaceIsWrittenOrCountedAsNotWritten) {
  // The L of three cubes: a pure quad mesh; and its map before rounding (not an integer-grid
  // map), whose walks do not all close.
  const std::string path = WriteMesh(test::MakeLSlabMesh(4), "ipvf_l_slab_faces");
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(RunQuadPipeline(path, 100, 0.0, &run));
  ExpectFacesAccountedFor(run.quad.report, run.quad.quads, true);
  EXPECT_TRUE(run.quad.report.IsPureQuadMesh());
  QuadMesh defective;
  const QuadExtractionReport r =
      ExtractQuads(run.input.mesh, run.on_mesh.grid.seamless.param, &defective);
  EXPECT_FALSE(r.IsPureQuadMesh());
  EXPECT_GT(r.unclosed_faces + r.degenerate_faces + r.polygons, 0);
  ExpectFacesAccountedFor(r, defective, true);
}

TEST(QuadPipelineTest, RealMeshFacesAreAccountedFor) {
  // plane_holes (27 windows, some smaller than a quad) at 1000 quads: the polygons along the
  // windows and every defect must all be counted.
  IPVF_TEST_MESH(path, "plane_holes.obj");
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(RunQuadPipeline(path, 1000, 0.25, &run));
  EXPECT_EQ(run.on_mesh.grid.not_integer, 0);
  EXPECT_EQ(run.on_mesh.grid.unresolved_relations, 0);
  ExpectFacesAccountedFor(run.quad.report, run.quad.quads, false);
  EXPECT_GT(run.quad.defects.boundary_polygons, 0);
}

TEST(QuadPipelineTest, HandlesSmallerThanAQuadAreCounted) {
  // A closed genus-2 slab whose two square holes are smaller than the quads asked for (a unit
  // hole, quads of about 1.4): the quad mesh cannot be pure there (docs/quads.md section 7, not
  // fixed yet), and the run says so with its defects and exit code 5.
  const std::string path = WriteMesh(test::MakeTwoHoledSlabMesh(4), "ipvf_two_holed_slab");
  FieldRun run;
  ASSERT_NO_FATAL_FAILURE(RunQuadPipeline(path, 20, 0.0, &run));
  ExpectFacesAccountedFor(run.quad.report, run.quad.quads, true);
  const QuadDefects& d = run.quad.defects;
  EXPECT_EQ(d.input_euler_characteristic, -2);
  std::printf(
      "two-holed slab at 20 quads: %d quads, Euler characteristic %d, %d defects; %d roundings, "
      "kept one finer on %d faces\n",
      run.quad.report.quads, d.euler_characteristic, d.Count(), run.quad.grid.roundings,
      run.quad.grid.finer_faces);
  EXPECT_GT(d.Count(), 0);
  EXPECT_EQ(static_cast<int>(d.where.size()) + (d.TopologyMatches() ? 0 : 1), d.Count());
  EXPECT_EQ(Outcome(run).code, ExitCode::kQuadDefects);
  // With defects left, every retry ran: the nearest rounding, four nearby scales and the one
  // with finer quads around the defects (detail_sizing.h).
  EXPECT_EQ(run.quad.grid.roundings, 7);
}

std::string SampleArgs() {
  return std::string("--mesh=") + IPVF_SOURCE_DIR +
         "/data/inspired_mesh.obj --constraints=" + IPVF_SOURCE_DIR +
         "/data/inspired_mesh.constraints --quiet";
}

nlohmann::json ReadReport(const std::string& dir) {
  std::ifstream in(dir + "/report.json");
  return nlohmann::json::parse(in);
}

TEST(QuadPipelineTest, TimeLimitStillWritesTheQuadMeshAndSaysSo) {
  const std::string out = testing::TempDir() + "/quad_time_limit";
  fs::remove_all(out);
  std::string log;
  const int code = test::RunCommand(
      IPVF_BINARY, SampleArgs() + " --quad_size=2 --quad_time_limit_s=1e-9 --output_dir=" + out,
      &log);
  EXPECT_EQ(code, static_cast<int>(ExitCode::kTimeLimit)) << log;
  ASSERT_TRUE(fs::exists(out + "/quads.obj")) << log;
  const nlohmann::json report = ReadReport(out);
  EXPECT_TRUE(report["integer_grid"]["time_limit_hit"].get<bool>());
  EXPECT_TRUE(report["quads"]["time_limit_hit"].get<bool>());
  EXPECT_EQ(report["outcome"]["exit_code"].get<int>(), code);
  EXPECT_NE(log.find("hit --quad_time_limit_s"), std::string::npos) << log;
  EXPECT_GT(report["quads"]["quads"].get<int>(), 0);
  // Without the limit it is not hit, and the run succeeds.
  const int again =
      test::RunCommand(IPVF_BINARY, SampleArgs() + " --quad_size=2 --output_dir=" + out, &log);
  EXPECT_EQ(again, 0) << log;
  const nlohmann::json uncapped = ReadReport(out);
  EXPECT_FALSE(uncapped["quads"]["time_limit_hit"].get<bool>());
  EXPECT_EQ(uncapped["outcome"]["exit_code"].get<int>(), 0);
  EXPECT_EQ(uncapped["quads"]["defects"]["count"].get<int>(), 0);
}

// A tube thinner than a quad: at 30 quads the rounding collapses it and no face is left. The
// run says so with exit code 5 (it used to write an empty quads.obj and exit 0).
TEST(QuadPipelineTest, AQuadStageThatLeavesNoFaceExitsWithFive) {
  const std::string path = WriteMesh(test::MakeTorusMesh(1.0, 0.05, 48, 12), "ipvf_thin_torus");
  const std::string out = testing::TempDir() + "/quad_thin_torus";
  fs::remove_all(out);
  std::string log;
  const int code = test::RunCommand(
      IPVF_BINARY, "--mesh=" + path + " --target_quads=30 --quiet --output_dir=" + out, &log);
  EXPECT_EQ(code, static_cast<int>(ExitCode::kQuadDefects)) << log;
  const nlohmann::json report = ReadReport(out);
  EXPECT_EQ(report["outcome"]["exit_code"].get<int>(), code);
  EXPECT_TRUE(report["quads"]["defects"]["empty"].get<bool>());
  EXPECT_NE(log.find("no face at all"), std::string::npos) << log;
}

// The same mesh and flags give the same bytes with one thread and with two.
TEST(QuadPipelineTest, OneAndTwoThreadsWriteTheSameBytes) {
  std::map<std::string, std::string> first;
  for (int threads : {1, 2}) {
    const std::string out = testing::TempDir() + "/quad_threads_" + std::to_string(threads);
    fs::remove_all(out);
    std::string log;
    ASSERT_EQ(test::RunCommand(IPVF_BINARY,
                               SampleArgs() + " --target_quads=400 --num_threads=" +
                                   std::to_string(threads) + " --output_dir=" + out,
                               &log),
              0)
        << log;
    for (const char* name : {"field.rawfield", "param.obj", "igm.obj", "quads.obj"}) {
      std::ifstream in(out + "/" + name, std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      ASSERT_FALSE(bytes.str().empty()) << name;
      if (threads == 1) {
        first[name] = bytes.str();
      } else {
        EXPECT_TRUE(bytes.str() == first[name]) << name << " differs with 2 threads";
      }
    }
  }
}

}  // namespace
}  // namespace ipvf
