#!/usr/bin/env bash
# The proxy solve's faces per quad (docs/quads.md, section 1b): for each mesh, ipvf at --target_quads=$SIZE
# (default 3000) with each --proxy_faces_per_quad in $VALUES (default "0 2 3 4"; 0 = no proxy), default flags
# otherwise, one process at a time. Prints a markdown row per run: the proxy's faces, iterations and seconds,
# the mesh's iterations and solve seconds, the quad stage, the whole run (wall, /usr/bin/time), and from
# report.json the quad mesh's irregular vertices, non-quad faces and mean |corner angle - 90| after the
# relaxation (ipvf's own counters; benchmarks/quad_quality gives the independent figures).
#   benchmarks/proxy_sweep.sh ../shared/meshes/joint.obj ../shared/meshes/fertility_tri.obj
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/ipvf ] || { echo "proxy_sweep: build/ipvf missing: build ./build first" >&2; exit 1; }
[ $# -gt 0 ] || { echo "usage: benchmarks/proxy_sweep.sh MESH..." >&2; exit 1; }
size=${SIZE:-3000}
read -r -a values <<<"${VALUES:-0 2 3 4}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| mesh | quads asked | faces per quad | proxy faces | proxy iterations | proxy s | mesh iterations | mesh solve s | quad stage s | whole run s | irregular | non-quad | angle dev ° |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  for k in "${values[@]}"; do
    dir=$out/${name}_$k
    code=0
    /usr/bin/time -f "%e" -o "$out/time" build/ipvf --mesh="$mesh" --target_quads="$size" \
      --proxy_faces_per_quad="$k" --output_dir="$dir" --quiet >/dev/null 2>"$out/err" || code=$?
    if [ ! -f "$dir/report.json" ]; then
      echo "| $name | $size | $k | failed (exit $code): $(head -1 "$out/err") | | | | | | | | | |"
      continue
    fi
    python3 - "$dir/report.json" "$(tail -1 "$out/time")" "$name" "$size" "$k" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
wall, name, size, k = sys.argv[2:]
p = r.get("proxy", {})
res = r["result"]
q = r.get("quads", {})
g = r.get("integer_grid", {})
quad = g.get("seconds", 0) + q.get("seconds", 0) + q.get("relaxation", {}).get("seconds", 0)
used = p.get("used", False)
cells = [name, size, k,
         p["faces"] if used else "–", p["iterations"] if used else "–",
         f"{p['seconds']:.2f}" if used else "–",
         res["iterations"], f"{res['solve_seconds']:.2f}", f"{quad:.2f}", wall,
         q.get("irregular_vertices", "–"), q.get("non_quad_faces", "–"),
         f"{q['relaxation']['angle_deviation_mean_after']:.2f}" if q else "–"]
print("| " + " | ".join(str(c) for c in cells) + " |")
PY
  done
done
