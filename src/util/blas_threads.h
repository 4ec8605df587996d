// OpenBLAS thread count (CHOLMOD's supernodal factorization runs in BLAS).
#ifndef IPVF_UTIL_BLAS_THREADS_H_
#define IPVF_UTIL_BLAS_THREADS_H_

namespace ipvf {

// n >= 1 sets the count; n == 0 leaves OpenBLAS' default (all cores, or OPENBLAS_NUM_THREADS).
void SetBlasThreads(int n);

}  // namespace ipvf

#endif  // IPVF_UTIL_BLAS_THREADS_H_
