// Measures of a parameterization, computed from the UVs as written and the mesh points in world
// coordinates (not from the integration's own matrices):
//  - flipped faces: UV signed area <= 0 (corners in the face's file order, which is
//    counter-clockwise about its normal);
//  - Poisson error per face, e_f = (|grad u - alpha~_f| + |grad v - beta~_f|) / (|alpha~_f| +
//  |beta~_f|)
//    (paper §5 "Implementation details": normalized by the field's length), mean and max;
//  - seam mismatch: over seam edges f -> g with endpoints p, q, the largest
//    |(psi_g(q) - psi_g(p)) - i^k' (psi_f(q) - psi_f(p))| (zero when seamless up to translation),
//    absolute and relative to the mean UV edge length.
#ifndef IPVF_INTEGRATE_PARAM_MEASURES_H_
#define IPVF_INTEGRATE_PARAM_MEASURES_H_

#include <complex>
#include <vector>

#include "integrate/seamless_integration.h"

namespace ipvf {

struct ParamMeasures {
  int flipped_faces = 0;
  int first_flipped_face = -1;
  double poisson_mean = 0.0, poisson_max = 0.0;
  double seam_mismatch = 0.0;              // absolute, in UV units
  double seam_mismatch_relative = 0.0;     // divided by the mean UV edge length
  std::vector<double> face_poisson_error;  // e_f per face
  std::vector<bool> face_flipped;          // per face
};

ParamMeasures MeasureParameterization(const TriMesh& mesh, const MeshGeometry& geometry,
                                      const Parameterization& param);

// Twice the signed UV area of face f with the corner (u, v) in `uv` (indexed like param.uv):
// > 0 for a face that keeps its orientation, <= 0 for a flipped (or degenerate) one.
inline double TwiceUvArea(const Parameterization& param,
                          const std::vector<std::complex<double>>& uv, int f) {
  const auto& c = param.corner[f];
  const std::complex<double> a = uv[c[1]] - uv[c[0]], b = uv[c[2]] - uv[c[0]];
  return a.real() * b.imag() - a.imag() * b.real();
}

// The faces with TwiceUvArea <= 0 (NaN included).
inline int CountFlippedFaces(const Parameterization& param,
                             const std::vector<std::complex<double>>& uv) {
  int flips = 0;
  for (int f = 0; f < static_cast<int>(param.corner.size()); ++f)
    flips += !(TwiceUvArea(param, uv, f) > 0.0);
  return flips;
}

}  // namespace ipvf

#endif  // IPVF_INTEGRATE_PARAM_MEASURES_H_
