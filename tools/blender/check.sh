#!/usr/bin/env bash
# Runs the Blender add-on's checks: the headless one (check_ipvf_remesh.py in blender -b) on a
# closed and an open shared mesh, then the window one (gui_check_ipvf_remesh.py on a virtual X
# display). Installs Debian's blender and xvfb if missing (apt-get), as
# benchmarks/quads_vs_peers.sh does for blender. Exit code 1 if a check failed.
#   bash tools/blender/check.sh [IPVF]       IPVF defaults to build/ipvf
# CLOSED=M.off OPEN=M.obj choose other meshes (defaults: ../shared/meshes/fandisk.off and
# aircraft.obj); SCREENSHOTS=DIR also writes the window check's screenshots there.
set -euo pipefail
cd "$(dirname "$0")/../.."
ipvf=${1:-build/ipvf}
closed=${CLOSED:-../shared/meshes/fandisk.off}
open=${OPEN:-../shared/meshes/aircraft.obj}
[ -x "$ipvf" ] || { echo "check.sh: $ipvf missing: build it (cmake --build build --target ipvf)" >&2; exit 1; }

missing=()
dpkg-query -W -f='${Status}' blender 2>/dev/null | grep -q "install ok installed" || missing+=(blender)
command -v xvfb-run >/dev/null || missing+=(xvfb)
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  echo "check.sh: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

hausdorff=()  # benchmarks/hausdorff, when built, compares the distances to the input too
[ -x build/benchmarks/hausdorff ] && hausdorff=(--hausdorff=build/benchmarks/hausdorff)
status=0
blender -b --factory-startup --python tools/blender/check_ipvf_remesh.py -- \
  --ipvf="$ipvf" --mesh="$closed" --mesh="$open" "${hausdorff[@]}" 2>&1 \
  | grep -E '^(PASS|FAIL|SKIP|TIME|REPORT|[0-9]+ passed)' || status=1  # pipefail: blender's code too
xvfb-run -a -s "-screen 0 1280x720x24" blender --factory-startup --enable-event-simulate \
  --python tools/blender/gui_check_ipvf_remesh.py -- --ipvf="$ipvf" --mesh="$closed" \
  ${SCREENSHOTS:+--screenshots="$SCREENSHOTS"} 2>&1 | grep -E '^(PASS|FAIL|[0-9]+ passed)' || status=1
exit $status
