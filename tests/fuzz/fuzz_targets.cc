#include "fuzz_targets.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "field/constraints.h"
#include "field/field_io.h"
#include "field/strokes.h"
#include "field/strokes_io.h"
#include "mesh/mesh_geometry.h"
#include "mesh/mesh_io.h"
#include "mesh/tri_mesh.h"
#include "render/render_scene.h"
#include "util/ply_format.h"

namespace ipvf::fuzz {
namespace {

// A 4 x 4 grid of squares split into 32 triangles, slightly curved.
struct FixedMesh {
  FixedMesh() {
    const int n = 4;
    std::vector<TriMesh::VertexHandle> v;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        v.push_back(mesh.add_vertex({double(i), double(j), 0.05 * (i * i - j)}));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        mesh.add_face(v[a], v[b], v[d]);
        mesh.add_face(v[a], v[d], v[c]);
      }
    std::string error;
    ComputeMeshGeometry(mesh, &geometry, &error);
  }
  TriMesh mesh;
  MeshGeometry geometry;
};

const FixedMesh& Mesh() {
  static const FixedMesh* m = new FixedMesh();
  return *m;
}

// One scratch path per process and extension (libFuzzer may run several jobs).
std::string ScratchPath(const char* extension) {
  const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return dir + "/ipvf_fuzz_" + std::to_string(getpid()) + extension;
}

// A contract of what a target parses: on violation, one line and abort (a crash for libFuzzer
// and for the replay test).
void Contract(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz contract violated: %s\n", what);
  std::abort();
}

std::string Scratch(const uint8_t* data, size_t size, const char* extension) {
  const std::string path = ScratchPath(extension);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace

int FuzzConstraints(const uint8_t* data, size_t size) {
  const std::string path = Scratch(data, size, ".constraints");
  std::vector<RawConstraint> raw;
  std::vector<FaceConstraint> out;
  std::string error;
  if (ParseConstraintsText(path, &raw, &error))
    PrepareConstraints(raw, Mesh().geometry, path, &out, &error);
  return 0;
}

namespace {
// A field file read by `reader`, then converted on the fixed mesh.
int FuzzField(const uint8_t* data, size_t size, const char* extension,
              bool (*reader)(const std::string&, RawField*, std::string*)) {
  const std::string path = Scratch(data, size, extension);
  RawField raw;
  FrameField field;
  std::string error;
  if (reader(path, &raw, &error)) RawFieldToFrameField(raw, Mesh().geometry, path, &field, &error);
  return 0;
}
}  // namespace

int FuzzRawField(const uint8_t* data, size_t size) {
  return FuzzField(data, size, ".rawfield", ReadRawField);
}

int FuzzFfield(const uint8_t* data, size_t size) {
  return FuzzField(data, size, ".ffield", ReadFfield);
}

int FuzzDmat(const uint8_t* data, size_t size) {
  const std::string path = Scratch(data, size, ".dmat");
  Eigen::MatrixXd m;
  std::string error;
  ReadDmat(path, &m, &error);
  for (int level : {1, 2}) {
    std::vector<RawConstraint> raw;
    std::vector<FaceConstraint> out;
    if (ReadConstraintsDmatTable(path, Mesh().geometry.num_faces(), level, &raw, &error))
      PrepareConstraints(raw, Mesh().geometry, path, &out, &error);
  }
  return 0;
}

int FuzzMesh(const uint8_t* data, size_t size) {
  // The first byte picks the format, the rest is the file.
  if (size == 0) return 0;
  static const char* const kExtensions[3] = {".obj", ".off", ".ply"};
  const std::string path = Scratch(data + 1, size - 1, kExtensions[data[0] % 3]);
  TriMesh mesh;
  std::string error;
  std::vector<std::string> warnings;
  if (!ReadTriMesh(path, &mesh, &error, &warnings)) {
    Contract(!error.empty() && error.find('\n') == std::string::npos,
             "a rejected mesh gets one non-empty line");
    return 0;
  }
  // What ipvf may assume of a mesh it read: faces, triangles only, finite points.
  Contract(mesh.n_faces() > 0, "a read mesh has faces");
  for (const auto& fh : mesh.faces()) Contract(fh.valence() == 3, "a read mesh has triangles");
  for (const auto& vh : mesh.vertices())
    for (int d = 0; d < 3; ++d) Contract(std::isfinite(mesh.point(vh)[d]), "finite points");
  // Written as PLY (ipvf's writer) and read again, it is the same mesh, with no repair.
  const std::string again_path = ScratchPath("_again.ply");
  std::ofstream(again_path, std::ios::binary | std::ios::trunc) << FormatPly(ToPlyMesh(mesh));
  TriMesh again;
  std::vector<std::string> again_warnings;
  Contract(ReadTriMesh(again_path, &again, &error, &again_warnings), "a re-written mesh reads");
  Contract(again_warnings.empty(), "a re-written mesh needs no repair");
  Contract(again.n_vertices() == mesh.n_vertices() && again.n_faces() == mesh.n_faces(),
           "a re-written mesh has the same size");
  for (const auto& fh : mesh.faces()) {
    auto a = fh.vertices().begin();
    for (const auto& vh : again.fv_range(again.face_handle(fh.idx())))
      Contract((*a++).idx() == vh.idx(), "a re-written mesh has the same faces");
  }
  for (const auto& vh : mesh.vertices())
    Contract(mesh.point(vh) == again.point(vh), "a re-written mesh has the same points");
  MeshGeometry geometry;
  std::vector<int> components;
  if (ComputeMeshGeometry(mesh, &geometry, &error)) FaceComponents(mesh, &components);
  return 0;
}

int FuzzResult(const uint8_t* data, size_t size) {
  // A result folder as ipvf_render reads it. The first byte picks the fuzzed file: param.obj
  // alone, or a valid param.obj of the fixed mesh with the rest as singularities.sings,
  // seams.txt or quads.obj.
  if (size == 0) return 0;
  const std::string dir = ScratchPath("_result.d");
  ::mkdir(dir.c_str(), 0700);
  for (const char* name : {"/param.obj", "/singularities.sings", "/seams.txt"})
    std::remove((dir + name).c_str());
  static const char* const kFiles[4] = {"/param.obj", "/singularities.sings", "/seams.txt",
                                        "/quads.obj"};
  const char* fuzzed = kFiles[data[0] % 4];
  std::remove((dir + "/quads.obj").c_str());
  if (data[0] % 4 != 0) {
    std::ofstream obj(dir + "/param.obj");
    const TriMesh& mesh = Mesh().mesh;
    for (const auto& vh : mesh.vertices())
      obj << "v " << mesh.point(vh)[0] << " " << mesh.point(vh)[1] << " " << mesh.point(vh)[2]
          << "\n";
    for (const auto& vh : mesh.vertices())
      obj << "vt " << mesh.point(vh)[0] << " " << mesh.point(vh)[1] << "\n";
    for (const auto& fh : mesh.faces()) {
      obj << "f";
      for (const auto& vh : fh.vertices()) obj << " " << vh.idx() + 1 << "/" << vh.idx() + 1;
      obj << "\n";
    }
  }
  {
    std::ofstream out(dir + fuzzed, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  RenderScene scene;
  std::string error;
  if (ReadSceneFromResultDir(dir, "", &scene, &error)) FlippedFaces(scene);
  return 0;
}

// A strokes file on the fixed mesh, traced; what StrokeConstraints returns must pass
// PrepareConstraints (one constraint per face, vectors in the face plane, a and b not parallel),
// so a failure there is a bug and traps.
int FuzzStrokes(const uint8_t* data, size_t size) {
  const std::string path = Scratch(data, size, ".strokes");
  std::vector<Stroke> strokes;
  std::vector<RawConstraint> raw;
  std::vector<FaceConstraint> out;
  std::string error;
  if (ReadStrokes(path, Mesh().mesh, &strokes, &error) &&
      StrokeConstraints(Mesh().mesh, Mesh().geometry, strokes, &raw, &error) &&
      !PrepareConstraints(raw, Mesh().geometry, path, &out, &error))
    __builtin_trap();
  return 0;
}

Target TargetByName(const std::string& name) {
  if (name == "constraints") return FuzzConstraints;
  if (name == "rawfield") return FuzzRawField;
  if (name == "ffield") return FuzzFfield;
  if (name == "dmat") return FuzzDmat;
  if (name == "mesh") return FuzzMesh;
  if (name == "result") return FuzzResult;
  if (name == "strokes") return FuzzStrokes;
  return nullptr;
}

}  // namespace ipvf::fuzz
