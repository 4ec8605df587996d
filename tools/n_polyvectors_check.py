#!/usr/bin/python3
"""Numerical checks for docs/n_polyvectors.md (integrable 6-PolyVector fields).

Every claim in the note that is not a one-line identity is checked here. Sections:
  A  representation (coefficients, the constraint 4 C2 = C4^2, orientation, relabelings)
  B  PolyCurl for n = 6 (residuals vanish iff the projections agree as sets)
  C  order preservation: the 6-set PolyQuotient, Lemma 6, on hand-made matchings
  D  weights (sensitivity of the curl coefficients for a unit regular set)
  E  lattice, seams, rounding over the Eisenstein integers
  F  singularities on closed meshes (smoothest 6-RoSy, Poincare-Hopf)
Run: python3 tools/n_polyvectors_check.py   (needs numpy: apt-get install python3-numpy; ~10 s)
"""
import numpy as np

rng = np.random.default_rng(20150706)
W = np.exp(1j * np.pi / 3)  # omega, the rotation by 60 degrees
S3 = np.sqrt(3.0)


# ---------------------------------------------------------------------------------------
# Basic objects. A face carries alpha, beta (complex, local frame); gamma = -alpha - beta.
# ---------------------------------------------------------------------------------------
def triple(a, b):
    return np.array([a, b, -a - b])


def cyclic(a, b):
    """The 6-set in counter-clockwise order (alpha, -gamma, beta, -alpha, gamma, -beta)."""
    g = -a - b
    return np.array([a, -g, b, -a, g, -b])


def orientation(a, b):
    return (b * np.conj(a)).imag  # Im(beta conj(alpha)), Eq. 15


def coefficients(a, b):
    g = -a - b
    c4 = -(a * a + b * b + g * g)
    c2 = a * a * b * b + b * b * g * g + g * g * a * a
    c0 = -(a * b * g) ** 2
    return c4, c2, c0


def random_face():
    """Random alpha, beta with positive orientation, mean length of alpha, beta, gamma = 1."""
    while True:
        a, b = rng.normal(size=2) + 1j * rng.normal(size=2)
        if orientation(a, b) < 0:
            a, b = b, a
        t = triple(a, b)
        s = np.mean(np.abs(t))
        a, b = a / s, b / s
        if orientation(a, b) > 0.05:
            return a, b


def unit(z):
    return z / abs(z)


def projections(a, b, e):
    """x = <v, e> = Re(v conj(e)) for v = alpha, beta, gamma (Eq. 8, paper_notes item 2)."""
    return (triple(a, b) * np.conj(e)).real


def curl_coefficients(x):
    X = x * x
    return np.array([-X.sum(), X[0] * X[1] + X[1] * X[2] + X[2] * X[0], -X.prod()])  # c4, c2, c0


def vandermonde(x):
    return (x[0] - x[1]) * (x[1] - x[2]) * (x[2] - x[0])


def e3(x):
    return x[0] * x[1] * x[2]


def quotient_residual(xf, xg):
    """Division-free 6-set PolyQuotient: Delta_f e3_g - Delta_g e3_f."""
    return vandermonde(xf) * e3(xg) - vandermonde(xg) * e3(xf)


def consecutive_quotients(x):
    """q(V[j], V[j+1]) = <V[j],e>/<V[j+1],e> for j = 0, 1, 2 of the cyclic order."""
    P = np.array([x[0], -x[2], x[1], -x[0], x[2], -x[1]])
    return np.array([P[0] / P[1], P[1] / P[2], P[2] / P[3]])


def hdr(s):
    print("\n" + s)
    print("-" * len(s))


