// The closest point of a triangle to a point, for the distance tools (benchmarks/hausdorff,
// benchmarks/quad_quality).
#ifndef IPVF_BENCHMARKS_CLOSEST_POINT_H_
#define IPVF_BENCHMARKS_CLOSEST_POINT_H_

#include <Eigen/Core>
#include <array>

namespace ipvf::benchmarks {

using Vec = Eigen::Vector3d;
using Tri = std::array<Vec, 3>;

// Ericson, Real-Time Collision Detection, 5.1.5: the closest point of triangle abc to p.
inline Vec ClosestPoint(const Vec& p, const Tri& t) {
  const Vec &a = t[0], &b = t[1], &c = t[2];
  const Vec ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace ipvf::benchmarks

#endif  // IPVF_BENCHMARKS_CLOSEST_POINT_H_
