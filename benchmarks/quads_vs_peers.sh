#!/usr/bin/env bash
# Quad meshes side by side: ipvf against QuadriFlow (Huang et al. 2018, the copy inside Debian 12's
# Blender 3.4, run by benchmarks/quadriflow.py). For each mesh and each of three sizes
# (--target_quads=1000, --target_quads=3000, --quad_size=1) ipvf runs from scratch (default flags)
# and QuadriFlow gets the same target: the requested count, or at quad size 1 the number of quads
# ipvf made. Both quad meshes go through benchmarks/quad_quality, which reads only the input and
# the OBJ (no report), so the quality columns are measured the same way for both. Writes a
# markdown table to stdout. Installs blender if missing (apt-get); needs ./build with the
# benchmarks built and python3.
#   benchmarks/quads_vs_peers.sh [MESH...]      default: ../shared/meshes/*.obj *.off
# SIZES="target_quads=1000" benchmarks/quads_vs_peers.sh M... runs fewer sizes (a quick check);
# IPVF_FLAGS="--quad_relax_sweeps=0" passes more flags to every ipvf run.
# seconds: ipvf, the whole run (wall clock, date +%s.%N, reading the mesh and writing every output
# included); QuadriFlow, the remesh operator alone (not Blender's start, import or export). The
# last two columns are ipvf's own timers from report.json (result.field_seconds: the proxy's and
# the mesh's solve; and integer_grid + quads + quads.relaxation seconds), used for nothing else.
# Seed 0, sharp-edge preservation off; on
# meshes with a boundary QuadriFlow runs with --preserve_boundary (without it, it folds quads
# along the boundary: inspired_mesh at 1000 quads, minimum scaled Jacobian -0.995 against 0.561
# with it), as a user would run it. One process at a time.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! dpkg-query -W -f='${Status}' blender 2>/dev/null | grep -q "install ok installed"; then
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  echo "quads_vs_peers: installing blender" >&2
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends blender >/dev/null
fi
for tool in build/ipvf build/benchmarks/quad_quality; do
  [ -x "$tool" ] || { echo "quads_vs_peers: $tool missing: build ./build with the benchmarks" >&2; exit 1; }
