// Quality of a quad-dominant mesh against the triangle mesh it was made from (the side-by-side
// benchmark with QuadriFlow, benchmarks/quads_vs_peers.sh). Reads only the two meshes, never a
// report, so ipvf's quads.obj and any other tool's OBJ are measured the same way. Prints one
// markdown row (--header: the header first; --json: one JSON object instead):
//   quads (4 distinct corners) | non-quad faces | irregular vertices (not on a boundary edge,
//   valence != 4) | boundary edges (used by one face) | corner angle |angle - 90 deg| mean and
//   p95 over the quads' corners | scaled Jacobian: minimum over the quads and mean of the
//   per-quad minima | two-sided Hausdorff distance / the input's bounding-box diagonal |
//   non-manifold edges (used by more than two faces)
//   quad_quality --input=mesh.obj --quads=out/quads.obj [--header] [--json]
// Scaled Jacobian at a corner: ((e1 x e2) . n) / (|e1| |e2|), e1 to the next corner, e2 to the
// previous one, n the quad's unit Newell normal; 1 on a square, <= 0 at a reflex or folded
// corner. A corner with a zero-length edge counts as 90 deg off and scaled Jacobian 0.
// Hausdorff: each mesh is sampled at its vertices, edge midpoints and triangle centroids, each
// sample's distance to the closest triangle of the other is found with a bounding-volume
// hierarchy; polygons are split into triangles from their first corner (a quad along its 0-2
// diagonal). Sampled, so a lower bound on the exact distance, as in benchmarks/hausdorff.
// --input goes through ipvf's mesh reader (OBJ or OFF, validated); --quads is read as the
// polygons it holds (v and f lines, a/b/c corners, negative indices), without manifold checks.
#include <gflags/gflags.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"

DEFINE_string(input, "", "The input triangle mesh (OBJ or OFF).");
DEFINE_string(quads, "", "The quad-dominant mesh (OBJ).");
DEFINE_bool(header, false, "Print the markdown header before the row.");
DEFINE_bool(json, false, "Print one JSON object instead of a markdown row.");

namespace {

using ipvf::ClosestPoint;
using Tri = ipvf::Triangle3;
using Vec = Eigen::Vector3d;

struct PolyMesh {
  std::vector<Vec> points;
  std::vector<std::vector<int>> faces;  // 0-based
};

// One OBJ corner token: "a", "a/b", "a//c" or "a/b/c"; the position index, resolved (negative:
// relative to the vertices read so far) and checked later against the final vertex count.
bool ParseCorner(const std::string& token, int vertices_so_far, long* index) {
  const std::string head = token.substr(0, token.find('/'));
  if (head.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long i = std::strtol(head.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || i == 0) return false;
  *index = i > 0 ? i - 1 : vertices_so_far + i;
  return true;
}

bool ReadPolygons(const std::string& path, PolyMesh* mesh, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  std::string line;
  std::vector<int> face_line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key)) continue;
    if (key == "v") {
      double x, y, z;
      if (!(ls >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        *error = path + ": line " + std::to_string(number) + ": a vertex needs 3 finite numbers";
        return false;
      }
      mesh->points.emplace_back(x, y, z);
    } else if (key == "f") {
      std::vector<int> face;
      std::string token;
      while (ls >> token) {
        long index;
        if (!ParseCorner(token, static_cast<int>(mesh->points.size()), &index)) {
          *error = path + ": line " + std::to_string(number) + ": bad face corner '" + token + "'";
          return false;
        }
        if (index < 0 || index > 2147483647L) {
          *error = path + ": line " + std::to_string(number) + ": vertex index out of range";
          return false;
        }
        face.push_back(static_cast<int>(index));
      }
      if (face.size() < 3) {
        *error = path + ": line " + std::to_string(number) + ": a face needs at least 3 corners";
        return false;
      }
      mesh->faces.push_back(face);
      face_line.push_back(number);
    }  // vt, vn, o, g, s, usemtl, mtllib, l, comments: ignored
  }
  for (size_t f = 0; f < mesh->faces.size(); ++f)
    for (int v : mesh->faces[f])
      if (v >= static_cast<int>(mesh->points.size())) {
        *error = path + ": line " + std::to_string(face_line[f]) + ": vertex index " +
                 std::to_string(v + 1) + " out of range (" + std::to_string(mesh->points.size()) +
                 " vertices)";
        return false;
      }
  if (mesh->faces.empty()) {
    *error = path + ": no faces";
    return false;
  }
  return true;
}

