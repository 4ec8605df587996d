// Pictures: image size, not blank, red pixels if and only if the parameterization has
// flipped faces, the same pictures from memory (ipvf --render) and from a result folder
// (ipvf_render), and clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "render/image.h"
#include "render/render_results.h"
#include "render/render_scene.h"
#include "render/surface_render.h"
#include "render/uv_layout.h"
#include "test_meshes.h"

namespace ipvf {
namespace {

namespace fs = std::filesystem;

// The mesh of `mesh` with uv = (u(p), v(p)) per corner and the frame (du, dv) per face.
RenderScene SceneOf(const TriMesh& mesh, double (*u)(const Eigen::Vector3d&),
                    double (*v)(const Eigen::Vector3d&)) {
  RenderScene scene = SceneFromMesh(mesh);
  for (const std::array<int, 3>& f : scene.faces) {
    std::array<Eigen::Vector2d, 3> t;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d& p = scene.vertices[f[c]];
      t[c] = Eigen::Vector2d(u(p), v(p));
    }
    scene.corner_uv.push_back(t);
    scene.frame.push_back({Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)});
  }
  return scene;
}

RenderScene Patch() {
  return SceneOf(
      test::MakeGridMesh(8, 8, [](double x, double y) { return 0.1 * std::sin(x + y); }),
      [](const Eigen::Vector3d& p) { return p.x(); },
      [](const Eigen::Vector3d& p) { return p.y(); });
}

// Swaps two corners' uv: the face is reversed in the parameterization.
void FlipFace(RenderScene* scene, int f) {
  std::swap(scene->corner_uv[f][1], scene->corner_uv[f][2]);
}

int RedPixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += IsFlipRed(image.at(x, y));
  return n;
}

// Pixels that differ from the white background.
double CoveredFraction(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      n += p[0] < 250 || p[1] < 250 || p[2] < 250;
    }
  return static_cast<double>(n) / (image.width * image.height);
}

TEST(RenderTest, FlippedFacesAreExactlyTheReversedUvTriangles) {
  RenderScene scene = Patch();
  const std::vector<bool> none = FlippedFaces(scene);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
  FlipFace(&scene, 17);
  const std::vector<bool> flipped = FlippedFaces(scene);
  EXPECT_EQ(std::count(flipped.begin(), flipped.end(), true), 1);
  EXPECT_TRUE(flipped[17]);
}

TEST(RenderTest, PanelsHaveTheRequestedSizeAndShowTheMesh) {
  const RenderScene scene = Patch();
  SurfaceRenderer renderer;
  for (SurfaceStyle style : {SurfaceStyle::kField, SurfaceStyle::kParam}) {
    Image image;
    std::string error;
    ASSERT_TRUE(renderer.Render(scene, style, {{0, 0, -1}, "front"}, 200, &image, &error)) << error;
    EXPECT_EQ(image.width, 200);
    EXPECT_EQ(image.height, 200);
    // The 8x8 patch seen from the front fills most of the square.
    EXPECT_GT(CoveredFraction(image), 0.4);
    EXPECT_EQ(RedPixels(image), 0);
  }
}

TEST(RenderTest, RedPixelsIfAndOnlyIfAFaceIsFlipped) {
  RenderScene scene = Patch();
  SurfaceRenderer renderer;
  std::string error;
  Image clean, flipped, layout_clean, layout_flipped;
  ASSERT_TRUE(
      renderer.Render(scene, SurfaceStyle::kParam, {{0, 0, -1}, "front"}, 240, &clean, &error));
  ASSERT_TRUE(DrawUvLayoutPng(scene, {}, &layout_clean, &error)) << error;
  FlipFace(&scene, 40);
  ASSERT_TRUE(
      renderer.Render(scene, SurfaceStyle::kParam, {{0, 0, -1}, "front"}, 240, &flipped, &error));
  ASSERT_TRUE(DrawUvLayoutPng(scene, {}, &layout_flipped, &error)) << error;
  EXPECT_EQ(RedPixels(clean), 0);
  EXPECT_GT(RedPixels(flipped), 20);
  EXPECT_EQ(RedPixels(layout_clean), 0);
  EXPECT_GT(RedPixels(layout_flipped), 20);
  // The field picture never uses the flip colour.
  Image field;
  ASSERT_TRUE(
      renderer.Render(scene, SurfaceStyle::kField, {{0, 0, -1}, "front"}, 240, &field, &error));
  EXPECT_EQ(RedPixels(field), 0);
}

