#include "mesh/mesh_decimation.h"

#include <glog/logging.h>

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <array>
#include <map>
#include <utility>
#include <vector>

#include "mesh/mesh_validation.h"

namespace ipvf {
namespace {

// ModAspectRatioT's bound: a collapse may leave triangles thinner than this only if it makes
// the thinnest around the vertex less thin. Without it, quadric collapses on joint (12,000 of
// 41,808 faces) left 5 faces of zero area by the input check's measure.
constexpr float kMaxAspectRatio = 10.0f;

// Refuses a collapse that would leave an edge longer than a bound: collapsing v0 into v1 joins
// v1 to v0's neighbours. The quadric error alone lets planar parts decimate into triangles many
// quads wide, on which a field, constant per face, cannot follow what the quads need.
template <class MeshT>
class ModMaxEdgeLengthT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModMaxEdgeLengthT, MeshT, MaxEdgeLength);
  explicit ModMaxEdgeLengthT(MeshT& mesh) : Base(mesh, /*is_binary=*/true), mesh_(mesh) {}
  void set_max_length(double length) { max_squared_ = length * length; }
  float collapse_priority(const CollapseInfo& ci) override {
    for (const auto& w : mesh_.vv_range(ci.v0))
      if (w != ci.v1 && (mesh_.point(w) - ci.p1).sqrnorm() > max_squared_)
        return float(Base::ILLEGAL_COLLAPSE);
    return float(Base::LEGAL_COLLAPSE);
  }

 private:
  MeshT& mesh_;
  double max_squared_ = 0.0;
};

// Marks the kept features in copy's status (requested here, so that it outlives the
// decimater's own request).
void MarkFeatures(const KeptFeatures& keep, TriMesh* copy) {
  copy->request_vertex_status();
  copy->request_edge_status();
  CHECK(keep.edge.empty() || keep.edge.size() == copy->n_edges());
  CHECK(keep.locked.empty() || keep.locked.size() == copy->n_vertices());
  for (const auto& eh : copy->edges()) {
    if (keep.edge.empty() || !keep.edge[eh.idx()]) continue;
    copy->status(eh).set_feature(true);
    copy->status(eh.v0()).set_feature(true);
    copy->status(eh.v1()).set_feature(true);
  }
  for (const auto& vh : copy->vertices())
    if (!keep.locked.empty() && keep.locked[vh.idx()]) copy->status(vh).set_locked(true);
}

// The feature edges of the decimated copy as pairs of its vertices' positions (the rebuild
// renumbers the vertices, and a collapse moves none).
using Point = std::array<double, 3>;
std::vector<std::pair<Point, Point>> FeatureEdgePoints(const TriMesh& copy) {
  std::vector<std::pair<Point, Point>> edges;
  for (const auto& eh : copy.edges()) {
    if (!copy.status(eh).feature()) continue;
    const auto& a = copy.point(eh.v0());
    const auto& b = copy.point(eh.v1());
    edges.push_back({{a[0], a[1], a[2]}, {b[0], b[1], b[2]}});
  }
  return edges;
}

// Per edge of `out`: whether it is one of `edges` (by its end points' positions).
std::vector<bool> FeatureEdgesOf(const TriMesh& out,
                                 const std::vector<std::pair<Point, Point>>& edges) {
  std::map<Point, int> vertex;
  for (const auto& vh : out.vertices()) {
    const auto& p = out.point(vh);
    vertex.emplace(Point{p[0], p[1], p[2]}, vh.idx());
  }
  std::vector<bool> feature(out.n_edges(), false);
  for (const auto& [a, b] : edges) {
    const auto ia = vertex.find(a), ib = vertex.find(b);
    if (ia == vertex.end() || ib == vertex.end()) continue;
    const auto h = out.find_halfedge(out.vertex_handle(ia->second), out.vertex_handle(ib->second));
    if (h.is_valid()) feature[out.edge_handle(h).idx()] = true;
  }
  return feature;
}

}  // namespace

bool DecimateMesh(const TriMesh& mesh, size_t target_faces, TriMesh* out, std::string* error,
                  const KeptFeatures* keep, std::vector<bool>* copy_feature_edge) {
  using Decimater = OpenMesh::Decimater::DecimaterT<TriMesh>;
  TriMesh copy = mesh;
  copy.request_face_normals();
  copy.update_face_normals();  // ModNormalFlippingT compares against them
  if (keep) MarkFeatures(*keep, &copy);
  std::vector<std::pair<Point, Point>> feature_edges;
  {
    Decimater decimater(copy);
    OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle normal_flipping;
    OpenMesh::Decimater::ModAspectRatioT<TriMesh>::Handle aspect_ratio;
    decimater.add(quadric);
    decimater.add(normal_flipping);
    decimater.add(aspect_ratio);
    decimater.module(aspect_ratio).set_aspect_ratio(kMaxAspectRatio);
    ModMaxEdgeLengthT<TriMesh>::Handle max_edge;
    if (keep && keep->max_edge_length > 0.0) {
      decimater.add(max_edge);
      decimater.module(max_edge).set_max_length(keep->max_edge_length);
    }
    decimater.initialize();
    decimater.decimate_to_faces(0, target_faces);
    // While the decimater lives: it holds the status flags that mark the collapsed elements
    // deleted, and releases them when it goes.
    copy.garbage_collection();
    if (keep) feature_edges = FeatureEdgePoints(copy);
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
  if (!BuildValidatedMesh("the decimated copy", std::move(soup), out, &warnings, error))
    return false;
  if (keep && copy_feature_edge) *copy_feature_edge = FeatureEdgesOf(*out, feature_edges);
  return true;
}

}  // namespace ipvf
