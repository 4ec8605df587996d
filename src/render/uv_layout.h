// The UV layout in 2D, drawn with Cairo: every face of the cut mesh at its
// (u, v) (flipped faces filled red), the seams thick and blue (both copies of each seam edge),
// the mesh boundary black. SVG for zooming into large layouts, PNG for a quick look.
#ifndef IPVF_RENDER_UV_LAYOUT_H_
#define IPVF_RENDER_UV_LAYOUT_H_

#include <string>

#include "render/image.h"
#include "render/render_scene.h"

namespace ipvf {

struct UvLayoutOptions {
  int size = 1000;                 // the longer side, in pixels (SVG: points)
  int max_outlined_faces = 30000;  // above this, faces are filled without outlines
};

// False with a message if the scene has no parameterization.
bool DrawUvLayoutPng(const RenderScene& scene, const UvLayoutOptions& options, Image* image,
                     std::string* error);
bool DrawUvLayoutSvg(const RenderScene& scene, const UvLayoutOptions& options, std::string* svg,
                     std::string* error);

}  // namespace ipvf

#endif  // IPVF_RENDER_UV_LAYOUT_H_
