#!/usr/bin/env bash
# Ceres solver comparison, in the style of Ceres' bundle_adjuster: every mesh through a matrix of
# minimizer x linear solver x sparse library x ordering, default flags otherwise (stopping test
# on). gauss_newton is the default (factorization reuse on); gauss_newton_exact is the same with
# --reuse_factorization=false. Writes a markdown table: seconds per iteration, iterations and seconds to the stopping
# test, final energy, success (exit code 0).
#   benchmarks/compare_solvers.sh [--max_iterations=N] MESH...     (needs ./build, python3)
# A sidecar MESH_STEM.constraints next to a mesh is used as --constraints.
set -euo pipefail
cd "$(dirname "$0")/.."
extra=()
while [[ "${1:-}" == --* ]]; do extra+=("$1"); shift; done
bin=${IPVF_BIN:-./build/ipvf}
out=$(mktemp -d)
configs=(
  "gauss_newton sparse_normal_cholesky suite_sparse amd"
  "gauss_newton_exact sparse_normal_cholesky suite_sparse amd"
  "gauss_newton sparse_normal_cholesky suite_sparse metis"
  "dogleg sparse_normal_cholesky suite_sparse amd"
  "dogleg sparse_normal_cholesky suite_sparse metis"
  "levenberg_marquardt sparse_normal_cholesky suite_sparse amd"
  "dogleg sparse_normal_cholesky eigen_sparse amd"
  "dogleg sparse_normal_cholesky cx_sparse amd"
  "levenberg_marquardt cgnr suite_sparse amd"
)
echo "| mesh | faces | minimizer | linear solver | sparse library | ordering | s/iteration | iterations | seconds to stop | final energy | success |"
echo "|---|---:|---|---|---|---|---:|---:|---:|---:|---|"
for mesh in "$@"; do
  stem="${mesh%.*}"
  cargs=()
  [ -f "$stem.constraints" ] && cargs+=(--constraints="$stem.constraints")
  for config in "${configs[@]}"; do
    read -r minimizer linear library ordering <<< "$config"
    margs=(--minimizer="$minimizer")
    [ "$minimizer" = gauss_newton_exact ] && margs=(--minimizer=gauss_newton --reuse_factorization=false)
    dir="$out/$(basename "$stem")_${minimizer}_${linear}_${library}_${ordering}"
    set +e
    "$bin" --mesh="$mesh" --output_dir="$dir" --quiet "${margs[@]}" --linear_solver="$linear" \
      --sparse_linear_algebra_library="$library" --ordering="$ordering" "${cargs[@]}" "${extra[@]}" >/dev/null 2>&1
    code=$?
    set -e
    python3 - "$dir/report.json" "$(basename "$mesh")" "$config" "$code" <<'PY'
import json, os, sys
path, name, config, code = sys.argv[1:5]
m, l, s, o = config.split()
if not os.path.exists(path):
    print(f"| {name} | | {m} | {l} | {s} | {o} | | | | | exit {code}, no report |"); sys.exit()
r = json.load(open(path)); res = r["result"]
energy = r["stages"][-1]["energy_end"]["total"] if r["stages"] else float("nan")
print(f"| {name} | {r['mesh']['faces']} | {m} | {l} | {s} | {o} | {res['seconds_per_iteration']:.3f} | "
      f"{res['iterations']} | {res['solve_seconds']:.1f} | {energy:.3g} | {'yes' if code == '0' else 'no (exit ' + code + ')'} |")
PY
  done
done
rm -rf "$out"