# =======================================================================================
hdr("A. Representation")
N = 2000
err_poly = err_c2 = err_odd = err_roots = err_orient = err_area = err_det = 0.0
err_relabel = 0.0
min_heron = np.inf
for _ in range(N):
    a, b = random_face()
    t = triple(a, b)
    P = np.poly(np.concatenate([t, -t]))  # z^6 + p1 z^5 + ... + p6
    c4, c2, c0 = coefficients(a, b)
    err_odd = max(err_odd, np.max(np.abs(P[[1, 3, 5]])))
    err_poly = max(err_poly, abs(P[2] - c4), abs(P[4] - c2), abs(P[6] - c0))
    err_c2 = max(err_c2, abs(4 * c2 - c4 * c4))
    # closed forms in alpha, beta: C4 = -2(a^2+ab+b^2), C2 = (a^2+ab+b^2)^2, C0 = -a^2 b^2 (a+b)^2
    q = a * a + a * b + b * b
    err_poly = max(err_poly, abs(c4 + 2 * q), abs(c2 - q * q), abs(c0 + (a * b * (a + b)) ** 2))
    # roots from (C4, C0): t^3 + (C4/2) t - e3 = 0, e3 = sqrt(-C0) (either sign)
    r = np.roots([1, 0, c4 / 2, -np.sqrt(-c0 + 0j)])
    got = np.sort_complex(np.concatenate([r, -r]))
    want = np.sort_complex(np.concatenate([t, -t]))
    err_roots = max(err_roots, np.max(np.abs(got - want)), abs(np.sum(r)))
    # orientation: consecutive cross products in the cyclic order all equal A
    V = cyclic(a, b)
    A = orientation(a, b)
    crosses = [(V[(j + 1) % 6] * np.conj(V[j])).imag for j in range(6)]
    err_orient = max(err_orient, max(abs(c - A) for c in crosses))
    turn = sum(np.angle(V[(j + 1) % 6] / V[j]) for j in range(6))
    err_orient = max(err_orient, abs(turn - 2 * np.pi))
    # (sum |v|^2)^2 - |C4|^2 = 12 A^2
    s2 = np.sum(np.abs(t) ** 2)
    err_area = max(err_area, abs(s2 * s2 - abs(c4) ** 2 - 12 * A * A))
    # relabelings by the 6 rotations leave C's, A unchanged
    for k in range(6):
        a2, b2 = V[k], V[(k + 2) % 6]
        cc = coefficients(a2, b2)
        err_relabel = max(err_relabel, abs(cc[0] - c4), abs(cc[1] - c2), abs(cc[2] - c0),
                          abs(orientation(a2, b2) - A))
    # A = (2/sqrt3) det J for the map whose coordinate gradients are alpha, beta, gamma
    J = rng.normal(size=(2, 2))
    grads0 = (2 / S3) * np.array([1j, 1j * W ** 2, 1j * W ** 4])  # planar grad u, v, w
    g = [complex(*(J.T @ np.array([z.real, z.imag]))) for z in grads0]
    err_det = max(err_det, abs(orientation(g[0], g[1]) - (2 / S3) * np.linalg.det(J)),
                  abs(sum(g)))
    # a general triple (no signed sum zero) violates 4 C2 = C4^2
    u = rng.normal(size=3) + 1j * rng.normal(size=3)
    C4g = -np.sum(u * u)
    C2g = u[0] ** 2 * u[1] ** 2 + u[1] ** 2 * u[2] ** 2 + u[2] ** 2 * u[0] ** 2
    heron = -(u.sum()) * (-u[0] + u[1] + u[2]) * (u[0] - u[1] + u[2]) * (u[0] + u[1] - u[2])
    err_poly = max(err_poly, abs((C4g ** 2 - 4 * C2g) - heron))
    min_heron = min(min_heron, abs(C4g ** 2 - 4 * C2g))
reg = coefficients(1.0 + 0j, W ** 2)
print(f"{N} random fields (mean length 1):")
print(f"  odd coefficients of (z^2-a^2)(z^2-b^2)(z^2-g^2)      max |.| = {err_odd:.1e}")
print(f"  C4, C2, C0 closed forms vs np.poly; Heron factorization max err = {err_poly:.1e}")
print(f"  4 C2 - C4^2 for alpha+beta+gamma = 0                  max |.| = {err_c2:.1e}")
print(f"  4 C2 - C4^2 for random triples (no sum zero)          min |.| = {min_heron:.1e}")
print(f"  roots of t^3 + (C4/2) t - sqrt(-C0) = the 6-set      max err = {err_roots:.1e}")
print(f"  consecutive crosses = A, total turning = 2 pi         max err = {err_orient:.1e}")
print(f"  (sum|v|^2)^2 - |C4|^2 - 12 A^2                        max |.| = {err_area:.1e}")
print(f"  C's and A under the 6 rotations of the labels         max err = {err_relabel:.1e}")
print(f"  A - (2/sqrt3) det J, gradients sum                    max err = {err_det:.1e}")
print(f"  regular triple (1, w^2, w^4): C4 = {abs(reg[0]):.1e}, C2 = {abs(reg[1]):.1e},"
      f" C0 = {reg[2].real:+.3f}")
a, b = random_face()
print(f"  reflected labels (alpha, gamma): A changes sign: {orientation(a, b):+.3f} ->"
      f" {orientation(a, -a - b):+.3f}")

# =======================================================================================
hdr("B. PolyCurl (n = 6)")


def rotation_targets(xf, k):
    """Projections (x_alpha_g, x_beta_g, x_gamma_g) when V_f[j] is matched to V_g[j+k]."""
    P = np.array([xf[0], -xf[2], xf[1], -xf[0], xf[2], -xf[1]])
    return np.array([P[(0 - k) % 6], P[(2 - k) % 6], P[(4 - k) % 6]])


def reflection_targets(xf, k):
    """Projections when V_f[j] is matched to V_g[k - j] (a reflection of the hexagon)."""
    P = np.array([xf[0], -xf[2], xf[1], -xf[0], xf[2], -xf[1]])
    return np.array([P[k % 6], P[(k - 2) % 6], P[(k - 4) % 6]])


