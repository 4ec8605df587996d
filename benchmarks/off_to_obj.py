# Writes an OFF triangle mesh as OBJ (v and f lines only), for Blender, which reads no OFF:
#   python3 benchmarks/off_to_obj.py IN.off OUT.obj
# Used by quads_vs_peers.sh and feature_quads.sh; read_off is chord_bound.py's OFF reader too.
# Exit 1 with one line naming the file when it is not an OFF file or has fewer lines than its
# header announces.
import sys


def read_off_rows(source):
    """The vertex rows (x y z tokens, as written) and face rows (n i j k ...) of an OFF file."""
    try:
        lines = [l.split("#", 1)[0].split() for l in open(source)]
    except OSError as e:
        sys.exit(f"{source}: {e.strerror}")
    lines = [l for l in lines if l]
    if not lines or not lines[0][0].endswith("OFF"):
        sys.exit(f"{source}: not an OFF file")
    head = lines[0]
    counts, rest = (head[1:4], lines[1:]) if len(head) > 1 else (lines[1][:3], lines[2:])
    try:
        nv, nf = int(counts[0]), int(counts[1])
    except (IndexError, ValueError):
        sys.exit(f"{source}: the OFF header has no vertex and face counts")
    if len(rest) < nv + nf:
        sys.exit(f"{source}: {nv} vertices and {nf} faces announced, {len(rest)} lines follow")
    return rest[:nv], rest[nv:nv + nf]


def read_off(source):
    """(points, faces) of an OFF file: points as float triples, faces as 0-based index lists."""
    vertices, faces = read_off_rows(source)
    return ([tuple(float(x) for x in l[:3]) for l in vertices],
            [[int(i) for i in l[1:1 + int(l[0])]] for l in faces])


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: off_to_obj.py IN.off OUT.obj")
    vertices, faces = read_off_rows(sys.argv[1])
    with open(sys.argv[2], "w") as f:
        for l in vertices:
            f.write("v " + " ".join(l[:3]) + "\n")
        for l in faces:
            f.write("f " + " ".join(str(int(i) + 1) for i in l[1:1 + int(l[0])]) + "\n")

if __name__ == "__main__":
    main()
