#include "util/blas_threads.h"

#include <omp.h>

#include <cstdlib>

extern "C" void openblas_set_num_threads(int num_threads);  // libopenblas (linked first)

namespace ipvf {

void SetBlasThreads(int n) {
  if (n >= 1) openblas_set_num_threads(n);
  // No active level allowed: each parallel region runs with a team of one (OpenMP 5.0 §2.6.1),
  // including those with a num_threads clause. OMP_MAX_ACTIVE_LEVELS in the environment wins
  // (OMP_MAX_ACTIVE_LEVELS=1 gives CHOLMOD its 4 threads back, as benchmarks/openmp_threads.sh
  // compares).
  if (n == 1 && std::getenv("OMP_MAX_ACTIVE_LEVELS") == nullptr) omp_set_max_active_levels(0);
}

}  // namespace ipvf
