#!/usr/bin/env bash
# Quads a user can trust (trust issue): every mesh at three sizes (--target_quads=1000,
# --target_quads=3000, --quad_size=1), default flags otherwise, one thread each, JOBS runs at a
# time; then, from each report.json, the exit code and quads.defects (src/quad/quad_defects.h),
# and per size how many closed inputs gave a closed, pure quad mesh with no inverted quad, and
# how many inverted quads the open inputs gave. Markdown on stdout.
#   benchmarks/quad_trust.sh [MESH...]          default: ../shared/meshes/*.obj *.off
# IPVF=path for another binary; JOBS=1 for one run at a time (default 2); OUT=folder to keep the
# runs (default: a temporary folder, removed at the end); IPVF_FLAGS="..." for more flags.
# The command of the inner bash (single-quoted) expands its own variables.
# shellcheck disable=SC2016
set -euo pipefail
cd "$(dirname "$0")/.."
ipvf=${IPVF:-build/ipvf}
[ -x "$ipvf" ] || { echo "quad_trust: $ipvf missing: build ./build first" >&2; exit 1; }
[ $# -gt 0 ] || set -- ../shared/meshes/*.obj ../shared/meshes/*.off
jobs=${JOBS:-2}
out=${OUT:-}
if [ -z "$out" ]; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
mkdir -p "$out"
export ipvf out IPVF_FLAGS
for mesh in "$@"; do
  for size in target_quads=1000 target_quads=3000 quad_size=1; do
    echo "$mesh $size"
  done
done | xargs -P "$jobs" -L 1 bash -c '
  name=$(basename "${0%.*}")_${1/=/}
  # shellcheck disable=SC2086
  "$ipvf" --mesh="$0" --"$1" --num_threads=1 --output_dir="$out/$name" --quiet $IPVF_FLAGS \
    >"$out/$name.log" 2>&1 || true'
python3 - "$out" "$@" <<'PY'
import json, os, sys
out, meshes = sys.argv[1], sys.argv[2:]
sizes = ["target_quads=1000", "target_quads=3000", "quad_size=1"]
print("| mesh | size | exit | quads | hole edges | interior polygons | boundary polygons | inverted | "
      "min scaled Jacobian | Euler characteristic (input) | map flips | roundings |")
print("|---|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|")
summary = {s: {"closed": 0, "closed_ok": [], "closed_bad": [], "open_inverted": {}} for s in sizes}
for mesh in meshes:
    stem = os.path.splitext(os.path.basename(mesh))[0]
    for size in sizes:
        path = f"{out}/{stem}_{size.replace('=', '')}/report.json"
        try:
            r = json.load(open(path))
        except (OSError, ValueError):
            print(f"| {stem} | {size} | no report | | | | | | | | | |")
            continue
        q, g = r.get("quads", {}), r.get("integer_grid", {})
        d = q.get("defects", {})
        print(f"| {stem} | {size} | {r['outcome']['exit_code']} | {q.get('quads', '–')} | "
              f"{d.get('hole_edges', '–')} | {d.get('interior_polygons', '–')} | "
              f"{d.get('boundary_polygons', '–')} | {d.get('inverted_quads', '–')} | "
              f"{d.get('min_scaled_jacobian', float('nan')):.3f} | "
              f"{d.get('euler_characteristic', '–')} ({d.get('input_euler_characteristic', '–')}) | "
              f"{g.get('flipped_faces_after', '–')} | {g.get('roundings', '–')} |")
        s = summary[size]
        is_closed = q.get("boundary_vertices", 0) == 0  # no quad vertex on the input's boundary
        if is_closed:
            s["closed"] += 1
            (s["closed_ok"] if d.get("count", 1) == 0 else s["closed_bad"]).append(stem)
        else:
            s["open_inverted"][stem] = d.get("inverted_quads", "–")
print()
print("| size | closed inputs: closed, pure quad, no inverted quad | inverted quads on the open inputs |")
print("|---|---|---|")
for size in sizes:
    s = summary[size]
    bad = f" (not {', '.join(s['closed_bad'])})" if s["closed_bad"] else ""
    inv = ", ".join(f"{k} {v}" for k, v in s["open_inverted"].items()) or "–"
    print(f"| {size} | {len(s['closed_ok'])} of {s['closed']}{bad} | {inv} |")
PY
