#!/usr/bin/env bash
# The authors' public implementation of "Integrable PolyVector Fields" (libigl's
# igl::integrable_polyvector_fields at commit dbfa2b70, tutorial 510's solver path, run by
# benchmarks/reference_driver.cc with the paper's parameters) and ipvf, side by side on the same
# problems, every final field judged the same way by ipvf (--init_field=FIELD --max_iterations=0:
# report.json's largest curl off constrained pairs, singularities, flips, Poisson error) and by
# benchmarks/field_stats (frame angle deviation). One markdown table per case on stdout.
#
# Run from the repository root, with ipvf and field_stats built:
#   benchmarks/reference_side_by_side.sh
#   CASES="inspired bumpy" benchmarks/reference_side_by_side.sh
#   S_VALUES="0.1 0.5 0.9" CASES=bumpy benchmarks/reference_side_by_side.sh   # paper Fig. 11's s
#   IPVF=/path/to/before/ipvf FIELD_STATS=/path/to/before/field_stats benchmarks/reference_side_by_side.sh
# Environment (defaults in brackets):
#   IPVF [build/ipvf], FIELD_STATS [build/benchmarks/field_stats]: the binaries measured; any
#     build (e.g. a "before" build) can be given.
#   PAPER_FLAGS [configs/paper.flags]: the flag file of the third row.
#   REFERENCE [$(dirname "$0")/../../shared/reference]: holds libigl-dbfa2b70/ (never copied into
#     the repository; when it is absent the script says so in one line and exits 0).
#   MESHES [$(dirname "$0")/../../shared/meshes], FRAMES [$(dirname "$0")/../../shared/notes/
#     curvature-frames]: the meshes and the 20-frame constraint sets (NAME_pc20_b/bc.dmat,
#     NAME_pc20.constraints).
#   CASES [inspired bumpy fandisk cheburashka fertility]; S_VALUES [0.5]: the barrier's s for the
#     bumpy case (both tools; the other cases use 0.5); LARGE_MESH [fertility_tri.obj]: the mesh of
#     the "fertility" case; REF_MAX_ITERATIONS [200].
#   REF_BUILD [/tmp/ipvf_reference_build]: where the driver is compiled (once; again when the .cc
#     is newer); WORK [/tmp/ipvf_side_by_side]: everything the runs write.
# Needs: g++, Eigen 3 in /usr/include/eigen3, python3, GNU time at /usr/bin/time
# (apt-get install -y time). All runs use one thread (OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=1,
# ipvf --num_threads=1 --blas_threads=1; the authors' code is single-threaded).
#
# Per case, in this order: the authors' code (stops when the largest relative order-preserving curl
# off constrained pairs is below 1e-3, measured as ipvf measures it, or after REF_MAX_ITERATIONS),
# ipvf with its defaults (its strict curl test 1e-3 plus the paper's test), ipvf with
# --flagfile=PAPER_FLAGS (the paper's energy and test alone), and the paper's energy with ipvf's
# strict curl test added (--stop_curl=1e-3: it runs until the largest curl is below 1e-3 too).
# Wall, CPU (user + sys) and peak RSS are GNU time's, for the whole process. The last column is
# the authors' wall time over ipvf's, given only when both final fields have a largest curl below
# 1e-3.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
REFERENCE=${REFERENCE:-$(dirname "$0")/../../shared/reference}
libigl=$REFERENCE/libigl-dbfa2b70
if [ ! -d "$libigl/include/igl" ]; then
  echo "reference_side_by_side: no authors' code at $libigl (set REFERENCE); nothing to compare"
  exit 0
fi
libigl=$(cd "$libigl" && pwd)
MESHES=$(cd "${MESHES:-$(dirname "$0")/../../shared/meshes}" && pwd)
FRAMES=$(cd "${FRAMES:-$(dirname "$0")/../../shared/notes/curvature-frames}" && pwd)
IPVF=$(realpath -m "${IPVF:-build/ipvf}")
FIELD_STATS=$(realpath -m "${FIELD_STATS:-build/benchmarks/field_stats}")
PAPER_FLAGS=$(realpath -m "${PAPER_FLAGS:-$repo/configs/paper.flags}")
CASES=${CASES:-inspired bumpy fandisk cheburashka fertility}
S_VALUES=${S_VALUES:-0.5}
LARGE_MESH=${LARGE_MESH:-fertility_tri.obj}
REF_MAX_ITERATIONS=${REF_MAX_ITERATIONS:-200}
REF_BUILD=${REF_BUILD:-/tmp/ipvf_reference_build}
WORK=${WORK:-/tmp/ipvf_side_by_side}

