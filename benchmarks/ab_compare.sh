#!/usr/bin/env bash
# Two ipvf binaries on the same runs: wall seconds, user seconds, peak RSS, and whether the
# outputs are byte-identical. For a change that should only make a run faster or leaner (build
# the parent commit in a git worktree for A). The runs alternate A, B, A, B, ... REPEATS times
# per mesh, unpinned. Writes a markdown table to stdout.
#   [IPVF_FLAGS="--target_quads=3000"] [REPEATS=2] benchmarks/ab_compare.sh A/ipvf B/ipvf MESH...
# Needs GNU time (/usr/bin/time, Debian package `time`) and python3.
set -euo pipefail
a=$1 b=$2
shift 2
repeats=${REPEATS:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| mesh | flags | binary | runs | wall s (median) | user s (median) | peak RSS MB (max) | outputs identical |"
echo "|---|---|---|---:|---:|---:|---:|---|"
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  for ((i = 0; i < repeats; i++)); do
    for which in A B; do
      bin=$a
      [[ $which == B ]] && bin=$b
      # shellcheck disable=SC2086
      /usr/bin/time -o "$out/time" -f "%e %U %M" "$bin" --mesh="$mesh" \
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
    bin=$a
    [[ $which == B ]] && bin=$b
    python3 - "$out/$name.$which.times" "$name" "${IPVF_FLAGS:-defaults}" "$which: $bin" \
      "$(sort -u "$out/$name.same" | tr '\n' ' ')" <<'PY'
import statistics, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
print(f"| {sys.argv[2]} | `{sys.argv[3]}` | {sys.argv[4]} | {len(rows)} | "
      f"{statistics.median(r[0] for r in rows):.2f} | {statistics.median(r[1] for r in rows):.2f} | "
      f"{max(r[2] for r in rows) / 1024:.1f} | {sys.argv[5].strip()} |")
PY
  done
done
