// Runs ipvf_batch as a user would on a tiny folder: a good mesh with a constraints sidecar, a
// broken mesh, and a flat patch.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "report/batch_summary.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

namespace fs = std::filesystem;

int RunBatch(const std::string& args, std::string* output) {
  return test::RunCommand(IPVF_BATCH_BINARY, args, output);
}

std::string MakeInputFolder() {
  // One folder per test: ctest runs tests in parallel.
  const fs::path dir =
      fs::path(testing::TempDir()) /
      (std::string("batch_in_") + testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path src = IPVF_SOURCE_DIR;
  fs::copy_file(src / "data/inspired_mesh.obj", dir / "sample.obj");
  fs::copy_file(src / "data/inspired_mesh.constraints", dir / "sample.constraints");
  std::ofstream(dir / "broken.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
  std::ofstream flat(dir / "flat.off");
  flat << "OFF\n9 8 0\n";
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) flat << i << " " << j << " 0\n";
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = 3 * j + i;
      flat << "3 " << a << " " << a + 1 << " " << a + 4 << "\n3 " << a << " " << a + 4 << " "
           << a + 3 << "\n";
    }
  std::ofstream(dir / "notes.txt") << "not a mesh\n";
  return dir.string();
}

std::map<std::string, BatchRow> Rows(const std::string& out) {
  std::map<std::string, BatchRow> rows;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory() && fs::exists(e.path() / "batch_status.json"))
      rows[e.path().filename().string()] = ReadBatchRow(e.path().string());
  return rows;
}

TEST(BatchTest, AFailingMeshNeverStopsTheBatchAndResumeSkipsFinishedOnes) {
  const std::string in = MakeInputFolder();
  const std::string out = testing::TempDir() + "/batch_out";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(RunBatch("--input_dir=" + in + " --output_dir=" + out + " --jobs=2", &log), 0) << log;
  auto rows = Rows(out);
  ASSERT_EQ(rows.size(), 3u) << log;
  EXPECT_EQ(rows["sample"].status, "ok");
  EXPECT_EQ(rows["sample"].input, "sample.constraints");
  EXPECT_EQ(rows["sample"].flips, 0);
  EXPECT_LT(rows["sample"].poisson_mean, 1e-3);
  EXPECT_GT(rows["sample"].peak_memory_mb, 1.0);
  EXPECT_EQ(rows["broken"].status, "bad input");
  EXPECT_EQ(rows["flat"].status, "ok");
  EXPECT_NE(log.find("ETA"), std::string::npos) << log;
  std::ifstream csv(out + "/summary.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 4);  // header + 3 meshes
  std::ifstream md(out + "/summary.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("| 3 | 2 |"), std::string::npos) << ss.str();  // 3 meshes, 2 ok
  EXPECT_NE(ss.str().find("By status: "), std::string::npos) << ss.str();
  EXPECT_NE(log.find("ok 2"), std::string::npos) << log;
  EXPECT_NE(log.find("bad input 1"), std::string::npos) << log;

  ASSERT_EQ(RunBatch("--input_dir=" + in + " --output_dir=" + out + " --resume", &log), 0) << log;
  EXPECT_NE(log.find("0 meshes (3 already finished)"), std::string::npos) << log;
  EXPECT_EQ(Rows(out).size(), 3u);
}

// The quad outcomes (exit codes 4 and 5) come after the field's stopping test was met.
TEST(BatchTest, StatusesCountPerWordAndTheQuadOutcomesMetTheStoppingTest) {
  EXPECT_TRUE(MetStoppingTest("ok"));
  EXPECT_TRUE(MetStoppingTest("time limit"));
  EXPECT_TRUE(MetStoppingTest("quad defects"));
  EXPECT_FALSE(MetStoppingTest("not converged"));
  EXPECT_FALSE(MetStoppingTest("bad input"));
  EXPECT_FALSE(MetStoppingTest("timeout"));
  EXPECT_EQ(StatusCounts({"ok", "quad defects", "ok", "timeout"}),
            "ok 2, quad defects 1, timeout 1");
  EXPECT_EQ(StatusCounts({}), "none");
}

TEST(BatchTest, ShardsMergeIntoOneSummary) {
  const std::string in = MakeInputFolder();
  const std::string a = testing::TempDir() + "/batch_shard0",
                    b = testing::TempDir() + "/batch_shard1";
  const std::string merged = testing::TempDir() + "/batch_merged";
  for (const auto& d : {a, b, merged}) fs::remove_all(d);
  std::string log;
  ASSERT_EQ(RunBatch("--input_dir=" + in + " --output_dir=" + a + " --shard=0/2", &log), 0) << log;
  ASSERT_EQ(RunBatch("--input_dir=" + in + " --output_dir=" + b + " --shard=1/2", &log), 0) << log;
  EXPECT_EQ(Rows(a).size() + Rows(b).size(), 3u);
  ASSERT_EQ(RunBatch("--merge=" + a + "," + b + " --output_dir=" + merged, &log), 0) << log;
  std::ifstream csv(merged + "/summary.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 4);
}

TEST(BatchTest, TimeoutKillsTheRunAndSaysSo) {
  const std::string in = MakeInputFolder();
  const std::string out = testing::TempDir() + "/batch_timeout";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(
      RunBatch("--input_dir=" + in + " --output_dir=" + out + " --per_mesh_timeout_s=0.3", &log), 0)
      << log;
  EXPECT_EQ(Rows(out)["sample"].status, "timeout") << log;
}

TEST(BatchTest, RenderPutsEachThumbnailInTheSummary) {
  const std::string in = MakeInputFolder();
  const std::string out = testing::TempDir() + "/batch_render";
  fs::remove_all(out);
  std::string log;
  // Name order: broken, flat, sample; shard 0/3 and 1/3 are broken and flat.
  for (const char* shard : {"0/3", "1/3"})
    ASSERT_EQ(RunBatch("--input_dir=" + in + " --output_dir=" + out +
                           " --render --render_size=64 --shard=" + shard,
                       &log),
              0)
        << log;
  auto rows = Rows(out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows["flat"].status, "ok");
  EXPECT_EQ(rows["flat"].thumbnail, out + "/flat/thumbnail.png");
  EXPECT_TRUE(fs::exists(out + "/flat/param.png"));
  EXPECT_EQ(rows["broken"].thumbnail, "");
  std::ifstream md(out + "/summary.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find(" picture |"), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("| <img src=\"flat/thumbnail.png\" width=\"128\"> |"), std::string::npos)
      << ss.str();
  EXPECT_EQ(RunBatch("--input_dir=" + in + " --output_dir=" + out + " --render_size=2", &log), 1);
  EXPECT_NE(log.find("--render_size must be in [16, 8192] (got 2)"), std::string::npos) << log;
}

TEST(BatchTest, BadFlagsAreRejected) {
  std::string log;
  EXPECT_EQ(RunBatch("--input_dir=/nonexistent --output_dir=/tmp/x", &log), 1);
  EXPECT_NE(log.find("/nonexistent: no such folder"), std::string::npos) << log;
  EXPECT_EQ(RunBatch("--input_dir=. --output_dir=/tmp/x --shard=2/2", &log), 1);
  EXPECT_NE(log.find("--shard must be K/N"), std::string::npos) << log;
}

}  // namespace
}  // namespace ipvf
