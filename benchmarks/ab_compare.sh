#!/usr/bin/env bash
# Two ipvf commands on the same runs: wall seconds (min and median), user and system seconds,
# peak RSS, and whether the outputs are byte-identical. For a change that should only make a run
# faster or leaner: A and B are command lines (split on spaces), e.g. another binary (the parent
# commit built in a git worktree) or the same one under an environment variable
# ("env OMP_MAX_ACTIVE_LEVELS=1 build/ipvf", as benchmarks/openmp_threads.sh does). The runs
# alternate A, B, A, B, ... REPEATS times per mesh; PIN=N runs them under `taskset -c N`. Writes
# markdown table rows to stdout (HEADER=1: with the header first).
#   [IPVF_FLAGS="--target_quads=3000"] [REPEATS=2] [PIN=0] [HEADER=1] \
#     benchmarks/ab_compare.sh "A command" "B command" MESH...
# Needs GNU time (/usr/bin/time, Debian package `time`) and python3.
set -euo pipefail
read -r -a a <<<"$1"
read -r -a b <<<"$2"
shift 2
repeats=${REPEATS:-2}
prefix=()
[[ -n ${PIN:-} ]] && prefix=(taskset -c "$PIN")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if [[ ${HEADER:-1} == 1 ]]; then
  echo "| mesh | flags | command | pinned | runs | wall s (min) | wall s (median) | user s | system s | peak RSS MB (max) | outputs identical |"
  echo "|---|---|---|---|---:|---:|---:|---:|---:|---:|---|"
fi
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  for ((i = 0; i < repeats; i++)); do
    for which in A B; do
      cmd=("${a[@]}")
      [[ $which == B ]] && cmd=("${b[@]}")
      # shellcheck disable=SC2086
      /usr/bin/time -o "$out/time" -f "%e %U %S %M" "${prefix[@]}" "${cmd[@]}" --mesh="$mesh" \
        --output_dir="$out/$name.$which" --num_threads=1 --quiet ${IPVF_FLAGS:-} >/dev/null || true
      cat "$out/time" >>"$out/$name.$which.times"
    done
    same=yes
    for f in "$out/$name.A"/*.obj "$out/$name.A"/field.rawfield; do
      [[ -f $f ]] || continue
      cmp -s "$f" "$out/$name.B/$(basename "$f")" || same=no
    done
    echo "$same" >>"$out/$name.same"
  done
  for which in A B; do
    label="${b[*]}"
    [[ $which == A ]] && label="${a[*]}"
    python3 - "$out/$name.$which.times" "$name" "${IPVF_FLAGS:-defaults}" "$which: $label" \
      "${PIN:-no}" "$(sort -u "$out/$name.same" | tr '\n' ' ')" <<'PY'
import statistics, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
wall = [r[0] for r in rows]
pinned = "no" if sys.argv[5] == "no" else f"core {sys.argv[5]}"
print(f"| {sys.argv[2]} | `{sys.argv[3]}` | {sys.argv[4]} | {pinned} | {len(rows)} | {min(wall):.2f} | "
      f"{statistics.median(wall):.2f} | {statistics.median(r[1] for r in rows):.2f} | "
      f"{statistics.median(r[2] for r in rows):.2f} | {max(r[3] for r in rows) / 1024:.1f} | "
      f"{sys.argv[6].strip()} |")
PY
  done
done