bool IsQuad(const std::vector<int>& f) {
  return f.size() == 4 && std::set<int>(f.begin(), f.end()).size() == 4;
}

// Axis-aligned bounding-box tree over triangles, median split on the longest axis, leaves of at
// most 4; nearest-triangle queries visit the nearer child first and skip boxes farther than the
// best distance found.
class Bvh {
 public:
  explicit Bvh(std::vector<Tri> tris) : tris_(std::move(tris)) {
    order_.resize(tris_.size());
    std::iota(order_.begin(), order_.end(), 0);
    centroids_.reserve(tris_.size());
    for (const Tri& t : tris_) centroids_.push_back((t[0] + t[1] + t[2]) / 3.0);
    Build(0, static_cast<int>(tris_.size()));
  }

  double SquaredDistance(const Vec& p) const {
    double best = HUGE_VAL;
    int stack[128], top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (BoxDistance(n, p) >= best) continue;
      if (n.left < 0) {
        for (int i = n.begin; i < n.end; ++i)
          best = std::min(best, (ClosestPoint(p, tris_[order_[i]]) - p).squaredNorm());
        continue;
      }
      const double dl = BoxDistance(nodes_[n.left], p), dr = BoxDistance(nodes_[n.right], p);
      const int near = dl <= dr ? n.left : n.right, far = dl <= dr ? n.right : n.left;
      if (std::max(dl, dr) < best) stack[top++] = far;
      if (std::min(dl, dr) < best) stack[top++] = near;
    }
    return best;
  }

 private:
  struct Node {
    Vec lo, hi;
    int left = -1, right = -1, begin = 0, end = 0;
  };

  static double BoxDistance(const Node& n, const Vec& p) {
    return (n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0).squaredNorm();
  }

  int Build(int begin, int end) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Vec lo = tris_[order_[begin]][0], hi = lo, clo = centroids_[order_[begin]], chi = clo;
    for (int i = begin; i < end; ++i) {
      for (const Vec& q : tris_[order_[i]]) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      clo = clo.cwiseMin(centroids_[order_[i]]), chi = chi.cwiseMax(centroids_[order_[i]]);
    }
    nodes_[id].lo = lo, nodes_[id].hi = hi, nodes_[id].begin = begin, nodes_[id].end = end;
    if (end - begin <= 4) return id;
    int axis;
    (chi - clo).maxCoeff(&axis);
    const int mid = (begin + end) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](int a, int b) { return centroids_[a][axis] < centroids_[b][axis]; });
    const int left = Build(begin, mid), right = Build(mid, end);  // depth ~ log2(n) < 128
    nodes_[id].left = left, nodes_[id].right = right;
    return id;
  }

  std::vector<Tri> tris_;
  std::vector<Vec> centroids_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// A polygon mesh as triangles (fan from the first corner) and its samples: the vertices used
// by faces, the midpoints of the polygon edges (each once), the triangle centroids.
void TrianglesAndSamples(const PolyMesh& m, std::vector<Tri>* tris, std::vector<Vec>* samples) {
  std::vector<bool> used(m.points.size(), false);
  std::set<std::pair<int, int>> edges;
  for (const auto& f : m.faces) {
    for (size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      used[a] = true;
      if (a != b) edges.insert({std::min(a, b), std::max(a, b)});
    }
    for (size_t k = 1; k + 1 < f.size(); ++k) {
      const Tri t = {m.points[f[0]], m.points[f[k]], m.points[f[k + 1]]};
      tris->push_back(t);
      samples->push_back((t[0] + t[1] + t[2]) / 3.0);
    }
  }
  for (size_t v = 0; v < m.points.size(); ++v)
    if (used[v]) samples->push_back(m.points[v]);
  for (const auto& [a, b] : edges) samples->push_back(0.5 * (m.points[a] + m.points[b]));
}

