#!/usr/bin/env bash
# CHOLMOD's OpenMP loops on one thread (ipvf's default with --blas_threads=1, command A) against
# CHOLMOD's own team (OMP_MAX_ACTIVE_LEVELS=1, what ipvf did before, command B), on whole runs,
# unpinned and pinned to core 0: benchmarks/ab_compare.sh twice. Markdown table on stdout.
#   [IPVF_FLAGS="--target_quads=3000"] [REPEATS=2] benchmarks/openmp_threads.sh MESH...
# Needs a built tree in ./build.
set -euo pipefail
cd "$(dirname "$0")/.."
benchmarks/ab_compare.sh build/ipvf "env OMP_MAX_ACTIVE_LEVELS=1 build/ipvf" "$@"
PIN=0 HEADER=0 benchmarks/ab_compare.sh build/ipvf "env OMP_MAX_ACTIVE_LEVELS=1 build/ipvf" "$@"