done
[ $# -gt 0 ] || set -- ../shared/meshes/*.obj ../shared/meshes/*.off

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
read -r -a sizes <<<"${SIZES:-target_quads=1000 target_quads=3000 quad_size=1}"
read -r -a ipvf_flags <<<"${IPVF_FLAGS:-}"
blank=" | | | | | | | | |"  # the 9 quality cells after the first, on a failure row

echo "| mesh | faces | size | method | quads | non-quad faces | irregular vertices | boundary edges | angle dev mean ° | angle dev p95 ° | min scaled Jacobian | mean per-quad min SJ | Hausdorff / diagonal | non-manifold edges | seconds | ipvf field solve s | ipvf quad stage s |"
echo "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  obj=$mesh
  if [[ $mesh == *.off ]]; then  # Blender reads no OFF
    obj=$out/$name.obj
    if ! python3 benchmarks/off_to_obj.py "$mesh" "$obj" 2>"$out/off.err"; then
      echo "| $name | – | all | both | cannot convert to OBJ: $(tail -1 "$out/off.err" | tr '|' '/')$blank | | – | – |"
      continue
    fi
  fi
  faces=$(grep -c '^f ' "$obj" 2>/dev/null || true)
  faces=${faces:-–}
  # Boundary edges of the input (edges of one face): QuadriFlow keeps the boundary then.
  boundary=$(python3 - "$obj" <<'PY'
import sys
from collections import Counter
edges = Counter()
for line in open(sys.argv[1]):
    if line.startswith("f "):
        f = [int(t.split("/")[0]) for t in line.split()[1:]]
        for a, b in zip(f, f[1:] + f[:1]):
            edges[(min(a, b), max(a, b))] += 1
print(sum(1 for c in edges.values() if c == 1))
PY
  )
  qf_flags=()
  [ "${boundary:-0}" -gt 0 ] && qf_flags=(--preserve_boundary)
  for size in "${sizes[@]}"; do
    label=${size/target_quads=/target }
    label=${label/quad_size=/quad size }
    d=$out/$name.${size/=/}

    # ipvf
    rc=0
    t0=$(date +%s.%N)
    ./build/ipvf --mesh="$mesh" --output_dir="$d" --"$size" --quiet ${ipvf_flags[@]+"${ipvf_flags[@]}"} >"$out/ipvf.log" 2>&1 || rc=$?
    t1=$(date +%s.%N)
    seconds=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
    read -r solve quad_stage < <(python3 - "$d/report.json" <<'PY'
import json, sys
try:
    r = json.load(open(sys.argv[1]))
except (OSError, ValueError):
    print("– –"); sys.exit(0)
solve = r.get("result", {}).get("field_seconds", r.get("result", {}).get("solve_seconds"))
g, q = r.get("integer_grid", {}), r.get("quads", {})
stage = g["seconds"] + q["seconds"] if "seconds" in g and "seconds" in q else None
if stage is not None:
    stage += q.get("relaxation", {}).get("seconds", 0.0)
print(f"{solve:.2f}" if solve is not None else "–", f"{stage:.2f}" if stage is not None else "–")
PY
    )
    ipvf_quads=
    if [ -s "$d/quads.obj" ] && row=$(./build/benchmarks/quad_quality --input="$mesh" --quads="$d/quads.obj" 2>"$out/qq.err"); then
      ipvf_quads=$(echo "$row" | awk -F'|' '{ gsub(/ /, "", $2); print $2 }')
      echo "| $name | $faces | $label | ipvf $row $seconds | $solve | $quad_stage |"
    elif [ -s "$d/quads.obj" ]; then
      echo "| $name | $faces | $label | ipvf | unreadable quads.obj: $(head -1 "$out/qq.err")$blank | $seconds | $solve | $quad_stage |"
    else
      echo "| $name | $faces | $label | ipvf | no quads.obj (exit $rc)$blank | $seconds | $solve | $quad_stage |"
    fi

    # QuadriFlow, same target
    target=${size#target_quads=}
    qlabel=$label
    if [[ $size == quad_size=* ]]; then
      target=$ipvf_quads
      qlabel="$label (QuadriFlow target ${target:-–})"
    fi
    if [ -z "$target" ] || [ "$target" -lt 1 ]; then
      echo "| $name | $faces | $qlabel | QuadriFlow | not run (no ipvf quad count)$blank | | – | – |"
      continue
    fi
    rc=0
    : >"$out/qq.err"
    blender -b --factory-startup --python benchmarks/quadriflow.py -- --input="$obj" \
      --output="$d/quadriflow.obj" --target_faces="$target" --seed=0 "${qf_flags[@]}" >"$out/qf.log" 2>&1 || rc=$?
    seconds=$(awk '/^quadriflow: [0-9.]+ s,/ { print $2 }' "$out/qf.log")
    if [ "$rc" -eq 0 ] && [ -s "$d/quadriflow.obj" ] &&
      row=$(./build/benchmarks/quad_quality --input="$mesh" --quads="$d/quadriflow.obj" 2>"$out/qq.err"); then
      echo "| $name | $faces | $qlabel | QuadriFlow $row $seconds | – | – |"
    else
      why=$(cat "$out/qf.log" "$out/qq.err" 2>/dev/null | grep -m1 -E '^(quadriflow|quad_quality): |Error' | tr '|' '/' || true)
      why=${why#quadriflow: "$obj": }
      echo "| $name | $faces | $qlabel | QuadriFlow | failed (exit $rc)${why:+: $why}$blank | ${seconds:-} | – | – |"
    fi
  done
  rm -rf "$out/$name".*
done
