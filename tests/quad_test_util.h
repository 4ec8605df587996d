// Helpers shared by the quad tests.
#ifndef IPVF_TESTS_QUAD_TEST_UTIL_H_
#define IPVF_TESTS_QUAD_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <utility>

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"
#include "pipeline/field_pipeline.h"
#include "quad/quad_extraction.h"

namespace ipvf::test {

// After PrepareField, the stages as `ipvf --target_quads` runs them: the solve with `options`
// (from `start` when given: the proxy's field), then the integer-grid map and the quads, and the
// results on the mesh. Fails the test when the stopping test is not met or there is no map.
inline void SolveAndComputeQuads(const SolverOptions& options, const IntegerGridOptions& grid,
                                 const FrameField* start, FieldRun* run) {
  const SolveDomain domain = DomainOf(run->input, run->constraints, run->initial);
  run->solve = SolveField(options, StoppingTest(), domain, run->initial, nullptr, start);
  ASSERT_TRUE(run->solve.stopping_test_met);
  run->quad = ComputeQuads(grid, run->input, run->constraints.features, domain, run->solve.field);
  ASSERT_TRUE(run->quad.ok) << run->quad.error;
  run->on_mesh = ResultsOnMesh(*run);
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
