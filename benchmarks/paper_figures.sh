#!/usr/bin/env bash
# The paper's experiments (Diamanti et al. 2015, §6, Fig. 7-11) from the command line, one
# markdown table row each, next to the paper's claim; every run writes its pictures (--render)
# and its whole result folder under OUT.
#   benchmarks/paper_figures.sh [MESH [OUT]]   MESH an OBJ or OFF; default: ../shared/meshes/bumpy.off, out/paper_figures
# NCONSTRAINTS=20 (the curvature frames, as in the authors' own examples). Needs ./build with the
# benchmarks (edit_constraints, mesh_variants, field_stats) and python3. Default flags otherwise
# (the paper's weights and schedule; the stopping test on); IPVF_FLAGS="--partial_constraints=direction"
# passes more flags to every ipvf run.
#
# Base: --curvature_constraints on the NCONSTRAINTS most anisotropic faces (full frames, the
# principal directions, Rusinkiewicz 2004); the run's constraints.txt is the base constraint file.
#  Fig. 7  projection: the base constraints with b turned to 45 degrees from a (a principal
#          direction and a direction at 45 degrees); the interpolated field (ipvf's initial field,
#          Diamanti et al. 2014) against the integrable one: mean / max angle change per face.
#  Fig. 8  mesh quality and noise: the base constraints on the mesh, on a decimated copy (half the
#          faces, OpenMesh's quadric decimater) and on a copy with vertex noise (+-0.2 mean edge
#          lengths along the normal), carried by closest face: flips, Poisson error, singularities.
#  Fig. 9  non-orthogonal and partial: the base constraints skewed to 60 degrees; the angle
#          between the u and v iso-lines on the constrained faces against 60. Then the partial
#          constraints alone (a only), starting from the skewed result, as the paper does: the
#          smoothness energy (Eq. 18 at w_s = 1, from the field) and singularities. And two
#          crossing loops of strokes (--strokes; the fourth column).
#  Fig. 10 noise in the initial guess: no constraints, --init_noise=0 against 0.5: still
#          integrable, no flips; the extra singularities (the paper: about 200 more).
#  Fig. 11 the angle parameter s: the base constraints with --barrier_s=0.1 and 0.9: mean
#          |angle(alpha, beta) - 90 deg| and singularities (the paper: 0.9 squarer, more singular).
set -euo pipefail
cd "$(dirname "$0")/.."
mesh=${1:-../shared/meshes/bumpy.off}
out=${2:-out/paper_figures}
n=${NCONSTRAINTS:-20}
bin=build/benchmarks
for tool in build/ipvf $bin/edit_constraints $bin/mesh_variants $bin/field_stats; do
  [ -x "$tool" ] || { echo "paper_figures: $tool missing: build ./build with the benchmarks" >&2; exit 1; }
done
[ -f "$mesh" ] || { echo "paper_figures: $mesh: no such mesh" >&2; exit 1; }
mkdir -p "$out"
# One read of the mesh (OBJ or OFF): its triangles (polygons fanned), for the constraint
# fraction, and the strokes of Fig. 9's fourth column, written to $out/strokes.txt: two loops
# around the mesh through the mesh vertices nearest to 48 points on each of the circles through
# its centroid in the xy and xz planes, at the mean vertex distance.
faces=$(python3 - "$mesh" "$out/strokes.txt" <<'PY'
import math, sys
path = sys.argv[1]
lines = [l.split("#", 1)[0].split() for l in open(path)]
lines = [l for l in lines if l]
if path.lower().endswith(".off"):
    head = lines[0]
    counts, rest = (head[1:4], lines[1:]) if len(head) > 1 else (lines[1][:3], lines[2:])
    nv, nf = int(counts[0]), int(counts[1])
    points = [list(map(float, l[:3])) for l in rest[:nv]]
    triangles = sum(int(l[0]) - 2 for l in rest[nv:nv + nf])
else:
    points = [list(map(float, l[1:4])) for l in lines if l[0] == "v"]
    triangles = sum(len(l) - 3 for l in lines if l[0] == "f")
print(triangles)
c = [sum(p[k] for p in points) / len(points) for k in range(3)]
r = sum(math.dist(p, c) for p in points) / len(points)
with open(sys.argv[2], "w") as f:
    f.write("# two loops around the mesh, crossing twice (benchmarks/paper_figures.sh)\n")
    for plane in ((0, 1), (0, 2)):
        f.write("stroke\n")
        last = None
        for i in range(49):
            q = list(c)
            q[plane[0]] += r * math.cos(2 * math.pi * i / 48)
            q[plane[1]] += r * math.sin(2 * math.pi * i / 48)
            v = min(points, key=lambda p: math.dist(p, q))  # a surface point near the circle
            if v is not last:
                f.write("p %.17g %.17g %.17g\n" % tuple(v))
            last = v
PY
)
fraction=$(awk -v n="$n" -v f="$faces" 'BEGIN { printf "%.10g", n / f }')

