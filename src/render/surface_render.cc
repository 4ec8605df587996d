#include "render/surface_render.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <vector>

#include "render/cairo_image.h"
#include "render/gl_api.h"

namespace ipvf {
namespace {

constexpr int kSupersample = 2;

// OpenGL and OSMesa, loaded by SurfaceRenderer::MakeCurrent before anything is drawn.
const GlApi* gl = nullptr;

// Colours (RGB 0-255). None of them passes IsFlipRed except kFlipped.
constexpr float kBase[3] = {0.78f, 0.80f, 0.86f};   // the mesh without texture
constexpr float kAlpha[3] = {0.08f, 0.24f, 0.85f};  // alpha glyphs
constexpr float kBeta[3] = {0.0f, 0.55f, 0.22f};    // beta glyphs
constexpr double kPositive[3] = {0.95, 0.55, 0.0};  // singularity index > 0 (orange)
constexpr double kNegative[3] = {0.50, 0.0, 0.80};  // singularity index < 0 (purple)
constexpr float kFlipped[3] = {1.0f, 0.0f, 0.0f};

struct Camera {
  Eigen::Vector3d center, right, up, back;  // back = towards the camera
  double radius = 1.0;
  int pixels = 1;
  Eigen::Vector3d Eye(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - center;
    return {d.dot(right), d.dot(up), d.dot(back)};
  }
  // Pixel coordinates (x right, y down) in a pixels x pixels image.
  Eigen::Vector2d Pixel(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d e = Eye(p);
    return {(e.x() / radius * 0.5 + 0.5) * pixels, (0.5 - e.y() / radius * 0.5) * pixels};
  }
  // The depth OpenGL stores for p with glOrtho(-r, r, -r, r, -3r, 3r).
  double Depth(const Eigen::Vector3d& p) const { return 0.5 - Eye(p).z() / (6.0 * radius); }
};

Camera MakeCamera(const RenderScene& scene, const Eigen::Vector3d& direction, int pixels) {
  Camera c;
  Eigen::Vector3d lo = scene.vertices.front(), hi = lo;
  for (const auto& v : scene.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  c.center = 0.5 * (lo + hi);
  c.radius = std::max(0.5 * (hi - lo).norm(), 1e-300) * 1.04;  // a small margin
  c.back = -direction.normalized();
  const Eigen::Vector3d up_hint =
      std::abs(c.back.y()) > 0.95 ? Eigen::Vector3d(0, 0, -1) : Eigen::Vector3d(0, 1, 0);
  c.right = up_hint.cross(c.back).normalized();
  c.up = c.back.cross(c.right);
  c.pixels = pixels;
  return c;
}

// A tileable 256x256 texture of one 2x2 block of grid cells: two light checker colours, the
// u = integer lines (vertical, blue) and the v = integer lines (horizontal, green).
std::vector<uint8_t> GridTexture() {
  constexpr int n = 256, half = n / 2, line = 5;
  std::vector<uint8_t> t(n * n * 4);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      uint8_t* p = &t[(y * n + x) * 4];
      const bool dark = (x < half) != (y < half);
      uint8_t rgb[3] = {static_cast<uint8_t>(dark ? 200 : 245),
                        static_cast<uint8_t>(dark ? 204 : 245),
                        static_cast<uint8_t>(dark ? 214 : 245)};
      const bool u_line = x % half < line || x % half >= half - line;
      const bool v_line = y % half < line || y % half >= half - line;
      if (u_line) rgb[0] = 30, rgb[1] = 80, rgb[2] = 210;
      if (v_line) rgb[0] = 20, rgb[1] = 150, rgb[2] = 60;
      p[0] = rgb[0], p[1] = rgb[1], p[2] = rgb[2], p[3] = 255;
    }
  return t;
}

void SetColor(const float* c) { gl->Color3f(c[0], c[1], c[2]); }

// Cairo over an image: drawing goes to a copy, written back when the overlay ends.
class Overlay {
 public:
  explicit Overlay(Image* image)
      : image_(image), surface_(ImageToCairoSurface(*image)), cr_(cairo_create(surface_)) {}
  ~Overlay() {
    cairo_destroy(cr_);
    *image_ = CairoSurfaceToImage(surface_);
    cairo_surface_destroy(surface_);
  }
  cairo_t* cr() { return cr_; }

