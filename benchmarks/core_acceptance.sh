#!/usr/bin/env bash
# The core issue's acceptance runs: the bundled sample, inspired_mesh with the authors'
# tutorial-510 DMAT constraints (both vectors, and the first only), fertility_tri without
# constraints, each for MAX_ITERATIONS with the stopping test off (this measures the field
# solver). Prints a markdown table from each run's report.json.
#   benchmarks/core_acceptance.sh [MAX_ITERATIONS]      (needs ./build and python3)
set -euo pipefail
cd "$(dirname "$0")/.."
iterations=${1:-100}
shared=${IPVF_SHARED_MESHES:-../shared/meshes}
out=$(mktemp -d)
run() {
  local name=$1; shift
  ./build/ipvf --output_dir="$out/$name" --max_iterations="$iterations" --stopping_test=false --quiet "$@" >/dev/null || true
  python3 - "$out/$name/report.json" "$name" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
res, d0 = r["result"], r["initial_field"]["diagnostics"]
d = res["diagnostics"]
monotone = all(s["energy_end"]["total"] < s["energy_start"]["total"] for s in r["stages"])
print(f"| {sys.argv[2]} | {r['mesh']['faces']} | {r['constraints']['faces']} | {res['iterations']} | "
      f"{d0['curl_max']:.3g} | {d['curl_max']:.3g} | {d0['curl_max']/d['curl_max']:.0f}x | "
      f"{d['curl_max_excluding_constrained_pairs']:.3g} | {d['curl_mean']:.2g} | {d['reversed_faces']} | "
      f"{d['min_orientation']:.3f} | {'yes' if monotone else 'NO'} | {res['solve_seconds']:.1f} |")
PY
}
echo "| run | faces | constraints | iterations | max curl before | max curl after | reduction | max curl, constrained pairs left out | mean curl after | reversed frames | min Im(β ᾱ) | energy falls every stage | solve s |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|"
run "sample (data/, paper.flags)" --mesh=data/inspired_mesh.obj --constraints=data/inspired_mesh.constraints --flagfile=configs/paper.flags
if [ -d "$shared" ]; then
  run "inspired_mesh + 510 DMAT, level 2" --mesh="$shared/inspired_mesh.obj" \
      --constraints_dmat="$shared/inspired_mesh_510_b.dmat,$shared/inspired_mesh_510_bc.dmat" --flagfile=configs/paper.flags
  run "inspired_mesh + 510 DMAT, level 1 (partial)" --mesh="$shared/inspired_mesh.obj" --constraints_dmat_level=1 \
      --constraints_dmat="$shared/inspired_mesh_510_b.dmat,$shared/inspired_mesh_510_bc.dmat" --flagfile=configs/paper.flags
  run "fertility_tri, no constraints" --mesh="$shared/fertility_tri.obj"
fi
rm -rf "$out"
