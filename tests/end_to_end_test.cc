// Runs the ipvf binary as a user would and checks its outputs.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_meshes.h"

namespace ipvf {
namespace {

namespace fs = std::filesystem;

int RunIpvf(const std::string& args, std::string* output) {
  const std::string log = testing::TempDir() + "/ipvf_run.log";
  const std::string command = std::string(IPVF_BINARY) + " " + args + " > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  *output = ss.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(EndToEndTest, BundledSampleReachesTheAcceptanceFigures) {
  const std::string out = testing::TempDir() + "/e2e_sample";
  fs::remove_all(out);
  const std::string src = IPVF_SOURCE_DIR;
  std::string log;
  ASSERT_EQ(RunIpvf("--mesh=" + src + "/data/inspired_mesh.obj --constraints=" + src +
                        "/data/inspired_mesh.constraints --flagfile=" + src +
                        "/configs/paper.flags --quiet --output_dir=" + out,
                    &log),
            0)
      << log;
  for (const char* f : {"field.rawfield", "initial_field.rawfield", "report.json", "run.flags"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const auto report = ReadJson(out + "/report.json");
  const auto& result = report["result"];
  EXPECT_TRUE(result["ok"].get<bool>());
  EXPECT_EQ(result["diagnostics"]["reversed_faces"].get<int>(), 0);
  EXPECT_GT(result["diagnostics"]["min_orientation"].get<double>(), 0.0);
  // Largest order-preserving curl falls >= 100x on every edge (NOTES.md item 17: the
  // constrained-pair floor is ~2.5e-3 of the field length).
  const double before = report["initial_field"]["diagnostics"]["curl_max"].get<double>();
  const double after = result["diagnostics"]["curl_max"].get<double>();
  EXPECT_LT(after, before / 100.0) << before << " -> " << after;
  // Energy decreases in every stage.
  for (const auto& s : report["stages"])
    EXPECT_LT(s["energy_end"]["total"].get<double>(), s["energy_start"]["total"].get<double>());
  std::ifstream field(out + "/field.rawfield");
  int n = 0, faces = 0;
  field >> n >> faces;
  EXPECT_EQ(n, 4);
  EXPECT_EQ(faces, 4288);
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

TEST(EndToEndTest, SharedMeshWithoutConstraints) {
  IPVF_REQUIRE_SHARED_MESH(mesh, "bumpy.off");
  const std::string out = testing::TempDir() + "/e2e_bumpy";
  std::string log;
  ASSERT_EQ(RunIpvf("--mesh=" + mesh + " --max_iterations=60 --quiet --output_dir=" + out, &log), 0)
      << log;
  const auto report = ReadJson(out + "/report.json");
  EXPECT_EQ(report["initial_field"]["source"].get<std::string>(), "cross field");
  EXPECT_EQ(report["result"]["diagnostics"]["reversed_faces"].get<int>(), 0);
}

}  // namespace
}  // namespace ipvf
