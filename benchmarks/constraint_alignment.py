#!/usr/bin/env python3
"""How closely a field follows its constraints' iso-line directions.

  benchmarks/constraint_alignment.py FIELD.rawfield CONSTRAINTS.txt

CONSTRAINTS.txt is an ipvf constraint file (`face_id ax ay az [bx by bz]`, iso-line directions
in world coordinates; the constraints.txt an ipvf run writes). The field is ipvf's gradient
field (Directional .rawfield, N vectors per face), so a parameter's iso-lines follow a on a face
when that parameter's gradient is perpendicular to a. Per constrained face: the smallest
|90 deg - angle(a, v)| over the face's field vectors v, as lines. Prints the count, mean, p95
and max in degrees. Reads only the two files.
"""
import math
import sys


def read_rawfield(path):
    tokens = open(path).read().split()
    n, faces = int(tokens[0]), int(tokens[1])
    values = [float(t) for t in tokens[2:]]
    if len(values) != 3 * n * faces:
        sys.exit(f"{path}: {len(values)} numbers after the header, {3 * n * faces} expected")
    return [[values[3 * (f * n + k):3 * (f * n + k) + 3] for k in range(n)] for f in range(faces)]


def read_constraints(path):
    out = []
    for number, line in enumerate(open(path), 1):
        fields = line.split("#", 1)[0].split()
        if not fields:
            continue
        if len(fields) not in (4, 7):
            sys.exit(f"{path}:{number}: expected 'face_id ax ay az [bx by bz]'")
        out.append((int(fields[0]), [float(x) for x in fields[1:4]]))
    return out


def line_angle(a, b):
    dot = sum(x * y for x, y in zip(a, b))
    norms = math.sqrt(sum(x * x for x in a)) * math.sqrt(sum(x * x for x in b))
    return math.degrees(math.acos(min(1.0, abs(dot) / norms))) if norms > 0 else 90.0


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    field = read_rawfield(sys.argv[1])
    deviations = sorted(min(abs(90.0 - line_angle(a, v)) for v in field[f])
                        for f, a in read_constraints(sys.argv[2]))
    if not deviations:
        sys.exit(f"{sys.argv[2]}: no constraints")
    p95 = deviations[math.ceil(0.95 * len(deviations)) - 1]
    print(f"{len(deviations)} constrained faces: iso-line deviation from the constraint mean "
          f"{sum(deviations) / len(deviations):.2f} deg, p95 {p95:.2f}, max {deviations[-1]:.2f}")


if __name__ == "__main__":
    main()
