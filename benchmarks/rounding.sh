#!/usr/bin/env bash
# Integer rounding (quad issue, paper Fig. 12): for each mesh and quad size, the integer-grid
# map of ipvf's field and the per-corner (u, v) change it causes, with the flips before and
# after. Writes a markdown table to stdout. Needs a built tree in ./build and python3.
#   benchmarks/rounding.sh "QUAD_SIZES" MESH...      e.g. benchmarks/rounding.sh "8 4 2 1" a.obj
# The field is solved once per mesh (default flags); each quad size then re-runs ipvf from that
# field (--init_field=field.rawfield --max_iterations=0 --quad_size=Q), which integrates and
# rounds it without solving again.
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=$1
shift
out=$(mktemp -d)
echo "| mesh | faces | quad size (edges) | quads per unit length | translations | singular copies | not integer | not nearest | solves | corner change mean | corner change max | flips before | flips after | Poisson mean after | rounding s |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  ./build/ipvf --mesh="$mesh" --output_dir="$out/$name.field" --quiet >/dev/null 2>&1 || true
  for q in $sizes; do
    ./build/ipvf --mesh="$mesh" --init_field="$out/$name.field/field.rawfield" --max_iterations=0 \
      --output_dir="$out/$name" --quad_size="$q" --quiet >/dev/null 2>&1 || true
    python3 - "$out/$name/report.json" "$name" "$q" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
g = r.get("integer_grid")
if g is None:
    print(f"| {sys.argv[2]} | {r['mesh']['faces']} | {sys.argv[3]} | failed | | | | | | | | | | | |")
    sys.exit(0)
print(f"| {sys.argv[2]} | {r['mesh']['faces']} | {sys.argv[3]} | {g['quads_per_length']:.3g} | "
      f"{g['integer_translations']} | {g['integer_vertices']} | {g['not_integer']} | {g.get('alternative_roundings', 0)} | {g['solves']} | "
      f"{g['corner_change_mean']:.3f} | {g['corner_change_max']:.3f} | {g['flipped_faces_before']} | "
      f"{g['flipped_faces_after']} | {g['poisson_mean_after']:.2e} | {g['seconds']:.2f} |")
PY
  done
done
rm -rf "$out"
