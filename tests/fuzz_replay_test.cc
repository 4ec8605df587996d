// The fuzz smoke run of the test suite (issue 5): every file of the committed corpus
// (tests/fuzz/corpus/<target>/: seeds, and every crash the fuzzers found, as regressions) goes
// through its target, built here without libFuzzer. A crash fails the suite; the seeds that are
// valid inputs must also be accepted by the readers, so that the fuzzers start from real files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "field/constraints.h"
#include "fuzz/fuzz_targets.h"

namespace ipvf {
namespace {

namespace fs = std::filesystem;

class FuzzReplayTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzReplayTest, EveryCorpusFileRunsCleanly) {
  const fs::path dir = fs::path(IPVF_SOURCE_DIR) / "tests/fuzz/corpus" / GetParam();
  const fuzz::Target target = fuzz::TargetByName(GetParam());
  ASSERT_NE(target, nullptr);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(target(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
    ++files;
  }
  EXPECT_GE(files, 2) << "corpus missing: run tests/fuzz/make_seed_corpus.py";
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplayTest,
                         ::testing::Values("constraints", "rawfield", "ffield", "dmat", "mesh"));

TEST(FuzzSeedsTest, ValidSeedsAreAcceptedByTheReaders) {
  const fs::path dir = fs::path(IPVF_SOURCE_DIR) / "tests/fuzz/corpus";
  std::vector<RawConstraint> raw;
  std::string error;
  EXPECT_TRUE(ParseConstraintsText((dir / "constraints/seed_full").string(), &raw, &error))
      << error;
  EXPECT_EQ(raw.size(), 7u);
}

}  // namespace
}  // namespace ipvf
