// The picture files of a result folder: field.png and param.png (two views side by
// side, or the one --render_view), uv.png and uv.svg (the UV layout), thumbnail.png (the
// parameterization, or the field when there is none, for ipvf_batch's summary.md). Written
// atomically, like every ipvf output.
#ifndef IPVF_RENDER_RENDER_RESULTS_H_
#define IPVF_RENDER_RENDER_RESULTS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/render_scene.h"

namespace ipvf {

struct RenderOptions {
  int size = 800;         // pixels per square 3D panel; the UV layout's longer side
  bool has_view = false;  // one panel along `view`, instead of the two default views
  Eigen::Vector3d view{0, 0, -1};
  int thumbnail_size = 256;  // 0: no thumbnail
};

// "front", "back", "left", "right", "top", "bottom" (the camera looks along -z, +z, +x, -x,
// -y, +y) or "x,y,z", the direction the camera looks along. False with a message otherwise.
bool ParseViewDirection(const std::string& text, Eigen::Vector3d* direction, std::string* error);

// The options of the --render_size and --render_view flags (view "" = the two default
// views); false with a message naming the flag and the allowed values.
bool MakeRenderOptions(int size, const std::string& view, RenderOptions* options,
                       std::string* error);

// The two default views look along the axis of the smallest bounding-box extent, from both
// sides, so that each shows the largest projected area.
std::vector<Eigen::Vector3d> DefaultViews(const RenderScene& scene);

// Writes the pictures into `dir`; `written` gets the file names. False with a message.
bool RenderResults(const RenderScene& scene, const RenderOptions& options, const std::string& dir,
                   std::vector<std::string>* written, std::string* error);

}  // namespace ipvf

#endif  // IPVF_RENDER_RENDER_RESULTS_H_