double MaxDistance(const std::vector<Vec>& samples, const Bvh& other) {
  double worst = 0.0;
  for (const Vec& p : samples) worst = std::max(worst, other.SquaredDistance(p));
  return std::sqrt(worst);
}

struct Quality {
  int input_faces = 0, faces = 0, quads = 0, non_quad_faces = 0, irregular_vertices = 0,
      boundary_edges = 0, non_manifold_edges = 0, corners = 0;
  double angle_mean = NAN, angle_p95 = NAN, jacobian_min = NAN, jacobian_min_mean = NAN;
  double hausdorff = 0, input_to_quads = 0, quads_to_input = 0, diagonal = 0;
};

void MeasureConnectivity(const PolyMesh& m, Quality* q) {
  std::map<std::pair<int, int>, int> edge_faces;
  std::vector<std::set<int>> neighbours(m.points.size());
  for (const auto& f : m.faces) {
    ++(IsQuad(f) ? q->quads : q->non_quad_faces);
    std::set<std::pair<int, int>> own;  // an edge twice in one face still counts once for it
    for (size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      if (a == b) continue;
      neighbours[a].insert(b), neighbours[b].insert(a);
      own.insert({std::min(a, b), std::max(a, b)});
    }
    for (const auto& e : own) ++edge_faces[e];
  }
  std::vector<bool> on_boundary(m.points.size(), false);
  for (const auto& [e, count] : edge_faces)
    if (count == 1) ++q->boundary_edges, on_boundary[e.first] = on_boundary[e.second] = true;
  for (const auto& [e, count] : edge_faces) q->non_manifold_edges += count > 2;
  for (size_t v = 0; v < m.points.size(); ++v)
    if (!neighbours[v].empty() && !on_boundary[v] && neighbours[v].size() != 4)
      ++q->irregular_vertices;
}

void MeasureQuads(const PolyMesh& m, Quality* q) {
  std::vector<double> deviations;
  double sum_min = 0.0;
  for (const auto& f : m.faces) {
    if (!IsQuad(f)) continue;
    Vec n = Vec::Zero();  // Newell
    for (int k = 0; k < 4; ++k) {
      const Vec &a = m.points[f[k]], &b = m.points[f[(k + 1) % 4]];
      n += Vec((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
               (a.x() - b.x()) * (a.y() + b.y()));
    }
    const double n_norm = n.norm();
    double quad_min = HUGE_VAL;
    for (int k = 0; k < 4; ++k) {
      const Vec& p = m.points[f[k]];
      const Vec e1 = m.points[f[(k + 1) % 4]] - p, e2 = m.points[f[(k + 3) % 4]] - p;
      const double l = e1.norm() * e2.norm();
      if (l == 0.0) {
        deviations.push_back(90.0);
        quad_min = std::min(quad_min, 0.0);
        continue;
      }
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180.0 / M_PI;
      deviations.push_back(std::abs(angle - 90.0));
      quad_min = std::min(quad_min, n_norm > 0 ? e1.cross(e2).dot(n) / (n_norm * l) : 0.0);
    }
    q->jacobian_min = std::isnan(q->jacobian_min) ? quad_min : std::min(q->jacobian_min, quad_min);
    sum_min += quad_min;
  }
  q->corners = static_cast<int>(deviations.size());
  if (deviations.empty()) return;
  q->jacobian_min_mean = sum_min / q->quads;
  q->angle_mean = std::accumulate(deviations.begin(), deviations.end(), 0.0) / deviations.size();
  // Nearest-rank 95th percentile: the smallest value with at least 95% of the corners at or below.
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * deviations.size())) - 1;
  std::nth_element(deviations.begin(), deviations.begin() + rank, deviations.end());
  q->angle_p95 = deviations[rank];
}

std::string Number(double x, const char* format) {
  if (std::isnan(x)) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, x);
  return buffer;
}