 private:
  Image* image_;
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

void Legend(cairo_t* cr, int size, const std::vector<std::string>& lines) {
  const double font = std::max(9.0, size / 50.0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font);
  double y = size - font * 0.6 - (lines.size() - 1) * font * 1.3;
  for (const std::string& line : lines) {
    cairo_move_to(cr, font * 0.6, y);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_show_text(cr, line.c_str());
    y += font * 1.3;
  }
}

}  // namespace

struct SurfaceRenderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer;
  int buffer_size = 0;
  GLuint texture = 0;
};

SurfaceRenderer::SurfaceRenderer() : impl_(new Impl) {}

SurfaceRenderer::~SurfaceRenderer() {
  if (impl_->context) gl->DestroyContext(impl_->context);
}

namespace {

// One scene, style and view on its way into a picture: what the drawing steps below share.
struct Frame {
  Frame(const RenderScene& s, SurfaceStyle st, const Camera& c, int sz)
      : scene(s), style(st), cam(c), size(sz) {}
  const RenderScene& scene;
  SurfaceStyle style;
  Camera cam;
  int size = 0;               // output pixels; the rendered (supersampled) size is cam.pixels
  std::vector<bool> flipped;  // per face (kParam only)
  std::vector<Eigen::Vector3d> normal;  // per face
  double cell = 1.0;                    // UV length of one grid cell of the texture
};

bool CheckScene(const RenderScene& scene, SurfaceStyle style, const SurfaceView& view,
                std::string* error) {
  if (scene.faces.empty() || scene.vertices.empty()) {
    *error = "render: the mesh is empty";
    return false;
  }
  if (style == SurfaceStyle::kParam && scene.corner_uv.size() != scene.faces.size()) {
    *error = "render: no parameterization to show";
    return false;
  }
  if (style == SurfaceStyle::kQuads && scene.quad_faces.empty()) {
    *error = "render: no quad mesh to show";
    return false;
  }
  if (!(view.direction.norm() > 0.0) || !view.direction.allFinite()) {
    *error = "render: the view direction must be a non-zero vector";
    return false;
  }
  return true;
}

// Projection, view matrix and lights for the camera.
void SetUpView(const Camera& cam) {
  const double r = cam.radius;
  gl->Viewport(0, 0, cam.pixels, cam.pixels);
  gl->ClearColor(1, 1, 1, 1);
  gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl->Enable(GL_DEPTH_TEST);
  gl->MatrixMode(GL_PROJECTION);
  gl->LoadIdentity();
  gl->Ortho(-r, r, -r, r, -3 * r, 3 * r);
  gl->MatrixMode(GL_MODELVIEW);
  gl->LoadIdentity();
  // A headlight from the upper left, in eye coordinates, and two-sided lighting (open meshes
  // show their back side).
  const GLfloat light_dir[4] = {-0.3f, 0.4f, 1.0f, 0.0f};
  const GLfloat diffuse[4] = {0.72f, 0.72f, 0.72f, 1.0f};
  const GLfloat ambient[4] = {0.38f, 0.38f, 0.38f, 1.0f};
  gl->Lightfv(GL_LIGHT0, GL_POSITION, light_dir);
  gl->Lightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  gl->LightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  gl->LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  gl->Enable(GL_LIGHT0);
  gl->Enable(GL_COLOR_MATERIAL);
  gl->ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl->Enable(GL_NORMALIZE);
  // View matrix (column-major): rows right, up, back. Positions are sent relative to the
  // centre (float precision on meshes far from the origin), so there is no translation.
  GLdouble mv[16] = {0};
  for (int k = 0; k < 3; ++k) {
    mv[4 * k + 0] = cam.right[k];
    mv[4 * k + 1] = cam.up[k];
    mv[4 * k + 2] = cam.back[k];
  }
  mv[15] = 1.0;
  gl->LoadMatrixd(mv);
}

// Face normals, flipped faces and the texture's cell size.
void ComputeFaceData(Frame* frame) {
  const RenderScene& scene = frame->scene;
  const size_t nf = scene.faces.size();
  const bool param = frame->style == SurfaceStyle::kParam;
  frame->flipped = param ? FlippedFaces(scene) : std::vector<bool>(nf, false);
  double uv_area = 0.0;
  frame->normal.resize(nf);
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = scene.faces[f];
    const Eigen::Vector3d n = (scene.vertices[t[1]] - scene.vertices[t[0]])
                                  .cross(scene.vertices[t[2]] - scene.vertices[t[0]]);
    frame->normal[f] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d(0, 0, 1);
    if (param) {
      const auto& q = scene.corner_uv[f];
      const Eigen::Vector2d a = q[1] - q[0], b = q[2] - q[0];
      uv_area += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
    }
  }
  // About 500 grid cells over the surface.
  frame->cell = uv_area > 0.0 ? std::sqrt(uv_area / 500.0) : 1.0;
}

// The surface, flat shaded with the face normals: plain, or (kParam) with the grid texture
// on the faces that are not flipped and red on those that are.
void DrawSurface(const Frame& frame, GLuint* texture) {
  const RenderScene& scene = frame.scene;
  const size_t nf = scene.faces.size();
  const bool param = frame.style == SurfaceStyle::kParam;
  std::vector<float> pos, nor, tex;
  pos.reserve(nf * 9), nor.reserve(nf * 9);
  auto push_face = [&](size_t f) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = scene.vertices[scene.faces[f][k]] - frame.cam.center;
      for (int c = 0; c < 3; ++c) pos.push_back(static_cast<float>(p[c]));
      for (int c = 0; c < 3; ++c) nor.push_back(static_cast<float>(frame.normal[f][c]));
      if (param)
        for (int c = 0; c < 2; ++c)
          tex.push_back(static_cast<float>(scene.corner_uv[f][k][c] / (2.0 * frame.cell)));
    }
  };
  gl->Enable(GL_LIGHTING);
  gl->Enable(GL_POLYGON_OFFSET_FILL);
  gl->PolygonOffset(1.0f, 1.0f);
  gl->EnableClientState(GL_VERTEX_ARRAY);
  gl->EnableClientState(GL_NORMAL_ARRAY);
  auto draw = [&]() {
    gl->VertexPointer(3, GL_FLOAT, 0, pos.data());
    gl->NormalPointer(GL_FLOAT, 0, nor.data());
    if (!tex.empty()) gl->TexCoordPointer(2, GL_FLOAT, 0, tex.data());
    gl->DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(pos.size() / 3));
  };
  if (param) {
    if (!*texture) {
      const std::vector<uint8_t> grid = GridTexture();
      gl->GenTextures(1, texture);
      gl->BindTexture(GL_TEXTURE_2D, *texture);
      gl->TexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
      gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     grid.data());
    }
    gl->BindTexture(GL_TEXTURE_2D, *texture);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    gl->TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    for (size_t f = 0; f < nf; ++f)
      if (!frame.flipped[f]) push_face(f);
    gl->Enable(GL_TEXTURE_2D);
    gl->EnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl->Color3f(1, 1, 1);
    draw();
    gl->DisableClientState(GL_TEXTURE_COORD_ARRAY);
    gl->Disable(GL_TEXTURE_2D);
    pos.clear(), nor.clear(), tex.clear();
    for (size_t f = 0; f < nf; ++f)
      if (frame.flipped[f]) push_face(f);
    SetColor(kFlipped);
    draw();
  } else {
    for (size_t f = 0; f < nf; ++f) push_face(f);
    SetColor(kBase);
    draw();
  }
  gl->DisableClientState(GL_NORMAL_ARRAY);
  gl->Disable(GL_LIGHTING);
  gl->Disable(GL_POLYGON_OFFSET_FILL);
}

