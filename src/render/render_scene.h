// What the pictures show, independent of how it was computed: the triangle mesh, and
// optionally the frame field, the singularities, the parameterization and the seams. Built
// from a run in memory (SceneFromRun, ipvf --render) or from a result folder written by ipvf
// (ReadSceneFromResultDir, tools/ipvf_render), so both give the same pictures.
#ifndef IPVF_RENDER_RENDER_SCENE_H_
#define IPVF_RENDER_RENDER_SCENE_H_

#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "mesh/tri_mesh.h"

namespace ipvf {

struct FieldRun;

struct RenderScene {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  // Per face, alpha and beta in world coordinates (the glyphs); empty: no field.
  std::vector<std::array<Eigen::Vector3d, 2>> frame;
  // Singular vertices and their indices in quarter turns.
  std::vector<std::pair<int, int>> singularities;
  // Per face, the (u, v) of its three corners; empty: no parameterization.
  std::vector<std::array<Eigen::Vector2d, 3>> corner_uv;
  // Seam edges as vertex pairs.
  std::vector<std::pair<int, int>> seams;
  // The quad mesh (quads.obj), drawn as a wireframe over the surface; empty: none.
  std::vector<Eigen::Vector3d> quad_vertices;
  std::vector<std::vector<int>> quad_faces;
};

// Per face: the parameterization reverses the face (signed UV area <= 0, the definition of
// param_measures). Empty when the scene has no parameterization.
std::vector<bool> FlippedFaces(const RenderScene& scene);

// The vertices and faces of `mesh` only.
RenderScene SceneFromMesh(const TriMesh& mesh);
RenderScene SceneFromRun(const FieldRun& run);

// Reads DIR/param.obj (or `mesh_path` when given: any mesh ipvf reads), and, when present,
// DIR/field.rawfield, DIR/singularities.sings, DIR/seams.txt and DIR/quads.obj. False with a
// one-line message naming the file on any defect.
bool ReadSceneFromResultDir(const std::string& dir, const std::string& mesh_path,
                            RenderScene* scene, std::string* error);

}  // namespace ipvf

#endif  // IPVF_RENDER_RENDER_SCENE_H_