TEST(RenderTest, AHiddenFlippedFaceStillShowsRed) {
  // A flipped face on the far side of a torus: the face itself is hidden from the front, its
  // marker is not.
  RenderScene scene = SceneOf(
      test::MakeTorusMesh(2.0, 0.8, 24, 10),
      [](const Eigen::Vector3d& p) { return std::atan2(p.y(), p.x()); },
      [](const Eigen::Vector3d& p) { return p.z(); });
  std::vector<bool> before = FlippedFaces(scene);
  int far = -1;
  for (size_t f = 0; f < scene.faces.size() && far < 0; ++f) {
    const Eigen::Vector3d c =
        (scene.vertices[scene.faces[f][0]] + scene.vertices[scene.faces[f][1]] +
         scene.vertices[scene.faces[f][2]]) /
        3.0;
    if (!before[f] && c.z() < -0.7) far = static_cast<int>(f);
  }
  ASSERT_GE(far, 0);
  SurfaceRenderer renderer;
  std::string error;
  Image image_before, image_after;
  // Looking down +z from above (camera at +z): the face at z < -0.7 is on the hidden side.
  ASSERT_TRUE(renderer.Render(scene, SurfaceStyle::kParam, {{0, 0, -1}, "top"}, 240, &image_before,
                              &error));
  const int red_before = RedPixels(image_before);
  FlipFace(&scene, far);
  ASSERT_TRUE(
      renderer.Render(scene, SurfaceStyle::kParam, {{0, 0, -1}, "top"}, 240, &image_after, &error));
  // atan2's branch cut reverses a row of faces already; those are red in both pictures.
  const int flips_before = static_cast<int>(std::count(before.begin(), before.end(), true));
  EXPECT_EQ(red_before > 0, flips_before > 0);
  EXPECT_GT(RedPixels(image_after), red_before);
}

TEST(RenderTest, QuadWireframeIsDrawnOverTheSurface) {
  RenderScene scene = Patch();
  SurfaceRenderer renderer;
  Image bare, wired;
  std::string error;
  scene.frame.clear();  // the field view without glyphs is the quad view without the wires
  ASSERT_TRUE(
      renderer.Render(scene, SurfaceStyle::kField, {{0, 0, -1}, "front"}, 200, &bare, &error));
  EXPECT_FALSE(
      renderer.Render(scene, SurfaceStyle::kQuads, {{0, 0, -1}, "front"}, 200, &wired, &error));
  EXPECT_EQ(error, "render: no quad mesh to show");
  // A 4 x 4 grid of quads over the unit square, slightly above the z = 0.1 sin(x + y) patch.
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
      scene.quad_vertices.emplace_back(i / 4.0, j / 4.0, 0.1 * std::sin((i + j) / 4.0));
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int a = 5 * j + i;
      scene.quad_faces.push_back({a, a + 1, a + 6, a + 5});
    }
  ASSERT_TRUE(
      renderer.Render(scene, SurfaceStyle::kQuads, {{0, 0, -1}, "front"}, 200, &wired, &error))
      << error;
  auto dark = [](const Image& im) {
    int n = 0;
    for (int y = 0; y < im.height * 3 / 4; ++y)  // above the legend
      for (int x = 0; x < im.width; ++x) n += im.at(x, y)[0] < 60 && im.at(x, y)[2] < 70;
    return n;
  };
  EXPECT_EQ(dark(bare), 0);
  EXPECT_GT(dark(wired), 500);  // 10 lines across a ~200-pixel patch
  EXPECT_EQ(RedPixels(wired), 0);
}

