#!/usr/bin/env bash
# Runs ipvf on every mesh of ../shared/meshes with its accompanying field or constraints where
# ../shared/meshes/README.md lists one (else none) and writes a markdown table from each
# report.json. Extra arguments go to every ipvf run (e.g. --max_iterations=300).
#   benchmarks/shared_meshes.sh [ipvf flags...]      (needs ./build and python3)
set -euo pipefail
cd "$(dirname "$0")/.."
shared=${IPVF_SHARED_MESHES:-../shared/meshes}
out=${IPVF_OUT:-$(mktemp -d)}
mkdir -p "$out"
declare -A extra=(
  [bumpy.off]="--init_field=$shared/bumpy.rawfield"
  [torus.obj]="--init_field=$shared/torus.rawfield"
  [cheburashka.off]="--init_field=$shared/cheburashka.rawfield"
  [horsers.off]="--init_field=$shared/horsers.rawfield"
  [inspired_mesh.obj]="--constraints_dmat=$shared/inspired_mesh_510_b.dmat,$shared/inspired_mesh_510_bc.dmat"
  [lilium.obj]="--constraints_dmat=$shared/lilium_b.dmat,$shared/lilium_bc.dmat"
  [bumpy-cube.obj]="--constraints_dmat=$shared/bumpy-cube.dmat"
)
echo "| mesh | faces | input | exit | iterations | seconds | singularities (index sum) | flips | Poisson mean | Poisson max | seam mismatch | ended by |"
echo "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"
for path in "$shared"/*.obj "$shared"/*.off; do
  name=$(basename "$path")
  args=${extra[$name]:-}
  set +e
  "${IPVF_BIN:-./build/ipvf}" --mesh="$path" --output_dir="$out/${name%.*}" --quiet $args "$@" > "$out/${name%.*}.log" 2>&1
  code=$?
  set -e
  python3 - "$out/${name%.*}/report.json" "$name" "$code" "${args:+$(basename "${args#*=}")}" <<'PY'
import json, sys, os
path, name, code, inp = sys.argv[1:5]
if not os.path.exists(path):
    print(f"| {name} | | {inp or 'none'} | {code} | | | | | | | | no report |"); sys.exit()
r = json.load(open(path)); i = r["integration"]; res = r["result"]
print(f"| {name} | {r['mesh']['faces']} | {inp or 'none'} | {code} | {res['iterations']} | {res['total_seconds']:.1f} | "
      f"{i['singularities']} ({i['singularity_index_sum']:g}) | {i['flipped_faces']} | {i['poisson_mean']:.2e} | "
      f"{i['poisson_max']:.2e} | {i['seam_mismatch']:.1e} | {r['stopping_test']['ended_by']} |")
PY
done
