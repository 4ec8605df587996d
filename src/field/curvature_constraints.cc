#include "field/curvature_constraints.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/curvature.h"

namespace ipvf {
namespace {

std::string Str(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

bool CurvatureConstraints(const TriMesh& mesh, const MeshGeometry& geometry, double fraction,
                          double min_anisotropy, std::vector<RawConstraint>* out,
                          std::string* error, int* num_eligible) {
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    *error = "curvature constraints: fraction " + Str(fraction) + " is not in (0, 1]";
    return false;
  }
  if (!(min_anisotropy >= 0.0 && min_anisotropy < 1.0)) {
    *error =
        "curvature constraints: minimal anisotropy " + Str(min_anisotropy) + " is not in [0, 1)";
    return false;
  }
  std::vector<FaceCurvature> curvature;
  if (!EstimateFaceCurvatures(mesh, geometry, CurvatureOptions(), &curvature, error)) return false;

  const double negligible = kNegligibleCurvature / geometry.mean_edge_length;
  std::vector<long long> rank_key(curvature.size(), 0);  // A_f / kAnisotropyResolution, rounded
  std::vector<int> eligible;
  for (int f = 0; f < static_cast<int>(curvature.size()); ++f) {
    const double magnitude = std::abs(curvature[f].k1) + std::abs(curvature[f].k2);
    if (!(magnitude > negligible)) continue;
    const double anisotropy = std::abs(curvature[f].k1 - curvature[f].k2) / magnitude;
    if (!(anisotropy > min_anisotropy)) continue;
    rank_key[f] = std::llround(anisotropy / kAnisotropyResolution);
    eligible.push_back(f);
  }
  std::sort(eligible.begin(), eligible.end(), [&](int f, int g) {
    return rank_key[f] != rank_key[g] ? rank_key[f] > rank_key[g] : f < g;
  });
  const long requested = std::max(1L, std::lround(fraction * geometry.num_faces()));
  const size_t taken = std::min(eligible.size(), static_cast<size_t>(requested));

  out->clear();
  for (size_t i = 0; i < taken; ++i) {
    RawConstraint c;
    c.face = eligible[i];
    c.full = true;
    c.a = curvature[c.face].d1;
    c.b = curvature[c.face].d2;
    out->push_back(c);
  }
  if (num_eligible != nullptr) *num_eligible = static_cast<int>(eligible.size());
  return true;
}

}  // namespace ipvf
