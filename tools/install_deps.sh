#!/usr/bin/env bash
# Installs everything ipvf needs to build and test, from Debian 12 packages only.
# Idempotent: packages already present are skipped, and `apt-get update` runs only
# when a package is missing. Used by both README commands and by .ci/run.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  clang-format           # tools/check_format.sh (a test)
  libeigen3-dev          # Eigen 3.4
  libceres-dev           # Ceres Solver 2.1 (pulls SuiteSparse/CHOLMOD)
  libsuitesparse-dev     # CHOLMOD for the initial field and integration
  libopenblas-dev        # linked ahead of Ceres: CHOLMOD factorizes faster than with ATLAS (benchmarks/README.md, "OpenBLAS against ATLAS")
  libmetis-dev           # nested-dissection orderings
  libopenmesh-dev        # OpenMesh 9 halfedge mesh
  libgflags-dev libgoogle-glog-dev
  libgtest-dev libgmock-dev
  nlohmann-json3-dev     # report.json
  libosmesa6-dev         # pictures: OpenGL off-screen (Mesa llvmpipe), no display needed
  libcairo2-dev          # pictures: UV layout, overlays, PNG and SVG files
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  echo "ipvf: installing ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
