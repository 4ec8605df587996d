#!/usr/bin/env bash
# Quad meshes (quad issue acceptance): for each mesh and quad size, the quad mesh ipvf extracts
# from its integer-grid map, with every defect count, irregular vertices against singularities,
# the Hausdorff distance to the input (benchmarks/hausdorff) and the rounding error. Writes a
# markdown table to stdout. Needs ./build (with benchmarks) and python3.
#   benchmarks/quads.sh "QUAD_SIZES" MESH...       e.g. benchmarks/quads.sh "2 1" a.obj b.off
# The field is solved once per mesh (default flags); each quad size re-runs ipvf from it
# (--init_field=field.rawfield --max_iterations=0 --quad_size=Q).
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=$1
shift
out=$(mktemp -d)
echo "| mesh | faces | quad size | quads | non-quad faces (at the boundary) | open lines | irregular vertices | singularities | valence ≠ 4 − index | Hausdorff / diagonal | corner change mean | flips after rounding | not integer | pure quad mesh | rounding + extraction s |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|"
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  ./build/ipvf --mesh="$mesh" --output_dir="$out/$name.field" --quiet >/dev/null 2>&1 || true
  for q in $sizes; do
    rm -rf "$out/$name"
    ./build/ipvf --mesh="$mesh" --init_field="$out/$name.field/field.rawfield" --max_iterations=0 \
      --output_dir="$out/$name" --quad_size="$q" --quiet >/dev/null 2>&1 || true
    h=$(./build/benchmarks/hausdorff --a="$mesh" --b="$out/$name/quads.obj" 2>/dev/null | awk -F'|' '{print $5}' || echo " - ")
    python3 - "$out/$name/report.json" "$name" "$q" "$h" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
g, q = r.get("integer_grid"), r.get("quads")
if g is None or q is None:
    print(f"| {sys.argv[2]} | {r['mesh']['faces']} | {sys.argv[3]} | failed |" + " |" * 11)
    sys.exit(0)
print(f"| {sys.argv[2]} | {r['mesh']['faces']} | {sys.argv[3]} | {q['quads']} | {q['non_quad_faces']} ({q.get('non_quad_boundary_faces', 0)}) | "
      f"{q['open_lines']} | {q['irregular_vertices']} | {q['singularities']} | {q['singular_valence_mismatch']} | "
      f"{sys.argv[4].strip()} | {g['corner_change_mean']:.3f} | {g['flipped_faces_after']} | {g['not_integer']} | "
      f"{'yes' if q['pure_quad_mesh'] else 'no'} | {g['seconds'] + q['seconds']:.2f} |")
PY
  done
done
rm -rf "$out"
