#!/usr/bin/env bash
# Quads that follow sharp edges and boundaries (constraints issue, item 3). For each mesh, two
# whole ipvf runs at SIZE (default --quad_size=1), without and with FLAG (default
# --align_sharp_edges=30), then benchmarks/feature_alignment (the share of the sharp-edge length
# within 0.05 quad edges of a quad edge; input and quads.obj only) and benchmarks/quad_quality.
# The non-quad faces at the boundary come from report.json (quads.non_quad_boundary_faces).
#   benchmarks/feature_quads.sh MESH...
#   FLAG=--align_boundary benchmarks/feature_quads.sh ../shared/meshes/lilium.obj ...
# SIZE=--target_quads=3000 for another size; IPVF=path for another ipvf binary. Markdown on stdout.
# PEER=1 adds a third row per mesh: QuadriFlow inside Blender (benchmarks/quadriflow.py, seed 0)
# with its sharp-edge preservation (--preserve_sharp; with the flag --align_boundary instead:
# --preserve_boundary) at the quad count of ipvf's run with the flag, measured by the same two
# tools; its seconds are the remesh operator's alone. Needs blender (quads_vs_peers.sh installs
# it).
set -euo pipefail
cd "$(dirname "$0")/.."
flag=${FLAG:---align_sharp_edges=30}
size=${SIZE:---quad_size=1}
ipvf=${IPVF:-build/ipvf}
for tool in "$ipvf" build/benchmarks/feature_alignment build/benchmarks/quad_quality; do
  [ -x "$tool" ] || { echo "feature_quads: $tool missing: build ./build with the benchmarks" >&2; exit 1; }
done
peer=${PEER:-}
if [ -n "$peer" ] && ! command -v blender >/dev/null; then
  echo "feature_quads: PEER=1 needs blender (apt-get install blender)" >&2
  exit 1
fi
qf_flag=--preserve_sharp
[ "$flag" = --align_boundary ] && qf_flag=--preserve_boundary
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| mesh | run | sharp length within 0.05 quad edges | quads | non-quad (at boundary) | singularities | irregular | angle dev mean ° | Hausdorff / diag | solve s | quad stage s | seconds |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
# One table row for quad mesh Q of MESH: NAME LABEL MESH Q REPORT SECONDS (REPORT may be empty).
row() {
  local name=$1 label=$2 mesh=$3 quads_obj=$4 report=$5 seconds=$6
  local align quality quads irregular angle hausdorff nonquad boundary sings solve stage
  align=$(build/benchmarks/feature_alignment --input="$mesh" --quads="$quads_obj" 2>&1 |
    awk -F'|' '{ gsub(/ /, "", $4); print $4 }') || align="–"
  quality=$(build/benchmarks/quad_quality --input="$mesh" --quads="$quads_obj")
  read -r quads irregular angle hausdorff < <(echo "$quality" |
    awk -F'|' '{ for (i = 2; i <= NF; ++i) gsub(/ /, "", $i); print $2, $4, $6, $10 }')
  if [ -n "$report" ]; then
    read -r nonquad boundary sings solve stage < <(python3 - "$report" <<'PY'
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
  else
    nonquad=$(awk '/^f / && NF != 5 { n++ } END { print n + 0 }' "$quads_obj")
    echo "| $name | $label | $align | $quads | $nonquad (–) | – | $irregular | $angle | $hausdorff | – | – | $seconds |"
  fi
}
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
    row "$name" "$label" "$mesh" "$d/quads.obj" "$d/report.json" "$seconds"
    [ "$run" = on ] && on_quads=$(awk '/^f / { n++ } END { print n + 0 }' "$d/quads.obj")
  done
  [ -n "$peer" ] || continue
  obj=$mesh
  if [[ $mesh == *.off ]]; then  # Blender reads no OFF
    obj=$out/$name.obj
    python3 benchmarks/off_to_obj.py "$mesh" "$obj"
  fi
  label="QuadriFlow $qf_flag"
  if [ -z "${on_quads:-}" ] || [ "$on_quads" -lt 1 ]; then
    echo "| $name | $label | not run (no ipvf quad count) | | | | | | | | | |"
    continue
  fi
  rc=0
  blender -b --factory-startup --python benchmarks/quadriflow.py -- --input="$obj" \
    --output="$out/$name.qf.obj" --target_faces="$on_quads" --seed=0 "$qf_flag" >"$out/qf.log" 2>&1 || rc=$?
  seconds=$(awk '/^quadriflow: [0-9.]+ s,/ { print $2 }' "$out/qf.log")
  if [ "$rc" -eq 0 ] && [ -s "$out/$name.qf.obj" ]; then
    row "$name" "$label (target $on_quads)" "$mesh" "$out/$name.qf.obj" "" "${seconds:-–}"
  else
    why=$(grep -m1 -E '^quadriflow: |Error' "$out/qf.log" | tr '|' '/' || true)
    echo "| $name | $label | failed (exit $rc)${why:+: $why} | | | | | | | | | |"
  fi
  on_quads=
done
