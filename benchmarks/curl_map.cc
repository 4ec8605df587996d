// Where a field's curl is left (speed issue, item 2: "where is koala's worst edge, what holds it"):
//   curl_map --mesh=M --field=F.rawfield [--constraints=C] [--threshold=1e-3] [--top=10]
// reads the mesh, the constraints (an ipvf constraints file, e.g. a run's constraints.txt) and a
// field (.rawfield, as ipvf writes field.rawfield), and prints
//   - how many interior edges have a relative order-preserving curl above the threshold, split by
//     how many of their two faces are constrained (0, 1, 2) and by their distance in faces to the
//     nearest constrained face and to the nearest singular vertex of the field;
//   - the `top` worst edges with those figures.
// The curl is the report's (OrderPreservingCurl, src/field/curl_measure.h), singularities from the
// field's matchings (src/integrate/matchings.h).
#include <gflags/gflags.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <map>
#include <numeric>

#include "field/curl_measure.h"
#include "integrate/matchings.h"
#include "pipeline/field_pipeline.h"

DEFINE_string(mesh, "", "The mesh (OBJ, OFF, PLY or STL).");
DEFINE_string(field, "", "The field (.rawfield).");
DEFINE_string(constraints, "", "Optional ipvf constraints file (face_id ax ay az [bx by bz]).");
DEFINE_double(threshold, 1e-3, "Edges with a relative curl above this are counted.");
DEFINE_int32(top, 10, "The worst edges listed.");

namespace {

// Breadth-first distance in faces (across interior edges) from the faces marked in `source`.
std::vector<int> FaceDistance(const ipvf::MeshGeometry& geometry, const std::vector<bool>& source) {
  const int nf = geometry.num_faces();
  std::vector<std::vector<int>> next(nf);
  for (const ipvf::InteriorEdge& e : geometry.interior_edges) {
    next[e.f].push_back(e.g);
    next[e.g].push_back(e.f);
  }
  std::vector<int> distance(nf, -1);
  std::deque<int> queue;
  for (int f = 0; f < nf; ++f)
    if (source[f]) distance[f] = 0, queue.push_back(f);
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (int g : next[f])
      if (distance[g] < 0) distance[g] = distance[f] + 1, queue.push_back(g);
  }
  return distance;
}

const char* Bucket(int d) {
  if (d < 0) return "none";
  if (d == 0) return "0";
  if (d <= 2) return "1-2";
  if (d <= 5) return "3-5";
  if (d <= 20) return "6-20";
  return ">20";
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  ipvf::FieldInputs inputs;
  inputs.mesh_path = FLAGS_mesh;
  inputs.constraints_path = FLAGS_constraints;
  inputs.init_field_path = FLAGS_field;
  ipvf::FieldRun run;
  std::string error;
  if (FLAGS_field.empty() || !ipvf::PrepareField(inputs, &run, &error)) {
    std::fprintf(stderr, "curl_map: %s\n",
                 FLAGS_field.empty() ? "--field is required" : error.c_str());
    return 1;
  }
  const ipvf::MeshGeometry& geometry = run.input.geometry;
  const ipvf::FrameField& field = run.initial.field;
  const std::vector<double> curl = ipvf::OrderPreservingCurl(run.input.mesh, geometry, field);
  const ipvf::Singularities singularities = ipvf::ComputeSingularities(
      run.input.mesh, geometry, field, ipvf::ComputeMatchings(run.input.mesh, geometry, field));
  const std::vector<bool>& constrained = run.constraints.constrained;  // one entry per face
  std::vector<bool> singular_face(geometry.num_faces(), false);
  for (int v : singularities.vertex)
    for (const auto& fh : run.input.mesh.vf_range(run.input.mesh.vertex_handle(v)))
      singular_face[fh.idx()] = true;
  const std::vector<int> to_constraint = FaceDistance(geometry, constrained);
  const std::vector<int> to_singularity = FaceDistance(geometry, singular_face);

  const char* buckets[] = {"0", "1-2", "3-5", "6-20", ">20", "none"};
  std::map<std::string, int> by_constraint, by_singularity;
  int above = 0, by_constrained_faces[3] = {0, 0, 0};
  for (size_t i = 0; i < curl.size(); ++i) {
    if (!(curl[i] > FLAGS_threshold)) continue;
    const ipvf::InteriorEdge& e = geometry.interior_edges[i];
    ++above;
    ++by_constrained_faces[int(constrained[e.f]) + int(constrained[e.g])];
    ++by_constraint[Bucket(std::min(to_constraint[e.f], to_constraint[e.g]))];
    ++by_singularity[Bucket(std::min(to_singularity[e.f], to_singularity[e.g]))];
  }
  std::printf(
      "%s: %zu interior edges, %d with curl > %g; %zu singular vertices, %zu constrained faces\n",
      FLAGS_mesh.c_str(), curl.size(), above, FLAGS_threshold, singularities.vertex.size(),
      run.constraints.constraints.size());
  std::printf("  by constrained faces on the edge: 0: %d, 1: %d, 2: %d\n", by_constrained_faces[0],
              by_constrained_faces[1], by_constrained_faces[2]);
  std::printf("  by distance (faces) to a constrained face:");
  for (const char* b : buckets) std::printf(" %s: %d", b, by_constraint[b]);
  std::printf("\n  by distance (faces) to a face at a singular vertex:");
  for (const char* b : buckets) std::printf(" %s: %d", b, by_singularity[b]);
  std::printf("\n");
  std::vector<size_t> order(curl.size());
  std::iota(order.begin(), order.end(), 0);
  const size_t top = std::min<size_t>(std::max(FLAGS_top, 0), order.size());
  std::partial_sort(order.begin(), order.begin() + top, order.end(),
                    [&](size_t a, size_t b) { return curl[a] > curl[b]; });
  std::printf(
      "| edge | curl | faces | constrained | to constraint | to singularity "
      "|\n|---:|---:|---|---|---:|---:|\n");
  for (size_t k = 0; k < top; ++k) {
    const ipvf::InteriorEdge& e = geometry.interior_edges[order[k]];
    std::printf("| %d | %.3g | %d, %d | %d%d | %d | %d |\n", e.edge_index, curl[order[k]], e.f, e.g,
                int(constrained[e.f]), int(constrained[e.g]),
                std::min(to_constraint[e.f], to_constraint[e.g]),
                std::min(to_singularity[e.f], to_singularity[e.g]));
  }
  return 0;
}