# run NAME FLAGS...: a whole ipvf run into $out/NAME, with pictures; its wall seconds in NAME.seconds.
run() {
  local name=$1
  shift
  local t0 t1
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086  # IPVF_FLAGS: whitespace-separated flags
  build/ipvf --output_dir="$out/$name" --render --render_size=400 --quiet "$@" ${IPVF_FLAGS:-} >"$out/$name.log" 2>&1 || true
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }' >"$out/$name.seconds"
}
# figures NAME: "iterations, flips, Poisson mean/max, singularities, max curl, seconds" of a run.
figures() {
  python3 - "$out/$1/report.json" "$(cat "$out/$1.seconds")" <<'PY'
import json, sys
try:
    r = json.load(open(sys.argv[1]))
except (OSError, ValueError):
    print("no report (see the .log)"); sys.exit(0)
i, res = r.get("integration", {}), r.get("result", {})
d = res.get("diagnostics", {})
print(f"{res.get('iterations', '–')} it., {i.get('flipped_faces', '–')} flipped, Poisson "
      f"{i.get('poisson_mean', float('nan')):.1e} / {i.get('poisson_max', float('nan')):.1e}, "
      f"{i.get('singularities', '–')} sing., curl max "
      f"{d.get('curl_max_excluding_constrained_pairs', float('nan')):.1e}, {sys.argv[2]} s")
PY
}
# smoothness NAME: the smoothness energy (Eq. 18) of a run's field at w_s = 1 (the last stage's
# smoothness energy over that stage's w_s; the energy is linear in w_s).
smoothness() {
  python3 - "$out/$1/report.json" <<'PY'
import json, sys
st = json.load(open(sys.argv[1]))["stages"][-1]
print(f"{st['energy_end']['smoothness'] / st['w_smooth']:.3g}")
PY
}
# stat KEY LINE: the value of key=value in a field_stats line.
stat() { echo "$2" | tr ' ' '\n' | awk -F= -v k="$1" '$1 == k { print $2 }'; }

run base --mesh="$mesh" --curvature_constraints="$fraction" --curvature_min_anisotropy=0.5
base=$out/base/constraints.txt
[ -s "$base" ] || { echo "paper_figures: the base run wrote no constraints.txt (see $out/base.log)" >&2; exit 1; }
constraints=$(grep -vc '^#' "$base")

echo "| figure | experiment | paper's claim | measured |"
echo "|---|---|---|---|"

# Fig. 7
$bin/edit_constraints --mesh="$mesh" --constraints="$base" --beta_angle=45 --output="$out/c45.txt" >/dev/null
run fig7 --mesh="$mesh" --constraints="$out/c45.txt"
s=$($bin/field_stats --mesh="$mesh" --field="$out/fig7/field.rawfield" --reference="$out/fig7/initial_field.rawfield")
echo "| 7 | $constraints frames (a principal direction, b at 45°) projected to integrable | reasonably similar to the input, integrable | angle change mean $(stat angle_change_mean "$s")°, max $(stat angle_change_max "$s")°; $(figures fig7) |"