fail() { echo "reference_side_by_side: $*" >&2; exit 1; }
for tool in "$IPVF" "$FIELD_STATS"; do
  [ -x "$tool" ] || fail "$tool missing: build ipvf first (or set IPVF / FIELD_STATS)"
done
[ -f "$PAPER_FLAGS" ] || fail "$PAPER_FLAGS missing (set PAPER_FLAGS)"
for name in $CASES; do
  case $name in inspired | bumpy | fandisk | cheburashka | fertility) ;;
    *) fail "unknown case '$name' (inspired bumpy fandisk cheburashka fertility)" ;;
  esac
done
[ -x /usr/bin/time ] || fail "/usr/bin/time missing: apt-get install -y time"
command -v python3 >/dev/null || fail "python3 missing"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
threads=(--num_threads=1 --blas_threads=1)

# ---- the driver, compiled outside the repository against the unmodified libigl ----
mkdir -p "$REF_BUILD" "$WORK"
driver=$REF_BUILD/reference_driver
if [ ! -x "$driver" ] || [ "$here/reference_driver.cc" -nt "$driver" ]; then
  echo "reference_side_by_side: compiling $driver (about 30 s)" >&2
  g++ -O3 -DNDEBUG -std=c++17 -w -I/usr/include/eigen3 -I"$libigl/include" \
    "$here/reference_driver.cc" -o "$driver.tmp"
  mv "$driver.tmp" "$driver"
fi

# ---- conditions ----
commit=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "$repo" status --porcelain --untracked-files=no 2>/dev/null)" ]; then
  commit="$commit with uncommitted changes"
fi
binary_commit=""
[ -f "$(dirname "$IPVF")/COMMIT" ] && binary_commit=" (binaries' COMMIT file: $(cut -c1-7 "$(dirname "$IPVF")/COMMIT"))"
echo "## Authors' code vs ipvf, side by side"
echo
echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "- machine: $(nproc --all) cores ($(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc) allowed to this run), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
echo "- load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "- threads: 1 for every run (OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=1, ipvf ${threads[*]})"
echo "- ipvf: $IPVF, repository at $commit$binary_commit; row 3 flags: $PAPER_FLAGS"
echo "- authors' code: $libigl (libigl dbfa2b70), $(g++ --version | head -1), -O3 -DNDEBUG"
echo "- judge: $IPVF --init_field=FIELD --max_iterations=0 (report.json) and $FIELD_STATS"
echo

# ---- helpers ----

# Wall, CPU (user + sys) seconds and peak RSS in MB from a GNU time -v file: "wall cpu mb".
time_figures() {
  python3 - "$1" <<'PY'
import sys
wall = cpu = rss = 0.0
for line in open(sys.argv[1]):
    key, _, value = line.strip().rpartition(": ")
    if key.startswith("Elapsed (wall clock)"):
        for part in value.split(":"):
            wall = wall * 60 + float(part)
    elif key in ("User time (seconds)", "System time (seconds)"):
        cpu += float(value)
    elif key == "Maximum resident set size (kbytes)":
        rss = float(value) / 1024
print(f"{wall:.2f} {cpu:.2f} {rss:.0f}")
PY
}