// Field glyphs on evenly spread faces: one face per cell of a 3D grid whose spacing is about
// 14 output pixels, each glyph a cross of the +-alpha and +-beta segments. Returns how many.
int DrawGlyphs(const Frame& frame) {
  const RenderScene& scene = frame.scene;
  const Camera& cam = frame.cam;
  const size_t nf = scene.faces.size();
  const double spacing = 2.0 * cam.radius * 14.0 / frame.size;
  std::unordered_map<long long, size_t> chosen;
  std::vector<double> norms;
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = scene.faces[f];
    const Eigen::Vector3d c =
        (scene.vertices[t[0]] + scene.vertices[t[1]] + scene.vertices[t[2]]) / 3.0;
    const Eigen::Vector3d q = ((c - cam.center) / spacing).array().floor();
    const long long key = (static_cast<long long>(q.x()) * 73856093LL) ^
                          (static_cast<long long>(q.y()) * 19349663LL) ^
                          (static_cast<long long>(q.z()) * 83492791LL);
    chosen.emplace(key, f);
    norms.push_back(scene.frame[f][0].norm());
    norms.push_back(scene.frame[f][1].norm());
  }
  std::nth_element(norms.begin(), norms.begin() + norms.size() / 2, norms.end());
  const double median = std::max(norms[norms.size() / 2], 1e-300);
  std::vector<size_t> faces;
  for (const auto& [key, f] : chosen) faces.push_back(f);
  std::sort(faces.begin(), faces.end());
  std::vector<float> lines_alpha, lines_beta;
  const double lift = 2e-3 * cam.radius;
  for (size_t f : faces) {
    const auto& t = scene.faces[f];
    const Eigen::Vector3d& n = frame.normal[f];
    const Eigen::Vector3d c =
        (scene.vertices[t[0]] + scene.vertices[t[1]] + scene.vertices[t[2]]) / 3.0 +
        (n.dot(cam.back) >= 0.0 ? lift : -lift) * n;  // towards the camera
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d v = scene.frame[f][k] / median;
      const Eigen::Vector3d d =
          0.36 * spacing * (v.norm() > 1.6 ? Eigen::Vector3d(v.normalized() * 1.6) : v);
      std::vector<float>& out = k == 0 ? lines_alpha : lines_beta;
      for (const Eigen::Vector3d& p :
           {Eigen::Vector3d(c - d - cam.center), Eigen::Vector3d(c + d - cam.center)})
        for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(p[i]));
    }
  }
  gl->LineWidth(1.6f * kSupersample);
  gl->Enable(GL_LINE_SMOOTH);
  for (int k = 0; k < 2; ++k) {
    const std::vector<float>& lines = k == 0 ? lines_alpha : lines_beta;
    SetColor(k == 0 ? kAlpha : kBeta);
    gl->VertexPointer(3, GL_FLOAT, 0, lines.data());
    gl->DrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() / 3));
  }
  return static_cast<int>(faces.size());
}

