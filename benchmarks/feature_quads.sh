#!/usr/bin/env bash
# Quads that follow sharp edges and boundaries (constraints issue, item 3). For each mesh, two
# whole ipvf runs at SIZE (default --quad_size=1), without and with FLAG (default
# --align_sharp_edges=30), then benchmarks/feature_alignment (the share of the sharp-edge length
# within 0.05 quad edges of a quad edge; input and quads.obj only) and benchmarks/quad_quality.
# The non-quad faces at the boundary come from report.json (quads.non_quad_boundary_faces).
#   benchmarks/feature_quads.sh MESH...
#   FLAG=--align_boundary benchmarks/feature_quads.sh ../shared/meshes/lilium.obj ...
# SIZE=--target_quads=3000 for another size; IPVF=path for another ipvf binary. Markdown on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
flag=${FLAG:---align_sharp_edges=30}
size=${SIZE:---quad_size=1}
ipvf=${IPVF:-build/ipvf}
for tool in "$ipvf" build/benchmarks/feature_alignment build/benchmarks/quad_quality; do
  [ -x "$tool" ] || { echo "feature_quads: $tool missing: build ./build with the benchmarks" >&2; exit 1; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| mesh | run | sharp length within 0.05 quad edges | quads | non-quad (at boundary) | singularities | irregular | angle dev mean ° | Hausdorff / diag | solve s | quad stage s | seconds |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  for run in off on; do
    d=$out/$name.$run
    extra=()
    [ "$run" = on ] && extra=("$flag")
    t0=$(date +%s.%N)
    "$ipvf" --mesh="$mesh" --output_dir="$d" "$size" --quiet "${extra[@]}" >"$d.log" 2>&1 || true
    t1=$(date +%s.%N)
    seconds=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
    label=default
    [ "$run" = on ] && label=$flag
    if [ ! -s "$d/quads.obj" ]; then
      echo "| $name | $label | no quads.obj ($(tail -1 "$d.log" | tr '|' '/')) | | | | | | | | | $seconds |"
      continue
    fi
    align=$(build/benchmarks/feature_alignment --input="$mesh" --quads="$d/quads.obj" 2>&1 |
      awk -F'|' '{ gsub(/ /, "", $4); print $4 }') || align="–"
    quality=$(build/benchmarks/quad_quality --input="$mesh" --quads="$d/quads.obj")
    read -r quads irregular angle hausdorff < <(echo "$quality" |
      awk -F'|' '{ for (i = 2; i <= NF; ++i) gsub(/ /, "", $i); print $2, $4, $6, $10 }')
    read -r nonquad boundary sings solve stage < <(python3 - "$d/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
q, g = r.get("quads", {}), r.get("integer_grid", {})
print(q.get("non_quad_faces", "–"), q.get("non_quad_boundary_faces", "–"),
      r.get("integration", {}).get("singularities", "–"),
      f"{r['result']['solve_seconds']:.1f}",
      f"{g.get('seconds', 0) + q.get('seconds', 0) + q.get('relaxation', {}).get('seconds', 0):.1f}")
PY
    )
    echo "| $name | $label | $align | $quads | $nonquad ($boundary) | $sings | $irregular | $angle | $hausdorff | $solve | $stage | $seconds |"
  done
done
