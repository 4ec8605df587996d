// The vocabulary every layer shares (the bottom layer, src/common/): the field's layout per face
// and the per-edge constants the energy terms need, precomputed once from the mesh
// (src/mesh/mesh_geometry.h), so that the cost functions know nothing of OpenMesh and the mesh
// layer nothing of the energy.
#ifndef IPVF_COMMON_EDGE_CONSTANTS_H_
#define IPVF_COMMON_EDGE_CONSTANTS_H_

#include <complex>

namespace ipvf {

// Field layout per face (paper §5 "Variables"):
//   z_f = [Re(alpha_f), Im(alpha_f), Re(beta_f), Im(beta_f)],
// expressed in the face's local complex frame (first edge = real axis).
inline constexpr int kFaceBlockSize = 4;

// One interior edge e shared by faces f and g.
struct EdgeConstants {
  // The unit edge vector e in the complex frame of f and of g (same orientation in 3D).
  std::complex<double> e_f{1.0, 0.0};
  std::complex<double> e_g{1.0, 0.0};
  // Levi-Civita transport from f's frame to g's frame, Eq. 6/18: a vector v_f in f
  // equals v_g = v_f * t_fg in g, with t_fg = conj(e_f) * e_g for unit edge vectors
  // (docs/paper_notes.md item 3).
  std::complex<double> t_fg{1.0, 0.0};
};

}  // namespace ipvf

#endif  // IPVF_COMMON_EDGE_CONSTANTS_H_
