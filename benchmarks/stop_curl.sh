#!/usr/bin/env bash
# The strict stopping test (speed issue, item 1): each mesh with default flags and with
# --stop_curl=X for each X, one whole run each; per run the iterations, seconds (report.json's
# result.total_seconds), Cholesky factorizations, the largest curl off constrained pairs, the Poisson error mean / max,
# flips, singularities and whether the test was met. Markdown on stdout.
#   benchmarks/stop_curl.sh "1e-3 1e-4" MESH... [-- EXTRA FLAGS]
# IPVF=path for another ipvf binary; NO_OFF=1 leaves out the run with the paper's test alone.
# --stop_curl is passed after the extra flags, so that it wins over a flag file's (configs/paper.flags
# sets 0). The 0 run keeps the matched curl unless the extra flags turn it off (--w_matched_curl=0).
set -euo pipefail
cd "$(dirname "$0")/.."
values=$1
shift
meshes=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do meshes+=("$1"); shift; done
[ $# -gt 0 ] && shift
extra=("$@")
ipvf=${IPVF:-build/ipvf}
[ -x "$ipvf" ] || { echo "stop_curl: $ipvf missing: build ./build" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| mesh | faces | --stop_curl | met | iterations | factorizations | seconds | curl max | Poisson mean / max | flipped | singularities |"
echo "|---|---:|---|---|---:|---:|---:|---:|---|---:|---:|"
for mesh in "${meshes[@]}"; do
  name=$(basename "${mesh%.*}")
  for value in $([ "${NO_OFF:-0}" = 1 ] || echo 0) $values; do
    d=$out/$name.$value
    "$ipvf" --mesh="$mesh" --output_dir="$d" --quiet "${extra[@]}" --stop_curl="$value" >"$d.log" 2>&1 || true
    python3 - "$d/report.json" "$name" "$value" <<'PY'
import json, sys
name, value = sys.argv[2], sys.argv[3]
try:
    r = json.load(open(sys.argv[1]))
except (OSError, ValueError):
    print(f"| {name} | – | {value} | no report | | | | | | | |"); sys.exit(0)
res, i = r["result"], r["integration"]
print(f"| {name} | {r['mesh'].get('faces', '–')} | {'off (paper test)' if value == '0' else value} | "
      f"{'yes' if r['stopping_test']['met'] else 'no'} | {res['iterations']} | {res.get('factorizations', '–')} | "
      f"{res['total_seconds']:.1f} | "
      f"{res['diagnostics']['curl_max_excluding_constrained_pairs']:.1e} | "
      f"{i['poisson_mean']:.1e} / {i['poisson_max']:.1e} | {i['flipped_faces']} | {i['singularities']} |")
PY
  done
done
