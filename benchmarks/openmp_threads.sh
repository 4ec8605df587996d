#!/usr/bin/env bash
# CHOLMOD's OpenMP loops on one thread (ipvf's default with --blas_threads=1) against CHOLMOD's
# own team of 4 (OMP_MAX_ACTIVE_LEVELS=1, what ipvf did before), on whole runs: wall, user and
# system seconds, and whether the outputs are byte-identical. Each mesh runs REPEATS times in
# each setting, alternating; unpinned, and pinned to core 0 with taskset (as the benchmarks that
# run one half of the meshes per core do). Writes a markdown table to stdout.
#   [IPVF_FLAGS="--target_quads=3000"] [REPEATS=2] benchmarks/openmp_threads.sh MESH...
# Needs a built tree in ./build and GNU time (/usr/bin/time, Debian package `time`).
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${REPEATS:-2}
out=$(mktemp -d)
echo "| mesh | flags | pinned | CHOLMOD OpenMP | runs | wall s (min) | wall s (median) | user s | system s | outputs identical |"
echo "|---|---|---|---|---:|---:|---:|---:|---:|---|"
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  for pin in no yes; do
    prefix=()
    [[ $pin == yes ]] && prefix=(taskset -c 0)
    for ((i = 0; i < repeats; i++)); do
      for mode in one four; do
        env_=()
        [[ $mode == four ]] && env_=(OMP_MAX_ACTIVE_LEVELS=1)
        # shellcheck disable=SC2086
        env "${env_[@]}" /usr/bin/time -o "$out/time" -f "%e %U %S" "${prefix[@]}" ./build/ipvf \
          --mesh="$mesh" --output_dir="$out/$name.$mode" --num_threads=1 --quiet ${IPVF_FLAGS:-} >/dev/null
        echo "$(cat "$out/time")" >>"$out/$name.$pin.$mode.times"
      done
      same=yes
      for f in "$out/$name.one"/*.obj "$out/$name.one"/field.rawfield; do
        [[ -f $f ]] || continue
        cmp -s "$f" "$out/$name.four/$(basename "$f")" || same=no
      done
      echo "$same" >>"$out/$name.$pin.same"
    done
    for mode in one four; do
      python3 - "$out/$name.$pin.$mode.times" "$name" "${IPVF_FLAGS:-}" "$pin" "$mode" \
        "$(sort -u "$out/$name.$pin.same" | tr '\n' ' ')" <<'PY'
import statistics, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
wall = [r[0] for r in rows]
label = "1 thread (default)" if sys.argv[5] == "one" else "team of 4 (OMP_MAX_ACTIVE_LEVELS=1)"
print(f"| {sys.argv[2]} | `{sys.argv[3] or 'defaults'}` | {sys.argv[4]} | {label} | {len(rows)} | {min(wall):.2f} | "
      f"{statistics.median(wall):.2f} | {statistics.median(r[1] for r in rows):.2f} | "
      f"{statistics.median(r[2] for r in rows):.2f} | {sys.argv[6].strip()} |")
PY
    done
  done
done
rm -rf "$out"
