#include "field/initial_field.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <complex>
#include <random>

namespace ipvf {
namespace {

using Complex = std::complex<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

// Orientation threshold below which a frame counts as degenerate (relative to |a||b|).
constexpr double kMinRelativeOrientation = 1e-6;

// An affine map from a face's unknowns y to its coefficients x = [Re C0, Im C0, Re C2, Im C2].
struct FaceMap {
  int first_unknown = -1;  // column of the face's first unknown
  int num_unknowns = 0;    // 4 free, 2 partial, 0 full
  double T[4][4] = {};     // x = T y + c
  double c[4] = {};
};

// Adds a complex coefficient times x_face[offset..offset+1] (Re, Im) to the two real rows.
void AddComplexTerm(const FaceMap& map, int offset, Complex coefficient, int row,
                    Triplets* triplets, Eigen::VectorXd* rhs) {
  // (Re, Im) of coefficient * X = [[cr, -ci], [ci, cr]] [Xr, Xi]
  const double a[2][2] = {{coefficient.real(), -coefficient.imag()},
                          {coefficient.imag(), coefficient.real()}};
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 2; ++j) {
      const int xj = offset + j;
      if (a[r][j] == 0.0) continue;
      for (int k = 0; k < map.num_unknowns; ++k)
        if (map.T[xj][k] != 0.0)
          triplets->emplace_back(row + r, map.first_unknown + k, a[r][j] * map.T[xj][k]);
      (*rhs)[row + r] -= a[r][j] * map.c[xj];
    }
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void FrameFromCoefficients(Complex c0, Complex c2, Complex* alpha, Complex* beta, bool* nudged) {
  const Complex disc = std::sqrt(c2 * c2 - 4.0 * c0);
  const Complex w1 = 0.5 * (-c2 + disc), w2 = 0.5 * (-c2 - disc);
  *alpha = std::sqrt(w1);
  *beta = std::sqrt(w2);
  if (std::imag(*beta * std::conj(*alpha)) < 0.0) *beta = -*beta;
  *nudged = false;
  const double orientation = std::imag(*beta * std::conj(*alpha));
  if (!(orientation > kMinRelativeOrientation * std::abs(*alpha) * std::abs(*beta)) ||
      std::abs(*alpha) == 0.0 || std::abs(*beta) == 0.0) {
    const Complex big = std::abs(w1) >= std::abs(w2) ? std::sqrt(w1) : std::sqrt(w2);
    *alpha = std::abs(big) > 0.0 ? big : Complex(1.0, 0.0);
    *beta = Complex(0.0, 1.0) * *alpha;
    *nudged = true;
  }
}

int RepairOrientation(FrameField* field) {
  int replaced = 0;
  for (int f = 0; f < field->num_faces(); ++f) {
    Complex a = field->alpha(f), b = field->beta(f);
    if (std::imag(b * std::conj(a)) < 0.0) b = -b;
    if (!(std::imag(b * std::conj(a)) > kMinRelativeOrientation * std::abs(a) * std::abs(b)) ||
        std::abs(a) == 0.0) {
      if (std::abs(a) == 0.0) a = std::abs(b) > 0 ? b : Complex(1.0, 0.0);
      const double len = std::abs(b) > 0 ? std::abs(b) : std::abs(a);
      b = Complex(0.0, 1.0) * a / std::abs(a) * len;
      ++replaced;
    }
    field->set(f, a, b);
  }
  return replaced;
}

std::vector<double> ScaleToConstraints(const std::vector<int>& component_of_face,
                                       int num_components,
                                       const std::vector<FaceConstraint>& constraints,
                                       bool partial_holds_length, FrameField* field) {
  // Per component: the summed length that the field's vectors should have (target) and have
  // (have), over the vectors of the constraints that hold a length where there are any, else
  // over all vectors.
  std::vector<double> target(num_components, 0.0), have(num_components, 0.0);
  std::vector<bool> constrained(num_components, false);
  for (const FaceConstraint& c : constraints) {
    if (!c.full && !partial_holds_length) continue;
    const int k = component_of_face[c.face];
    constrained[k] = true;
    target[k] += std::abs(c.alpha);
    have[k] += std::abs(field->alpha(c.face));
    if (c.full) {
      target[k] += std::abs(c.beta);
      have[k] += std::abs(field->beta(c.face));
    }
  }
  for (int f = 0; f < field->num_faces(); ++f) {
    const int k = component_of_face[f];
    if (constrained[k]) continue;
    target[k] += 2.0;
    have[k] += std::abs(field->alpha(f)) + std::abs(field->beta(f));
  }
  std::vector<double> scale(num_components, 1.0);
  for (int k = 0; k < num_components; ++k)
    if (have[k] > 0.0) scale[k] = target[k] / have[k];
  for (int f = 0; f < field->num_faces(); ++f) {
    double* z = field->face(f);
    for (int j = 0; j < 4; ++j) z[j] *= scale[component_of_face[f]];
  }
  return scale;
}

namespace {

// Which faces carry a constraint, and which components have one.
struct ConstraintLayout {
  const std::vector<int>& component_of_face;
  std::vector<const FaceConstraint*> constraint_of_face;  // per face, or nullptr
  std::vector<bool> component_constrained;
  bool Constrained(int face) const { return component_constrained[component_of_face[face]]; }
};

// The affine map of every face of a constrained component: free faces have 4 unknowns, partial
// constraints 2 (C0 = -a^4 - a^2 C2), full constraints none.
std::vector<FaceMap> FaceMaps(const ConstraintLayout& layout, int* num_unknowns) {
  const int num_faces = static_cast<int>(layout.component_of_face.size());
  std::vector<FaceMap> maps(num_faces);
  *num_unknowns = 0;
  for (int f = 0; f < num_faces; ++f) {
    if (!layout.Constrained(f)) continue;
    FaceMap& m = maps[f];
    const FaceConstraint* c = layout.constraint_of_face[f];
    m.first_unknown = *num_unknowns;
    if (c == nullptr) {
      m.num_unknowns = 4;
      for (int k = 0; k < 4; ++k) m.T[k][k] = 1.0;
    } else if (!c->full) {
      // Partial: C0 = -a^4 - a^2 C2 (a is a root of the frame polynomial).
      m.num_unknowns = 2;
      const Complex p = c->alpha * c->alpha, q = p * p;
      m.T[0][0] = -p.real();
      m.T[0][1] = p.imag();
      m.T[1][0] = -p.imag();
      m.T[1][1] = -p.real();
      m.T[2][0] = 1.0;
      m.T[3][1] = 1.0;
      m.c[0] = -q.real();
      m.c[1] = -q.imag();
    } else {
      const Complex a2 = c->alpha * c->alpha, b2 = c->beta * c->beta;
      const Complex c0 = a2 * b2, c2 = -(a2 + b2);
      m.c[0] = c0.real();
      m.c[1] = c0.imag();
      m.c[2] = c2.real();
      m.c[3] = c2.imag();
    }
    *num_unknowns += m.num_unknowns;
  }
  return maps;
}

// min |A y - rhs|^2 over y (num_unknowns entries; A from its triplets, num_rows rows) by sparse
// Cholesky of A^T A. A tiny Tikhonov term keeps A^T A positive definite where the constraints
// leave a zero-energy direction (flat regions with only partial constraints).
bool SolveLeastSquares(const Triplets& triplets, int num_rows, int num_unknowns,
                       const Eigen::VectorXd& rhs, Eigen::VectorXd* y, std::string* error) {
  *y = Eigen::VectorXd::Zero(num_unknowns);
  if (num_unknowns == 0) return true;
  Eigen::SparseMatrix<double> A(num_rows, num_unknowns);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SparseMatrix<double> N = A.transpose() * A;
  const double mean_diagonal = N.diagonal().sum() / std::max(1, num_unknowns);
  for (int k = 0; k < num_unknowns; ++k) N.coeffRef(k, k) += 1e-10 * mean_diagonal + 1e-300;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholesky(N);
  if (cholesky.info() != Eigen::Success) {
    *error = "initial field: the sparse Cholesky factorization failed";
    return false;
  }
  *y = cholesky.solve(A.transpose() * rhs);
  if (cholesky.info() != Eigen::Success || !y->allFinite()) {
    *error = "initial field: the sparse Cholesky solve failed";
    return false;
  }
  return true;
}

// The smoothest (C0, C2) under the constraints: linear least squares over the interior edges
// of the constrained components, C0_f t^4 = C0_g and C2_f t^2 = C2_g.
bool SolveCoefficients(const MeshGeometry& geometry, const ConstraintLayout& layout,
                       const std::vector<FaceMap>& maps, int num_unknowns, Eigen::VectorXd* y,
                       std::string* error) {
  Triplets triplets;
  int num_rows = 0;
  for (const InteriorEdge& e : geometry.interior_edges)
    if (layout.Constrained(e.f)) num_rows += 4;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(num_rows);
  int row = 0;
  for (const InteriorEdge& e : geometry.interior_edges) {
    if (!layout.Constrained(e.f)) continue;
    const Complex t2 = e.constants.t_fg * e.constants.t_fg, t4 = t2 * t2;
    AddComplexTerm(maps[e.f], 0, t4, row, &triplets, &rhs);        // C0_f t^4
    AddComplexTerm(maps[e.g], 0, -1.0, row, &triplets, &rhs);      // - C0_g
    AddComplexTerm(maps[e.f], 2, t2, row + 2, &triplets, &rhs);    // C2_f t^2
    AddComplexTerm(maps[e.g], 2, -1.0, row + 2, &triplets, &rhs);  // - C2_g
    row += 4;
  }
  return SolveLeastSquares(triplets, num_rows, num_unknowns, rhs, y, error);
}

// The frame of every face of a constrained component from its (C0, C2): the constraint where
// there is one (a partial constraint's other direction from C0), else the polynomial's roots.
void SetConstrainedFrames(const ConstraintLayout& layout, const std::vector<FaceMap>& maps,
                          const Eigen::VectorXd& y, FrameField* field, InitialFieldInfo* info) {
  for (int f = 0; f < field->num_faces(); ++f) {
    if (!layout.Constrained(f)) continue;
    const FaceMap& m = maps[f];
    double x[4];
    for (int j = 0; j < 4; ++j) {
      x[j] = m.c[j];
      for (int k = 0; k < m.num_unknowns; ++k) x[j] += m.T[j][k] * y[m.first_unknown + k];
    }
    const Complex c0(x[0], x[1]), c2(x[2], x[3]);
    const FaceConstraint* c = layout.constraint_of_face[f];
    Complex alpha, beta;
    if (c != nullptr && c->full) {
      alpha = c->alpha;
      beta = c->beta;
    } else if (c != nullptr) {
      // alpha is the constraint; the other root pair has beta^2 = C0 / alpha^2.
      alpha = c->alpha;
      beta = std::sqrt(c0 / (alpha * alpha));
      if (std::imag(beta * std::conj(alpha)) < 0.0) beta = -beta;
      if (!(std::imag(beta * std::conj(alpha)) >
            kMinRelativeOrientation * std::abs(alpha) * std::abs(beta))) {
        beta = Complex(0.0, 1.0) * alpha;
        ++info->nudged_faces;
      }
    } else {
      bool nudged = false;
      FrameFromCoefficients(c0, c2, &alpha, &beta, &nudged);
      info->nudged_faces += nudged;
    }
    field->set(f, alpha, beta);
  }
}

// The smoothest n-RoSy field (Knöppel et al. 2013) on the unconstrained components: the
// smallest eigenvector of the connection Laplacian of c = alpha^n (c_f t^n - c_g per edge), by
// inverse power iteration with the face areas as mass, normalized per component. n = 4: the
// cross {alpha, i alpha, ...}; n = 6: the regular 6-set with beta = omega^2 alpha
// (docs/n_polyvectors.md section 6; gamma = -alpha - beta = omega^4 alpha).
bool SmoothestRoSyField(const MeshGeometry& geometry, const ConstraintLayout& layout,
                        int num_components, int n_rosy, FrameField* field, InitialFieldInfo* info,
                        std::string* error) {
  const int num_faces = geometry.num_faces();
  const std::vector<int>& component_of_face = layout.component_of_face;
  std::vector<int> unknown_of_face(num_faces, -1);
  int n = 0;
  for (int f = 0; f < num_faces; ++f)
    if (!layout.Constrained(f)) unknown_of_face[f] = n++;
  Triplets triplets;
  int row = 0;
  for (const InteriorEdge& e : geometry.interior_edges) {
    if (layout.Constrained(e.f)) continue;
    const Complex t2 = e.constants.t_fg * e.constants.t_fg, t4 = t2 * t2;
    const Complex tn = n_rosy == 6 ? t4 * t2 : t4;
    const int uf = 2 * unknown_of_face[e.f], ug = 2 * unknown_of_face[e.g];
    // rows: (Re, Im) of c_f t^n - c_g
    triplets.emplace_back(row, uf, tn.real());
    triplets.emplace_back(row, uf + 1, -tn.imag());
    triplets.emplace_back(row, ug, -1.0);
    triplets.emplace_back(row + 1, uf, tn.imag());
    triplets.emplace_back(row + 1, uf + 1, tn.real());
    triplets.emplace_back(row + 1, ug + 1, -1.0);
    row += 2;
  }
  Eigen::SparseMatrix<double> A(row, 2 * n);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SparseMatrix<double> L = A.transpose() * A;
  double mean_area = 0.0;
  for (int f = 0; f < num_faces; ++f)
    if (unknown_of_face[f] >= 0) mean_area += geometry.face_area[f];
  mean_area /= std::max(1, n);
  Eigen::VectorXd mass(2 * n);
  for (int f = 0; f < num_faces; ++f)
    if (unknown_of_face[f] >= 0)
      mass[2 * unknown_of_face[f]] = mass[2 * unknown_of_face[f] + 1] =
          geometry.face_area[f] / mean_area;
  // Shift: keeps L + eps M positive definite when L is singular (trivial holonomy, e.g. a
  // flat torus); small enough not to change the eigenvector.
  const double eps = 1e-8 * std::max(L.diagonal().sum(), 1.0) / mass.sum();
  for (int k = 0; k < 2 * n; ++k) L.coeffRef(k, k) += eps * mass[k];
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholesky(L);
  if (cholesky.info() != Eigen::Success) {
    *error = "initial field: the factorization of the connection Laplacian failed";
    return false;
  }
  // Start: the constant 1 in every local frame (deterministic).
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
  for (int k = 0; k < n; ++k) x[2 * k] = 1.0;
  std::vector<double> norm2(num_components);
  auto normalize = [&](Eigen::VectorXd* v) {
    std::fill(norm2.begin(), norm2.end(), 0.0);
    for (int f = 0; f < num_faces; ++f) {
      const int u = unknown_of_face[f];
      if (u < 0) continue;
      norm2[component_of_face[f]] +=
          mass[2 * u] * ((*v)[2 * u] * (*v)[2 * u] + (*v)[2 * u + 1] * (*v)[2 * u + 1]);
    }
    for (int f = 0; f < num_faces; ++f) {
      const int u = unknown_of_face[f];
      if (u < 0 || !(norm2[component_of_face[f]] > 0)) continue;
      const double s = 1.0 / std::sqrt(norm2[component_of_face[f]]);
      (*v)[2 * u] *= s;
      (*v)[2 * u + 1] *= s;
    }
  };
  normalize(&x);
  constexpr int kMaxPowerIterations = 50;
  for (int it = 0; it < kMaxPowerIterations; ++it) {
    Eigen::VectorXd next = cholesky.solve(mass.cwiseProduct(x));
    if (cholesky.info() != Eigen::Success || !next.allFinite()) {
      *error = "initial field: the inverse power iteration failed";
      return false;
    }
    normalize(&next);
    const double change = (next - x).cwiseAbs2().dot(mass);
    x.swap(next);
    ++info->power_iterations;
    if (change < 1e-20) break;
  }
  for (int f = 0; f < num_faces; ++f) {
    const int u = unknown_of_face[f];
    if (u < 0) continue;
    const Complex c(x[2 * u], x[2 * u + 1]);  // c = alpha^n
    // Knöppel et al. keep only the direction: |alpha| = 1 per face. (The eigenvector's
    // magnitude varies strongly, e.g. it nearly vanishes around singularities; kept, it would
    // start the barrier of Eq. 22 active on those faces.)
    const double root = n_rosy == 6 ? 1.0 / 6.0 : 0.25;
    Complex alpha = std::abs(c) > 0.0 ? std::pow(c / std::abs(c), root) : Complex(1.0, 0.0);
    if (std::abs(c) == 0.0) ++info->nudged_faces;
    const Complex turn = n_rosy == 6 ? std::polar(1.0, 2.0 * M_PI / 3.0) : Complex(0.0, 1.0);
    field->set(f, alpha, turn * alpha);
  }
  return true;
}

// Where the constraints are, and which components have some (counted in info).
ConstraintLayout Layout(const std::vector<int>& component_of_face, int num_components,
                        const std::vector<FaceConstraint>& constraints, InitialFieldInfo* info) {
  ConstraintLayout layout{component_of_face,
                          std::vector<const FaceConstraint*>(component_of_face.size()),
                          std::vector<bool>(num_components, false)};
  for (const FaceConstraint& c : constraints) {
    layout.constraint_of_face[c.face] = &c;
    layout.component_constrained[component_of_face[c.face]] = true;
  }
  for (int c = 0; c < num_components; ++c)
    (layout.component_constrained[c] ? info->constrained_components
                                     : info->cross_field_components)++;
  return layout;
}

// A 6-field on the constrained components (docs/n_polyvectors.md section 5): the regular 6-set
// whose sixth power c = alpha^6 is the smoothest under the constraints, c_f t^6 = c_g in least
// squares over the interior edges with c fixed to (a / |a|)^6 on every constrained face (a the
// constraint's alpha, partial or full): one sparse Cholesky solve. Per free face alpha =
// (c / |c|)^(1/6), beta = omega^2 alpha; a constrained face keeps its constraint: alpha (and
// beta for a full one; a partial one's beta is omega^2 alpha at alpha's length). Departure from
// the frame path: a full constraint's beta does not enter the interpolation, only the solve's
// closeness term (Eq. 23); a regular 6-set cannot hold it.
bool ConstrainedSixField(const MeshGeometry& geometry, const ConstraintLayout& layout,
                         FrameField* field, InitialFieldInfo* info, std::string* error) {
  const int num_faces = geometry.num_faces();
  std::vector<int> unknown(num_faces, -1);
  std::vector<Complex> fixed(num_faces, 0.0);
  int n = 0;
  for (int f = 0; f < num_faces; ++f) {
    if (!layout.Constrained(f)) continue;
    const FaceConstraint* c = layout.constraint_of_face[f];
    if (c != nullptr)
      fixed[f] = std::pow(c->alpha / std::abs(c->alpha), 6);
    else
      unknown[f] = n++;
  }
  Triplets triplets;
  std::vector<double> rhs_values;
  int row = 0;
  for (const InteriorEdge& e : geometry.interior_edges) {
    if (!layout.Constrained(e.f) || (unknown[e.f] < 0 && unknown[e.g] < 0)) continue;
    const Complex t2 = e.constants.t_fg * e.constants.t_fg;
    const Complex t6 = t2 * t2 * t2;
    // Rows (Re, Im) of c_f t^6 - c_g, the fixed values moved to the right-hand side.
    Complex known = 0.0;
    if (unknown[e.f] >= 0) {
      const int u = 2 * unknown[e.f];
      triplets.emplace_back(row, u, t6.real());
      triplets.emplace_back(row, u + 1, -t6.imag());
      triplets.emplace_back(row + 1, u, t6.imag());
      triplets.emplace_back(row + 1, u + 1, t6.real());
    } else {
      known += fixed[e.f] * t6;
    }
    if (unknown[e.g] >= 0) {
      triplets.emplace_back(row, 2 * unknown[e.g], -1.0);
      triplets.emplace_back(row + 1, 2 * unknown[e.g] + 1, -1.0);
    } else {
      known -= fixed[e.g];
    }
    rhs_values.push_back(-known.real());
    rhs_values.push_back(-known.imag());
    row += 2;
  }
  Eigen::VectorXd y;
  if (!SolveLeastSquares(triplets, row, 2 * n,
                         Eigen::Map<const Eigen::VectorXd>(rhs_values.data(), row), &y, error))
    return false;
  // The free faces at their component's mean |alpha| of the constraints (as the frame path's
  // interpolation meets the constraints at their lengths; ScaleToConstraints then rules).
  const int num_components = static_cast<int>(layout.component_constrained.size());
  std::vector<double> length(num_components, 0.0);
  std::vector<int> count(num_components, 0);
  for (int f = 0; f < num_faces; ++f)
    if (const FaceConstraint* c = layout.constraint_of_face[f]) {
      length[layout.component_of_face[f]] += std::abs(c->alpha);
      ++count[layout.component_of_face[f]];
    }
  const Complex omega2 = std::polar(1.0, 2.0 * M_PI / 3.0);
  for (int f = 0; f < num_faces; ++f) {
    if (!layout.Constrained(f)) continue;
    const FaceConstraint* c = layout.constraint_of_face[f];
    if (c != nullptr) {
      field->set(f, c->alpha, c->full ? c->beta : omega2 * c->alpha);
      continue;
    }
    const int component = layout.component_of_face[f];
    const double scale = length[component] / count[component];
    const Complex v(y[2 * unknown[f]], y[2 * unknown[f] + 1]);
    const Complex alpha =
        scale * (std::abs(v) > 0.0 ? std::pow(v / std::abs(v), 1.0 / 6.0) : Complex(1.0, 0.0));
    if (std::abs(v) == 0.0) ++info->nudged_faces;
    field->set(f, alpha, omega2 * alpha);
  }
  return true;
}

}  // namespace

bool ComputeInitialField(const MeshGeometry& geometry, const std::vector<int>& component_of_face,
                         int num_components, const std::vector<FaceConstraint>& constraints,
                         bool partial_holds_length, FrameField* field, InitialFieldInfo* info,
                         std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  const int num_faces = geometry.num_faces();
  *info = InitialFieldInfo();
  *field = FrameField(num_faces);

  const ConstraintLayout layout = Layout(component_of_face, num_components, constraints, info);

  // Constrained components: one linear least-squares solve in (C0, C2).
  if (info->constrained_components > 0) {
    int num_unknowns = 0;
    const std::vector<FaceMap> maps = FaceMaps(layout, &num_unknowns);
    Eigen::VectorXd y;
    if (!SolveCoefficients(geometry, layout, maps, num_unknowns, &y, error)) return false;
    SetConstrainedFrames(layout, maps, y, field, info);
  }
  if (info->cross_field_components > 0 &&
      !SmoothestRoSyField(geometry, layout, num_components, 4, field, info, error))
    return false;

  info->component_scale = ScaleToConstraints(component_of_face, num_components, constraints,
                                             partial_holds_length, field);
  info->seconds = Seconds(start);
  return true;
}

bool SmoothestSixField(const MeshGeometry& geometry, const std::vector<int>& component_of_face,
                       int num_components, FrameField* field, InitialFieldInfo* info,
                       std::string* error, const std::vector<FaceConstraint>& constraints,
                       bool partial_holds_length) {
  const auto start = std::chrono::steady_clock::now();
  *info = InitialFieldInfo();
  *field = FrameField(geometry.num_faces());
  const ConstraintLayout layout = Layout(component_of_face, num_components, constraints, info);
  if (info->constrained_components > 0 &&
      !ConstrainedSixField(geometry, layout, field, info, error))
    return false;
  if (info->cross_field_components > 0 &&
      !SmoothestRoSyField(geometry, layout, num_components, 6, field, info, error))
    return false;
  if (!constraints.empty())
    info->component_scale = ScaleToConstraints(component_of_face, num_components, constraints,
                                               partial_holds_length, field);
  info->seconds = Seconds(start);
  return true;
}

int PerturbField(double fraction, unsigned seed, const std::vector<bool>& keep, FrameField* field) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  int perturbed = 0;
  for (int f = 0; f < field->num_faces(); ++f) {
    if (f < static_cast<int>(keep.size()) && keep[f]) continue;
    const std::complex<double> a = field->alpha(f), b = field->beta(f);
    for (int attempt = 0; attempt < 16; ++attempt) {
      const std::complex<double> na = a + fraction * std::abs(a) * std::polar(1.0, angle(rng));
      const std::complex<double> nb = b + fraction * std::abs(b) * std::polar(1.0, angle(rng));
      if ((nb * std::conj(na)).imag() > 0.0) {
        field->set(f, na, nb);
        ++perturbed;
        break;
      }
    }
  }
  return perturbed;
}

}  // namespace ipvf
