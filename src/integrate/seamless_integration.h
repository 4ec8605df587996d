// Combing and seamless Poisson integration (paper §3.2 steps 1-2, §5 "Implementation details").
//
// The mesh is cut along the cut graph into a disk per component. Every mesh vertex splits into
// one cut-mesh vertex per wedge of faces between seam (or boundary) edges around it. The field is
// combed across the non-seam edges (each face's vectors cyclically relabelled so the matching
// there is the identity); across a seam edge f -> g the combed frames differ by a rotation
// shift k', and the parameterization psi = u + i v must satisfy, at both endpoints,
//   psi_g = i^k' psi_f + t_arc                                   (seamless up to translation)
// with one translation per cut arc. These are complex-linear equalities; they are eliminated
// exactly (sparse Gaussian elimination over the cut-mesh vertices and translations) before the
// least-squares solve of
//   min sum_f A_f ( |grad u - alpha~_f|^2 + |grad v - beta~_f|^2 ),
// with one cut-mesh vertex fixed per component, by sparse Cholesky (CHOLMOD).
// Integer translations and singular vertices (the integer-grid map) are imposed through
// IntegrationOptions by src/quad/integer_grid_map.*.
#ifndef IPVF_INTEGRATE_SEAMLESS_INTEGRATION_H_
#define IPVF_INTEGRATE_SEAMLESS_INTEGRATION_H_

#include <Eigen/Core>
#include <array>
#include <complex>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "field/frame_field.h"
#include "integrate/cut_graph.h"
#include "integrate/matchings.h"
#include "mesh/mesh_geometry.h"
#include "mesh/tri_mesh.h"

