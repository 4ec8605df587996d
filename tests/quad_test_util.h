// Helpers shared by the quad tests.
#ifndef IPVF_TESTS_QUAD_TEST_UTIL_H_
#define IPVF_TESTS_QUAD_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"
#include "pipeline/field_pipeline.h"
#include "pipeline/run_pipeline.h"
#include "quad/quad_extraction.h"

namespace ipvf::test {

// The whole run as `ipvf --mesh=PATH --target_quads=N` runs it: RunPipeline with the tool's
// defaults, after `change` (when given) has changed the options a test sets on purpose. Fails
// the test when the stopping test is not met or there is no integer-grid map.
inline void RunAsTheTool(const std::string& path, long target_quads, FieldRun* run,
                         const std::function<void(PipelineOptions*)>& change = nullptr) {
  PipelineOptions options;
  options.inputs.mesh_path = path;
  options.inputs.target_quads = target_quads;
  if (change) change(&options);
  std::string error;
  ASSERT_TRUE(RunPipeline(options, PipelineHooks(), run, &error)) << error;
  ASSERT_TRUE(run->solve.stopping_test_met);
  ASSERT_TRUE(run->quad.ok) << run->quad.error;
}

// V - E + F of a quad mesh.
inline int EulerCharacteristic(const QuadMesh& q) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& f : q.faces)
    for (size_t k = 0; k < f.size(); ++k) ++edges[std::minmax(f[k], f[(k + 1) % f.size()])];
  return static_cast<int>(q.vertices.size()) - static_cast<int>(edges.size()) +
         static_cast<int>(q.faces.size());
}

// The point of `mesh` nearest to p, by brute force over the triangles (a test oracle, not the
// relaxation's local walk), and its triangle.
inline Eigen::Vector3d NearestPointOnMesh(const TriMesh& mesh, const Eigen::Vector3d& p,
                                          int* face = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d nearest = p;
  for (const auto& fh : mesh.faces()) {
    const Eigen::Vector3d q = ClosestPoint(p, FaceTriangle(mesh, fh.idx()));
    if ((q - p).norm() < best) {
      best = (q - p).norm();
      nearest = q;
      if (face) *face = fh.idx();
    }
  }
  return nearest;
}

}  // namespace ipvf::test

#endif  // IPVF_TESTS_QUAD_TEST_UTIL_H_
