#!/usr/bin/env bash
# Prints, per layer (one library per folder, CMakeLists.txt "Layers"), the folders its files
# include, and the tools/tests/benchmarks above them. The build enforces the allowed sets (each
# layer compiles against an include root of links to its allowed folders only); this shows what
# is actually used. Run from anywhere, or as `cmake --build build --target ipvf_layers`.
set -euo pipefail
cd "$(dirname "$0")/.."
layers="common util cost_functions mesh field solve integrate quad pipeline report render"
for layer in $layers; do
  if [ "$layer" = cost_functions ]; then dir=cost_functions; else dir=src/$layer; fi
  uses=$(grep -ho '#include "[a-z_]*/' "$dir"/*.h "$dir"/*.cc 2>/dev/null |
    sed 's/#include "//; s#/##' | sort -u | grep -v -x -e "$layer" -e ceres -e Eigen || true)
  printf '%-15s -> %s\n' "$layer" "$(echo $uses)"
done
for dir in tools tests benchmarks; do
  uses=$(grep -rho '#include "[a-z_]*/' "$dir" --include='*.cc' --include='*.h' |
    sed 's/#include "//; s#/##' | sort -u | grep -v -x -e ceres -e Eigen -e fuzz || true)
  printf '%-15s -> %s\n' "$dir" "$(echo $uses)"
done
