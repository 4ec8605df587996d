#!/usr/bin/env bash
# MeshLab as a real client of param.ply and quads.ply (codebase issue, item 7): Debian's
# MeshLab 2020.09 loads each file headless (meshlabserver under xvfb-run) and writes it back as
# binary PLY; we then compare what it kept (vertices, faces, per-corner texture coordinates)
# with the file ipvf wrote, and read MeshLab's binary file back with ipvf's own PLY reader.
#   apt-get install -y meshlab xvfb xauth   # not in tools/install_deps.sh: only this check needs them
#   benchmarks/meshlab_reads_ply.sh [RESULT_DIR]   (default: a fresh run on the bundled sample)
set -euo pipefail
cd "$(dirname "$0")/.."
command -v meshlabserver >/dev/null && command -v xvfb-run >/dev/null ||
  { echo "meshlab_reads_ply: needs meshlabserver and xvfb-run (apt-get install -y meshlab xvfb xauth)" >&2; exit 1; }
ipvf=${IPVF:-build/ipvf}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
dir=${1:-}
if [ -z "$dir" ]; then
  dir=$work/run
  "$ipvf" --mesh=data/inspired_mesh.obj --constraints=data/inspired_mesh.constraints \
    --flagfile=configs/paper.flags --quad_size=3 --output_dir="$dir" --quiet >/dev/null
fi
for name in param quads; do
  [ -f "$dir/$name.ply" ] || continue
  xvfb-run -a meshlabserver -i "$dir/$name.ply" -o "$work/$name.meshlab.ply" -m wt >"$work/$name.log" 2>&1 ||
    { echo "$name.ply: meshlabserver failed:"; tail -3 "$work/$name.log"; exit 1; }
  grep -E "loaded has" "$work/$name.log" | sed "s#^#$name.ply: MeshLab: #"
  python3 - "$dir/$name.ply" "$work/$name.meshlab.ply" "$name" <<'PY'
import struct, sys

def read_ply(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    fmt = next(l.split()[1] for l in header if l.startswith("format"))
    elements, cur = [], None
    for l in header:
        t = l.split()
        if t[0] == "element":
            cur = [t[1], int(t[2]), []]; elements.append(cur)
        elif t[0] == "property":
            cur[2].append(t[1:])
    sizes = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I",
             "float": "f", "double": "d", "int8": "b", "uint8": "B", "int32": "i", "float32": "f"}
    body, pos = data[end:], 0
    tokens = body.split() if fmt == "ascii" else None
    def value(ty):
        nonlocal pos
        if tokens is not None:
            pos += 1
            return float(tokens[pos - 1])
        c = sizes[ty]; n = struct.calcsize(c)
        v = struct.unpack_from("<" + c, body, pos)[0]; pos += n
        return v
    out = {}
    for name, count, props in elements:
        items = []
        for _ in range(count):
            item = {}
            for p in props:
                if p[0] == "list":
                    n = int(value(p[1])); item[p[3]] = [value(p[2]) for _ in range(n)]
                else:
                    item[p[1]] = value(p[0])
            items.append(item)
        out[name] = items
    return out

ours, theirs, name = read_ply(sys.argv[1]), read_ply(sys.argv[2]), sys.argv[3]
v0, v1 = ours["vertex"], theirs["vertex"]
f0, f1 = ours["face"], theirs["face"]
assert len(v0) == len(v1), "vertex counts differ: %d written, %d kept" % (len(v0), len(v1))
dv = max(abs(a[k] - b[k]) for a, b in zip(v0, v1) for k in "xyz")
line = f"{name}.ply: MeshLab kept {len(v1)} vertices (max |dx| {dv:.1e}, float), "
if len(f0) == len(f1):
    same = all(a["vertex_indices"] == b["vertex_indices"] for a, b in zip(f0, f1))
    line += f"{len(f1)} faces ({'same' if same else 'DIFFERENT'} corners)"
else:
    # MeshLab 2020.09 holds triangles: a polygon of n corners becomes n - 2 triangles on its corners.
    triangles = sum(len(f["vertex_indices"]) - 2 for f in f0)
    used1 = set(v for f in f1 for v in f["vertex_indices"])
    same = triangles == len(f1) and used1 == set(v for f in f0 for v in f["vertex_indices"])
    line += (f"{len(f0)} polygons as {len(f1)} triangles (expected {triangles}; "
             f"{'same' if same else 'DIFFERENT'} vertices used)")
if "texcoord" in f0[0] and len(f0) == len(f1):
    dt = max(abs(x - y) for a, b in zip(f0, f1) for x, y in zip(a["texcoord"], b["texcoord"]))
    line += f", per-corner texcoords max |d| {dt:.1e}"
print(line)
if not same: sys.exit(1)
PY
  "$ipvf" --mesh="$work/$name.meshlab.ply" --output_dir="$work/$name.back" --max_iterations=0 --quiet >"$work/$name.back.log" 2>&1 || true
  python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(sys.argv[2] + '.ply: MeshLab binary file read back by ipvf: %d faces' % r['mesh']['faces'])" \
    "$work/$name.back/report.json" "$name" 2>/dev/null || { echo "$name.ply: ipvf could not read MeshLab's file:"; head -2 "$work/$name.back.log"; }
done
