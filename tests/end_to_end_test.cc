// Runs the ipvf binary as a user would and checks its outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "test_meshes.h"

namespace ipvf {
namespace {

namespace fs = std::filesystem;

int RunIpvf(const std::string& args, std::string* output) {
  return test::RunCommand(IPVF_BINARY, args, output);
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string SampleArgs() {
  const std::string src = IPVF_SOURCE_DIR;
  return "--mesh=" + src + "/data/inspired_mesh.obj --constraints=" + src +
         "/data/inspired_mesh.constraints --flagfile=" + src + "/configs/paper.flags --quiet";
}

TEST(EndToEndTest, BundledSampleMeetsTheStoppingTest) {
  const std::string out = testing::TempDir() + "/e2e_sample";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(RunIpvf(SampleArgs() + " --output_dir=" + out, &log), 0) << log;
  for (const char* f : {"field.rawfield", "initial_field.rawfield", "param.obj",
                        "singularities.sings", "seams.txt", "report.json", "run.flags"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const auto report = ReadJson(out + "/report.json");
  EXPECT_TRUE(report["stopping_test"]["met"].get<bool>());
  const auto& integration = report["integration"];
  EXPECT_EQ(integration["flipped_faces"].get<int>(), 0);
  EXPECT_LT(integration["poisson_mean"].get<double>(), 1e-3);
  EXPECT_LT(integration["seam_mismatch"].get<double>(), 1e-9);
  EXPECT_EQ(integration["cut_mesh_euler_characteristic"].get<int>(), 1);
  EXPECT_EQ(integration["comb_mismatches"].get<int>(), 0);
  EXPECT_LT(report["result"]["iterations"].get<int>(), 100);  // stopped by the test, not the cap
  // Each stage's singularities are the stage before's plus those born minus those gone; the
  // first stage starts from the initial field's.
  int born = 0, gone = 0, last = -1;
  for (const auto& stage : report["stages"]) {
    const auto& in = stage["integration"];
    const int b = in["singularities_born"].get<int>(), g = in["singularities_gone"].get<int>();
    EXPECT_GE(b, 0);
    EXPECT_GE(g, 0);
    if (last >= 0) {
      EXPECT_EQ(in["singularities"].get<int>(), last + b - g);
    }
    last = in["singularities"].get<int>();
    born += b;
    gone += g;
  }
  EXPECT_EQ(report["result"]["singularities_born"].get<int>(), born);
  EXPECT_EQ(report["result"]["singularities_gone"].get<int>(), gone);
  // The constraints keep their given length (unit mean): the initial field meets them there.
  EXPECT_NEAR(report["initial_field"]["diagnostics"]["length_constrained_mean"].get<double>(), 1.0,
              1e-6);

  // param.obj: input vertices and faces in input order, one vt per cut-mesh vertex.
  std::ifstream obj(out + "/param.obj");
  int v = 0, vt = 0, f = 0;
  long max_vt_index = 0;
  for (std::string line; std::getline(obj, line);) {
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("vt ", 0) == 0) ++vt;
    if (line.rfind("f ", 0) == 0) {
      ++f;
      std::istringstream ls(line.substr(2));
      for (std::string corner; ls >> corner;)
        max_vt_index = std::max(max_vt_index, std::stol(corner.substr(corner.find('/') + 1)));
    }
  }
  EXPECT_EQ(v, 2244);
  EXPECT_EQ(f, 4288);
  EXPECT_GE(vt, v);
  EXPECT_EQ(max_vt_index, vt);
}

TEST(EndToEndTest, StopCurlRunsOnUntilEveryEdgeIsCurlFree) {
  // The paper's test stops the sample with a largest curl of several 1e-2 (0.074 measured);
  // with --stop_curl the run goes on until that is below the threshold too.
  const std::string out = testing::TempDir() + "/e2e_stop_curl";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(RunIpvf(SampleArgs() + " --stop_curl=1e-4 --output_dir=" + out, &log), 0) << log;
  const auto report = ReadJson(out + "/report.json");
  EXPECT_TRUE(report["stopping_test"]["met"].get<bool>());
  EXPECT_EQ(report["stopping_test"]["curl_max"].get<double>(), 1e-4);
  const auto& result = report["result"];
  EXPECT_LT(result["diagnostics"]["curl_max_excluding_constrained_pairs"].get<double>(), 1e-4);
  EXPECT_GT(result["iterations"].get<int>(), 65);
  EXPECT_EQ(report["integration"]["flipped_faces"].get<int>(), 0);
  EXPECT_LT(report["integration"]["poisson_mean"].get<double>(), 1e-3);
  // A negative threshold is a flag error: one line naming it, nothing written.
  EXPECT_NE(RunIpvf(SampleArgs() + " --stop_curl=-1 --output_dir=" + out + "_bad", &log), 0);
  EXPECT_NE(log.find("--stop_curl"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out + "_bad"));
}

TEST(EndToEndTest, CeresMinimizersMeetTheStrictTestInTheSameIterations) {
  // Ceres' trust-region minimizers stay a first-class path: on the sample
  // both meet the paper's test and --stop_curl=1e-3 in the same iterations as the default
  // Gauss-Newton (measured), with the same largest curl to 1e-6.
  const std::string base = testing::TempDir() + "/e2e_ceres_";
  std::string log;
  const std::string gn = base + "gauss_newton";
  fs::remove_all(gn);
  ASSERT_EQ(RunIpvf(SampleArgs() + " --stop_curl=1e-3 --output_dir=" + gn, &log), 0) << log;
  const auto reference = ReadJson(gn + "/report.json");
  for (const std::string minimizer : {"dogleg", "levenberg_marquardt"}) {
    const std::string out = base + minimizer;
    fs::remove_all(out);
    ASSERT_EQ(RunIpvf(SampleArgs() + " --stop_curl=1e-3 --minimizer=" + minimizer +
                          " --output_dir=" + out,
                      &log),
              0)
        << minimizer << ": " << log;
    const auto report = ReadJson(out + "/report.json");
    EXPECT_EQ(report["flags"]["minimizer"].get<std::string>(), minimizer);
    EXPECT_TRUE(report["stopping_test"]["met"].get<bool>()) << minimizer;
    const auto& d = report["result"]["diagnostics"];
    EXPECT_LT(d["curl_max_excluding_constrained_pairs"].get<double>(), 1e-3) << minimizer;
    EXPECT_NEAR(
        d["curl_max_excluding_constrained_pairs"].get<double>(),
        reference["result"]["diagnostics"]["curl_max_excluding_constrained_pairs"].get<double>(),
        1e-6)
        << minimizer;
    EXPECT_EQ(report["result"]["iterations"].get<int>(),
              reference["result"]["iterations"].get<int>())
        << minimizer;
    EXPECT_EQ(report["integration"]["flipped_faces"].get<int>(), 0) << minimizer;
  }
}

TEST(EndToEndTest, MatchedCurlMeetsTheStrictTestSoonerWithEitherMinimizer) {
  // --w_matched_curl (cost_functions/matched_curl_term.h): switched on once the matchings have
  // settled, it takes the sample to the strict test in fewer iterations than without it, with
  // Gauss-Newton and with Ceres' dogleg (the term's scale and matchings change between Solves).
  const std::string base = testing::TempDir() + "/e2e_matched_";
  std::string log;
  const std::string plain = base + "off";
  fs::remove_all(plain);
  ASSERT_EQ(RunIpvf(SampleArgs() + " --stop_curl=1e-3 --output_dir=" + plain, &log), 0) << log;
  const auto reference = ReadJson(plain + "/report.json");
  EXPECT_FALSE(reference["stopping_test"].contains("matched_curl_from_stage"));
  for (const std::string minimizer : {"gauss_newton", "dogleg"}) {
    const std::string out = base + minimizer;
    fs::remove_all(out);
    ASSERT_EQ(RunIpvf(SampleArgs() + " --stop_curl=1e-3 --w_matched_curl=10 --minimizer=" +
                          minimizer + " --output_dir=" + out,
                      &log),
              0)
        << minimizer << ": " << log;
    const auto report = ReadJson(out + "/report.json");
    EXPECT_TRUE(report["stopping_test"]["met"].get<bool>()) << minimizer;
    ASSERT_TRUE(report["stopping_test"].contains("matched_curl_from_stage")) << minimizer;
    const int from = report["stopping_test"]["matched_curl_from_stage"].get<int>();
    EXPECT_GE(from, 1) << minimizer;
    for (const auto& stage : report["stages"])  // off before that stage, on from it
      EXPECT_EQ(stage["matched_curl"].get<bool>(), stage["stage"].get<int>() >= from)
          << minimizer << ", stage " << stage["stage"].get<int>();
    EXPECT_LT(report["result"]["diagnostics"]["curl_max_excluding_constrained_pairs"].get<double>(),
              1e-3)
        << minimizer;
    EXPECT_EQ(report["integration"]["flipped_faces"].get<int>(), 0) << minimizer;
    EXPECT_LT(report["result"]["iterations"].get<int>(),
              reference["result"]["iterations"].get<int>())
        << minimizer;
  }
}

TEST(EndToEndTest, FieldSolverAcceptanceOnTheSample) {
  // The solver's acceptance figures, with the stopping test off and 100 iterations.
  const std::string out = testing::TempDir() + "/e2e_solver";
  fs::remove_all(out);
  std::string log;
  RunIpvf(SampleArgs() + " --stopping_test=false --max_iterations=100 --output_dir=" + out, &log);
  const auto report = ReadJson(out + "/report.json");
  const auto& result = report["result"];
  EXPECT_TRUE(result["ok"].get<bool>());
  EXPECT_EQ(result["iterations"].get<int>(), 100);
  EXPECT_EQ(result["diagnostics"]["reversed_faces"].get<int>(), 0);
  // Largest order-preserving curl falls >= 100x on every edge that does not join two
  // constrained faces. Between constrained faces whose directions disagree no field is curl-free
  // (docs/paper_notes.md item 17): there it stays at a floor of a few 1e-3 of the field length.
  const auto& initial = report["initial_field"]["diagnostics"];
  const double before = initial["curl_max_excluding_constrained_pairs"].get<double>();
  const double after = result["diagnostics"]["curl_max_excluding_constrained_pairs"].get<double>();
  EXPECT_LT(after, before / 100.0) << before << " -> " << after;
  EXPECT_LT(result["diagnostics"]["curl_max"].get<double>(), 1e-2);
  for (const auto& s : report["stages"])
    EXPECT_LT(s["energy_end"]["total"].get<double>(), s["energy_start"]["total"].get<double>());
}

TEST(EndToEndTest, QuadSizeWritesTheIntegerGridMap) {
  const std::string out = testing::TempDir() + "/e2e_igm";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(RunIpvf(SampleArgs() + " --quad_size=3 --output_dir=" + out, &log), 0) << log;
  const auto report = ReadJson(out + "/report.json");
  const auto& g = report["integer_grid"];
  EXPECT_LT(g["max_integer_residual"].get<double>(), 1e-9);
  EXPECT_EQ(g["not_integer"].get<int>(), 0);
  EXPECT_EQ(g["flipped_faces_after"].get<int>(), 0);
  EXPECT_GT(g["quads_per_length"].get<double>(), 0.0);
  // igm.obj: the same mesh and corners as param.obj, the singular vertex at an integer point.
  std::ifstream sings(out + "/singularities.sings");
  int n = 0, count = 0, singular = -1, index = 0;
  sings >> n >> count >> singular >> index;
  ASSERT_EQ(count, 1);
  std::ifstream obj(out + "/igm.obj");
  std::vector<std::pair<double, double>> vt;
  int faces = 0, singular_corners = 0;
  for (std::string line; std::getline(obj, line);) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "vt") {
      double u, v;
      ls >> u >> v;
      vt.emplace_back(u, v);
    }
    if (tag != "f") continue;
    ++faces;
    for (std::string corner; ls >> corner;) {
      if (std::stoi(corner) - 1 != singular) continue;
      const auto& [u, v] = vt.at(std::stoi(corner.substr(corner.find('/') + 1)) - 1);
      EXPECT_NEAR(u, std::round(u), 1e-9);
      EXPECT_NEAR(v, std::round(v), 1e-9);
      ++singular_corners;
    }
  }
  EXPECT_EQ(faces, 4288);
  EXPECT_GE(singular_corners, 3);
  EXPECT_EQ(RunIpvf(SampleArgs() + " --quad_size=-1 --output_dir=" + out + "/bad", &log), 1);
  EXPECT_NE(log.find("--quad_size must be >= 0"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out + "/bad"));
}

TEST(EndToEndTest, UnmetStoppingTestExitsWithThreeAndSaysSo) {
  const std::string out = testing::TempDir() + "/e2e_unmet";
  fs::remove_all(out);
  std::string log;
  EXPECT_EQ(RunIpvf(SampleArgs() + " --max_iterations=5 --output_dir=" + out, &log), 3) << log;
  const auto report = ReadJson(out + "/report.json");
  EXPECT_FALSE(report["stopping_test"]["met"].get<bool>());
  EXPECT_EQ(report["stopping_test"]["ended_by"].get<std::string>(), "max_iterations reached");
  EXPECT_TRUE(fs::exists(out + "/param.obj"));
}

// --help: ipvf's own flags first, in groups, with their defaults; glog's only under --helpfull.
TEST(EndToEndTest, HelpListsTheToolsFlagsInGroupsAndNotGlogs) {
  std::string help, full;
  ASSERT_EQ(RunIpvf("--help", &help), 0) << help;
  EXPECT_EQ(help.rfind("ipvf: integrable frame fields", 0), 0u) << help.substr(0, 200);
  for (const char* group :
       {"Input:", "Field", "Solve", "Integration", "Quads:", "Output:", "Runtime:"})
    EXPECT_NE(help.find(std::string("\n") + group), std::string::npos) << group;
  for (const char* flag : {"--mesh=", "--w_smooth=1", "--barrier_s=0.5", "--stop_curl=0.001",
                           "--target_quads=0", "--quads_on_proxy=true", "--num_threads=0"})
    EXPECT_NE(help.find(flag), std::string::npos) << flag;
  EXPECT_EQ(help.find("\nOther:"), std::string::npos) << "a flag of tools/ipvf.cc in no group";
  EXPECT_EQ(help.find("logtostderr"), std::string::npos);
  RunIpvf("--helpfull", &full);
  EXPECT_NE(full.find("logtostderr"), std::string::npos);
}

TEST(EndToEndTest, BadInputGivesOneLineAndNoOutput) {
  const std::string out = testing::TempDir() + "/e2e_bad";
  fs::remove_all(out);
  std::string log;
  EXPECT_EQ(RunIpvf("--mesh=/nonexistent.obj --output_dir=" + out, &log), 1);
  EXPECT_NE(log.find("/nonexistent.obj: no such file"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunIpvf("--mesh=" + std::string(IPVF_SOURCE_DIR) +
                        "/data/inspired_mesh.obj --w_barrier=-1 --output_dir=" + out,
                    &log),
            1);
  EXPECT_NE(log.find("--w_barrier must be >= 0"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
}

TEST(EndToEndTest, RealMeshWithoutConstraints) {
  IPVF_TEST_MESH(mesh, "bumpy.off");
  const std::string out = testing::TempDir() + "/e2e_bumpy";
  std::string log;
  ASSERT_EQ(RunIpvf("--mesh=" + mesh + " --quiet --output_dir=" + out, &log), 0) << log;
  const auto report = ReadJson(out + "/report.json");
  EXPECT_EQ(report["initial_field"]["source"].get<std::string>(), "cross field");
  EXPECT_EQ(report["result"]["diagnostics"]["reversed_faces"].get<int>(), 0);
  EXPECT_EQ(report["integration"]["flipped_faces"].get<int>(), 0);
  EXPECT_LT(report["integration"]["poisson_mean"].get<double>(), 1e-3);
  EXPECT_EQ(report["integration"]["singularity_index_sum"].get<double>(), 2.0);  // chi of a sphere
}

// --n=6 (docs/n_polyvectors.md): the smoothest 6-field solved with the 6-field terms to the
// strict stopping test, integrated with 6-fold transitions; field.rawfield and
// singularities.sings say N = 6, the indices in sixths sum to chi (0 on the torus) and no face
// flips. What the 6-field path does not support yet, and --n other than 4 or 6, is refused in
// one line with no output.
TEST(EndToEndTest, SixFieldOnATorus) {
  IPVF_TEST_MESH(mesh, "torus.obj");
  const std::string out = testing::TempDir() + "/e2e_six";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(RunIpvf("--mesh=" + mesh + " --n=6 --num_threads=1 --quiet --output_dir=" + out, &log),
            0)
      << log;
  const auto report = ReadJson(out + "/report.json");
  EXPECT_EQ(report["n"].get<int>(), 6);
  EXPECT_EQ(report["initial_field"]["source"].get<std::string>(), "smoothest 6-field");
  EXPECT_EQ(report["integration"]["flipped_faces"].get<int>(), 0);
  EXPECT_LT(report["integration"]["seam_mismatch"].get<double>(), 1e-9);
  EXPECT_EQ(report["integration"]["singularity_index_sum"].get<double>(), 0.0);
  EXPECT_GT(report["integration"]["singularities"].get<int>(), 0);
  EXPECT_LT(report["result"]["diagnostics"]["curl_max"].get<double>(), 1e-3);
  std::ifstream field(out + "/field.rawfield"), sings(out + "/singularities.sings");
  int n = 0, faces = 0;
  field >> n >> faces;
  EXPECT_EQ(n, 6);
  EXPECT_EQ(faces, report["mesh"]["faces"].get<int>());
  sings >> n;
  EXPECT_EQ(n, 6);

  const std::string refused = testing::TempDir() + "/e2e_six_refused";
  fs::remove_all(refused);
  EXPECT_EQ(RunIpvf("--mesh=" + mesh + " --n=6 --target_quads=100 --output_dir=" + refused, &log),
            1);
  EXPECT_NE(log.find("--n=6 does not support --quad_size/--target_quads yet"), std::string::npos)
      << log;
  EXPECT_EQ(RunIpvf("--mesh=" + mesh + " --n=5 --output_dir=" + refused, &log), 1);
  EXPECT_NE(log.find("--n must be 4 (frames) or 6 (6-fields) (got 5)"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(refused));
}

// --n=6 with the sample's 42 full constraints (frames: two line families 90 degrees apart on
// each constrained face): the constrained smoothest 6-field, then the same strict test, met
// with no flipped face.
TEST(EndToEndTest, SixFieldWithConstraints) {
  const std::string src = IPVF_SOURCE_DIR;
  const std::string out = testing::TempDir() + "/e2e_six_constrained";
  std::string log;
  ASSERT_EQ(RunIpvf("--mesh=" + src + "/data/inspired_mesh.obj --constraints=" + src +
                        "/data/inspired_mesh.constraints --n=6 --num_threads=1 --quiet "
                        "--output_dir=" +
                        out,
                    &log),
            0)
      << log;
  const auto report = ReadJson(out + "/report.json");
  EXPECT_EQ(report["initial_field"]["source"].get<std::string>(), "6-field constraints");
  EXPECT_EQ(report["constraints"]["full"].get<int>(), 42);
  EXPECT_EQ(report["integration"]["flipped_faces"].get<int>(), 0);
  EXPECT_LT(report["result"]["diagnostics"]["curl_max_excluding_constrained_pairs"].get<double>(),
            1e-3);
}

TEST(EndToEndTest, EveryComponentIsSolvedAndReported) {
  // Two disjoint curved patches in one OBJ: both are solved, and report.json has one entry per
  // component whose faces add up to the mesh.
  const TriMesh patch = test::MakeGridMesh(
      8, 8, [](double x, double y) { return 0.2 * std::sin(2 * x) * std::cos(y); });
  const std::string path = testing::TempDir() + "/two_patches.obj";
  {
    std::ofstream out(path);
    for (int copy = 0; copy < 2; ++copy)
      for (const auto& vh : patch.vertices()) {
        const auto& p = patch.point(vh);
        out << "v " << p[0] + 10.0 * copy << " " << p[1] << " " << p[2] << "\n";
      }
    for (int copy = 0; copy < 2; ++copy)
      for (const auto& fh : patch.faces()) {
        out << "f";
        for (const auto& vh : fh.vertices())
          out << " " << vh.idx() + 1 + copy * static_cast<int>(patch.n_vertices());
        out << "\n";
      }
  }
  const std::string out = testing::TempDir() + "/e2e_components";
  fs::remove_all(out);
  std::string log;
  EXPECT_EQ(RunIpvf("--mesh=" + path + " --output_dir=" + out, &log), 0) << log;
  std::ifstream in(out + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["mesh"]["components"].get<int>(), 2);
  ASSERT_EQ(report["components"].size(), 2u);
  for (const auto& c : report["components"]) {
    EXPECT_EQ(c["faces"].get<int>(), static_cast<int>(patch.n_faces()));
    EXPECT_EQ(c["flipped_faces"].get<int>(), 0);
    EXPECT_LT(c["poisson_mean"].get<double>(), 1e-3);
  }
}

}  // namespace
}  // namespace ipvf
