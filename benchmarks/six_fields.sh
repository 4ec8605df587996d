#!/usr/bin/env bash
# 6-fields (--n=6, docs/n_polyvectors.md) on every mesh: default flags otherwise, one thread each,
# JOBS runs at a time; from each report.json the exit code, iterations, the largest curl on an edge
# (SixFieldCurl), flipped faces, the mean Poisson error, the seam mismatch, the singularities and
# their index sum (chi on a closed mesh), and the whole run's wall time. Markdown on stdout.
#   benchmarks/six_fields.sh [MESH...]          default: ../shared/meshes/*.obj *.off
# IPVF=path for another binary; JOBS=1 for one run at a time (default 2); OUT=folder to keep the
# runs (default: a temporary folder, removed at the end); IPVF_FLAGS="..." for more flags.
# The command of the inner bash (single-quoted) expands its own variables.
# shellcheck disable=SC2016
set -euo pipefail
cd "$(dirname "$0")/.."
ipvf=${IPVF:-build/ipvf}
[ -x "$ipvf" ] || { echo "six_fields: $ipvf missing: build ./build first" >&2; exit 1; }
[ $# -gt 0 ] || set -- ../shared/meshes/*.obj ../shared/meshes/*.off
jobs=${JOBS:-2}
out=${OUT:-}
if [ -z "$out" ]; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
mkdir -p "$out"
export ipvf out IPVF_FLAGS
printf '%s\n' "$@" | xargs -P "$jobs" -I{} bash -c '
  name=$(basename "${0%.*}")
  TIMEFORMAT=%R
  # shellcheck disable=SC2086
  { time "$ipvf" --mesh="$0" --n=6 --num_threads=1 --output_dir="$out/$name" --quiet \
      $IPVF_FLAGS >"$out/$name.log" 2>&1 || true; } 2>"$out/$name.seconds"' {}
python3 - "$out" "$@" <<'PY'
import json, os, sys
out, meshes = sys.argv[1], sys.argv[2:]
print("| mesh | faces | exit | iterations | max curl | flipped | Poisson mean | seam mismatch | "
      "singularities | index sum | seconds |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for mesh in meshes:
    stem = os.path.splitext(os.path.basename(mesh))[0]
    try:
        r = json.load(open(f"{out}/{stem}/report.json"))
    except (OSError, ValueError):
        print(f"| {stem} | | no report | | | | | | | | |")
        continue
    i, d, m = r["integration"], r["result"]["diagnostics"], r["mesh"]
    seconds = float(open(f"{out}/{stem}.seconds").read())
    print(f"| {stem} | {m['faces']} | {r['outcome']['exit_code']} | {r['result']['iterations']} | "
          f"{d['curl_max']:.2e} | {i['flipped_faces']} | {i['poisson_mean']:.2e} | "
          f"{i['seam_mismatch']:.1e} | {i['singularities']} | {i['singularity_index_sum']:g} | "
          f"{seconds:.1f} |")
PY
