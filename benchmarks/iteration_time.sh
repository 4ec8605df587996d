#!/usr/bin/env bash
# Time per Gauss-Newton iteration of ipvf, split into Jacobian evaluation, residual evaluation
# and linear solve (Ceres' own timers), next to a bare CHOLMOD factorization of the same normal
# matrix (factorization_floor). The stopping test is off (no integration between stages), so
# the figures are the solver's alone. Writes a markdown table to stdout.
#   [IPVF_FLAGS="--minimizer=dogleg ..."] benchmarks/iteration_time.sh [ITERATIONS] MESH...
# Needs a built tree in ./build and python3 (to read report.json). s/iteration leaves out the
# first stage's setup (Ceres' preprocessing of the first Solve, or gauss_newton's one symbolic
# analysis), which a run pays once; Ceres' preprocessing of later stages stays in.
set -euo pipefail
cd "$(dirname "$0")/.."
iterations=10
if [[ "${1:-}" =~ ^[0-9]+$ ]]; then iterations=$1; shift; fi
out=$(mktemp -d)
echo "| mesh | faces | iterations | s/iteration | Jacobian s/it | residual s/it | linear solve s/it | bare J^T J s | bare factorize s | bare solve s | s/iteration ÷ bare factorize | s/iteration ÷ (bare J^T J + factorize + solve) |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  # shellcheck disable=SC2086
  ./build/ipvf --mesh="$mesh" --output_dir="$out/$name" --max_iterations="$iterations" --stopping_test=false --quiet ${IPVF_FLAGS:-} >/dev/null || true
  floor=$(./build/benchmarks/factorization_floor --mesh="$mesh" --repeats=3)
  python3 - "$out/$name/report.json" "$floor" "$name" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
res = r["result"]; n = res["iterations"]
cells = [c.strip() for c in sys.argv[2].strip().strip("|").split("|")]
jtj, factor, solve = float(cells[5]), float(cells[7]), float(cells[8])
per = (res["solve_seconds"] - r["stages"][0]["preprocessor_seconds"]) / n
print(f"| {sys.argv[3]} | {r['mesh']['faces']} | {n} | {per:.3f} | {res['jacobian_seconds']/n:.3f} | "
      f"{res['residual_seconds']/n:.3f} | {res['linear_solver_seconds']/n:.3f} | {jtj:.3f} | {factor:.3f} | "
      f"{solve:.3f} | {per/factor:.2f} | {per/(jtj+factor+solve):.2f} |")
PY
done
rm -rf "$out"
