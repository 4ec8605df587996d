// Shared polynomial math of the frame-field energy (paper §4-5), templated over the
// scalar type so that one definition serves double, ceres::Jet (autodiff) and the
// hand-coded Jacobians. A frame is {alpha, beta, -alpha, -beta}, alpha, beta complex.
#ifndef IPVF_COST_FUNCTIONS_FRAME_POLYNOMIALS_H_
#define IPVF_COST_FUNCTIONS_FRAME_POLYNOMIALS_H_

#include <complex>

#include "common/edge_constants.h"

namespace ipvf {

// Re(v * conj(e)) for v = (v_re, v_im) and a unit edge e = (e_re, e_im): the 3-D dot
// product <v, e> of Eq. 1/8 (docs/paper_notes.md item 2).
template <typename T>
inline T EdgeProjection(const T& v_re, const T& v_im, double e_re, double e_im) {
  return v_re * e_re + v_im * e_im;
}

// The four projections on an interior edge, each face's vectors on the edge in its own frame:
// p = (x_f, y_f, x_g, y_g), x = <alpha, e>, y = <beta, e> (PolyCurl, PolyQuotient, matched curl).
template <typename T>
inline void EdgeProjections(const T* z_f, const T* z_g, const EdgeConstants& edge, T* p) {
  p[0] = EdgeProjection(z_f[0], z_f[1], edge.e_f.real(), edge.e_f.imag());
  p[1] = EdgeProjection(z_f[2], z_f[3], edge.e_f.real(), edge.e_f.imag());
  p[2] = EdgeProjection(z_g[0], z_g[1], edge.e_g.real(), edge.e_g.imag());
  p[3] = EdgeProjection(z_g[2], z_g[3], edge.e_g.real(), edge.e_g.imag());
}

// Complex product (a_re + i a_im)(b_re + i b_im), written out so that it works for Jets.
template <typename T>
inline void ComplexMul(const T& a_re, const T& a_im, const T& b_re, const T& b_im, T* re, T* im) {
  *re = a_re * b_re - a_im * b_im;
  *im = a_re * b_im + a_im * b_re;
}

// The frame polynomial's coefficients, Eq. 17:
//   C0 = alpha^2 beta^2,  C2 = -(alpha^2 + beta^2).
// z = [Re alpha, Im alpha, Re beta, Im beta]; c0, c2 are (re, im) pairs.
template <typename T>
inline void FrameCoefficients(const T* z, T* c0, T* c2) {
  T a2_re, a2_im, b2_re, b2_im;
  ComplexMul(z[0], z[1], z[0], z[1], &a2_re, &a2_im);
  ComplexMul(z[2], z[3], z[2], z[3], &b2_re, &b2_im);
  ComplexMul(a2_re, a2_im, b2_re, b2_im, &c0[0], &c0[1]);
  c2[0] = -(a2_re + b2_re);
  c2[1] = -(a2_im + b2_im);
}

// Geometric order of the frame, the left side of Eq. 15: Im(beta * conj(alpha)).
template <typename T>
inline T FrameOrientation(const T* z) {
  return z[3] * z[0] - z[2] * z[1];
}

// Writes the 4x4 Jacobian block of the residual [Re, Im of a; Re, Im of b], a and b two
// holomorphic functions of (alpha, beta), with respect to [Re alpha, Im alpha, Re beta, Im beta],
// given their complex derivatives times `scale`. For a holomorphic h(alpha):
//   d(Re h, Im h) / d(Re alpha, Im alpha) = [[Re h', -Im h'], [Im h', Re h']].
inline void FillHolomorphicBlock(const std::complex<double>& da_a, const std::complex<double>& db_a,
                                 const std::complex<double>& da_b, const std::complex<double>& db_b,
                                 double scale, double* jac) {
  const std::complex<double> d[2][2] = {{da_a, db_a}, {da_b, db_b}};  // [residual pair][var]
  for (int pair = 0; pair < 2; ++pair) {
    double* row_re = jac + (2 * pair) * 4;
    double* row_im = jac + (2 * pair + 1) * 4;
    for (int var = 0; var < 2; ++var) {
      const std::complex<double> h = scale * d[pair][var];
      row_re[2 * var] = h.real();
      row_re[2 * var + 1] = -h.imag();
      row_im[2 * var] = h.imag();
      row_im[2 * var + 1] = h.real();
    }
  }
}

}  // namespace ipvf

#endif  // IPVF_COST_FUNCTIONS_FRAME_POLYNOMIALS_H_
