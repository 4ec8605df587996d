// Hausdorff distance between two meshes (quad issue acceptance: quads.obj against the input),
// sampled at every vertex, edge midpoint and face centroid of each mesh, each sample's distance
// to the closest triangle of the other (brute force; polygons are fan-triangulated). Prints one
// markdown row: max A->B, max B->A, Hausdorff, and Hausdorff / bounding-box diagonal of A.
//   hausdorff --a=input.obj --b=out/quads.obj
// --a goes through ipvf's mesh reader (a valid input mesh); --b, when it is an OBJ, is read as
// the polygons it holds, without the manifold checks: the distance is a geometric measure, and
// a quad mesh with defects (duplicate faces, non-manifold vertices) still has one.
#include <gflags/gflags.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "mesh/closest_point.h"
#include "mesh/mesh_validation.h"
#include "mesh/tri_mesh.h"

DEFINE_string(a, "", "First mesh (the input).");
DEFINE_string(b, "", "Second mesh (e.g. quads.obj).");

namespace {

using ipvf::ClosestPoint;
using Tri = ipvf::Triangle3;
using Vec = Eigen::Vector3d;

std::vector<Tri> Triangles(const ipvf::TriMesh& mesh) {
  std::vector<Tri> out;
  for (const auto& fh : mesh.faces()) {
    Tri t;
    int k = 0;
    for (const auto& vh : fh.vertices()) {
      const auto& p = mesh.point(vh);
      t[k++] = Vec(p[0], p[1], p[2]);
    }
    out.push_back(t);
  }
  return out;
}

// The polygons of an OBJ, fan-triangulated; false (with a message) on a syntax error or an
// index out of range (both found by ReadObj) or a face with fewer than 3 corners.
bool PolygonTriangles(const std::string& path, std::vector<Tri>* out, std::string* error) {
  ipvf::PolygonSoup soup;
  if (!ipvf::ReadObj(path, &soup, error)) return false;
  for (size_t f = 0; f < soup.polygons.size(); ++f) {
    const std::vector<int>& poly = soup.polygons[f];
    if (poly.size() < 3) {
      *error = path + ": line " + std::to_string(soup.polygon_line[f]) +
               ": a face needs at least 3 corners";
      return false;
    }
    auto at = [&](int v) { return Vec(soup.points[v][0], soup.points[v][1], soup.points[v][2]); };
    for (size_t k = 1; k + 1 < poly.size(); ++k)
      out->push_back({at(poly[0]), at(poly[k]), at(poly[k + 1])});
  }
  if (out->empty()) {
    *error = path + ": no faces";
    return false;
  }
  return true;
}

std::vector<Vec> Samples(const std::vector<Tri>& tris) {
  std::vector<Vec> s;
  for (const Tri& t : tris) {
    s.push_back(t[0]);
    s.push_back((t[0] + t[1] + t[2]) / 3.0);
    for (int k = 0; k < 3; ++k) s.push_back(0.5 * (t[k] + t[(k + 1) % 3]));
  }
  return s;
}

double MaxDistance(const std::vector<Vec>& samples, const std::vector<Tri>& tris) {
  double worst = 0.0;
  for (const Vec& p : samples) {
    double best = HUGE_VAL;
    for (const Tri& t : tris) best = std::min(best, (ClosestPoint(p, t) - p).squaredNorm());
    worst = std::max(worst, best);
  }
  return std::sqrt(worst);
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  ipvf::TriMesh a, b;
  std::string error;
  std::vector<std::string> warnings;
  std::vector<Tri> tb;
  const bool b_is_obj = FLAGS_b.size() > 4 && FLAGS_b.compare(FLAGS_b.size() - 4, 4, ".obj") == 0;
  if (!ipvf::ReadTriMesh(FLAGS_a, &a, &error, &warnings) ||
      !(b_is_obj ? PolygonTriangles(FLAGS_b, &tb, &error)
                 : ipvf::ReadTriMesh(FLAGS_b, &b, &error, &warnings))) {
    std::fprintf(stderr, "hausdorff: %s\n", error.c_str());
    return 1;
  }
  const std::vector<Tri> ta = Triangles(a);
  if (!b_is_obj) tb = Triangles(b);
  Vec lo = ta[0][0], hi = lo;
  for (const Tri& t : ta)
    for (const Vec& p : t) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double ab = MaxDistance(Samples(ta), tb), ba = MaxDistance(Samples(tb), ta);
  const double h = std::max(ab, ba);
  std::printf("| %.4g | %.4g | %.4g | %.4f |\n", ab, ba, h, h / (hi - lo).norm());
  return 0;
}
