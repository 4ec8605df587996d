#include "util/blas_threads.h"

extern "C" void openblas_set_num_threads(int num_threads);  // libopenblas (linked first)

namespace ipvf {

void SetBlasThreads(int n) {
  if (n >= 1) openblas_set_num_threads(n);
}

}  // namespace ipvf