def face_with_projections(xg, eg):
    """A valid face (orientation > 0, alpha+beta+gamma = 0) whose projections on eg are xg."""
    assert abs(xg.sum()) < 1e-12
    y = rng.normal(size=3)
    y -= y.mean()
    v = (xg + 1j * y) * eg
    if orientation(v[0], v[1]) < 0:
        v = (xg - 1j * y) * eg
    return v[0], v[1]


def random_edge_pair():
    """The shared edge as a unit complex number in f's and in g's own frame."""
    ef = unit(complex(*rng.normal(size=2)))
    eg = ef * np.exp(1j * rng.uniform(0, 2 * np.pi))  # g's frame: another rotation
    return ef, eg


err_c2_rel = 0.0
curl_matched = 0.0
curl_random = []
lin = []
for _ in range(N):
    af, bf = random_face()
    ef, eg = random_edge_pair()
    xf = projections(af, bf, ef)
    cf = curl_coefficients(xf)
    err_c2_rel = max(err_c2_rel, abs(cf[1] - cf[0] ** 2 / 4), abs(xf.sum()))
    # Eq. 9 for n = 6: prod over the 6 values of (r - x) == prod (r^2 - x^2)
    Pr = np.poly(np.concatenate([xf, -xf]))
    err_c2_rel = max(err_c2_rel, np.max(np.abs(Pr[[1, 3, 5]])),
                     np.max(np.abs(Pr[[2, 4, 6]] - cf)))
    for k in range(6):
        for targets in (rotation_targets, reflection_targets):
            ag, bg = face_with_projections(targets(xf, k), eg)
            cg = curl_coefficients(projections(ag, bg, eg))
            curl_matched = max(curl_matched, np.max(np.abs(cf - cg)))
            # flipped edge orientation: same residual
            cgf = curl_coefficients(projections(ag, bg, -eg))
            curl_matched = max(curl_matched, np.max(np.abs(cg - cgf)))
    ag, bg = random_face()
    cg = curl_coefficients(projections(ag, bg, eg))
    curl_random.append(max(abs(cf[0] - cg[0]), abs(cf[2] - cg[2])))
    # a curl of delta on alpha_g: residuals O(delta)
    ag, bg = face_with_projections(rotation_targets(xf, 1), eg)
    for d in (1e-3, 1e-6):
        cg = curl_coefficients(projections(ag + d * eg, bg, eg))
        lin.append((d, max(abs(cf[0] - cg[0]), abs(cf[2] - cg[2])) / d))
curl_random = np.array(curl_random)
lin = np.array(lin)
print(f"{N} random faces f, each face's edge in its own frame:")
print(f"  Eq. 9 (n=6) == prod (r^2 - x_i^2); c2 - c4^2/4; sum x   max |.| = {err_c2_rel:.1e}")
print(f"  g matched to f by any of the 12 hexagon symmetries, edge flipped too:"
      f" max |c_f - c_g| = {curl_matched:.1e}")
print(f"  g an unrelated random face: max(|dc4|,|dc0|) median {np.median(curl_random):.2f},"
      f" min {curl_random.min():.1e}")
for d in (1e-3, 1e-6):
    r = lin[lin[:, 0] == d, 1]
    print(f"  curl delta = {d:.0e} on alpha_g: max(|dc4|,|dc0|)/delta in [{r.min():.2f},"
          f" {r.max():.2f}]")
# signed permutations with mixed signs are not realizable (projections must sum to zero)
import itertools
xf = projections(*random_face(), 1.0 + 0j)
n_ok = n_all = 0
for perm in itertools.permutations(range(3)):
    for signs in itertools.product((1, -1), repeat=3):
        n_all += 1
        xg = np.array(signs) * xf[list(perm)]
        n_ok += abs(xg.sum()) < 1e-12
print(f"  of the {n_all} signed permutations of (x_a, x_b, x_g), {n_ok} keep sum = 0"
      f" (the 12 symmetries of the hexagon)")

# =======================================================================================
hdr("C. Order preservation: the 6-set PolyQuotient")
names_rot = ["rotation 0 deg", "rotation 60", "rotation 120", "rotation 180", "rotation 240",
             "rotation 300"]
names_ref = ["reflection j->-j: swap beta,gamma", "reflection j->1-j", "reflection j->2-j",
             "reflection j->3-j", "reflection j->4-j", "reflection j->5-j"]