TEST(RenderTest, ErrorsAreOneLine) {
  SurfaceRenderer renderer;
  Image image;
  std::string error;
  RenderScene scene = Patch();
  scene.corner_uv.clear();
  EXPECT_FALSE(renderer.Render(scene, SurfaceStyle::kParam, {}, 100, &image, &error));
  EXPECT_EQ(error, "render: no parameterization to show");
  EXPECT_FALSE(renderer.Render(scene, SurfaceStyle::kField, {{0, 0, 0}, ""}, 100, &image, &error));
  EXPECT_EQ(error, "render: the view direction must be a non-zero vector");
  EXPECT_FALSE(DrawUvLayoutPng(scene, {}, &image, &error));
  Eigen::Vector3d d;
  EXPECT_TRUE(ParseViewDirection("back", &d, &error));
  EXPECT_EQ(d, Eigen::Vector3d(0, 0, 1));
  EXPECT_TRUE(ParseViewDirection("0,3,-4", &d, &error));
  EXPECT_NEAR((d - Eigen::Vector3d(0, 0.6, -0.8)).norm(), 0.0, 1e-15);
  for (const char* bad : {"1,2", "0,0,0", "a,b,c", "1,2,3,4", "sideways", "nan,1,1"}) {
    EXPECT_FALSE(ParseViewDirection(bad, &d, &error)) << bad;
    EXPECT_NE(error.find(bad), std::string::npos) << error;
  }
}

TEST(RenderTest, PngAndSvgFilesAreValid) {
  const RenderScene scene = Patch();
  const std::string dir = testing::TempDir() + "/render_files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RenderOptions options;
  options.size = 120;
  options.thumbnail_size = 64;
  std::vector<std::string> written;
  std::string error;
  ASSERT_TRUE(RenderResults(scene, options, dir, &written, &error)) << error;
  EXPECT_EQ(written, (std::vector<std::string>{"field.png", "param.png", "uv.png", "uv.svg",
                                               "thumbnail.png"}));
  auto read = [&](const std::string& name) {
    std::ifstream in(dir + "/" + name, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  Image image;
  ASSERT_TRUE(DecodePng(read("field.png"), &image));
  EXPECT_EQ(image.width, 240);  // front and back side by side
  EXPECT_EQ(image.height, 120);
  ASSERT_TRUE(DecodePng(read("thumbnail.png"), &image));
  EXPECT_EQ(image.width, 64);
  ASSERT_TRUE(DecodePng(read("uv.png"), &image));
  EXPECT_EQ(std::max(image.width, image.height), 120);
  const std::string svg = read("uv.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_FALSE(DecodePng("not a png", &image));
}

TEST(RenderTest, IpvfRenderAndIpvfRenderToolGiveTheSamePictures) {
  const std::string src = IPVF_SOURCE_DIR;
  const std::string out = testing::TempDir() + "/render_e2e";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(test::RunCommand(IPVF_BINARY,
                             "--mesh=" + src + "/data/inspired_mesh.obj --constraints=" + src +
                                 "/data/inspired_mesh.constraints --quiet --render "
                                 "--render_size=160 --output_dir=" +
                                 out,
                             &log),
            0)
      << log;
  ASSERT_EQ(test::RunCommand(
                IPVF_RENDER_BINARY,
                "--result_dir=" + out + " --render_size=160 --output_dir=" + out + "/again", &log),
            0)
      << log;
  for (const char* name : {"field.png", "param.png", "uv.png", "uv.svg", "thumbnail.png"}) {
    std::ifstream a(out + "/" + name, std::ios::binary),
        b(out + "/again/" + name, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
    const std::string sb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
    EXPECT_FALSE(sa.empty()) << name;
    EXPECT_EQ(sa, sb) << name;
  }
  // Bad input: one line, non-zero exit, nothing written.
  EXPECT_EQ(
      test::RunCommand(IPVF_RENDER_BINARY,
                       "--result_dir=" + out + "/missing --output_dir=" + out + "/none", &log),
      1);
  EXPECT_EQ(log, "ipvf_render: " + out + "/missing: no such folder\n");
  EXPECT_FALSE(fs::exists(out + "/none"));
  fs::create_directories(out + "/broken");
  fs::copy_file(out + "/param.obj", out + "/broken/param.obj");
  std::ofstream(out + "/broken/singularities.sings") << "4 2\n5 1\n";
  EXPECT_EQ(test::RunCommand(IPVF_RENDER_BINARY, "--result_dir=" + out + "/broken", &log), 1);
  EXPECT_NE(log.find("broken/singularities.sings:2: expected 'vertex index' (singularity 2 of 2)"),
            std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(out + "/broken/field.png"));
}

}  // namespace
}  // namespace ipvf
