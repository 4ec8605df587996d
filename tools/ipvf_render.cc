// ipvf_render: the pictures of an ipvf result folder, headless.
//   ipvf_render --result_dir=D [--mesh=M] [--output_dir=D] [--render_size=800]
//               [--render_view=front|back|left|right|top|bottom|x,y,z]
// Reads D/param.obj (the mesh and the parameterization; or --mesh when there is none) and,
// when present, D/field.rawfield, D/singularities.sings and D/seams.txt. Writes field.png,
// param.png, uv.png, uv.svg and thumbnail.png into --output_dir (default: D).
#include <gflags/gflags.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/render_results.h"
#include "render/render_scene.h"
#include "tools/flag_help.h"

DEFINE_string(result_dir, "", "An ipvf result folder (param.obj, field.rawfield, ...).");
DEFINE_string(mesh, "", "The input mesh, when the folder has no param.obj.");
DEFINE_string(output_dir, "", "Folder for the pictures (default: --result_dir).");
DEFINE_int32(render_size, 800,
             "Pixels per square 3D view (16 to 8192); the UV layout's longer side.");
DEFINE_string(render_view, "",
              "One view instead of front and back: front, back, left, right, top, bottom, or "
              "the direction x,y,z the camera looks along.");
DEFINE_int32(thumbnail_size, 256, "thumbnail.png size in pixels (0: none).");

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "ipvf_render: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  const std::string usage =
      "ipvf_render: pictures of an ipvf result folder\n  ipvf_render --result_dir=D";
  gflags::SetUsageMessage(usage);
  if (ipvf::ParseFlagsWithHelp(
          &argc, &argv, "tools/ipvf_render.cc", usage,
          {{"Pictures",
            {"result_dir", "mesh", "output_dir", "render_size", "render_view", "thumbnail_size"}}}))
    return 0;
  if (argc > 1)
    return Fail(std::string("unexpected argument '") + argv[1] + "' (flags are --name=value)");
  if (FLAGS_result_dir.empty()) return Fail("--result_dir is required");
  if (FLAGS_thumbnail_size < 0 || FLAGS_thumbnail_size > 8192)
    return Fail("--thumbnail_size must be in [0, 8192] (got " +
                std::to_string(FLAGS_thumbnail_size) + ")");
  ipvf::RenderOptions options;
  std::string error;
  if (!ipvf::MakeRenderOptions(FLAGS_render_size, FLAGS_render_view, &options, &error))
    return Fail(error);
  options.thumbnail_size = FLAGS_thumbnail_size;
  if (!std::filesystem::is_directory(FLAGS_result_dir))
    return Fail(FLAGS_result_dir + ": no such folder");
  ipvf::RenderScene scene;
  if (!ipvf::ReadSceneFromResultDir(FLAGS_result_dir, FLAGS_mesh, &scene, &error))
    return Fail(error);
  const std::string out = FLAGS_output_dir.empty() ? FLAGS_result_dir : FLAGS_output_dir;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return Fail(out + ": cannot create the output folder (" + ec.message() + ")");
  std::vector<std::string> written;
  if (!ipvf::RenderResults(scene, options, out, &written, &error)) return Fail(error);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string names;
  for (const std::string& w : written) names += (names.empty() ? "" : ", ") + w;
  std::printf("ipvf_render: %zu faces in %.2fs: %s in %s\n", scene.faces.size(), seconds,
              names.c_str(), std::filesystem::absolute(out).lexically_normal().c_str());
  return 0;
}