// Every quad-mesh face's edges (shared edges twice), lifted towards the camera.
void DrawQuadEdges(const Frame& frame) {
  const RenderScene& scene = frame.scene;
  const Camera& cam = frame.cam;
  std::vector<float> lines;
  const double lift = 3e-3 * cam.radius;
  for (const auto& f : scene.quad_faces)
    for (size_t k = 0; k < f.size(); ++k)
      for (int v : {f[k], f[(k + 1) % f.size()]}) {
        const Eigen::Vector3d q = scene.quad_vertices[v] - cam.center + lift * cam.back;
        for (int i = 0; i < 3; ++i) lines.push_back(static_cast<float>(q[i]));
      }
  gl->LineWidth(1.3f * kSupersample);
  gl->Color3f(0.1f, 0.1f, 0.12f);
  gl->VertexPointer(3, GL_FLOAT, 0, lines.data());
  gl->DrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() / 3));
}

// The Cairo marks in output pixels: singularities (kField) or circled flipped faces (the
// others), each only where the depth buffer shows it. Returns how many were drawn.
int DrawMarks(const Frame& frame, const std::vector<float>& depth, cairo_t* cr) {
  const RenderScene& scene = frame.scene;
  const Camera& cam = frame.cam;
  const int pixels = cam.pixels;
  Camera out_cam = cam;
  out_cam.pixels = frame.size;
  auto visible = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d px = cam.Pixel(p);
    const int x = static_cast<int>(px.x()), y = static_cast<int>(px.y());
    if (x < 0 || y < 0 || x >= pixels || y >= pixels) return false;
    float nearest = 1.0f;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int xx = std::clamp(x + dx, 0, pixels - 1), yy = std::clamp(y + dy, 0, pixels - 1);
        nearest = std::min(nearest, depth[static_cast<size_t>(pixels - 1 - yy) * pixels + xx]);
      }
    return cam.Depth(p) <= nearest + 0.01;
  };
  const double dot = std::max(2.5, frame.size / 160.0);
  int marks = 0;
  if (frame.style == SurfaceStyle::kField) {
    for (const auto& [v, index] : scene.singularities) {
      if (index == 0 || !visible(scene.vertices[v])) continue;
      const Eigen::Vector2d px = out_cam.Pixel(scene.vertices[v]);
      const double* c = index > 0 ? kPositive : kNegative;
      cairo_arc(cr, px.x(), px.y(), dot * std::sqrt(std::abs(index)), 0, 2 * M_PI);
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      ++marks;
    }
    return marks;
  }
  cairo_set_source_rgb(cr, kFlipped[0], kFlipped[1], kFlipped[2]);
  cairo_set_line_width(cr, std::max(1.5, frame.size / 400.0));
  for (size_t f = 0; f < scene.faces.size(); ++f) {
    if (!frame.flipped[f]) continue;
    ++marks;
    const auto& t = scene.faces[f];
    const Eigen::Vector3d c =
        (scene.vertices[t[0]] + scene.vertices[t[1]] + scene.vertices[t[2]]) / 3.0;
    const Eigen::Vector2d px = out_cam.Pixel(c);
    cairo_new_sub_path(cr);
    cairo_arc(cr, px.x(), px.y(), 2.5 * dot, 0, 2 * M_PI);
  }
  cairo_stroke(cr);
  return marks;
}

