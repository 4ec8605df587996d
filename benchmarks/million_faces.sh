#!/usr/bin/env bash
# A mesh of about a million faces to quads (speed issue, item 4): MESH (default the shared
# fandisk, 14,454 faces) Loop-subdivided ROUNDS times (default 3: 925,056 faces;
# build/benchmarks/subdivide_mesh), then one whole ipvf run with --target_quads=QUADS (default
# 10000) and default flags, and QuadriFlow inside Blender (benchmarks/quadriflow.py, seed 0) at
# the same target, one after the other. Each under /usr/bin/time -v for the wall time and the
# peak resident memory of the whole process (Blender's includes its own start and the import);
# QuadriFlow's remesh operator alone is timed by quadriflow.py. Then benchmarks/quad_quality on
# both quad meshes. Markdown on stdout; ipvf's progress lines (where the time goes) on stderr.
#   benchmarks/million_faces.sh [MESH] [ROUNDS] [QUADS]
# IPVF=path for another binary; OUT=folder to keep the meshes and runs (default: a temporary
# folder, removed at the end).
set -euo pipefail
cd "$(dirname "$0")/.."
mesh=${1:-../shared/meshes/fandisk.off}
rounds=${2:-3}
quads=${3:-10000}
ipvf=${IPVF:-build/ipvf}
for tool in "$ipvf" build/benchmarks/subdivide_mesh build/benchmarks/quad_quality; do
  [ -x "$tool" ] || { echo "million_faces: $tool missing: build ./build with the benchmarks" >&2; exit 1; }
done
command -v blender >/dev/null || { echo "million_faces: needs blender (apt-get install blender)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "million_faces: needs /usr/bin/time (apt-get install time)" >&2; exit 1; }
out=${OUT:-}
if [ -z "$out" ]; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
mkdir -p "$out"
big="$out/$(basename "${mesh%.*}")_x$((4 ** rounds)).obj"
build/benchmarks/subdivide_mesh --mesh="$mesh" --rounds="$rounds" --output="$big" >/dev/null

# "wall seconds|peak MB" from a /usr/bin/time -v log.
usage() {
  awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0;
                for (i = 1; i <= n; i++) s = s * 60 + t[i] }
              /Maximum resident set size/ { kb = $2 }
              END { printf "%.1f|%.0f", s, kb / 1024 }' "$1"
}

/usr/bin/time -v "$ipvf" --mesh="$big" --target_quads="$quads" --output_dir="$out/ipvf" \
  >"$out/ipvf.log" 2>"$out/ipvf.time" || true
cat "$out/ipvf.log" >&2
/usr/bin/time -v blender -b --factory-startup --python benchmarks/quadriflow.py -- \
  --input="$big" --output="$out/quadriflow.obj" --target_faces="$quads" \
  >"$out/quadriflow.log" 2>"$out/quadriflow.time" || true
qf_seconds=$(sed -n 's/^quadriflow: \([0-9.]*\) s.*/\1/p' "$out/quadriflow.log")
[ -n "$qf_seconds" ] || { echo "million_faces: QuadriFlow failed:" >&2; tail -5 "$out/quadriflow.log" >&2; }

faces=$(grep -c '^f ' "$big")
echo "$(basename "$big"): $faces faces, --target_quads=$quads"
echo
echo "| tool | wall s (process) | remesh s | peak MB | quads | non-quad | irregular | angle dev mean ° | min scaled Jacobian | Hausdorff / diag |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
row() {  # name, time log, remesh seconds, quads file
  local wall_mb q
  wall_mb=$(usage "$2")
  q=$(build/benchmarks/quad_quality --input="$big" --quads="$4" --json 2>/dev/null) || q="{}"
  python3 - "$1" "$wall_mb" "$3" "$q" <<'PY'
import json, sys
name, wall_mb, remesh, q = sys.argv[1:5]
q = json.loads(q) if q else {}
wall, mb = wall_mb.split("|")
if not q:
    print(f"| {name} | {wall} | {remesh} | {mb} | failed | | | | | |")
else:
    print(f"| {name} | {wall} | {remesh} | {mb} | {q['quads']} | {q['non_quad_faces']} | "
          f"{q['irregular_vertices']} | {q['angle_deviation_mean']:.2f} | "
          f"{q['scaled_jacobian_min']:.3f} | {q['hausdorff_over_diagonal']:.4f} |")
PY
}
row ipvf "$out/ipvf.time" "–" "$out/ipvf/quads.obj"
row QuadriFlow "$out/quadriflow.time" "${qf_seconds:-–}" "$out/quadriflow.obj"
