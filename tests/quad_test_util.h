// Helpers shared by the quad tests.
#ifndef IPVF_TESTS_QUAD_TEST_UTIL_H_
#define IPVF_TESTS_QUAD_TEST_UTIL_H_

#include <algorithm>
#include <map>
#include <utility>

#include "quad/quad_extraction.h"

namespace ipvf::test {

// V - E + F of a quad mesh.
inline int EulerCharacteristic(const QuadMesh& q) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& f : q.faces)
    for (size_t k = 0; k < f.size(); ++k) ++edges[std::minmax(f[k], f[(k + 1) % f.size()])];
  return static_cast<int>(q.vertices.size()) - static_cast<int>(edges.size()) +
         static_cast<int>(q.faces.size());
}

}  // namespace ipvf::test

#endif  // IPVF_TESTS_QUAD_TEST_UTIL_H_
