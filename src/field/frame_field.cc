#include "field/frame_field.h"

namespace ipvf {

double FrameField::MeanLength() const {
  const int n = num_faces();
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (int f = 0; f < n; ++f) sum += std::abs(alpha(f)) + std::abs(beta(f));
  return sum / (2.0 * n);
}

}  // namespace ipvf
