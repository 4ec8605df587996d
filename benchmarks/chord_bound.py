# What straight quad edges can do on curved sharp edges (constraints issue, item 3): the share of
# the sharp-edge length that would lie within TOL quad edges of a quad edge if every quad edge along
# the sharp curves had both ends on the curve and a given length (RATIO times the mean quad edge L).
# An estimate from the input alone, to set against benchmarks/feature_alignment's measured share:
#   python3 benchmarks/chord_bound.py MESH L [--angle 30] [--tolerance 0.05] [--ratios 1,1.3,1.6]
# L is the mean quad-edge length of the quad mesh (feature_alignment's last column). Sharp edges:
# interior edges whose face normals differ by more than --angle degrees (as feature_alignment).
# At each vertex where exactly two sharp edges meet, the curve's curvature is its turning angle
# between the points about L/2 along the curve on either side, over the arclength between them;
# elsewhere (corners, ends) it counts as straight. On an edge the radius R is 1 / the mean of its
# ends' curvatures; a chord of length l on a circle of radius R leaves the arc points with
# R (cos(phi) - cos(alpha)) > TOL * L off (alpha = asin(l / 2R)), the middle of the arc. The share
# is the length-weighted mean over the sharp edges of the share of the arc within TOL * L, with
# chords placed anywhere along the curve. Reads OBJ (v/f) and OFF; prints one line per ratio.
import argparse
import math
import sys

from off_to_obj import read_off  # the same directory


def load(path):
    if path.endswith(".off"):
        return read_off(path)
    points, faces = [], []
    try:
        text = open(path).read()
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    for line in text.splitlines():
        p = line.split()
        if p and p[0] == "v":
            points.append(tuple(float(x) for x in p[1:4]))
        elif p and p[0] == "f":
            faces.append([int(x.split("/")[0]) - 1 for x in p[1:]])
    return points, faces


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def main():
    ap = argparse.ArgumentParser(prog="chord_bound.py")
    ap.add_argument("mesh")
    ap.add_argument("quad_edge", type=float, help="mean quad-edge length L")
    ap.add_argument("--angle", type=float, default=30.0)
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--ratios", default="1,1.3,1.6")
    args = ap.parse_args()
    L = args.quad_edge
    if not L > 0:
        sys.exit("chord_bound.py: the quad edge length must be positive")
    points, faces = load(args.mesh)
    normals = []
    for f in faces:
        a, b, c = (points[i] for i in f[:3])
        u, v = sub(b, a), sub(c, a)
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        length = norm(n) or 1.0
        normals.append(tuple(x / length for x in n))
    edge_faces = {}
    for fi, f in enumerate(faces):
        for a, b in zip(f, f[1:] + f[:1]):
            edge_faces.setdefault((min(a, b), max(a, b)), []).append(fi)
    cos_sharp = math.cos(math.radians(args.angle))
    sharp = [e for e, fs in edge_faces.items()
             if len(fs) == 2 and dot(normals[fs[0]], normals[fs[1]]) < cos_sharp]
    if not sharp:
        print(f"{args.mesh}: no sharp edges over {args.angle:g} degrees")
        return
    at = {}
    for e in sharp:
        for v in e:
            at.setdefault(v, []).append(e)

    def edge_length(e):
        return norm(sub(points[e[0]], points[e[1]]))

    def curvature(v):
        if len(at[v]) != 2:
            return 0.0
        ends = []
        for e in at[v]:  # walk about L/2 along the curve from v through e
            u, walked = v, 0.0
            for _ in range(len(sharp)):
                w = e[0] if e[1] == u else e[1]
                walked += edge_length(e)
                u = w
                if walked >= 0.5 * L or len(at[u]) != 2 or u == v:
                    break
                e = at[u][0] if at[u][1] == e else at[u][1]
            ends.append((u, walked))
        (a, la), (b, lb) = ends
        d1, d2 = sub(points[v], points[a]), sub(points[b], points[v])
        if norm(d1) == 0.0 or norm(d2) == 0.0:
            return 0.0
        turn = math.acos(max(-1.0, min(1.0, dot(d1, d2) / (norm(d1) * norm(d2)))))
        return turn / (0.5 * (la + lb))

    kappa = {v: curvature(v) for v in at}

    def within(radius, chord):
        if math.isinf(radius):
            return 1.0
        if chord >= 2.0 * radius:
            chord = 2.0 * radius
        alpha = math.asin(chord / (2.0 * radius))
        c = math.cos(alpha) + args.tolerance * L / radius
        return 1.0 if c >= 1.0 else (alpha - math.acos(c)) / alpha

    total = sum(edge_length(e) for e in sharp)
    for ratio in (float(r) for r in args.ratios.split(",")):
        share = 0.0
        for e in sharp:
            k = 0.5 * (kappa[e[0]] + kappa[e[1]])
            share += edge_length(e) * within(1.0 / k if k > 1e-12 else math.inf, ratio * L)
        print(f"chords of {ratio:g} L on the curve: {100.0 * share / total:.1f}% of the sharp length "
              f"within {args.tolerance:g} L (L = {L:g}, {len(sharp)} sharp edges)")


if __name__ == "__main__":
    main()
