#include "render/render_results.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "render/surface_render.h"
#include "render/uv_layout.h"
#include "util/atomic_file.h"

namespace ipvf {

bool ParseViewDirection(const std::string& text, Eigen::Vector3d* direction, std::string* error) {
  static const std::pair<const char*, Eigen::Vector3d> kNamed[] = {
      {"front", {0, 0, -1}}, {"back", {0, 0, 1}}, {"left", {1, 0, 0}},
      {"right", {-1, 0, 0}}, {"top", {0, -1, 0}}, {"bottom", {0, 1, 0}}};
  for (const auto& [name, d] : kNamed)
    if (text == name) {
      *direction = d;
      return true;
    }
  std::istringstream in(text);
  Eigen::Vector3d d;
  char c1 = 0, c2 = 0;
  std::string rest;
  if (!(in >> d.x() >> c1 >> d.y() >> c2 >> d.z()) || c1 != ',' || c2 != ',' || (in >> rest) ||
      !d.allFinite() || d.norm() == 0.0) {
    *error =
        "'" + text + "' is not a view: front, back, left, right, top, bottom or a non-zero x,y,z";
    return false;
  }
  *direction = d.normalized();
  return true;
}

bool MakeRenderOptions(int size, const std::string& view, RenderOptions* options,
                       std::string* error) {
  if (size < 16 || size > 8192) {
    *error = "--render_size must be in [16, 8192] (got " + std::to_string(size) + ")";
    return false;
  }
  options->size = size;
  options->has_view = !view.empty();
  if (options->has_view && !ParseViewDirection(view, &options->view, error)) {
    *error = "--render_view: " + *error;
    return false;
  }
  return true;
}

std::vector<Eigen::Vector3d> DefaultViews(const RenderScene& scene) {
  Eigen::Vector3d lo = scene.vertices.front(), hi = lo;
  for (const auto& v : scene.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  int axis = 2;
  const Eigen::Vector3d extent = hi - lo;
  // Prefer z (the usual "front") unless another axis is clearly thinner.
  for (int k = 0; k < 2; ++k)
    if (extent[k] < 0.8 * extent[axis]) axis = k;
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  d[axis] = -1.0;
  return {d, -d};
}

bool RenderResults(const RenderScene& scene, const RenderOptions& options, const std::string& dir,
                   std::vector<std::string>* written, std::string* error) {
  SurfaceRenderer renderer;
  std::vector<SurfaceView> views;
  if (options.has_view) {
    views.push_back({options.view, "view"});
  } else {
    const auto d = DefaultViews(scene);
    views.push_back({d[0], "front"});
    views.push_back({d[1], "back"});
  }
  const bool has_param = scene.corner_uv.size() == scene.faces.size() && !scene.faces.empty();
  auto write = [&](const std::string& name, const std::string& bytes) {
    if (!WriteFileAtomically(dir + "/" + name, bytes, error)) return false;
    written->push_back(name);
    return true;
  };
  std::vector<std::pair<SurfaceStyle, std::string>> styles = {{SurfaceStyle::kField, "field.png"}};
  if (has_param) styles.push_back({SurfaceStyle::kParam, "param.png"});
  if (!scene.quad_faces.empty()) styles.push_back({SurfaceStyle::kQuads, "quads.png"});
  for (const auto& [style, name] : styles) {
    std::vector<Image> panels;
    for (const SurfaceView& view : views) {
      Image panel;
      if (!renderer.Render(scene, style, view, options.size, &panel, error)) return false;
      panels.push_back(std::move(panel));
    }
    if (!write(name, EncodePng(HStack(panels)))) return false;
  }
  if (has_param) {
    UvLayoutOptions uv;
    uv.size = options.size;
    Image image;
    std::string svg;
    if (!DrawUvLayoutPng(scene, uv, &image, error) || !write("uv.png", EncodePng(image)) ||
        !DrawUvLayoutSvg(scene, uv, &svg, error) || !write("uv.svg", svg))
      return false;
  }
  if (options.thumbnail_size > 0) {
    Image thumb;
    if (!renderer.Render(scene, has_param ? SurfaceStyle::kParam : SurfaceStyle::kField, views[0],
                         options.thumbnail_size, &thumb, error) ||
        !write("thumbnail.png", EncodePng(thumb)))
      return false;
  }
  return true;
}

}  // namespace ipvf
