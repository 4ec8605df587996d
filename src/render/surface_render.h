// Headless 3D pictures of a RenderScene: OpenGL through OSMesa, Mesa's
// off-screen software renderer (llvmpipe), so no display, GPU or device node is needed. Each
// panel is rendered at 2x and box-filtered down (anti-aliasing); singularity dots, flip
// markers and the legend are drawn over it with Cairo.
#ifndef IPVF_RENDER_SURFACE_RENDER_H_
#define IPVF_RENDER_SURFACE_RENDER_H_

#include <Eigen/Core>
#include <memory>
#include <string>

#include "render/image.h"
#include "render/render_scene.h"

namespace ipvf {

enum class SurfaceStyle {
  // (a) flat-shaded mesh, the frame field as line glyphs (alpha blue, beta green) on evenly
  // spread faces, singularities as dots (index > 0 orange, < 0 purple).
  kField,
  // (b) the mesh textured with the parameterization: a checkerboard with the integer iso-lines
  // of u (blue) and v (green); flipped faces red, each also circled in red, drawn over the
  // surface even where it is hidden, so a picture shows red if and only if a face is flipped.
  kParam,
  // (quads) the flat-shaded mesh with the quad mesh's edges drawn over it, dark.
  kQuads,
};

struct SurfaceView {
  Eigen::Vector3d direction{0.0, 0.0, -1.0};  // the camera looks along this direction
  std::string label;                          // printed in the legend, e.g. "front"
};

class SurfaceRenderer {
 public:
  SurfaceRenderer();
  ~SurfaceRenderer();
  SurfaceRenderer(const SurfaceRenderer&) = delete;
  SurfaceRenderer& operator=(const SurfaceRenderer&) = delete;

  // One square panel of size x size pixels. False with a message if OpenGL is unavailable
  // or the scene lacks what the style shows (kParam needs corner_uv).
  bool Render(const RenderScene& scene, SurfaceStyle style, const SurfaceView& view, int size,
              Image* image, std::string* error);

 private:
  // Creates the OSMesa context once and binds a pixels x pixels buffer to it.
  bool MakeCurrent(int pixels, std::string* error);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ipvf

#endif  // IPVF_RENDER_SURFACE_RENDER_H_
