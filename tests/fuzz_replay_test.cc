// The fuzz smoke run of the test suite, built without libFuzzer:
// - every file of the committed corpus (tests/fuzz/corpus/<target>/: seeds, and every crash the
//   fuzzers found, as regressions) goes through its target;
// - a short mutation run: a fixed-seed random mutator (byte flips, inserted tokens such as
//   "nan" or "1e308", deleted and duplicated ranges, truncation) applies 20,000
//   mutations per target to the seeds. It is much weaker than libFuzzer's coverage guidance,
//   but it runs in every build and under ASan/UBSan (-DIPVF_SANITIZE=ON).
// A crash fails the suite; the seeds that are valid inputs must also be accepted by the
// readers, so that the fuzzers start from real files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

#include "field/constraints.h"
#include "fuzz/fuzz_targets.h"
#include "mesh/tri_mesh.h"
#include "render/render_scene.h"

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

std::vector<std::string> ReadCorpus(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    files.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  return files;
}

// One random edit of `s`.
void Mutate(std::mt19937* rng, std::string* s) {
  static const char* const kTokens[] = {
      "nan", "-inf", "1e308",     "-1",        "0",        "4294967296", "99999999999", "\n",
      " ",   "#",    "f 1 2 3\n", "v 0 0 0\n", "1.5e-320", "0x1p3",      "+",           "."};
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(*rng); };
  const size_t size = s->size();
  switch (pick(6)) {
    case 0:  // flip a byte
      if (size) (*s)[pick(size)] = static_cast<char>(pick(256));
      break;
    case 1:  // insert a token
      s->insert(size ? pick(size + 1) : 0, kTokens[pick(std::size(kTokens))]);
      break;
    case 2:  // delete a range
      if (size) {
        const size_t at = pick(size);
        s->erase(at, 1 + pick(std::min<size_t>(16, size - at)));
      }
      break;
    case 3:  // duplicate a range
      if (size) {
        const size_t at = pick(size);
        s->insert(pick(size + 1), s->substr(at, 1 + pick(std::min<size_t>(64, size - at))));
      }
      break;
    case 4:  // truncate
      s->resize(size ? pick(size) : 0);
      break;
    default:  // replace a digit by another one
      for (int tries = 0; tries < 8 && size; ++tries) {
        const size_t at = pick(size);
        if (std::isdigit(static_cast<unsigned char>((*s)[at]))) {
          (*s)[at] = static_cast<char>('0' + pick(10));
          break;
        }
      }
  }
}

TEST_P(FuzzReplayTest, RandomMutationsOfTheSeedsRunCleanly) {
  const fs::path dir = fs::path(IPVF_SOURCE_DIR) / "tests/fuzz/corpus" / GetParam();
  const fuzz::Target target = fuzz::TargetByName(GetParam());
  ASSERT_NE(target, nullptr);
  const std::vector<std::string> corpus = ReadCorpus(dir);
  ASSERT_FALSE(corpus.empty());
  std::mt19937 rng(20261212);
  constexpr int kRuns = 20000;
  for (int run = 0; run < kRuns; ++run) {
    std::string input = corpus[run % corpus.size()];
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits; ++e) Mutate(&rng, &input);
    ASSERT_EQ(target(reinterpret_cast<const uint8_t*>(input.data()), input.size()), 0)
        << "run " << run << ", input:\n"
        << input;
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplayTest,
                         ::testing::Values("constraints", "rawfield", "ffield", "dmat", "mesh",
                                           "result", "strokes"));

TEST(FuzzSeedsTest, ValidSeedsAreAcceptedByTheReaders) {
  const fs::path dir = fs::path(IPVF_SOURCE_DIR) / "tests/fuzz/corpus";
  std::vector<RawConstraint> raw;
  std::string error;
  EXPECT_TRUE(ParseConstraintsText((dir / "constraints/seed_full").string(), &raw, &error))
      << error;
  EXPECT_EQ(raw.size(), 7u);
  // The mesh seeds of every format read as the fixed 32-face grid.
  for (const char* name :
       {"seed_grid_obj", "seed_grid_off", "seed_grid_ply", "seed_grid_binary_ply"}) {
    std::ifstream seed(dir / "mesh" / name, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(seed)),
                           std::istreambuf_iterator<char>());
    ASSERT_FALSE(data.empty()) << name;
    static const char* const kExtensions[3] = {".obj", ".off", ".ply"};
    const fs::path path =
        fs::path(testing::TempDir()) / (std::string(name) + kExtensions[data[0] % 3]);
    std::ofstream(path, std::ios::binary) << data.substr(1);
    TriMesh mesh;
    ASSERT_TRUE(ReadTriMesh(path.string(), &mesh, &error)) << name << ": " << error;
    EXPECT_EQ(mesh.n_faces(), 32u) << name;
    EXPECT_EQ(mesh.n_vertices(), 25u) << name;
  }
  // The result seeds are valid folders for ipvf_render's readers.
  const fs::path folder = fs::path(testing::TempDir()) / "fuzz_seed_result";
  fs::create_directories(folder);
  std::ifstream in(dir / "result/seed_param_obj", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(folder / "param.obj", std::ios::binary) << bytes.substr(1);
  RenderScene scene;
  EXPECT_TRUE(ReadSceneFromResultDir(folder.string(), "", &scene, &error)) << error;
  EXPECT_EQ(scene.faces.size(), 32u);
  EXPECT_EQ(scene.corner_uv.size(), 32u);
}

}  // namespace
}  // namespace ipvf
