#!/usr/bin/env bash
# One ipvf flag against quad-mesh quality (quad issue, items 1 and 4): for each mesh, size and
# value of the flag, a whole ipvf run (default flags otherwise, plus EXTRA), then
# benchmarks/quad_quality on its quads.obj. Prints a markdown table: per value the final
# singularities, the non-quad faces away from the boundary (and "pure" for a pure quad mesh),
# the mean |corner angle - 90 deg| and the Hausdorff distance / diagonal, and the wall seconds.
#   benchmarks/quad_settings.sh FLAG "VALUES" "SIZES" MESH... [-- EXTRA FLAGS]
#   e.g. benchmarks/quad_settings.sh design_smoothing "0 0.25 0.5 1" "t1000 t3000 q1" a.obj b.off
#        benchmarks/quad_settings.sh barrier_s "0.5 0.7 0.9" "t3000" a.obj -- --w_barrier=0.01
# SIZES: tN = --target_quads=N, qS = --quad_size=S. Needs ./build with the benchmarks and python3;
# IPVF=path runs another ipvf binary (e.g. a copy, so that ./build can be rebuilt meanwhile).
set -euo pipefail
cd "$(dirname "$0")/.."
flag=$1 values=$2 sizes=$3
shift 3
meshes=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do meshes+=("$1"); shift; done
[ $# -gt 0 ] && shift
extra=("$@")
ipvf=${IPVF:-build/ipvf}
for tool in "$ipvf" build/benchmarks/quad_quality; do
  [ -x "$tool" ] || { echo "quad_settings: $tool missing: build ./build with the benchmarks" >&2; exit 1; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for mesh in "${meshes[@]}"; do
  name=$(basename "${mesh%.*}")
  for size in $sizes; do
    case $size in
      t*) size_flag=--target_quads=${size#t} ;;
      q*) size_flag=--quad_size=${size#q} ;;
      *) echo "quad_settings: size $size is not tN or qS" >&2; exit 1 ;;
    esac
    for value in $values; do
      d=$out/$name.$size.$value
      t0=$(date +%s.%N)
      "$ipvf" --mesh="$mesh" --output_dir="$d" "$size_flag" --"$flag"="$value" --quiet \
        "${extra[@]}" >"$d.log" 2>&1 || true
      t1=$(date +%s.%N)
      awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }' >"$d.seconds"
      if [ -s "$d/quads.obj" ]; then
        ./build/benchmarks/quad_quality --input="$mesh" --quads="$d/quads.obj" --json >"$d.qq.json" 2>/dev/null || true
      fi
    done
  done
done
python3 - "$out" "$flag" "$values" <<'PY'
import json, os, sys, glob, collections
out, flag, values = sys.argv[1], sys.argv[2], sys.argv[3].split()
rows = collections.defaultdict(dict)
for rep in glob.glob(out + "/*/report.json"):
    name = os.path.basename(os.path.dirname(rep))
    mesh, size, value = name.split(".", 2)
    r = json.load(open(rep))
    qq = os.path.join(out, name + ".qq.json")
    q = json.load(open(qq)) if os.path.exists(qq) else {}
    quads = r.get("quads", {})
    interior = quads.get("non_quad_faces", 0) - quads.get("non_quad_boundary_faces", 0)
    seconds = open(os.path.join(out, name + ".seconds")).read()
    rows[(mesh, size)][value] = (r["integration"]["singularities"], interior,
                                 quads.get("pure_quad_mesh", False),
                                 q.get("angle_deviation_mean"), q.get("hausdorff_over_diagonal"), seconds)
print("| mesh | size | " + " | ".join(f"--{flag}={v}" for v in values) + " |")
print("|---|---|" + "---|" * len(values))
for (mesh, size), cells in sorted(rows.items()):
    line = []
    for v in values:
        if v not in cells:
            line.append("failed")
            continue
        s, nq, pure, a, h, t = cells[v]
        a = f"{a:.1f}°" if a is not None else "–"
        h = f"{h:.4f}" if h is not None else "–"
        line.append(f"{s} sing., {nq} non-quad{' (pure)' if pure else ''}, {a}, {h}, {t} s")
    print(f"| {mesh} | {size} | " + " | ".join(line) + " |")
PY
