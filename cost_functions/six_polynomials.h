// Shared polynomial math of the 6-PolyVector terms (docs/n_polyvectors.md), templated like
// frame_polynomials.h. A 6-field is {±alpha, ±beta, ±gamma} with gamma = -alpha - beta: the
// gradients of three coordinates of a map to the triangular lattice, so the face block is
// z = [Re alpha, Im alpha, Re beta, Im beta] as for frames, and gamma is never a variable.
// The problem builder adds them for 6-fields (SolverOptions::n = 6, src/solve/problem_builder.cc).
#ifndef IPVF_COST_FUNCTIONS_SIX_POLYNOMIALS_H_
#define IPVF_COST_FUNCTIONS_SIX_POLYNOMIALS_H_

#include "common/edge_constants.h"
#include "cost_functions/frame_polynomials.h"

namespace ipvf {

// The three projections on an interior edge of one face's 6-set, in the face's own frame (no
// transport, as after Eq. 10): x = (<alpha, e>, <beta, e>, <gamma, e>); they sum to 0.
template <typename T>
inline void SixProjections(const T* z, double e_re, double e_im, T* x) {
  x[0] = EdgeProjection(z[0], z[1], e_re, e_im);
  x[1] = EdgeProjection(z[2], z[3], e_re, e_im);
  x[2] = -x[0] - x[1];
}

// The curl polynomial of Eq. 9 over the six vectors, prod_i (r^2 - x_i^2) = r^6 + c4 r^4 +
// c2 r^2 + c0, with X_i = x_i^2: c4 = -(X_a + X_b + X_c), c0 = -X_a X_b X_c. Since the x_i sum
// to 0, c2 = c4^2 / 4 (docs/n_polyvectors.md, Lemma 1 on the projections), so c4 and c0 alone
// decide whether two faces' projections agree as sets (Lemma 4.1).
template <typename T>
inline void SixCurlCoefficients(const T* x, T* c4, T* c0) {
  *c4 = -(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  const T e3 = x[0] * x[1] * x[2];
  *c0 = -(e3 * e3);
}

// The order invariant of docs/n_polyvectors.md section 3: with the consecutive quotients q_i of
// the cyclic order (alpha, -gamma, beta, -alpha, gamma, -beta), rho = sum_i (q_i - 1/q_i) =
// Delta / e3, Delta = (x_a - x_b)(x_b - x_c)(x_c - x_a), e3 = x_a x_b x_c. A rotation of the
// 6-set keeps rho; a reflection (a matching that folds the set) flips the sign of Delta.
template <typename T>
inline void SixOrderInvariants(const T* x, T* delta, T* e3) {
  *delta = (x[0] - x[1]) * (x[1] - x[2]) * (x[2] - x[0]);
  *e3 = x[0] * x[1] * x[2];
}

// The 6-PolyVector's coefficients (docs/n_polyvectors.md section 1): P(z) = (z^2 - alpha^2)
// (z^2 - beta^2)(z^2 - gamma^2) = z^6 + C4 z^4 + C2 z^2 + C0 with gamma = -alpha - beta:
//   C4 = -2 (alpha^2 + alpha beta + beta^2),  C0 = -(alpha beta (alpha + beta))^2,
// and C2 = C4^2 / 4 (Lemma 1), so C4 and C0 determine the 6-set. (re, im) pairs.
template <typename T>
inline void SixCoefficients(const T* z, T* c4, T* c0) {
  T a2_re, a2_im, ab_re, ab_im, b2_re, b2_im, s_re, s_im, p_re, p_im;
  ComplexMul(z[0], z[1], z[0], z[1], &a2_re, &a2_im);
  ComplexMul(z[0], z[1], z[2], z[3], &ab_re, &ab_im);
  ComplexMul(z[2], z[3], z[2], z[3], &b2_re, &b2_im);
  c4[0] = -2.0 * (a2_re + ab_re + b2_re);
  c4[1] = -2.0 * (a2_im + ab_im + b2_im);
  const T sum_re = z[0] + z[2], sum_im = z[1] + z[3];
  ComplexMul(ab_re, ab_im, sum_re, sum_im, &p_re, &p_im);  // p = alpha beta (alpha + beta)
  ComplexMul(p_re, p_im, p_re, p_im, &s_re, &s_im);
  c0[0] = -s_re;
  c0[1] = -s_im;
}

// One residual's Jacobian row in a face block from its derivatives in the two free projections
// (a = <alpha, e>, b = <beta, e>): da/dz = (ex, ey, 0, 0), db/dz = (0, 0, ex, ey).
inline void SixJacobianRow(double d_a, double d_b, double ex, double ey, double* row) {
  row[0] = d_a * ex;
  row[1] = d_a * ey;
  row[2] = d_b * ex;
  row[3] = d_b * ey;
}

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_SIX_POLYNOMIALS_H_
