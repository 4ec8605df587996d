// Threads of CHOLMOD's dense kernels: OpenBLAS (the supernodal factorization runs in BLAS) and
// CHOLMOD's own OpenMP loops (Debian's libcholmod is built with OpenMP).
#ifndef IPVF_UTIL_BLAS_THREADS_H_
#define IPVF_UTIL_BLAS_THREADS_H_

namespace ipvf {

// n >= 1 sets OpenBLAS' thread count; n == 0 leaves OpenBLAS' default (all cores, or
// OPENBLAS_NUM_THREADS). n == 1 also runs every OpenMP parallel region on one thread:
// libcholmod's supernodal factorization (cholmod_super_numeric) opens OpenMP regions, with a
// team of 4 on this 2-core machine (strace: 3 worker threads started; still 2 with
// OMP_NUM_THREADS=1), and the wake-ups cost more than the loops (benchmarks/openmp_threads.sh;
// benchmarks/README.md, "CHOLMOD's OpenMP loops"), unless OMP_MAX_ACTIVE_LEVELS is set. n != 1
// leaves OpenMP as the environment sets it.
void SetBlasThreads(int n);

}  // namespace ipvf

#endif  // IPVF_UTIL_BLAS_THREADS_H_
