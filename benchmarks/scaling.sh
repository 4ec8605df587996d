#!/usr/bin/env bash
# Scaling study (issue 4): time and peak memory against faces, 1k to 160k faces. The large meshes
# are Loop subdivisions (benchmarks/subdivide_mesh) of shared meshes: torus (1,152 faces),
# bumpy (2,496 x 4^k) and spot (5,856 x 4^k). No sidecar field: every run starts from the
# Knoppel cross field. Per mesh:
#   - a bare CHOLMOD factorization of the normal matrix (factorization_floor),
#   - 10 iterations with the stopping test off, exact Gauss-Newton steps and the default
#     (factorization reuse): seconds per iteration,
#   - with --full: the default run to the stopping test (seconds, iterations, met), and its
#     peak RSS (/usr/bin/time).
# Writes OUT/scaling.tsv, prints a markdown table and the fitted exponents (least squares on
# log-log), and with gnuplot installed draws benchmarks/scaling.png.
#   benchmarks/scaling.sh [--full] OUT          (needs ./build, ../shared/meshes, python3)
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
if [ "${1:-}" = --full ]; then full=1; shift; fi
out=${1:?usage: benchmarks/scaling.sh [--full] OUT}
shared=${IPVF_SHARED_MESHES:-../shared/meshes}
bin=${IPVF_BIN:-./build/ipvf}
mkdir -p "$out/meshes"
make_mesh() {  # name source rounds
  [ -f "$out/meshes/$1.obj" ] || ./build/benchmarks/subdivide_mesh --mesh="$2" --rounds="$3" --output="$out/meshes/$1.obj" >/dev/null
}
make_mesh torus "$shared/torus.obj" 0
make_mesh bumpy "$shared/bumpy.off" 0
make_mesh spot "$shared/spot.obj" 0
make_mesh bumpy_x4 "$shared/bumpy.off" 1
make_mesh spot_x4 "$shared/spot.obj" 1
make_mesh bumpy_x16 "$shared/bumpy.off" 2
make_mesh spot_x16 "$shared/spot.obj" 2
make_mesh bumpy_x64 "$shared/bumpy.off" 3
tsv="$out/scaling.tsv"
printf "mesh\tfaces\tfactorize_s\texact_s_per_it\tdefault_s_per_it\tpeak_10it_kb\tfull_s\tfull_iterations\tfull_met\tfull_peak_kb\n" > "$tsv"
for name in torus bumpy spot bumpy_x4 spot_x4 bumpy_x16 spot_x16 bumpy_x64; do
  mesh="$out/meshes/$name.obj"
  floor=$(./build/benchmarks/factorization_floor --mesh="$mesh" --repeats=3)
  /usr/bin/time -f "%M" -o "$out/$name.exact.kb" "$bin" --mesh="$mesh" --output_dir="$out/$name.exact" \
    --max_iterations=10 --stopping_test=false --reuse_factorization=false --quiet >/dev/null 2>&1 || true
  /usr/bin/time -f "%M" -o "$out/$name.default.kb" "$bin" --mesh="$mesh" --output_dir="$out/$name.default" \
    --max_iterations=10 --stopping_test=false --quiet >/dev/null 2>&1 || true
  if [ $full = 1 ]; then
    /usr/bin/time -f "%M" -o "$out/$name.full.kb" "$bin" --mesh="$mesh" --output_dir="$out/$name.full" \
      --quiet >/dev/null 2>&1 || true
  fi
  python3 - "$out" "$name" "$floor" "$full" >> "$tsv" <<'PY'
import json, os, sys
out, name, floor, full = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4] == "1"
cells = [c.strip() for c in floor.strip().strip("|").split("|")]
def per_it(tag):
    r = json.load(open(f"{out}/{name}.{tag}/report.json"))["result"]
    return r["solve_seconds"] / r["iterations"]
kb = lambda tag: open(f"{out}/{name}.{tag}.kb").read().split()[-1]
row = [name, cells[1], cells[7], f"{per_it('exact'):.4f}", f"{per_it('default'):.4f}", kb("default")]
if full and os.path.exists(f"{out}/{name}.full/report.json"):
    r = json.load(open(f"{out}/{name}.full/report.json"))
    row += [f"{r['result']['total_seconds']:.2f}", str(r["result"]["iterations"]),
            "yes" if r["stopping_test"]["met"] else "no", kb("full")]
else:
    row += ["", "", "", ""]
print("\t".join(row))
PY
  echo "scaling: $name done" >&2
done
python3 - "$tsv" <<'PY'
import math, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])][1:]
def fit(xs, ys):
    lx = [math.log(x) for x in xs]; ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
print("| mesh | faces | bare factorize s | s/iteration, exact steps | s/iteration, default | peak RSS 10 its (KB/face) | to stopping test s | iterations | met | peak RSS full (KB/face) |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---|---:|")
for r in rows:
    f = int(r[1])
    full_mem = f"{int(r[9]) / f:.1f}" if r[9] else ""
    print(f"| {r[0]} | {f} | {r[2]} | {r[3]} | {r[4]} | {int(r[5]) / f:.1f} | {r[6]} | {r[7]} | {r[8]} | {full_mem} |")
faces = [int(r[1]) for r in rows]
print()
print(f"Fitted exponents (time ~ faces^k, least squares on log-log over {len(rows)} meshes):")
print(f"- bare factorization: k = {fit(faces, [float(r[2]) for r in rows]):.2f}")
print(f"- s/iteration, exact steps: k = {fit(faces, [float(r[3]) for r in rows]):.2f}")
print(f"- s/iteration, default: k = {fit(faces, [float(r[4]) for r in rows]):.2f}")
print(f"- peak RSS, 10 iterations: k = {fit(faces, [float(r[5]) for r in rows]):.2f}")
if all(r[6] for r in rows):
    print(f"- time to the stopping test: k = {fit(faces, [float(r[6]) for r in rows]):.2f}")
    print(f"- peak RSS, full run: k = {fit(faces, [float(r[9]) for r in rows]):.2f}")
PY
if command -v gnuplot >/dev/null; then
  gnuplot -e "tsv='$tsv'; png='benchmarks/scaling.png'" benchmarks/scaling.gp && echo "plot: benchmarks/scaling.png" >&2
fi