rows = []
err_rho = err_plus = err_formula = 0.0
T = 2000
for kind, targets, names in (("rot", rotation_targets, names_rot),
                              ("ref", reflection_targets, names_ref)):
    for k in range(6):
        curl, R, ratio = [], [], []
        for _ in range(T):
            af, bf = random_face()
            ef, eg = random_edge_pair()
            xf = projections(af, bf, ef)
            ag, bg = face_with_projections(targets(xf, k), eg)
            xg = projections(ag, bg, eg)
            cf, cg = curl_coefficients(xf), curl_coefficients(xg)
            curl.append(max(abs(cf[0] - cg[0]), abs(cf[2] - cg[2])))
            r = quotient_residual(xf, xg)
            R.append(abs(r))
            ratio.append(abs(r) / (2 * abs(vandermonde(xf) * e3(xf))))
            # rho = Delta/e3 = sum (q_i - 1/q_i); the printed-sign analogue sum (q_i + 1/q_i) = 3
            q = consecutive_quotients(xf)
            rho = vandermonde(xf) / e3(xf)
            err_rho = max(err_rho, abs(np.sum(q - 1 / q) - rho) / max(1.0, abs(rho)))
            err_plus = max(err_plus, abs(np.sum(q + 1 / q) - 3) / max(1.0, np.max(np.abs(q))))
            err_formula = max(err_formula, abs(np.prod(q) + 1))
        R, ratio = np.array(R), np.array(ratio)
        rows.append((names[k], max(curl), np.median(R), R.min(), R.max(),
                     np.max(np.abs(ratio - 1)) if kind == "ref" else np.nan, np.mean(R < 1e-2)))
print(f"{T} random pairs (f random, g built with the matched projections and random normal")
print("components), fields of mean length 1, residual R = Delta_f e3_g - Delta_g e3_f:")
print()
print("| matching f -> g                   | max PolyCurl | median abs R | min abs R | max abs R | abs R < 0.01 |")
print("|-----------------------------------|--------------|--------------|-----------|-----------|--------------|")
for name, c, med, mn, mx, _, sh in rows:
    print(f"| {name:33s} | {c:12.1e} | {med:12.1e} | {mn:9.1e} | {mx:9.1e} | {100 * sh:11.1f}% |")
print()
# the same construction for frames (paper, Eq. 21 with the sign of NOTES.md item 1)
fr = []
for _ in range(4 * T):
    while True:
        a, b = rng.normal(size=2) + 1j * rng.normal(size=2)
        if orientation(a, b) < 0:
            a, b = b, a
        sc = np.mean(np.abs([a, b]))
        a, b = a / sc, b / sc
        if orientation(a, b) > 0.05:
            break
    ef, eg = random_edge_pair()
    x, y = (a * np.conj(ef)).real, (b * np.conj(ef)).real
    k = rng.integers(4)
    P = [x, y, -x, -y]
    xg, yg = P[k % 4], P[(k - 1) % 4]  # reflection j -> k - j of (alpha, beta, -alpha, -beta)
    while True:
        yy = rng.normal(size=2)
        ag, bg = (xg + 1j * yy[0]) * eg, (yg + 1j * yy[1]) * eg
        if orientation(ag, bg) < 0:
            ag, bg = (xg - 1j * yy[0]) * eg, (yg - 1j * yy[1]) * eg
        if abs(orientation(ag, bg)) > 1e-3:
            break
    fr.append(abs((x * x - y * y) * xg * yg - (xg * xg - yg * yg) * x * y))
fr = np.array(fr)
print(f"  frames, same construction, the 4 reflections: median abs residual {np.median(fr):.1e},"
      f" abs < 0.01 in {100 * np.mean(fr < 1e-2):.1f}%")
refl_ratio = [r[5] for r in rows if not np.isnan(r[5])]
print(f"  reflections: max | abs R / (2 abs(Delta_f e3_f)) - 1 | = {np.max(refl_ratio):.1e}")
print(f"  sum_i (q_i - 1/q_i) - Delta/e3 (relative)   max = {err_rho:.1e}")
print(f"  sum_i (q_i + 1/q_i) - 3 (relative)           max = {err_plus:.1e}")
print(f"  q1 q2 q3 + 1                                  max = {err_formula:.1e}")
# the same check for f and g's labels relabelled (each face independently): R unchanged
err_lab = 0.0
n_sign_flip = 0
for _ in range(500):
    af, bf = random_face()
    ag, bg = random_face()
    ef, eg = random_edge_pair()
    r0 = quotient_residual(projections(af, bf, ef), projections(ag, bg, eg))
    Vf, Vg = cyclic(af, bf), cyclic(ag, bg)
    for k in range(6):
        for m in range(6):
            for sgn in (1, -1):  # the edge in both frames, either orientation
                r = quotient_residual(projections(Vf[k], Vf[(k + 2) % 6], sgn * ef),
                                      projections(Vg[m], Vg[(m + 2) % 6], sgn * eg))
                err_lab = max(err_lab, abs(abs(r) - abs(r0)))
                n_sign_flip += (r * r0 < 0)
print(f"  |R| under the 6 x 6 relabelings of f and g and a flipped edge: max change = {err_lab:.1e}"
      f" (R itself changes sign in {n_sign_flip} of {500 * 72} cases: odd relabelings)")