# The "fertility" case's constraints, made with ipvf itself and kept in $WORK/constraints (delete
# the folder to make them again): `ipvf --curvature_constraints=0.25` writes constraints.txt, full
# principal-curvature frames (iso-line convention, unit vectors) on the 25% most anisotropic faces;
# of those, 20 faces drawn with a fixed seed, no two sharing an edge (as the shared pc20 sets).
# The same 20 frames are written in ipvf's text format (iso-line directions c, as ipvf wrote them)
# and as the libigl DMAT pair in the gradient convention bc = n x c (c projected to the face
# plane, n the unit normal (p1 - p0) x (p2 - p0)): ipvf's +pi/2 rotation of c, so both tools get
# the same gradient vectors.
make_large_constraints() {
  local mesh=$1 out=$2
  [ -f "$out/large_pc20.constraints" ] && return 0
  mkdir -p "$out"
  # Exit code 1 here means only "not converged" (0 iterations): the file is what counts.
  "$IPVF" --mesh="$mesh" --curvature_constraints=0.25 --max_iterations=0 "${threads[@]}" \
    --output_dir="$out/curvature" --quiet >"$out/curvature.log" 2>&1 || true
  [ -f "$out/curvature/constraints.txt" ] ||
    fail "ipvf --curvature_constraints wrote no constraints on $mesh: see $out/curvature.log"
  python3 - "$mesh" "$out/curvature/constraints.txt" "$out" <<'PY'
import random, sys
mesh, source, out = sys.argv[1:4]
V, F = [], []
if mesh.lower().endswith(".off"):
    tokens = [t for line in open(mesh) for t in line.split("#")[0].split()]
    nv, nf = int(tokens[1]), int(tokens[2])
    V = [tuple(map(float, tokens[4 + 3 * i:7 + 3 * i])) for i in range(nv)]
    at = 4 + 3 * nv
    for _ in range(nf):
        k = int(tokens[at]); F.append(tuple(int(t) for t in tokens[at + 1:at + 1 + k])); at += 1 + k
else:
    for line in open(mesh):
        t = line.split()
        if t and t[0] == "v":
            V.append(tuple(map(float, t[1:4])))
        elif t and t[0] == "f":
            ids = [int(x.split("/")[0]) for x in t[1:]]
            F.append(tuple(i - 1 if i > 0 else len(V) + i for i in ids))
if any(len(f) != 3 for f in F):
    sys.exit(f"{mesh}: not a triangle mesh")
neighbours = {}
for fi, f in enumerate(F):
    for k in range(3):
        neighbours.setdefault(frozenset((f[k], f[(k + 1) % 3])), []).append(fi)
adjacent = [set() for _ in F]
for faces in neighbours.values():
    for a in faces:
        adjacent[a].update(g for g in faces if g != a)
frames = []
for line in open(source):
    t = line.split("#")[0].split()
    if len(t) == 7:
        frames.append((int(t[0]), t[1:7]))
random.Random(20).shuffle(frames)
chosen, blocked = [], set()
for face, values in frames:
    if face in blocked:
        continue
    chosen.append((face, values)); blocked.add(face); blocked.update(adjacent[face])
    if len(chosen) == 20:
        break
sub = lambda a, b: [x - y for x, y in zip(a, b)]
cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
dot = lambda a, b: sum(x * y for x, y in zip(a, b))
rows = []
with open(f"{out}/large_pc20.constraints", "w") as text:
    text.write(f"# 20 of ipvf --curvature_constraints=0.25's frames on {mesh}: face_id ax ay az bx by bz "
               "(iso-line directions c; bc = n x c in large_pc20_bc.dmat)\n")
    for face, values in chosen:
        text.write(f"{face} {' '.join(values)}\n")
        p = [V[i] for i in F[face]]
        n = cross(sub(p[1], p[0]), sub(p[2], p[0]))
        n = [x / dot(n, n) ** 0.5 for x in n]
        row = []
        for c in ([float(x) for x in values[:3]], [float(x) for x in values[3:]]):
            c = sub(c, [dot(c, n) * x for x in n])
            row += cross(n, c)
        rows.append(row)
with open(f"{out}/large_pc20_b.dmat", "w") as b:
    b.write(f"1 {len(chosen)}\n" + "".join(f"{face}\n" for face, _ in chosen))
with open(f"{out}/large_pc20_bc.dmat", "w") as bc:
    bc.write(f"6 {len(rows)}\n" + "".join(f"{row[j]:.17g}\n" for j in range(6) for row in rows))
PY
}

# One run under GNU time: run_timed TIMEFILE LOG COMMAND...; never fails, returns the exit code.
run_timed() {
  local timefile=$1 log=$2 rc=0
  shift 2
  /usr/bin/time -v -o "$timefile" "$@" >"$log" 2>&1 || rc=$?
  return $rc
}

