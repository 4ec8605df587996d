// Atomic outputs: a file is written under a temporary name and renamed, so a reader
// (or a killed run) sees the whole file or none.
#include "util/atomic_file.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "test_meshes.h"

namespace ipvf {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFileTest, WritesReplacesAndLeavesNoTemporaryFile) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ipvf_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string error;
  ASSERT_TRUE(WriteFileAtomically((dir / "a.txt").string(), "first", &error)) << error;
  ASSERT_TRUE(WriteFileAtomically((dir / "a.txt").string(), "second", &error)) << error;
  EXPECT_EQ(Slurp(dir / "a.txt"), "second");
  EXPECT_EQ(Names(dir), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFileTest, FailuresNameThePathAndLeaveNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ipvf_atomic_fail";
  fs::remove_all(dir);
  fs::create_directories(dir / "occupied");
  std::string error;
  EXPECT_FALSE(WriteFileAtomically((dir / "missing/a.txt").string(), "x", &error));
  EXPECT_NE(error.find("missing/a.txt: cannot write"), std::string::npos) << error;
  // The target is a folder: the rename fails and the temporary file is removed.
  EXPECT_FALSE(WriteFileAtomically((dir / "occupied").string(), "x", &error));
  EXPECT_NE(error.find("cannot rename"), std::string::npos) << error;
  EXPECT_EQ(Names(dir), std::vector<std::string>{"occupied"});
}

TEST(AtomicFileTest, AKilledRunLeavesCompleteFilesOrNone) {
  // A complete run, then runs killed (SIGKILL) at several moments: every file a killed run left
  // under its final name equals the complete run's (the files written before the kill are
  // deterministic: the initial field, written first), or parses (report.json).
  const std::string sample = std::string(IPVF_SOURCE_DIR) + "/data/inspired_mesh.obj";
  const std::string args =
      "--mesh=" + sample + " --quiet --max_iterations=10 --stopping_test=false";
  const fs::path full = fs::path(::testing::TempDir()) / "ipvf_kill_full";
  fs::remove_all(full);
  std::string output;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(test::RunCommand(IPVF_BINARY, args + " --output_dir=" + full.string(), &output), 3)
      << output;
  // Kill moments as fractions of the complete run's time, so that they fall inside the run on
  // a loaded machine too.
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int files_seen = 0;
  for (double fraction : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    char delay[32];
    std::snprintf(delay, sizeof(delay), "%.3f", fraction * seconds);
    const fs::path killed =
        fs::path(::testing::TempDir()) / ("ipvf_kill_" + std::to_string(int(fraction * 10)));
    fs::remove_all(killed);
    test::RunCommand("timeout",
                     std::string("-s KILL ") + delay + " " + IPVF_BINARY + " " + args +
                         " --output_dir=" + killed.string(),
                     &output);
    if (!fs::exists(killed)) continue;
    for (const std::string& name : Names(killed)) {
      if (name.find(".tmp.") != std::string::npos) continue;  // never renamed into place
      SCOPED_TRACE(killed.string() + "/" + name);
      ++files_seen;
      if (name == "report.json" || name == "run.flags") {
        EXPECT_FALSE(Slurp(killed / name).empty());
        continue;
      }
      EXPECT_EQ(Slurp(killed / name), Slurp(full / name));
    }
  }
  EXPECT_GT(files_seen, 0) << "no kill landed after the first output; the test checked nothing";
}

}  // namespace
}  // namespace ipvf