# near the mirror lines: a unit regular hexagon at angle theta to the edge
print()
print("Unit regular hexagon (alpha = e^{i theta}), its mirror image across the edge as g")
print("(labels beta, gamma swapped so that g is valid): the reflection j -> -j")
print()
print("| theta (deg) | rho_f = Delta/e3 | 3 sqrt3 tan(3 theta) | abs R (reflection) | (3 sqrt3/16) abs sin(6 theta) |")
print("|-------------|------------------|----------------------|------------------|-------------------------------|")
for th_deg in (0, 5, 10, 15, 20, 25, 30):
    th = np.radians(th_deg)
    af, bf = np.exp(1j * th), np.exp(1j * (th + 2 * np.pi / 3))
    xf = projections(af, bf, 1.0 + 0j)
    tf = triple(af, bf)
    ag, bg = np.conj(tf[0]), np.conj(tf[2])  # mirror across the edge, beta <-> gamma
    assert orientation(ag, bg) > 0
    xg = projections(ag, bg, 1.0 + 0j)
    rho = vandermonde(xf) / e3(xf) if abs(e3(xf)) > 1e-12 else np.inf
    pred = 3 * S3 * np.tan(3 * th) if abs(np.cos(3 * th)) > 1e-12 else np.inf
    print(f"| {th_deg:11d} | {rho:16.4f} | {pred:20.4f} | {abs(quotient_residual(xf, xg)):16.4f} |"
          f" {3 * S3 / 16 * abs(np.sin(6 * th)):29.4f} |")
# degenerate cases e3_f = 0 and Delta_f = 0: every reflection matching coincides with a rotation
def reflections_are_rotations(xf):
    return all(any(np.allclose(reflection_targets(xf, k), rotation_targets(xf, m)) for m in range(6))
               for k in range(6))


ok = reflections_are_rotations(np.array([0.0, 0.7, -0.7]))
print(f"\n  e3_f = 0 (x_f = (0, 0.7, -0.7)): each reflection's projections equal a rotation's: {ok}")
ok = reflections_are_rotations(np.array([0.4, 0.4, -0.8]))
print(f"  Delta_f = 0 (x_f = (0.4, 0.4, -0.8)): the same: {ok}")

# =======================================================================================
hdr("D. Weights: first-order sensitivity of the curl coefficients, unit sets")
th = np.linspace(0, np.pi, 3601)
# frames: unit cross alpha = e^{i th}, beta = i alpha; x = cos th, y = -sin th
x, y = np.cos(th), -np.sin(th)
g2 = 2 * np.sqrt(x * x + y * y)                    # |grad c2| = |(-2x, -2y)|
g0 = 2 * np.sqrt((x * y * y) ** 2 + (y * x * x) ** 2)  # |grad (x^2 y^2)|
print(f"frames, unit cross: max |grad c0|/|grad c2| = {np.max(g0 / g2):.4f};"
      f" times sqrt(w_p) = sqrt(10): {np.max(g0 / g2) * np.sqrt(10):.3f}")
# hexagon: projections on the plane x1+x2+x3 = 0; gradients projected on that plane
xs = np.stack([np.cos(th), np.cos(th + 2 * np.pi / 3), np.cos(th + 4 * np.pi / 3)])
X = xs * xs
n = np.ones(3) / S3
grad4 = -2 * xs
grad0 = -2 * np.stack([xs[0] * X[1] * X[2], xs[1] * X[0] * X[2], xs[2] * X[0] * X[1]])
grad0 -= n[:, None] * (n @ grad0)[None, :]
grad4 -= n[:, None] * (n @ grad4)[None, :]
r = np.linalg.norm(grad0, axis=0) / np.linalg.norm(grad4, axis=0)
print(f"hexagon, unit regular: |c4| = {np.max(X.sum(0)):.4f} (all theta), max |c0| ="
      f" {np.max(X.prod(0)):.4f}, max |grad c0|/|grad c4| = {r.max():.4f};"
      f" times w_p = 10: {10 * r.max():.3f}")
Rref = 2 * np.abs(vandermonde(xs) * e3(xs))
xq, yq = np.cos(th), -np.sin(th)
Rq = 2 * np.abs((xq * xq - yq * yq) * xq * yq)
print(f"reflection residual at unit scale: hexagon max 2|Delta e3| = {Rref.max():.4f},"
      f" frames max 2|(x^2-y^2)xy| = {Rq.max():.4f}")

# Jacobian of the curl coefficients (c4, c0) with respect to the projections, on the plane
# x1 + x2 + x3 = 0: its determinant is a constant times Delta e3 (frames: 4 xy (x^2 - y^2))
b1, b2 = np.array([1, -1, 0]) / np.sqrt(2), np.array([1, 1, -2]) / np.sqrt(6)
ratios = []
for _ in range(1000):
    s_, t_ = rng.normal(size=2)
    h = 1e-6

    def cc(s_, t_):
        c = curl_coefficients(s_ * b1 + t_ * b2)
        return np.array([c[0], c[2]])

    Jc = np.stack([(cc(s_ + h, t_) - cc(s_ - h, t_)) / (2 * h),
                   (cc(s_, t_ + h) - cc(s_, t_ - h)) / (2 * h)], 1)
    xx = s_ * b1 + t_ * b2
    ratios.append(np.linalg.det(Jc) / (vandermonde(xx) * e3(xx)))