std::string JsonNumber(double x) {
  if (std::isnan(x)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", x);
  return buffer;
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage("quad_quality --input=mesh.obj --quads=quads.obj [--header] [--json]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_input.empty() || FLAGS_quads.empty()) {
    std::fprintf(stderr, "quad_quality: --input and --quads are required\n");
    return 1;
  }
  ipvf::TriMesh input;
  PolyMesh quads;
  std::string error;
  std::vector<std::string> warnings;
  if (!ipvf::ReadTriMesh(FLAGS_input, &input, &error, &warnings) ||
      !ReadPolygons(FLAGS_quads, &quads, &error)) {
    std::fprintf(stderr, "quad_quality: %s\n", error.c_str());
    return 1;
  }
  PolyMesh in;
  for (const auto& vh : input.vertices()) {
    const auto& p = input.point(vh);
    in.points.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto& fh : input.faces()) {
    std::vector<int> f;
    for (const auto& vh : fh.vertices()) f.push_back(vh.idx());
    in.faces.push_back(f);
  }

  Quality q;
  q.input_faces = static_cast<int>(in.faces.size());
  q.faces = static_cast<int>(quads.faces.size());
  MeasureConnectivity(quads, &q);
  MeasureQuads(quads, &q);
  std::vector<Tri> in_tris, quad_tris;
  std::vector<Vec> in_samples, quad_samples;
  TrianglesAndSamples(in, &in_tris, &in_samples);
  TrianglesAndSamples(quads, &quad_tris, &quad_samples);
  Vec lo = in.points[0], hi = lo;
  for (const Vec& p : in.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  q.diagonal = (hi - lo).norm();
  const Bvh in_bvh(in_tris), quad_bvh(quad_tris);
  q.input_to_quads = MaxDistance(in_samples, quad_bvh);
  q.quads_to_input = MaxDistance(quad_samples, in_bvh);
  q.hausdorff = std::max(q.input_to_quads, q.quads_to_input);
  const double relative = q.diagonal > 0 ? q.hausdorff / q.diagonal : NAN;

  if (FLAGS_json) {
    std::printf(
        "{\"input\": %s, \"quads_file\": %s, \"input_faces\": %d, \"faces\": %d, \"quads\": %d, "
        "\"non_quad_faces\": %d, \"irregular_vertices\": %d, \"boundary_edges\": %d, "
        "\"quad_corners\": %d, \"angle_deviation_mean\": %s, \"angle_deviation_p95\": %s, "
        "\"scaled_jacobian_min\": %s, \"scaled_jacobian_min_mean\": %s, "
        "\"input_to_quads\": %s, \"quads_to_input\": %s, \"hausdorff\": %s, "
        "\"diagonal\": %s, \"hausdorff_over_diagonal\": %s, \"non_manifold_edges\": %d}\n",
        JsonString(FLAGS_input).c_str(), JsonString(FLAGS_quads).c_str(), q.input_faces, q.faces,
        q.quads, q.non_quad_faces, q.irregular_vertices, q.boundary_edges, q.corners,
        JsonNumber(q.angle_mean).c_str(), JsonNumber(q.angle_p95).c_str(),
        JsonNumber(q.jacobian_min).c_str(), JsonNumber(q.jacobian_min_mean).c_str(),
        JsonNumber(q.input_to_quads).c_str(), JsonNumber(q.quads_to_input).c_str(),
        JsonNumber(q.hausdorff).c_str(), JsonNumber(q.diagonal).c_str(),
        JsonNumber(relative).c_str(), q.non_manifold_edges);
    return 0;
  }
  if (FLAGS_header) {
    std::printf(
        "| quads | non-quad faces | irregular vertices | boundary edges | angle dev mean ° | "
        "angle dev p95 ° | min scaled Jacobian | mean per-quad min SJ | Hausdorff / diagonal | "
        "non-manifold edges |\n"
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  }
  std::printf("| %d | %d | %d | %d | %s | %s | %s | %s | %s | %d |\n", q.quads, q.non_quad_faces,
              q.irregular_vertices, q.boundary_edges, Number(q.angle_mean, "%.2f").c_str(),
              Number(q.angle_p95, "%.2f").c_str(), Number(q.jacobian_min, "%.3f").c_str(),
              Number(q.jacobian_min_mean, "%.3f").c_str(), Number(relative, "%.4f").c_str(),
              q.non_manifold_edges);
  return 0;
}
