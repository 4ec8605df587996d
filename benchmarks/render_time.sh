#!/usr/bin/env bash
# Render time of ipvf_render (all five pictures: read the result folder, render, encode, write)
# on ipvf result folders, best and worst of REPEATS runs, with peak memory. Writes a markdown
# table to stdout. Needs a built tree in ./build and GNU time (/usr/bin/time).
#   benchmarks/render_time.sh [REPEATS] RESULT_DIR...
# A result folder is what `ipvf --mesh=M --output_dir=D` writes, e.g. for the 100k-face koala:
#   ./build/ipvf --mesh=../shared/meshes/koala.obj --output_dir=/tmp/koala --quiet
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=3
if [[ "${1:-}" =~ ^[0-9]+$ ]]; then repeats=$1; shift; fi
out=$(mktemp -d)
echo "| result | faces | runs | seconds (min–max) | peak RSS MB | field.png KB | param.png KB | uv.svg KB |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for dir in "$@"; do
  times=()
  rss=0
  for ((i = 0; i < repeats; i++)); do
    /usr/bin/time -f "%e %M" -o "$out/time" ./build/ipvf_render --result_dir="$dir" --output_dir="$out/pictures" >"$out/log"
    read -r t m <"$out/time"
    times+=("$t")
    ((m > rss)) && rss=$m
  done
  faces=$(sed -n 's/^ipvf_render: \([0-9]*\) faces.*/\1/p' "$out/log")
  sorted=$(printf '%s\n' "${times[@]}" | sort -g)
  kb() { echo $(($(stat -c %s "$out/pictures/$1") / 1024)); }
  echo "| $(basename "$dir") | $faces | $repeats | $(echo "$sorted" | head -1)–$(echo "$sorted" | tail -1) | $((rss / 1024)) | $(kb field.png) | $(kb param.png) | $(kb uv.svg) |"
done
rm -rf "$out"
