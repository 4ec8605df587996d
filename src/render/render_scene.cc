#include "render/render_scene.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "field/field_io.h"
#include "integrate/param_io.h"
#include "mesh/mesh_validation.h"
#include "pipeline/field_pipeline.h"
#include "util/text_reader.h"

namespace ipvf {

std::vector<bool> FlippedFaces(const RenderScene& scene) {
  std::vector<bool> flipped(scene.corner_uv.size(), false);
  for (size_t f = 0; f < scene.corner_uv.size(); ++f) {
    const auto& t = scene.corner_uv[f];
    const Eigen::Vector2d a = t[1] - t[0], b = t[2] - t[0];
    flipped[f] = !(a.x() * b.y() - a.y() * b.x() > 0.0);
  }
  return flipped;
}

RenderScene SceneFromMesh(const TriMesh& mesh) {
  RenderScene scene;
  for (const auto& vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    scene.vertices.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto& fh : mesh.faces()) {
    std::array<int, 3> f{};
    int k = 0;
    for (const auto& vh : fh.vertices()) f[k++] = vh.idx();
    scene.faces.push_back(f);
  }
  return scene;
}

RenderScene SceneFromRun(const FieldRun& run) {
  const TriMesh& mesh = ResultsMesh(run);
  RenderScene scene = SceneFromMesh(mesh);
  const FrameField& field = run.on_mesh.field;
  for (int f = 0; f < field.num_faces(); ++f)
    scene.frame.push_back({ResultsGeometry(run).ToWorld(f, field.alpha(f)),
                           ResultsGeometry(run).ToWorld(f, field.beta(f))});
  const IntegrationResult& integration = run.on_mesh.integration;
  if (integration.ok) {
    const Singularities& s = integration.singularities;
    for (size_t i = 0; i < s.vertex.size(); ++i)
      scene.singularities.emplace_back(s.vertex[i], s.index[i]);
    const Parameterization& param = integration.param;
    for (size_t f = 0; f < param.corner.size(); ++f) {
      std::array<Eigen::Vector2d, 3> t;
      for (int k = 0; k < 3; ++k) {
        const std::complex<double> uv = param.uv[param.corner[f][k]];
        t[k] = Eigen::Vector2d(uv.real(), uv.imag());
      }
      scene.corner_uv.push_back(t);
    }
    for (const auto& eh : mesh.edges())
      if (integration.cut.seam[eh.idx()]) scene.seams.emplace_back(eh.v0().idx(), eh.v1().idx());
  }
  if (run.quad.ok) {
    scene.quad_vertices = run.quad.quads.vertices;
    scene.quad_faces = run.quad.quads.faces;
  }
  return scene;
}

namespace {

// Two integers from a line's first two tokens.
bool TwoIntegers(const std::vector<std::string>& t, long* a, long* b) {
  return t.size() >= 2 && ParseInteger(t[0], a) && ParseInteger(t[1], b);
}

bool ReadSings(const std::string& path, int num_vertices, RenderScene* scene, std::string* error) {
  TextReader reader(path);
  std::vector<std::string> t;
  long n = 0, count = 0;
  if (!reader.ok() || !reader.NextLine(&t) || !TwoIntegers(t, &n, &count) || count < 0) {
    *error = reader.FileError("expected a first line 'N #S'");
    return false;
  }
  for (long i = 0; i < count; ++i) {
    long v = 0, index = 0;
    if (!reader.NextLine(&t) || !TwoIntegers(t, &v, &index)) {
      *error = reader.Error("expected 'vertex index' (singularity " + std::to_string(i + 1) +
                            " of " + std::to_string(count) + ")");
      return false;
    }
    if (v < 0 || v >= num_vertices) {
      *error = reader.Error("vertex " + std::to_string(v) + " is out of range");
      return false;
    }
    scene->singularities.emplace_back(static_cast<int>(v), static_cast<int>(index));
  }
  return true;
}

bool ReadSeams(const std::string& path, int num_vertices, RenderScene* scene, std::string* error) {
  TextReader reader(path);
  std::vector<std::string> t;
  while (reader.NextLine(&t)) {
    long a = 0, b = 0;
    if (!TwoIntegers(t, &a, &b) || a < 0 || b < 0 || a >= num_vertices || b >= num_vertices) {
      *error = reader.Error("expected two vertex ids 'v0 v1' in range");
      return false;
    }
    scene->seams.emplace_back(static_cast<int>(a), static_cast<int>(b));
  }
  return true;
}

// quads.obj through the project's OBJ parser (indices, /vt/vn, syntax errors with the line).
bool ReadQuadObj(const std::string& path, RenderScene* scene, std::string* error) {
  PolygonSoup soup;
  if (!ReadObj(path, &soup, error)) return false;
  for (size_t v = 0; v < soup.points.size(); ++v) {
    const Eigen::Vector3d p(soup.points[v][0], soup.points[v][1], soup.points[v][2]);
    if (!p.allFinite()) {
      *error =
          path + ":" + std::to_string(soup.point_line[v]) + ": a vertex needs 3 finite numbers";
      return false;
    }
    scene->quad_vertices.push_back(p);
  }
  for (size_t f = 0; f < soup.polygons.size(); ++f) {
    if (soup.polygons[f].size() < 3) {
      *error =
          path + ":" + std::to_string(soup.polygon_line[f]) + ": a face needs at least 3 corners";
      return false;
    }
    scene->quad_faces.push_back(soup.polygons[f]);
  }
  return true;
}

}  // namespace

bool ReadSceneFromResultDir(const std::string& dir, const std::string& mesh_path,
                            RenderScene* scene, std::string* error) {
  namespace fs = std::filesystem;
  *scene = RenderScene();
  const fs::path d(dir);
  const bool has_param = fs::exists(d / "param.obj");
  if (!mesh_path.empty()) {
    TriMesh mesh;
    if (!ReadTriMesh(mesh_path, &mesh, error)) return false;
    *scene = SceneFromMesh(mesh);
    if (has_param) {
      ParamObj param;
      if (!ReadParamObj((d / "param.obj").string(), &param, error)) return false;
      if (param.faces != scene->faces) {
        *error = (d / "param.obj").string() + ": its faces are not those of " + mesh_path;
        return false;
      }
      scene->corner_uv = std::move(param.corner_uv);
    }
  } else if (has_param) {
    ParamObj param;
    if (!ReadParamObj((d / "param.obj").string(), &param, error)) return false;
    scene->vertices = std::move(param.vertices);
    scene->faces = std::move(param.faces);
    scene->corner_uv = std::move(param.corner_uv);
  } else {
    *error = dir + ": no param.obj (give the mesh with --mesh)";
    return false;
  }
  const int nv = static_cast<int>(scene->vertices.size());
  const int nf = static_cast<int>(scene->faces.size());
  if (fs::exists(d / "field.rawfield")) {
    const std::string path = (d / "field.rawfield").string();
    RawField raw;
    if (!ReadRawField(path, &raw, error)) return false;
    if (static_cast<int>(raw.vectors.size()) != nf || raw.n < 2) {
      *error = path + ": " + std::to_string(raw.vectors.size()) + " faces of " +
               std::to_string(raw.n) + " vectors; the mesh has " + std::to_string(nf) +
               " faces and a frame needs 2 vectors";
      return false;
    }
    for (const auto& v : raw.vectors) scene->frame.push_back({v[0], v[1]});
  }
  if (fs::exists(d / "singularities.sings") &&
      !ReadSings((d / "singularities.sings").string(), nv, scene, error))
    return false;
  if (fs::exists(d / "seams.txt") && !ReadSeams((d / "seams.txt").string(), nv, scene, error))
    return false;
  if (fs::exists(d / "quads.obj") && !ReadQuadObj((d / "quads.obj").string(), scene, error))
    return false;
  return true;
}

}  // namespace ipvf
