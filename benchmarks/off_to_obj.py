# Writes an OFF triangle mesh as OBJ (v and f lines only), for Blender, which reads no OFF:
#   python3 benchmarks/off_to_obj.py IN.off OUT.obj
# Used by quads_vs_peers.sh and feature_quads.sh. Exit 1 with one line naming the file when it
# is not an OFF file or has fewer lines than its header announces.
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: off_to_obj.py IN.off OUT.obj")
    source, target = sys.argv[1:]
    try:
        lines = [l.split("#", 1)[0].split() for l in open(source)]
    except OSError as e:
        sys.exit(f"{source}: {e.strerror}")
    lines = [l for l in lines if l]
    if not lines or not lines[0][0].endswith("OFF"):
        sys.exit(f"{source}: not an OFF file")
    head = lines[0]
    counts, rest = (head[1:4], lines[1:]) if len(head) > 1 else (lines[1][:3], lines[2:])
    nv, nf = int(counts[0]), int(counts[1])
    if len(rest) < nv + nf:
        sys.exit(f"{source}: {nv} vertices and {nf} faces announced, {len(rest)} lines follow")
    with open(target, "w") as f:
        for l in rest[:nv]:
            f.write("v " + " ".join(l[:3]) + "\n")
        for l in rest[nv:nv + nf]:
            f.write("f " + " ".join(str(int(i) + 1) for i in l[1:1 + int(l[0])]) + "\n")


if __name__ == "__main__":
    main()
