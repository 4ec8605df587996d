#include "render/uv_layout.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "render/cairo_image.h"

namespace ipvf {
namespace {

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Draws the layout into a width x height surface.
void Draw(const RenderScene& scene, const UvLayoutOptions& options, cairo_t* cr, double width,
          double height) {
  Eigen::Vector2d lo = scene.corner_uv[0][0], hi = lo;
  for (const auto& t : scene.corner_uv)
    for (const auto& p : t) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double margin = 0.03 * std::max(width, height);
  const double scale = std::min((width - 2 * margin) / std::max(hi.x() - lo.x(), 1e-300),
                                (height - 2 * margin) / std::max(hi.y() - lo.y(), 1e-300));
  auto to_px = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(margin + (p.x() - lo.x()) * scale,
                           height - margin - (p.y() - lo.y()) * scale);
  };
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const std::vector<bool> flipped = FlippedFaces(scene);
  const bool outline = static_cast<int>(scene.faces.size()) <= options.max_outlined_faces;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (int pass = 0; pass < 2; ++pass) {  // the flipped faces on top
    for (size_t f = 0; f < scene.faces.size(); ++f) {
      if (flipped[f] != (pass == 1)) continue;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d p = to_px(scene.corner_uv[f][k]);
        k == 0 ? cairo_move_to(cr, p.x(), p.y()) : cairo_line_to(cr, p.x(), p.y());
      }
      cairo_close_path(cr);
      if (pass == 1) {
        cairo_set_source_rgb(cr, 1.0, 0.0, 0.0);
        cairo_fill(cr);
      } else if (outline) {
        cairo_set_source_rgb(cr, 0.86, 0.88, 0.93);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.55, 0.57, 0.62);
        cairo_set_line_width(cr, 0.35);
        cairo_stroke(cr);
      } else {
        cairo_set_source_rgb(cr, 0.80, 0.83, 0.90);
        cairo_fill(cr);
      }
    }
  }
  // Edges used by one face only are the mesh boundary; seam edges are cut (two copies).
  std::map<std::pair<int, int>, int> edge_faces;
  for (const auto& t : scene.faces)
    for (int k = 0; k < 3; ++k) ++edge_faces[std::minmax(t[k], t[(k + 1) % 3])];
  std::set<std::pair<int, int>> seams;
  for (const auto& [a, b] : scene.seams) seams.insert(std::minmax(a, b));
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 0) {
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_set_line_width(cr, 1.0);
    } else {
      cairo_set_source_rgb(cr, 0.05, 0.35, 0.95);
      cairo_set_line_width(cr, 1.6);
    }
    for (size_t f = 0; f < scene.faces.size(); ++f) {
      const auto& t = scene.faces[f];
      for (int k = 0; k < 3; ++k) {
        const auto e = std::minmax(t[k], t[(k + 1) % 3]);
        const bool draw = pass == 0 ? edge_faces[e] == 1 : seams.count(e) > 0;
        if (!draw) continue;
        const Eigen::Vector2d p = to_px(scene.corner_uv[f][k]);
        const Eigen::Vector2d q = to_px(scene.corner_uv[f][(k + 1) % 3]);
        cairo_move_to(cr, p.x(), p.y());
        cairo_line_to(cr, q.x(), q.y());
      }
    }
    cairo_stroke(cr);
  }
  int flips = static_cast<int>(std::count(flipped.begin(), flipped.end(), true));
  char text[200];
  std::snprintf(text, sizeof(text), "UV layout: %zu faces, %zu seam edges (blue), %d flipped (red)",
                scene.faces.size(), seams.size(), flips);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double font = std::max(9.0, std::max(width, height) / 60.0);
  cairo_set_font_size(cr, font);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, margin * 0.5, font * 1.1);
  cairo_show_text(cr, text);
}

bool Extent(const RenderScene& scene, const UvLayoutOptions& options, int* w, int* h,
            std::string* error) {
  if (scene.corner_uv.empty() || scene.corner_uv.size() != scene.faces.size()) {
    *error = "render: no parameterization to lay out";
    return false;
  }
  Eigen::Vector2d lo = scene.corner_uv[0][0], hi = lo;
  for (const auto& t : scene.corner_uv)
    for (const auto& p : t) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double aspect =
      std::clamp((hi.y() - lo.y()) / std::max(hi.x() - lo.x(), 1e-300), 0.25, 4.0);
  *w = aspect <= 1.0 ? options.size : std::max(1, static_cast<int>(options.size / aspect));
  *h = aspect <= 1.0 ? std::max(1, static_cast<int>(options.size * aspect)) : options.size;
  return true;
}

}  // namespace

bool DrawUvLayoutPng(const RenderScene& scene, const UvLayoutOptions& options, Image* image,
                     std::string* error) {
  int w = 0, h = 0;
  if (!Extent(scene, options, &w, &h, error)) return false;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(surface);
  Draw(scene, options, cr, w, h);
  cairo_destroy(cr);
  *image = CairoSurfaceToImage(surface);
  cairo_surface_destroy(surface);
  return true;
}

bool DrawUvLayoutSvg(const RenderScene& scene, const UvLayoutOptions& options, std::string* svg,
                     std::string* error) {
  int w = 0, h = 0;
  if (!Extent(scene, options, &w, &h, error)) return false;
  svg->clear();
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(AppendToString, svg, w, h);
  cairo_t* cr = cairo_create(surface);
  Draw(scene, options, cr, w, h);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const bool ok = cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(surface);
  if (!ok) *error = "render: Cairo could not write the SVG";
  return ok;
}

}  // namespace ipvf