ratios = np.array(ratios)
print(f"det d(c4, c0)/d(x on the plane) / (Delta e3): {np.median(ratios):.6f}, spread"
      f" {np.ptp(ratios):.1e} (a constant: PolyCurl is first-order blind where Delta e3 = 0)")

# =======================================================================================
hdr("E. Lattice, seams, rounding")
M = np.array([[0, -1], [1, 1]])  # multiplication by omega on lattice coordinates


def heights(p):
    """(u, v, w): (2/sqrt3) Im(p), (2/sqrt3) Im(p w^4), (2/sqrt3) Im(p w^2)."""
    return (2 / S3) * np.array([p.imag, (p * W ** 4).imag, (p * W ** 2).imag])


ab = rng.integers(-50, 51, size=(1000, 2))
pts = ab[:, 0] + ab[:, 1] * W
H = np.array([heights(p) for p in pts])
print(f"u, v, w on 1000 lattice points a + b w: max distance to an integer ="
      f" {np.max(np.abs(H - np.round(H))):.1e}, max |u+v+w| = {np.max(np.abs(H.sum(1))):.1e}")
print(f"  (u, v, w) == (b, -a-b, a): {np.allclose(H, np.stack([ab[:, 1], -ab[:, 0] - ab[:, 1], ab[:, 0]], 1))}")
gr = [complex(*np.linalg.lstsq(np.array([[1, 0], [0, 1]]), np.array(
    [(heights(1.0 + 0j) - heights(0j))[k], (heights(1j) - heights(0j))[k]]), rcond=None)[0])
      for k in range(3)]
print(f"  planar gradients of u, v, w at {[round(np.degrees(np.angle(g)) % 360) for g in gr]} deg,"
      f" |grad| = {abs(gr[0]):.4f} (2/sqrt3 = {2 / S3:.4f}), Im(grad v conj(grad u)) ="
      f" {orientation(gr[0], gr[1]):+.4f}")
# rotating the map by omega: (u, v, w) -> (-v, -w, -u), i.e. one step back in the cyclic order
p = complex(*rng.normal(size=2))
print(f"  heights(w p) == (-v, -w, -u)(p): {np.allclose(heights(W * p), -heights(p)[[1, 2, 0]])}")
ok = True
for k in range(6):
    Jf = rng.normal(size=(2, 2))
    if np.linalg.det(Jf) < 0:
        Jf[0] *= -1
    grads0 = (2 / S3) * np.array([1j, 1j * W ** 2, 1j * W ** 4])  # grad u, grad v, grad w (planar)

    def grads_of(J):
        return [complex(*(J.T @ np.array([z.real, z.imag]))) for z in grads0]

    Rk = np.array([[np.cos(k * np.pi / 3), -np.sin(k * np.pi / 3)],
                   [np.sin(k * np.pi / 3), np.cos(k * np.pi / 3)]])
    af, bf, _ = grads_of(Jf)
    ag, bg, _ = grads_of(Rk @ Jf)
    Vf = cyclic(af, bf)
    ok &= np.allclose([ag, bg], [Vf[(0 - k) % 6], Vf[(2 - k) % 6]])
print(f"  psi_g = r^k psi_f + t gives (alpha_g, beta_g) = (V_f[-k], V_f[2-k]) for k = 0..5: {ok}")
Mk = [np.linalg.matrix_power(M, k) for k in range(7)]
print(f"  M = [[0,-1],[1,1]] on (u, v): M^6 = I: {np.array_equal(Mk[6], np.eye(2))};"
      f" det(I - M^k), k = 1..5: {[int(round(np.linalg.det(np.eye(2) - Mk[k]))) for k in range(1, 6)]}")
uv = rng.normal(size=2)
u, v = uv
p = (-u - v) + u * W  # psi = w + u omega with w = -u - v
print(f"  (u, v) -> M (u, v) is psi -> w psi: {np.allclose(heights(W * p)[:2], M @ uv)}")
print(f"  |1 - w^k|^2, k = 1..5: {[round(abs(1 - W ** k) ** 2, 12) for k in range(1, 6)]}")


def nearest_eisenstein(z):
    """Nearest point of Z[w]: the nearest of the three vertices of the lattice triangle."""
    b = z.imag * 2 / S3
    a = z.real - b / 2
    fa, fb = np.floor(a), np.floor(b)
    cands = [(fa, fb), (fa + 1, fb), (fa, fb + 1), (fa + 1, fb + 1)]
    pts = [c[0] + c[1] * W for c in cands]
    return min(pts, key=lambda q: abs(q - z))


err_round = 0
worst = 0.0
for _ in range(20000):
    z = complex(*rng.uniform(-20, 20, size=2))
    q = nearest_eisenstein(z)
    b0 = int(np.floor(z.imag * 2 / S3))
    a0 = int(np.floor(z.real - b0 / 2))
    brute = min((A + B * W for A in range(a0 - 3, a0 + 4) for B in range(b0 - 3, b0 + 4)),
                key=lambda q: abs(q - z))
    err_round += abs(abs(brute - z) - abs(q - z)) > 1e-12
    worst = max(worst, abs(q - z))