namespace ipvf {

// i^k, the rotation of a seam transition psi_g = i^k psi_f + t.
inline std::complex<double> PowI(int k) {
  static const std::complex<double> powers[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  return powers[((k % 4) + 4) % 4];
}

// The rotation of a seam transition psi_g = R psi_f + t of an n-field's parameterization:
// i^k for frames (n = 4), omega^k with omega = exp(i pi / 3) for 6-fields (n = 6).
inline std::complex<double> SeamRotation(int n, int k) {
  if (n != 6) return PowI(k);
  constexpr double h = 0.86602540378443864676;  // sqrt(3) / 2
  static const std::complex<double> powers[6] = {{1, 0},  {0.5, h},   {-0.5, h},
                                                 {-1, 0}, {-0.5, -h}, {0.5, -h}};
  return powers[((k % 6) + 6) % 6];
}

struct SeamEdge {
  int interior_edge = -1;     // index into MeshGeometry::interior_edges
  int shift = 0;              // k' of the combed frames, f -> g
  std::array<int, 2> f_side;  // cut-mesh vertices of the endpoints (v0, v1) in face f
  std::array<int, 2> g_side;  // and in face g
};

struct Parameterization {
  int n = 4;  // the field's symmetry: 4 (frames) or 6 (6-fields, see IntegrationOptions::n)
  std::vector<std::array<int, 3>> corner;  // per face: cut-mesh vertex of each corner (file order)
  std::vector<int> vertex_of;              // per cut-mesh vertex: its mesh vertex
  std::vector<std::complex<double>> uv;    // per cut-mesh vertex: u + i v
  std::vector<int> rotation;               // per face: combing shift r_f, in 0..n-1
  // The gradients the map is fitted to, grad u ~ alpha~ and grad v ~ beta~ (local frames): a
  // frame field's combed vectors; for a 6-field, those of psi = a + omega b (below).
  FrameField combed;
  std::vector<SeamEdge> seams;
  int cut_mesh_euler = 0;   // V - E + F of the cut mesh: 1 per disk
  int comb_mismatches = 0;  // non-seam edges whose combed matching is not the identity (0 expected)
};

struct IntegrationResult {
  bool ok = false;
  std::string error;
  Matchings matchings;
  Singularities singularities;
  CutGraph cut;
  Parameterization param;
  double seconds = 0.0;
  // Where the seconds go: matchings + singularities + cut graph; combing + seam elimination;
  // assembling A and N = A^T A; CHOLMOD analysis + factorization + solve.
  double topology_seconds = 0.0, elimination_seconds = 0.0, assembly_seconds = 0.0,
         factorization_seconds = 0.0;
};

// Extra equalities for the integer-grid map (src/quad/integer_grid_map.*): fixed values of seam
// translations (index into Parameterization::seams, value of t in psi_g = i^k psi_f + t) and of
// cut-mesh vertices, and a scale of the field (the parameterization scales with it). Indices
// are those of an earlier IntegrateField on the same mesh and field (they are deterministic).
// With fixed vertices, a component that has one gets no extra gauge vertex at 0.
struct IntegrationOptions {
  // 4: `field` is a frame field. 6: a 6-field (alpha, beta, gamma = -alpha - beta;
  // docs/n_polyvectors.md): its matchings are rotations of the 6-set by k * 60 degrees, the
  // combed alpha~ = V[r], beta~ = V[r + 2] are the gradients of lattice coordinates a, b, and
  // the map is psi = a + omega b in the plane (Cartesian UVs: the integer points of (a, b) are
  // the Eisenstein integers), so that a seam is psi_g = omega^k psi_f + t (SeamRotation); the
  // fitted gradients are then grad u = alpha~ + beta~ / 2, grad v = (sqrt 3 / 2) beta~, whose
  // error |grad psi - .|^2 weighs the three line fields alike.
  int n = 4;
  double scale = 1.0;
  std::vector<std::pair<int, std::complex<double>>> fixed_translations;
  std::vector<std::pair<int, std::complex<double>>> fixed_vertices;
};

IntegrationResult IntegrateField(const TriMesh& mesh, const MeshGeometry& geometry,
                                 const FrameField& field,
                                 const IntegrationOptions& options = IntegrationOptions());

// The integration as a reusable system: the cut mesh,
// the combing, the seam elimination, the normal equations N y = r over the free cut-mesh
// copies (two reals each, u then v) and N's Cholesky factor are built once; result() is what
// IntegrateField returns for the same arguments. FixedValueSolver (fixed_value_solver.h) adds
// fixed values on top of it with triangular solves against the kept factor instead of a new
// integration per rounding batch.
class SeamlessSystem {
 public:
  using Complex = std::complex<double>;
  // A cut-mesh copy's value as a combination of the complex unknowns (indices into y / 2).
  using Terms = std::vector<std::pair<int, Complex>>;

  SeamlessSystem(const TriMesh& mesh, const MeshGeometry& geometry, const FrameField& field,
                 const IntegrationOptions& options = IntegrationOptions());
  ~SeamlessSystem();
  SeamlessSystem(const SeamlessSystem&) = delete;
  SeamlessSystem& operator=(const SeamlessSystem&) = delete;

  bool ok() const { return result_.ok; }
  const IntegrationResult& result() const { return result_; }
  IntegrationResult TakeResult() { return std::move(result_); }

  int num_unknowns() const { return num_unknowns_; }  // complex; y has twice as many reals
  int num_components() const { return num_components_; }
  const Terms& terms(int copy) const { return terms_[copy]; }
  Complex constant(int copy) const { return constant_[copy]; }
  int component_of_copy(int copy) const { return component_of_copy_[copy]; }
  // N^-1 b for one or several right-hand sides (columns).
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const;
  // y0 = N^-1 r, the solution without extra fixed values.
  const Eigen::VectorXd& solution() const { return solution_; }
  // uv per copy for unknowns y, plus a translation per connected component.
  void Evaluate(const Eigen::VectorXd& y, const std::vector<Complex>& component_shift,
                std::vector<Complex>* uv) const;

 private:
  IntegrationResult result_;
  int num_unknowns_ = 0, num_components_ = 0;
  std::vector<Terms> terms_;
  std::vector<Complex> constant_;
  std::vector<int> component_of_copy_;
  Eigen::VectorXd solution_;
  struct Factor;
  std::unique_ptr<Factor> factor_;
};

}  // namespace ipvf

#endif  // IPVF_INTEGRATE_SEAMLESS_INTEGRATION_H_
