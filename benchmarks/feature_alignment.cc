// How closely a quad mesh follows the sharp edges of its input (constraints issue, item 3: "at
// least 95% of the sharp-edge length lies within 0.05 quad edges of a quad edge"). Reads only
// the two files: the input triangle mesh (ipvf's reader) and the quad mesh (OBJ polygons). The
// sharp edges are found here, independently of ipvf: interior edges whose two faces' normals
// differ by more than --angle degrees. Each sharp edge is sampled at 16 points; a sample's
// distance to the closest quad-mesh edge (segment), divided by the mean quad-edge length, is its
// misalignment. Prints one markdown row: sharp edges, their length, the fraction of that length
// within --tolerance quad edges (samples weighted by the length they stand for), the mean and the
// largest misalignment in quad edges, and the mean quad-edge length.
//   feature_alignment --input=mesh.off --quads=out/quads.obj [--angle=30] [--tolerance=0.05]
//   [--header] [--misaligned=FILE] [--min_run_edges=N]
//   feature_alignment --input=mesh.off --dihedral_histogram
// The second form reads only the input and prints the length of its interior edges by dihedral
// angle in 10-degree bins from 10 degrees (creases show as a cluster apart from the smooth
// surface's angles; a tessellated rounded part's lengths fall off steadily instead).
// --min_run_edges=N leaves out the sharp edges in runs of fewer than N edges (a run: sharp edges
// joined through vertices where exactly two sharp edges meet), as ipvf ignores sharp chains
// shorter than --feature_min_chain_edges. Found here independently: a run is not split at
// sharp turns, as ipvf's chains are, so it usually leaves out fewer edges than ipvf ignores
// (rocker-arm at 30 degrees: 585 against 684).
// --misaligned writes one line per sharp edge with a sample off by more than the tolerance:
// its two vertex ids (0-based, the input's), the share of its samples off, its largest
// misalignment in quad edges and its length; to find where the misses are.
#include <gflags/gflags.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

DEFINE_string(input, "", "The input triangle mesh.");
DEFINE_string(quads, "", "The quad mesh (OBJ).");
DEFINE_double(angle, 30.0,
              "Dihedral angle (degrees between the face normals) above which an edge is sharp.");
DEFINE_double(tolerance, 0.05,
              "Distance, in mean quad-edge lengths, that counts as on a quad edge.");
DEFINE_bool(header, false, "Print the markdown header first.");
DEFINE_bool(dihedral_histogram, false,
            "Print the input's edge length by dihedral angle (10-degree bins) and exit.");
DEFINE_int32(min_run_edges, 0,
             "Leave out sharp edges in runs of fewer edges (0: measure every sharp edge).");
DEFINE_string(misaligned, "",
              "Write the misaligned sharp edges to this file: 'from to share_off max length'.");

namespace {

using Vec = Eigen::Vector3d;

bool ReadQuadEdges(const std::string& path, std::vector<std::pair<Vec, Vec>>* edges,
                   std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open file";
    return false;
  }
  std::vector<Vec> points;
  std::map<std::pair<int, int>, bool> seen;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Vec p;
      if (!(ls >> p.x() >> p.y() >> p.z())) {
        *error = path + ":" + std::to_string(number) + ": a vertex needs three numbers";
        return false;
      }
      points.push_back(p);
    } else if (tag == "f") {
      std::vector<int> f;
      for (std::string t; ls >> t;) {
        const long i = std::strtol(t.c_str(), nullptr, 10);
        const long k = i < 0 ? static_cast<long>(points.size()) + i : i - 1;
        if (k < 0 || k >= static_cast<long>(points.size())) {
          *error = path + ":" + std::to_string(number) + ": corner index out of range";
          return false;
        }
        f.push_back(static_cast<int>(k));
      }
      for (size_t a = 0; a < f.size(); ++a) {
        const auto key = std::minmax(f[a], f[(a + 1) % f.size()]);
        if (seen.emplace(key, true).second)
          edges->emplace_back(points[key.first], points[key.second]);
      }
    }
  }
  if (edges->empty()) {
    *error = path + ": no faces";
    return false;
  }
  return true;
}