std::vector<std::string> LegendLines(const Frame& frame, const SurfaceView& view, int glyphs,
                                     int marks) {
  const RenderScene& scene = frame.scene;
  char line[200];
  std::vector<std::string> legend;
  if (frame.style == SurfaceStyle::kField) {
    std::snprintf(line, sizeof(line), "%s: %zu faces, field on %d faces (alpha blue, beta green)",
                  view.label.c_str(), scene.faces.size(), glyphs);
    legend.push_back(line);
    std::snprintf(line, sizeof(line),
                  "%zu singularities (%d visible): index > 0 orange, < 0 purple",
                  scene.singularities.size(), marks);
    legend.push_back(line);
  } else if (frame.style == SurfaceStyle::kQuads) {
    int quads = 0;
    for (const auto& f : scene.quad_faces) quads += f.size() == 4;
    std::snprintf(line, sizeof(line), "%s: %d quads, %zu other faces", view.label.c_str(), quads,
                  scene.quad_faces.size() - quads);
    legend.push_back(line);
  } else {
    std::snprintf(line, sizeof(line), "%s: u lines blue, v lines green, cell %.3g",
                  view.label.c_str(), frame.cell);
    legend.push_back(line);
    std::snprintf(line, sizeof(line), "%d flipped faces%s", marks, marks ? " (red, circled)" : "");
    legend.push_back(line);
  }
  return legend;
}

}  // namespace

bool SurfaceRenderer::MakeCurrent(int pixels, std::string* error) {
  Impl& m = *impl_;
  gl = LoadGl(error);  // loads once; later calls return the same table
  if (!gl) return false;
  if (!m.context) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           2,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           1,
                           0};
    m.context = gl->CreateContextAttribs(attribs, nullptr);
    if (!m.context) {
      *error = "render: OSMesa could not create an OpenGL context";
      return false;
    }
  }
  if (m.buffer_size != pixels) {
    m.buffer.assign(static_cast<size_t>(pixels) * pixels * 4, 0);
    m.buffer_size = pixels;
  }
  if (!gl->MakeCurrent(m.context, m.buffer.data(), GL_UNSIGNED_BYTE, pixels, pixels)) {
    *error = "render: OSMesa could not bind a " + std::to_string(pixels) + " pixel buffer";
    return false;
  }
  return true;
}

bool SurfaceRenderer::Render(const RenderScene& scene, SurfaceStyle style, const SurfaceView& view,
                             int size, Image* image, std::string* error) {
  if (!CheckScene(scene, style, view, error)) return false;
  const int pixels = size * kSupersample;
  if (!MakeCurrent(pixels, error)) return false;
  Frame frame(scene, style, MakeCamera(scene, view.direction, pixels), size);
  SetUpView(frame.cam);
  ComputeFaceData(&frame);
  DrawSurface(frame, &impl_->texture);
  int glyphs = 0;
  if (style == SurfaceStyle::kField && scene.frame.size() == scene.faces.size())
    glyphs = DrawGlyphs(frame);
  if (style == SurfaceStyle::kQuads) DrawQuadEdges(frame);
  gl->DisableClientState(GL_VERTEX_ARRAY);
  gl->Finish();
  std::vector<float> depth(static_cast<size_t>(pixels) * pixels);
  gl->ReadPixels(0, 0, pixels, pixels, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());

  // OSMesa's buffer is bottom row first.
  Image big(pixels, pixels);
  for (int y = 0; y < pixels; ++y)
    std::copy_n(&impl_->buffer[static_cast<size_t>(pixels - 1 - y) * pixels * 4],
                static_cast<size_t>(pixels) * 4, big.at(0, y));
  *image = Downsample(big, kSupersample);

  Overlay overlay(image);
  const int marks = DrawMarks(frame, depth, overlay.cr());
  Legend(overlay.cr(), size, LegendLines(frame, view, glyphs, marks));
  return true;
}

}  // namespace ipvf