# Judges FIELD with ipvf and field_stats into DIR: judge MESH FIELD DIR CONSTRAINT_ARGS...
judge() {
  local mesh=$1 field=$2 dir=$3
  shift 3
  [ -f "$field" ] || return 0
  "$IPVF" --mesh="$mesh" "$@" --init_field="$field" --max_iterations=0 "${threads[@]}" \
    --output_dir="$dir" --quiet >"$dir.log" 2>&1 || true
  "$FIELD_STATS" --mesh="$mesh" --field="$field" >"$dir.stats" 2>&1 || true
}

# One case: run_case LABEL MESH REF_B REF_BC S CONSTRAINT_ARGS... (ipvf's constraint flags).
run_case() {
  local label=$1 mesh=$2 ref_b=$3 ref_bc=$4 s=$5
  shift 5
  local d=$WORK/$label start=$SECONDS load
  load=$(cut -d' ' -f1-3 /proc/loadavg)
  rm -rf "$d"
  mkdir -p "$d/reference"
  local ref_rc=0 default_rc=0 paper_rc=0 strict_rc=0
  run_timed "$d/reference.time" "$d/reference/driver.log" "$driver" --mesh="$mesh" \
    --b="$ref_b" --bc="$ref_bc" --out="$d/reference/field.rawfield" --barrier_s="$s" \
    --max_iterations="$REF_MAX_ITERATIONS" || ref_rc=$?
  run_timed "$d/default.time" "$d/default.log" "$IPVF" --mesh="$mesh" "$@" "${threads[@]}" \
    --barrier_s="$s" --output_dir="$d/default" --quiet || default_rc=$?
  run_timed "$d/paper.time" "$d/paper.log" "$IPVF" --flagfile="$PAPER_FLAGS" --mesh="$mesh" "$@" \
    "${threads[@]}" --barrier_s="$s" --output_dir="$d/paper" --quiet || paper_rc=$?
  run_timed "$d/strict.time" "$d/strict.log" "$IPVF" --flagfile="$PAPER_FLAGS" --stop_curl=1e-3 \
    --mesh="$mesh" "$@" "${threads[@]}" --barrier_s="$s" --output_dir="$d/strict" --quiet ||
    strict_rc=$?
  judge "$mesh" "$d/reference/field.rawfield" "$d/judge_reference" "$@"
  judge "$mesh" "$d/default/field.rawfield" "$d/judge_default" "$@"
  judge "$mesh" "$d/paper/field.rawfield" "$d/judge_paper" "$@"
  judge "$mesh" "$d/strict/field.rawfield" "$d/judge_strict" "$@"
  local t
  for t in reference default paper strict; do time_figures "$d/$t.time" >"$d/$t.figures"; done
  echo "### $label: $(basename "$mesh"), barrier s = $s"
  echo
  python3 - "$d" "$ref_rc" "$default_rc" "$paper_rc" "$strict_rc" <<'PY'
import json, sys
d = sys.argv[1]
rcs = dict(zip(("reference", "default", "paper", "strict"), sys.argv[2:6]))
names = {"reference": "authors' code", "default": "ipvf defaults", "paper": "ipvf paper.flags",
         "strict": "ipvf paper.flags --stop_curl=1e-3"}

def load_json(path):
    try:
        return json.load(open(path))
    except (OSError, ValueError):
        return None

def key_values(path):
    values = {}
    try:
        for line in open(path):
            for token in line.split():
                key, eq, value = token.partition("=")
                if eq:
                    values[key] = value
    except OSError:
        pass
    return values

rows = {}
for tool in names:
    wall, cpu, mb = (float(x) for x in open(f"{d}/{tool}.figures").read().split())
    row = {"wall": wall, "cpu": cpu, "mb": mb, "rc": rcs[tool]}
    if tool == "reference":
        driver = {}
        for line in open(f"{d}/reference/driver.log"):
            if line.startswith("iterations="):
                driver = dict(t.partition("=")[::2] for t in line.split())
        row["iterations"] = driver.get("iterations")
        row["own"] = driver
    else:
        report = load_json(f"{d}/{tool}/report.json")
        row["iterations"] = report["result"]["iterations"] if report else None
        row["own"] = report["result"] if report else {}
        row["stopped"] = report["stopping_test"]["ended_by"] if report else None
    judged = load_json(f"{d}/judge_{tool}/report.json")
    if judged:
        row["curl"] = judged["result"]["diagnostics"]["curl_max_excluding_constrained_pairs"]
        row["sings"] = judged["integration"]["singularities"]
        row["flips"] = judged["integration"]["flipped_faces"]
        row["poisson"] = judged["integration"]["poisson_mean"]
    row["angle"] = key_values(f"{d}/judge_{tool}.stats").get("frame_angle_dev_mean")
    rows[tool] = row

print("| tool | iterations | wall s | CPU s | peak MB | largest curl | singularities | frame angle dev (°) "
      "| flips | Poisson mean | met | ref wall / ipvf wall |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
ref = rows["reference"]
for tool, row in rows.items():
    if "curl" not in row:
        print(f"| {names[tool]} | failed (exit {row['rc']}) | {row['wall']:.2f} | {row['cpu']:.2f} | "
              f"{row['mb']:.0f} | | | | | | | |")
        continue
    met = row["curl"] < 1e-3 and row["flips"] == 0
    ratio = "–"
    if tool != "reference" and "curl" in ref and ref["curl"] < 1e-3 and row["curl"] < 1e-3:
        ratio = f"{ref['wall'] / row['wall']:.2f}"
    angle = f"{float(row['angle']):.1f}" if row["angle"] else "–"
    print(f"| {names[tool]} | {row['iterations']} | {row['wall']:.2f} | {row['cpu']:.2f} | {row['mb']:.0f} | "
          f"{row['curl']:.2e} | {row['sings']} | {angle} | {row['flips']} | {row['poisson']:.2e} | "
          f"{'yes' if met else 'no'} | {ratio} |")
print()
own = ref["own"]
if own:
    print(f"Own timers: authors' code solve {float(own['solve_seconds']):.2f} s wall / "
          f"{float(own['cpu_seconds']):.2f} s CPU (initial field {own['init_seconds']} s, precompute "
          f"{own['precompute_seconds']} s), curl checks {own['curl_seconds']} s, its curl "
          f"{float(own['max_curl']):.2e}, met={own['met']}", end="")
for tool in ("default", "paper", "strict"):
    result = rows[tool]["own"]
    if result:
        print(f"; {names[tool]} solve {result['solve_seconds']:.2f} s of {result['total_seconds']:.2f} s "
              f"({rows[tool]['stopped']})", end="")
print(".")
PY
  echo
  echo "Case took $((SECONDS - start)) s (load average at its start: $load); files in $d."
  echo
}

# ---- the cases ----
for name in $CASES; do
  case $name in
    inspired)
      # The tutorial's 42 frames (unit, orthogonal: ipvf's +pi/2 rotation of the DMAT vectors gives
      # the same frame {a, b, -a, -b}); libigl's constraint level 2 = ipvf's default level.
      run_case inspired "$MESHES/inspired_mesh.obj" "$MESHES/inspired_mesh_510_b.dmat" \
        "$MESHES/inspired_mesh_510_bc.dmat" 0.5 \
        --constraints_dmat="$MESHES/inspired_mesh_510_b.dmat,$MESHES/inspired_mesh_510_bc.dmat"
      ;;
    bumpy | fandisk | cheburashka)
      # ipvf reads every constraint file (text or DMAT) as iso-line directions and rotates them by
      # +pi/2 (src/field/constraints.h), so it takes NAME_pc20.constraints (c = bc x n), which gives
      # back the gradient vectors bc that the authors' code takes from the DMAT pair.
      s_list=0.5
      [ "$name" = bumpy ] && s_list=$S_VALUES
      for s in $s_list; do
        label=$name
        [ "$name" = bumpy ] && label=bumpy_s$s
        run_case "$label" "$MESHES/$name.off" "$FRAMES/${name}_pc20_b.dmat" \
          "$FRAMES/${name}_pc20_bc.dmat" "$s" --constraints="$FRAMES/${name}_pc20.constraints"
      done
      ;;
    fertility)
      large=$MESHES/$LARGE_MESH
      make_large_constraints "$large" "$WORK/constraints/$(basename "${LARGE_MESH%.*}")"
      c=$WORK/constraints/$(basename "${LARGE_MESH%.*}")
      run_case "$(basename "${LARGE_MESH%.*}")" "$large" "$c/large_pc20_b.dmat" \
        "$c/large_pc20_bc.dmat" 0.5 --constraints="$c/large_pc20.constraints"
      ;;
    *) fail "unknown case '$name' (inspired bumpy fandisk cheburashka fertility)" ;;
  esac
done