double SegmentDistance(const Vec& p, const Vec& a, const Vec& b) {
  const Vec ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  ipvf::TriMesh mesh;
  std::string error;
  if (!ipvf::ReadTriMesh(FLAGS_input, &mesh, &error)) {
    std::fprintf(stderr, "feature_alignment: %s\n", error.c_str());
    return 1;
  }
  if (FLAGS_dihedral_histogram) {
    mesh.request_face_normals();
    mesh.update_face_normals();
    std::array<double, 18> bins{};  // [0, 10), [10, 20), ..., [170, 180] degrees
    for (const auto& eh : mesh.edges()) {
      if (eh.is_boundary()) continue;
      const double c = OpenMesh::dot(mesh.normal(eh.h0().face()), mesh.normal(eh.h1().face()));
      const double degrees = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
      const auto pa = mesh.point(eh.h0().from()), pb = mesh.point(eh.h0().to());
      bins[std::min<size_t>(17, static_cast<size_t>(degrees / 10.0))] +=
          (Vec(pb[0], pb[1], pb[2]) - Vec(pa[0], pa[1], pa[2])).norm();
    }
    std::printf("|");
    for (int b = 1; b < 18; ++b) std::printf(" %d-%d |", 10 * b, 10 * b + 10);
    std::printf("\n|");
    for (int b = 1; b < 18; ++b) std::printf(" %.2f |", bins[b]);
    std::printf("\n");
    return 0;
  }
  std::vector<std::pair<Vec, Vec>> quad_edges;
  if (!ReadQuadEdges(FLAGS_quads, &quad_edges, &error)) {
    std::fprintf(stderr, "feature_alignment: %s\n", error.c_str());
    return 1;
  }
  double quad_edge = 0.0;
  for (const auto& [a, b] : quad_edges) quad_edge += (b - a).norm();
  quad_edge /= static_cast<double>(quad_edges.size());
  // A uniform grid of the quad edges (cells of one quad edge) for the nearest-edge queries.
  Vec lo = quad_edges[0].first, hi = lo;
  for (const auto& [a, b] : quad_edges)
    lo = lo.cwiseMin(a).cwiseMin(b), hi = hi.cwiseMax(a).cwiseMax(b);
  const double cell = std::max(quad_edge, 1e-12);
  auto key = [&](const Vec& p) {
    const Eigen::Vector3d q = (p - lo) / cell;
    return std::array<long, 3>{static_cast<long>(std::floor(q.x())),
                               static_cast<long>(std::floor(q.y())),
                               static_cast<long>(std::floor(q.z()))};
  };
  std::map<std::array<long, 3>, std::vector<int>> grid;
  for (size_t i = 0; i < quad_edges.size(); ++i) {
    const auto [a, b] = quad_edges[i];
    const auto ka = key(a.cwiseMin(b)), kb = key(a.cwiseMax(b));
    for (long x = ka[0]; x <= kb[0]; ++x)
      for (long y = ka[1]; y <= kb[1]; ++y)
        for (long z = ka[2]; z <= kb[2]; ++z) grid[{x, y, z}].push_back(static_cast<int>(i));
  }
  // The distance to the closest quad edge, searching rings of cells outwards.
  auto nearest = [&](const Vec& p) {
    const auto k = key(p);
    double best = HUGE_VAL;
    for (long r = 0; r < 1000000; ++r) {
      for (long x = k[0] - r; x <= k[0] + r; ++x)
        for (long y = k[1] - r; y <= k[1] + r; ++y)
          for (long z = k[2] - r; z <= k[2] + r; ++z) {
            if (std::max({std::labs(x - k[0]), std::labs(y - k[1]), std::labs(z - k[2])}) != r)
              continue;
            const auto it = grid.find({x, y, z});
            if (it == grid.end()) continue;
            for (int i : it->second)
              best = std::min(best, SegmentDistance(p, quad_edges[i].first, quad_edges[i].second));
          }
      if (best <= r * cell) break;  // nothing beyond ring r can be closer
    }
    return best;
  };
  const double cos_sharp = std::cos(FLAGS_angle * M_PI / 180.0);
  int sharp = 0;
  double length = 0.0, within = 0.0, sum = 0.0, worst = 0.0;
  mesh.request_face_normals();
  mesh.update_face_normals();
  FILE* misaligned = nullptr;
  if (!FLAGS_misaligned.empty() && !(misaligned = std::fopen(FLAGS_misaligned.c_str(), "w"))) {
    std::fprintf(stderr, "feature_alignment: %s: cannot write file\n", FLAGS_misaligned.c_str());
    return 1;
  }
  std::vector<bool> is_sharp(mesh.n_edges(), false);
  std::vector<int> sharp_at(mesh.n_vertices(), 0);  // sharp edges per vertex
  for (const auto& eh : mesh.edges()) {
    if (eh.is_boundary()) continue;
    const auto n0 = mesh.normal(eh.h0().face()), n1 = mesh.normal(eh.h1().face());
    if (OpenMesh::dot(n0, n1) >= cos_sharp) continue;
    is_sharp[eh.idx()] = true;
    ++sharp_at[eh.v0().idx()], ++sharp_at[eh.v1().idx()];
  }
  // Runs: union of the sharp edges at each vertex where exactly two meet.
  std::vector<int> run(mesh.n_edges());
  for (size_t e = 0; e < run.size(); ++e) run[e] = static_cast<int>(e);
  auto find = [&](int e) {
    while (run[e] != e) e = run[e] = run[run[e]];
    return e;
  };
  for (const auto& vh : mesh.vertices()) {
    if (sharp_at[vh.idx()] != 2) continue;
    int first = -1;
    for (const auto& eh : vh.edges())
      if (is_sharp[eh.idx()]) {
        if (first < 0)
          first = eh.idx();
        else
          run[find(eh.idx())] = find(first);
      }
  }
  std::vector<int> run_edges(mesh.n_edges(), 0);
  for (const auto& eh : mesh.edges())
    if (is_sharp[eh.idx()]) ++run_edges[find(eh.idx())];
  int left_out = 0;
  for (const auto& eh : mesh.edges()) {
    if (!is_sharp[eh.idx()]) continue;
    if (run_edges[find(eh.idx())] < FLAGS_min_run_edges) {
      ++left_out;
      continue;
    }
    ++sharp;
    const auto pa = mesh.point(eh.h0().from()), pb = mesh.point(eh.h0().to());
    const Vec a(pa[0], pa[1], pa[2]), b(pb[0], pb[1], pb[2]);
    const double l = (b - a).norm();
    length += l;
    constexpr int kSamples = 16;
    int off = 0;
    double edge_worst = 0.0;
    for (int s = 0; s < kSamples; ++s) {
      const Vec p = a + (s + 0.5) / kSamples * (b - a);
      const double d = nearest(p) / quad_edge;
      within += d <= FLAGS_tolerance ? l / kSamples : 0.0;
      off += d <= FLAGS_tolerance ? 0 : 1;
      sum += d * l / kSamples;
      worst = std::max(worst, d);
      edge_worst = std::max(edge_worst, d);
    }
    if (misaligned && off > 0)
      std::fprintf(misaligned, "%d %d %.4f %.4f %.6g\n", eh.h0().from().idx(), eh.h0().to().idx(),
                   static_cast<double>(off) / kSamples, edge_worst, l);
  }
  if (misaligned) std::fclose(misaligned);
  if (FLAGS_header)
    std::printf(
        "| sharp edges | length | within %.3g quad edges | mean misalignment | max | quad edge |\n"
        "|---:|---:|---:|---:|---:|---:|\n",
        FLAGS_tolerance);
  if (FLAGS_min_run_edges > 0)
    std::fprintf(stderr,
                 "feature_alignment: %d sharp edges in runs of fewer than %d edges left out\n",
                 left_out, FLAGS_min_run_edges);
  if (length > 0.0)
    std::printf("| %d | %.4g | %.1f%% | %.3f | %.3f | %.4g |\n", sharp, length,
                100.0 * within / length, sum / length, worst, quad_edge);
  else  // nothing to follow: no share to report
    std::printf("| 0 | 0 | %s | – | – | %.4g |\n",
                left_out > 0 ? "no sharp edges in runs that long" : "no sharp edges", quad_edge);
  return 0;
}
