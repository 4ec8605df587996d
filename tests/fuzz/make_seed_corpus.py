#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz targets (tests/fuzz/corpus/<target>/seed_*): small valid
inputs for the fixed 32-face mesh of fuzz_targets.cc, plus the defective meshes of
tests/data/bad. Run from anywhere; overwrites the seed_* files only (crash-* regressions stay)."""
import os

here = os.path.dirname(os.path.abspath(__file__))
n = 4
pts = [(float(i), float(j), 0.05 * (i * i - j)) for j in range(n + 1) for i in range(n + 1)]
faces = []
for j in range(n):
    for i in range(n):
        a = j * (n + 1) + i
        b, c = a + 1, a + n + 1
        d = c + 1
        faces += [(a, b, d), (a, d, c)]


def sub(p, q):
    return tuple(x - y for x, y in zip(p, q))


def frame(f):
    a, b, c = (pts[v] for v in faces[f])
    return sub(b, a), sub(c, a)


def fmt(v):
    return " ".join("%.6f" % x for x in v)


def write(target, name, data):
    d = os.path.join(here, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "seed_" + name), "wb") as out:
        out.write(data if isinstance(data, bytes) else data.encode())


# constraints: face ax ay az [bx by bz]
write("constraints", "full", "".join("%d %s %s\n" % (f, fmt(frame(f)[0]), fmt(frame(f)[1])) for f in range(0, 32, 5)))
write("constraints", "partial", "# partial\n" + "".join("%d %s\n" % (f, fmt(frame(f)[0])) for f in (1, 2, 30)))
write("constraints", "bad", "0 1 0 0 0 1 0\n0 1 0 0 0 1 0\n40 1 0 0\n3 nan 0 0\n")
# rawfield: N #F, then N vectors per face
lines = ["4 32"]
for f in range(32):
    u, v = frame(f)
    neg = lambda w: tuple(-x for x in w)
    lines.append(" ".join(fmt(w) for w in (u, v, neg(u), neg(v))))
write("rawfield", "valid", "\n".join(lines) + "\n")
write("rawfield", "two_vectors", "2 32\n" + "".join("%s %s\n" % (fmt(frame(f)[0]), fmt(frame(f)[1])) for f in range(32)))
write("rawfield", "truncated", "4 32\n1 0 0 0 1 0\n")
# ffield: comment, optional target_frame, face count, header, k1 k2 d1 d2 per face
body = "".join("0.1 -0.2 %s %s\n" % (fmt(frame(f)[0]), fmt(frame(f)[1])) for f in range(32))
write("ffield", "valid", "# frame field\ntarget_frame\n32\nk1 k2 k1v_1 k1v_2 k1v_3 k2v_1 k2v_2 k2v_3\n" + body)
write("ffield", "no_target_frame", "# frame field\n32\nk1 k2 k1v_1 k1v_2 k1v_3 k2v_1 k2v_2 k2v_3\n" + body)
# dmat: "cols rows" then column-major values (ascii); a 7-column constraint table
rows = [(f,) + frame(f)[0] + frame(f)[1] for f in (0, 7, 19)]
cols = list(zip(*rows))
write("dmat", "table", "7 3\n" + "".join("%.6f\n" % x for col in cols for x in col))
write("dmat", "vector", "1 4\n1\n2\n3\n4\n")
# mesh: first byte 0 = OBJ, 1 = OFF, 2 = PLY
obj = "".join("v %s\n" % fmt(p) for p in pts) + "".join("f %d %d %d\n" % tuple(v + 1 for v in t) for t in faces)
write("mesh", "grid_obj", b"\x00" + obj.encode())
off = "OFF\n%d %d 0\n" % (len(pts), len(faces)) + "".join("%s\n" % fmt(p) for p in pts) + \
      "".join("3 %d %d %d\n" % t for t in faces)
write("mesh", "grid_off", b"\x01" + off.encode())
def ply_header(fmt_name):
    return ("ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nelement face %d\nproperty list uchar int vertex_indices\n"
            "property list uchar float texcoord\nend_header\n" % (fmt_name, len(pts), len(faces)))


ply = ply_header("ascii") + "".join("%s\n" % fmt(p) for p in pts) + \
      "".join("3 %d %d %d 6 0 0 1 0 1 1\n" % t for t in faces)
write("mesh", "grid_ply", b"\x02" + ply.encode())
import struct
binary = ply_header("binary_little_endian").encode() + b"".join(struct.pack("<3f", *p) for p in pts) + \
         b"".join(struct.pack("<B3iB6f", 3, *t, 6, 0, 0, 1, 0, 1, 1) for t in faces)
write("mesh", "grid_binary_ply", b"\x02" + binary)
bad = os.path.join(here, "..", "data", "bad")
first_byte = {".obj": b"\x00", ".off": b"\x01", ".ply": b"\x02"}
for name in sorted(os.listdir(bad)):
    if name[-4:] in first_byte:
        data = open(os.path.join(bad, name), "rb").read()
        write("mesh", "bad_" + name.replace(".", "_"), first_byte[name[-4:]] + data)
# result (ipvf_render's readers): first byte 0 = param.obj, 1 = singularities.sings, 2 = seams.txt,
# 3 = quads.obj
param = "".join("v %s\n" % fmt(p) for p in pts) + "".join("vt %.6f %.6f\n" % p[:2] for p in pts) + \
        "".join("f %d/%d %d/%d %d/%d\n" % (t[0] + 1, t[0] + 1, t[1] + 1, t[1] + 1, t[2] + 1, t[2] + 1) for t in faces)
write("result", "param_obj", b"\x00" + param.encode())
write("result", "sings", b"\x01" + b"4 2\n6 1\n12 -1\n")
write("result", "seams", b"\x02" + b"0 1\n1 2\n6 7\n")
write("result", "quads", b"\x03" + b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n")
# strokes (on the fixed 4 x 4 fuzz grid): 3-D points, face id + barycentric, and bad lines
write("strokes", "points", '# a polyline of 3-D points on the fixed 4 x 4 fuzz grid\np 0.300000 0.400000 -0.015500\np 1.700000 1.200000 0.084500\np 2.600000 2.900000 0.193000\np 3.800000 3.500000 0.547000\nstroke\np 0.200000 3.700000 -0.173000\np 3.900000 0.300000 0.755500\n')
write("strokes", "barycentric", '# two crossing strokes, face id + barycentric (u, v of vertices 1 and 2)\nb 0 0.2 0.3\nb 9 0.25 0.25\nb 22 0.3 0.3\nb 31 0.1 0.6\n\nstroke\nb 6 0.3 0.3\np 2.2 1.9 0.147000\nb 25 0.5 0.25\n')
write("strokes", "bad", 'p 1 2\nb 40 0.1 0.1\nb 3 0.9 0.9\np nan 0 0\nstroke extra\nq 1 2 3\nstroke\np 1 1 0\n')
