#include "mesh/mesh_decimation.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <vector>

#include "mesh/mesh_validation.h"

namespace ipvf {
namespace {

// ModAspectRatioT's bound: a collapse may leave triangles thinner than this only if it makes
// the thinnest around the vertex less thin. Without it, quadric collapses on joint (12,000 of
// 41,808 faces) left 5 faces of zero area by the input check's measure.
constexpr float kMaxAspectRatio = 10.0f;

}  // namespace

bool DecimateMesh(const TriMesh& mesh, size_t target_faces, TriMesh* out, std::string* error) {
  using Decimater = OpenMesh::Decimater::DecimaterT<TriMesh>;
  TriMesh copy = mesh;
  copy.request_face_normals();
  copy.update_face_normals();  // ModNormalFlippingT compares against them
  {
    Decimater decimater(copy);
    OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle normal_flipping;
    OpenMesh::Decimater::ModAspectRatioT<TriMesh>::Handle aspect_ratio;
    decimater.add(quadric);
    decimater.add(normal_flipping);
    decimater.add(aspect_ratio);
    decimater.module(aspect_ratio).set_aspect_ratio(kMaxAspectRatio);
    decimater.initialize();
    decimater.decimate_to_faces(0, target_faces);
    // While the decimater lives: it holds the status flags that mark the collapsed elements
    // deleted, and releases them when it goes.
    copy.garbage_collection();
  }
  // The collapses leave the mesh valid for OpenMesh but not always as ipvf's reader builds one
  // (an integration on it once failed with a Poisson system not positive definite, where the
  // same mesh written and read back integrated): rebuilt from its polygons.
  PolygonSoup soup;
  for (const auto& vh : copy.vertices()) {
    const auto& p = copy.point(vh);
    soup.points.push_back({p[0], p[1], p[2]});
  }
  for (const auto& fh : copy.faces()) {
    std::vector<int> polygon;
    for (const auto& vh : fh.vertices()) polygon.push_back(vh.idx());
    soup.polygons.push_back(std::move(polygon));
  }
  soup.point_line.assign(soup.points.size(), 0);
  soup.polygon_line.assign(soup.polygons.size(), 0);
  std::vector<std::string> warnings;
  *out = TriMesh();
  return BuildValidatedMesh("the decimated copy", std::move(soup), out, &warnings, error);
}

}  // namespace ipvf