# Fig. 8
$bin/mesh_variants --mesh="$mesh" --decimated="$out/decimated.obj" --decimate_fraction=0.5 \
  --noisy="$out/noisy.obj" --noise=0.2 --seed=1 >/dev/null
for variant in decimated noisy; do
  $bin/edit_constraints --mesh="$mesh" --constraints="$base" --transfer_to="$out/$variant.obj" \
    --output="$out/c_$variant.txt" >/dev/null
  run "fig8_$variant" --mesh="$out/$variant.obj" --constraints="$out/c_$variant.txt"
done
for variant in base fig8_decimated fig8_noisy; do
  label=${variant#fig8_}
  [ "$label" = base ] && label="original mesh"
  echo "| 8 | $constraints curvature frames, $label | Poisson error < 0.005, no inverted triangle | $(figures "$variant") |"
done

# Fig. 9
$bin/edit_constraints --mesh="$mesh" --constraints="$base" --beta_angle=60 --output="$out/c60.txt" >/dev/null
$bin/edit_constraints --mesh="$mesh" --constraints="$out/c60.txt" --partial --output="$out/c60_partial.txt" >/dev/null
run fig9_skewed --mesh="$mesh" --constraints="$out/c60.txt"
s=$($bin/field_stats --mesh="$mesh" --field="$out/fig9_skewed/field.rawfield" --param="$out/fig9_skewed/param.obj" --faces="$out/c60.txt")
echo "| 9 | $constraints frames skewed to 60° | skewed parameterization aligned with them | u/v iso-line angle on the constrained faces $(stat isoline_angle_mean "$s")° (constraint 60°); $(figures fig9_skewed) |"
run fig9_partial --mesh="$mesh" --constraints="$out/c60_partial.txt" --init_field="$out/fig9_skewed/field.rawfield"
for variant in fig9_skewed fig9_partial; do
  label="full skewed frames"
  [ "$variant" = fig9_partial ] && label="partial constraints only, from the skewed result"
  echo "| 9 | $label | partial: smoother | smoothness energy $(smoothness "$variant"); $(figures "$variant") |"
done

# Fig. 9, fourth column: two sets of strokes that cross (written at the start), partial
# constraints along each and full ones where they cross.
run fig9_strokes --mesh="$mesh" --strokes="$out/strokes.txt"
strokes=$(python3 - "$out/fig9_strokes/report.json" <<'PY'
import json, sys
try:
    r = json.load(open(sys.argv[1]))
except (OSError, ValueError):
    print("no report"); sys.exit(0)
print(f"{r['constraints']['sources']['strokes']} faces constrained by the strokes")
PY
)
echo "| 9 | two crossing loops of strokes (partial constraints, full where they cross) | supported | $strokes; $(figures fig9_strokes) |"

# Fig. 10
run fig10_smooth --mesh="$mesh"
run fig10_noise --mesh="$mesh" --init_noise=0.5 --init_noise_seed=1
echo "| 10 | no constraints, the smooth initial field | integrable, no flips | $(figures fig10_smooth) |"
echo "| 10 | the same with 50% noise in the initial field | still integrable, ~200 more singularities | $(figures fig10_noise) |"

# Fig. 11
for s_value in 0.1 0.9; do
  run "fig11_s$s_value" --mesh="$mesh" --constraints="$base" --barrier_s="$s_value"
  s=$($bin/field_stats --mesh="$mesh" --field="$out/fig11_s$s_value/field.rawfield")
  echo "| 11 | $constraints curvature frames, s = $s_value | 0.9: angles closer to 90°, more singularities | frame angle dev mean $(stat frame_angle_dev_mean "$s")°; $(figures "fig11_s$s_value") |"
done
echo "paper_figures: results and pictures in $out" >&2
