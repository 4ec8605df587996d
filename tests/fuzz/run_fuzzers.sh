#!/usr/bin/env bash
# Runs every libFuzzer target for SECONDS each (default 600), one after the other, from the
# committed corpus (copied to a scratch folder, which grows); crashes land in
# tests/fuzz/corpus/<target>/crash-* (commit them: the suite replays them). Prints one line per
# target: executions, executions per second, coverage, new corpus size.
#   tests/fuzz/run_fuzzers.sh [SECONDS] [TARGET...]    (needs build-fuzz, see README)
set -uo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(constraints rawfield ffield dmat mesh result strokes)
for t in "${targets[@]}"; do
  work=$(mktemp -d)
  cp tests/fuzz/corpus/"$t"/* "$work"/
  log="$work.log"
  build-fuzz/tests/fuzz/fuzz_"$t" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=4096 \
    -artifact_prefix=tests/fuzz/corpus/"$t"/crash- "$work" > "$log" 2>&1
  code=$?
  stats=$(grep -E "^#[0-9]+.*(DONE|pulse|NEW|REDUCE)" "$log" | tail -1)
  echo "fuzz_$t: exit $code, ${seconds}s: $stats"
  grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5
  rm -rf "$work"
done