print(f"  nearest Eisenstein integer by the 4 corners of the lattice cell: {err_round} of 20000"
      f" wrong; max distance {worst:.4f} (1/sqrt3 = {1 / S3:.4f})")
# Poisson energy: fitting all three coordinates = 2 x the Cartesian energy of psi
err = 0.0
for _ in range(1000):
    d1, d2 = rng.normal(size=2), rng.normal(size=2)   # grad u - alpha, grad w - gamma (vectors)
    sym = d1 @ d1 + d2 @ d2 + (d1 + d2) @ (d1 + d2)
    # psi = w + u omega: d psi = d2 (x) 1 + d1 (x) omega
    Jd = np.outer(np.array([1.0, 0.0]), d2) + np.outer(np.array([W.real, W.imag]), d1)
    err = max(err, abs(sym - 2 * np.sum(Jd * Jd)))
print(f"  |du|^2 + |dw|^2 + |du + dw|^2 - 2 |d psi|_F^2:  max = {err:.1e}")

# =======================================================================================
hdr("F. Singularities on closed meshes (smoothest 6-RoSy and a stretched copy)")


def icosphere(level, jitter=0.0):
    t = (1 + np.sqrt(5)) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
         (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    V = [np.array(v, float) / np.linalg.norm(v) for v in V]
    for _ in range(level):
        mid = {}
        NF = []

        def m(i, j):
            key = (min(i, j), max(i, j))
            if key not in mid:
                p = V[i] + V[j]
                V.append(p / np.linalg.norm(p))
                mid[key] = len(V) - 1
            return mid[key]

        for a, b, c in F:
            ab_, bc, ca = m(a, b), m(b, c), m(c, a)
            NF += [(a, ab_, ca), (b, bc, ab_), (c, ca, bc), (ab_, bc, ca)]
        F = NF
    V = np.array(V)
    if jitter > 0:
        V = V + jitter * rng.normal(size=V.shape) * 0.5 ** level
        V /= np.linalg.norm(V, axis=1)[:, None]
    return V, np.array(F)


def torus(nu, nv, R=1.0, r=0.4):
    V = []
    for i in range(nu):
        for j in range(nv):
            a, b = 2 * np.pi * i / nu, 2 * np.pi * j / nv
            V.append([(R + r * np.cos(b)) * np.cos(a), (R + r * np.cos(b)) * np.sin(a),
                      r * np.sin(b)])
    F = []
    idx = lambda i, j: (i % nu) * nv + (j % nv)
    for i in range(nu):
        for j in range(nv):
            F += [(idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)),
                  (idx(i, j), idx(i + 1, j + 1), idx(i, j + 1))]
    return np.array(V), np.array(F)


def frames(V, F):
    X, Y, Nn = [], [], []
    for a, b, c in F:
        x = V[b] - V[a]
        x /= np.linalg.norm(x)
        n = np.cross(V[b] - V[a], V[c] - V[a])
        n /= np.linalg.norm(n)
        X.append(x), Y.append(np.cross(n, x)), Nn.append(n)
    return np.array(X), np.array(Y), np.array(Nn)


def to_c(f, d, X, Y):
    return complex(d @ X[f], d @ Y[f])


