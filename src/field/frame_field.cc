#include "field/frame_field.h"

#include <algorithm>
#include <cmath>

namespace ipvf {

double FrameField::MeanLength() const {
  const int n = num_faces();
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (int f = 0; f < n; ++f) sum += std::abs(alpha(f)) + std::abs(beta(f));
  return sum / (2.0 * n);
}

LengthStats FieldLengthStats(const FrameField& field, const std::vector<bool>& constrained) {
  LengthStats stats;
  const int n = field.num_faces();
  if (n == 0) return stats;
  double sum = 0.0, sum2 = 0.0, constrained_sum = 0.0;
  int constrained_count = 0;
  for (int f = 0; f < n; ++f) {
    const double a = std::abs(field.alpha(f)), b = std::abs(field.beta(f));
    sum += a + b;
    sum2 += a * a + b * b;
    if (f < static_cast<int>(constrained.size()) && constrained[f]) {
      constrained_sum += a + b;
      constrained_count += 2;
    }
  }
  stats.mean = sum / (2.0 * n);
  const double variance = std::max(0.0, sum2 / (2.0 * n) - stats.mean * stats.mean);
  stats.cv = stats.mean > 0.0 ? std::sqrt(variance) / stats.mean : 0.0;
  if (constrained_count > 0) stats.constrained_mean = constrained_sum / constrained_count;
  return stats;
}

}  // namespace ipvf