def analyse(V, F, stretch=0.0, inside=None):
    X, Y, Nn = frames(V, F)
    C = V[F].mean(1)
    ref = V.mean(0) if inside is None else inside(C)
    if not np.all(np.einsum("ij,ij->i", Nn, C - ref) > 0):
        print("  (warning: some face normals point inwards)")
    edge_faces = {}
    for f, (a, b, c) in enumerate(F):
        for i, j in ((a, b), (b, c), (c, a)):
            edge_faces.setdefault((min(i, j), max(i, j)), []).append(f)
    edges = [(k, fs) for k, fs in edge_faces.items()]
    assert all(len(fs) == 2 for _, fs in edges)
    nF = len(F)

    def transport(f, g, key):
        d = V[key[1]] - V[key[0]]
        ef, eg = unit(to_c(f, d, X, Y)), unit(to_c(g, d, X, Y))
        return np.conj(ef) / np.conj(eg)  # t_fg (paper_notes item 3)

    D = np.zeros((len(edges), nF), complex)
    for r_, (key, (f, g)) in enumerate(edges):
        D[r_, f] = transport(f, g, key) ** 6
        D[r_, g] = -1
    w_, U = np.linalg.eigh(D.conj().T @ D)
    analyse.lowest = w_[:16]
    u6 = U[:, 0]
    alpha = np.array([z ** (1 / 6) for z in u6])  # any branch: the 6-RoSy is the same
    beta = alpha * W ** 2
    if stretch > 0:  # a smooth anisotropic stretch I + s p p^T, p = tangent part of a fixed axis
        d3 = np.array([0.3, 0.5, 0.8])
        d3 /= np.linalg.norm(d3)
        for f in range(nF):
            p = np.array([d3 @ X[f], d3 @ Y[f]])
            Mf = np.eye(2) + stretch * np.outer(p, p)
            alpha[f] = complex(*(Mf @ [alpha[f].real, alpha[f].imag]))
            beta[f] = complex(*(Mf @ [beta[f].real, beta[f].imag]))
    assert np.all(orientation(alpha, beta) > 0)
    # directed edge (v, x) -> face (v, x, y)
    nxt = {}
    for f, (a, b, c) in enumerate(F):
        nxt[(a, b)] = f
        nxt[(b, c)] = f
        nxt[(c, a)] = f
    corner = {}
    for f, (a, b, c) in enumerate(F):
        for v_, p_, q_ in ((a, b, c), (b, c, a), (c, a, b)):
            corner.setdefault(v_, []).append((f, p_, q_))
    indices = {}
    composed_bad = 0
    for v_, lst in corner.items():
        f, p_, q_ = lst[0]
        start = f
        rot, ang, comp = 0.0, 0.0, 0
        while True:
            da, db = V[p_] - V[v_], V[q_] - V[v_]
            ang += np.arctan2(np.linalg.norm(np.cross(da, db)), da @ db)
            g = nxt[(v_, q_)]  # the face after f around v, across edge (v, q)
            t = transport(f, g, (min(v_, q_), max(v_, q_)))
            Vf, Vg = cyclic(alpha[f], beta[f]), cyclic(alpha[g], beta[g])
            k = min(range(6), key=lambda k: sum(abs(Vg[(j + k) % 6] - Vf[j] * t) ** 2
                                                for j in range(6)))
            rot += sum(np.angle(Vg[(j + k) % 6] * np.conj(Vf[j] * t)) for j in range(6))
            comp = (comp + k) % 6
            a_, b_, c_ = F[g]
            p_, q_ = {a_: (b_, c_), b_: (c_, a_), c_: (a_, b_)}[v_]
            f = g
            if f == start:
                break
        defect = 2 * np.pi - ang
        m = (rot + 6 * defect) / (2 * np.pi)
        mi = int(round(m))
        assert abs(m - mi) < 1e-6, m
        composed_bad += (mi % 6) != comp
        if mi != 0:
            indices[v_] = mi
    return indices, composed_bad


def summary(name, V, F, stretch=0.0, inside=None):
    ind, bad = analyse(V, F, stretch, inside)
    chi = len(V) - len(F) * 3 // 2 + len(F)
    vals = sorted(ind.values())
    hist = {m: vals.count(m) for m in sorted(set(vals))}
    hist_s = ", ".join(f"{c} x {m:+d}/6" for m, c in hist.items()) or "none"
    print(f"| {name:38s} | {len(F):5d} | {chi:3d} | {hist_s:18s} | {sum(vals):+3d}/6 |"
          f" {bad:d} |")
    return ind


print("| mesh                                   | faces | chi | singularities      | sum    |"
      " composed != index |")
print("|----------------------------------------|-------|-----|--------------------|--------|"
      "---|")
Vi, Fi = icosphere(3)
s_a = summary("icosphere (level 3)", Vi, Fi)
low_ico = analyse.lowest.copy()
s_b = summary("same, field stretched by I + 0.5 p p^T", Vi, Fi, stretch=0.5)
Vj, Fj = icosphere(3, jitter=0.15)
s_c = summary("jittered icosphere (level 3)", Vj, Fj)
Vt, Ft = torus(40, 16)
tube = lambda C: np.stack([C[:, 0], C[:, 1], 0 * C[:, 2]], 1) / np.linalg.norm(C[:, :2], axis=1)[:, None]
s_d = summary("torus 40 x 16 (R = 1, r = 0.4)", Vt, Ft, inside=tube)
rho_axis = {m: [] for m in (-1, 1)}
for v_, m in s_d.items():
    rho_axis[m].append(np.linalg.norm(Vt[v_, :2]))
print(f"\n  torus: distance from the axis of the +1/6: {min(rho_axis[1]):.2f}-{max(rho_axis[1]):.2f},"
      f" of the -1/6: {min(rho_axis[-1]):.2f}-{max(rho_axis[-1]):.2f} (outer equator 1.4, inner 0.6)")
print(f"  icosphere, lowest eigenvalues of the 6-RoSy connection Laplacian: "
      f"{np.array2string(low_ico[:15], precision=4)}")
print(f"  stretched copy has the same singular vertices and indices: {s_a == s_b}")
P = Vi[sorted(s_a)]
ang = np.degrees(np.arccos(np.clip(P @ P.T, -1, 1))) + 1e3 * np.eye(len(P))
nn = ang.min(1)
print(f"  icosphere: angle from each singularity to its nearest: {nn.min():.1f} to {nn.max():.1f} deg"
      f" (icosahedron: 63.4); each has 5 others within {np.sort(ang, 1)[:, 4].max():.1f} deg")
