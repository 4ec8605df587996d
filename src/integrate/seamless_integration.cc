#include "integrate/seamless_integration.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "integrate/substitution_table.h"

namespace ipvf {
namespace {

using Complex = std::complex<double>;
using LinearTerm = std::pair<int, Complex>;  // variable, coefficient
using Cholesky = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Upper>;

// Exact elimination of complex-linear equalities sum_j c_j x_j = 0 (src/integrate/
// substitution_table.h keeps the expressions); this class picks the pivots and detects
// redundant and contradictory rows.
class Eliminator {
 public:
  // Variables [first_translation, constant) are translations, preferred as pivots; the
  // variable `constant` stands for the number 1 and is never eliminated.
  Eliminator(int num_variables, int first_translation, int constant)
      : table_(num_variables), first_translation_(first_translation), constant_(constant) {}

  void AddConstraint(const std::vector<LinearTerm>& row) {
    const std::vector<LinearTerm> acc = table_.Reduce(row);
    double largest = 0.0;
    for (const auto& t : acc) largest = std::max(largest, std::abs(t.second));
    std::vector<LinearTerm> kept;
    for (const auto& t : acc)
      if (std::abs(t.second) > 1e-12 * std::max(1.0, largest)) kept.push_back(t);
    if (kept.empty()) return;  // implied by earlier constraints
    if (kept.size() == 1 && kept[0].first == constant_) {
      inconsistent_ = true;  // 0 = c != 0
      return;
    }
    // Pivot: a translation if the row has one (they exist only to be eliminated), else the
    // copy with the largest coefficient.
    int pivot = -1;
    double best = -1.0;
    for (const auto& [w, c] : kept) {
      if (w == constant_) continue;
      const double score = std::abs(c) + (w >= first_translation_ ? 1e6 : 0.0);
      if (score > best) {
        best = score;
        pivot = w;
      }
    }
    Complex pivot_coefficient;
    for (const auto& [w, c] : kept)
      if (w == pivot) pivot_coefficient = c;
    std::vector<LinearTerm> e;
    for (const auto& [w, c] : kept)
      if (w != pivot) e.emplace_back(w, -c / pivot_coefficient);
    table_.Eliminate(pivot, std::move(e));
  }

  bool eliminated(int var) const { return table_.eliminated(var); }
  bool inconsistent() const { return inconsistent_; }
  const std::vector<LinearTerm>& expression(int var) const { return table_.expression(var); }

 private:
  SubstitutionTable<Complex> table_;
  int first_translation_;
  int constant_;
  bool inconsistent_ = false;
};

// Cut-mesh vertices: one copy per wedge between separating edges (seams and boundary edges)
// around each vertex; fills param->corner, vertex_of and cut_mesh_euler.
void BuildCutMeshVertices(const TriMesh& mesh, const CutGraph& cut,
                          const std::vector<std::array<int, 3>>& face_vertices,
                          Parameterization* param) {
  const int num_faces = static_cast<int>(mesh.n_faces());
  param->corner.assign(num_faces, {-1, -1, -1});
  auto separating = [&](const OpenMesh::SmartHalfedgeHandle& h) {
    return h.edge().is_boundary() || cut.seam[h.edge().idx()];
  };
  auto set_corner = [&](int f, int v, int copy) {
    for (int j = 0; j < 3; ++j)
      if (face_vertices[f][j] == v) param->corner[f][j] = copy;
  };
  for (const auto& vh : mesh.vertices()) {
    if (!vh.halfedge().is_valid()) continue;  // isolated vertex
    std::vector<OpenMesh::SmartHalfedgeHandle> ring;
    auto h = vh.halfedge();
    do {
      ring.push_back(h);
      h = h.prev().opp();  // counter-clockwise
    } while (h != vh.halfedge() && ring.size() < (1u << 20));
    // Separating edge between the faces of ring[i-1] and ring[i] is edge(ring[i]).
    int first = -1;
    for (size_t i = 0; i < ring.size(); ++i)
      if (separating(ring[i])) {
        first = static_cast<int>(i);
        break;
      }
    int copy = -1;
    for (size_t n = 0; n < ring.size(); ++n) {
      const auto& hh = ring[(std::max(first, 0) + n) % ring.size()];
      if (!hh.face().is_valid()) continue;
      if (copy < 0 || separating(hh)) {
        copy = static_cast<int>(param->vertex_of.size());
        param->vertex_of.push_back(vh.idx());
      }
      set_corner(hh.face().idx(), vh.idx(), copy);
    }
  }
  const int num_copies = static_cast<int>(param->vertex_of.size());
  param->cut_mesh_euler =
      num_copies - static_cast<int>(mesh.n_edges()) - cut.num_seam_edges + num_faces;
}

// Combing across non-seam edges (BFS): param->rotation, comb_mismatches and the combed field
// (scaled); the face components on the way, with the first face of each.
void CombField(const TriMesh& mesh, const MeshGeometry& geometry, const FrameField& field,
               const Matchings& matchings, const CutGraph& cut, double scale,
               Parameterization* param, std::vector<int>* component,
               std::vector<int>* component_seed) {
  const int n = param->n;
  const int num_faces = static_cast<int>(mesh.n_faces());
  param->rotation.assign(num_faces, -1);
  component->assign(num_faces, -1);
  TraverseFaces(
      mesh, [&](int edge) { return !cut.seam[edge]; },
      [&](int g, TriMesh::HalfedgeHandle from, int c) {
        (*component)[g] = c;
        if (!from.is_valid()) {
          component_seed->push_back(g);
          param->rotation[g] = 0;
          return;
        }
        const int f = mesh.face_handle(from).idx();
        const int i = matchings.interior_index[mesh.edge_handle(from).idx()];
        const InteriorEdge& e = geometry.interior_edges[i];
        const int k = e.f == f ? matchings.shift[i] : n - matchings.shift[i];
        param->rotation[g] = (param->rotation[f] + k) % n;
      });
  for (size_t i = 0; i < geometry.interior_edges.size(); ++i) {
    const InteriorEdge& e = geometry.interior_edges[i];
    if (!cut.seam[e.edge_index] &&
        (param->rotation[e.f] + matchings.shift[i] - param->rotation[e.g] + n) % n != 0)
      ++param->comb_mismatches;
  }
  param->combed = FrameField(num_faces);
  for (int f = 0; f < num_faces; ++f) {
    const int r = param->rotation[f];
    if (n == 6) {
      // psi = a + omega b, grad a = V[r], grad b = V[r + 2] (IntegrationOptions::n).
      const std::complex<double> a = SixFieldVector(field, f, r);
      const std::complex<double> b = SixFieldVector(field, f, (r + 2) % 6);
      param->combed.set(f, scale * (a + 0.5 * b), scale * (0.86602540378443864676 * b));
    } else {
      param->combed.set(f, scale * FrameVector(field, f, r),
                        scale * FrameVector(field, f, (r + 1) % 4));
    }
  }
}

// The seam edges with the corner copies on both sides and the shift between the combed frames.
void CollectSeams(const TriMesh& mesh, const MeshGeometry& geometry, const Matchings& matchings,
                  const CutGraph& cut, const std::vector<std::array<int, 3>>& face_vertices,
                  Parameterization* param) {
  for (const auto& eh : mesh.edges()) {
    if (!cut.seam[eh.idx()]) continue;
    SeamEdge s;
    s.interior_edge = matchings.interior_index[eh.idx()];
    const InteriorEdge& e = geometry.interior_edges[s.interior_edge];
    const int n = param->n;
    s.shift =
        ((param->rotation[e.f] + matchings.shift[s.interior_edge] - param->rotation[e.g]) % n + n) %
        n;
    for (int j = 0; j < 3; ++j) {
      const int v = face_vertices[e.f][j];
      if (v == e.v0) s.f_side[0] = param->corner[e.f][j];
      if (v == e.v1) s.f_side[1] = param->corner[e.f][j];
      const int w = face_vertices[e.g][j];
      if (w == e.v0) s.g_side[0] = param->corner[e.g][j];
      if (w == e.v1) s.g_side[1] = param->corner[e.g][j];
    }
    param->seams.push_back(s);
  }
}

// The unknowns of the least-squares problem: the cut-mesh copies neither eliminated nor fixed
// as a component's gauge, and every copy's value as a combination of them plus a constant.
struct Unknowns {
  const Eliminator* eliminator = nullptr;
  int num_copies = 0, one = 0;
  std::vector<int> column;  // per copy: its unknown, or -1
  int count = 0;

  std::vector<LinearTerm> Expression(int c, Complex* constant) const {
    std::vector<LinearTerm> e;
    *constant = 0.0;
    if (!eliminator->eliminated(c)) {
      if (column[c] >= 0) e.emplace_back(c, 1.0);
    } else {
      for (const auto& t : eliminator->expression(c)) {
        if (t.first == one) *constant += t.second;
        if (t.first < num_copies && column[t.first] >= 0) e.push_back(t);
      }
    }
    return e;
  }
};

// Free copies, less one fixed copy per component (the translation gauge) where no fixed vertex
// pins the component already.
Unknowns ChooseUnknowns(const Parameterization& param, const Eliminator& eliminator,
                        const std::vector<int>& component, int num_components,
                        const IntegrationOptions& options, int one) {
  const int num_faces = static_cast<int>(param.corner.size());
  const int num_copies = static_cast<int>(param.vertex_of.size());
  std::vector<bool> fixed(num_copies, false);
  std::vector<bool> component_fixed(num_components, false);
  {
    std::vector<int> component_of_copy(num_copies, -1);
    for (int f = 0; f < num_faces; ++f)
      for (int j = 0; j < 3; ++j) component_of_copy[param.corner[f][j]] = component[f];
    for (const auto& fixed_vertex : options.fixed_vertices)
      component_fixed[component_of_copy[fixed_vertex.first]] = true;
  }
  for (int f = 0; f < num_faces; ++f) {
    if (component_fixed[component[f]]) continue;
    for (int j = 0; j < 3 && !component_fixed[component[f]]; ++j) {
      const int c = param.corner[f][j];
      if (!eliminator.eliminated(c)) {
        fixed[c] = component_fixed[component[f]] = true;
      }
    }
  }
  Unknowns u;
  u.eliminator = &eliminator;
  u.num_copies = num_copies;
  u.one = one;
  u.column.assign(num_copies, -1);
  for (int c = 0; c < num_copies; ++c)
    if (!eliminator.eliminated(c) && !fixed[c]) u.column[c] = u.count++;
  return u;
}

// One face's 4 rows of the least-squares matrix A, sqrt(A_f) (grad u - alpha~, grad v - beta~):
// the columns they touch (the unknowns of the three corners' expressions, u and v each) with
// the 4 coefficients of each, and the right-hand side b_f minus the rows times the fixed values.
struct FaceRows {
  std::vector<int> cols;
  std::vector<double> rows;  // per entry of cols: its column of the face's 4 rows of A
  double b[4] = {0.0, 0.0, 0.0, 0.0};
};

void ComputeFaceRows(const TriMesh& mesh, const MeshGeometry& geometry,
                     const Parameterization& param,
                     const std::vector<std::array<int, 3>>& face_vertices, const Unknowns& unknowns,
                     int f, FaceRows* out) {
  Complex p[3];
  const auto q0 = mesh.point(mesh.vertex_handle(face_vertices[f][0]));
  for (int j = 0; j < 3; ++j) {
    const auto q = mesh.point(mesh.vertex_handle(face_vertices[f][j])) - q0;
    p[j] = geometry.ToLocal(f, Eigen::Vector3d(q[0], q[1], q[2]));
  }
  const double area = geometry.face_area[f];
  const double w = std::sqrt(area);
  std::vector<int>& cols = out->cols;
  std::vector<double>& rows = out->rows;
  cols.clear();
  rows.clear();
  double fixed_part[4] = {0.0, 0.0, 0.0, 0.0};  // rows of A times the fixed values
  for (int j = 0; j < 3; ++j) {
    // Hat-function gradient: i (p_{j+2} - p_{j+1}) / (2A), the opposite edge turned by +pi/2.
    const Complex G = Complex(0.0, 1.0) * (p[(j + 2) % 3] - p[(j + 1) % 3]) / (2.0 * area);
    Complex constant;
    const std::vector<LinearTerm> terms = unknowns.Expression(param.corner[f][j], &constant);
    if (constant != 0.0) {
      const double gr = w * G.real(), gi = w * G.imag();
      fixed_part[0] += gr * constant.real(), fixed_part[1] += gi * constant.real();
      fixed_part[2] += gr * constant.imag(), fixed_part[3] += gi * constant.imag();
    }
    for (const auto& [m, a] : terms) {
      const double gr = w * G.real(), gi = w * G.imag();
      // Column u of copy m, then column v: the four rows (grad u)_x, (grad u)_y, (grad v)_x,
      // (grad v)_y of psi = u + i v times a.
      const double cu[4] = {gr * a.real(), gi * a.real(), gr * a.imag(), gi * a.imag()};
      const double cv[4] = {-gr * a.imag(), -gi * a.imag(), gr * a.real(), gi * a.real()};
      for (int uv = 0; uv < 2; ++uv) {
        const int col = 2 * unknowns.column[m] + uv;
        const double* c = uv == 0 ? cu : cv;
        auto it = std::find(cols.begin(), cols.end(), col);
        if (it == cols.end()) {
          cols.push_back(col);
          rows.insert(rows.end(), c, c + 4);
        } else {
          double* dst = rows.data() + 4 * (it - cols.begin());
          for (int r = 0; r < 4; ++r) dst[r] += c[r];
        }
      }
    }
  }
  const Complex alpha = param.combed.alpha(f), beta = param.combed.beta(f);
  out->b[0] = w * alpha.real() - fixed_part[0];
  out->b[1] = w * alpha.imag() - fixed_part[1];
  out->b[2] = w * beta.real() - fixed_part[2];
  out->b[3] = w * beta.imag() - fixed_part[3];
}

// The normal equations N = A^T A (upper triangle) and rhs = A^T b, accumulated face by face:
// each face's rows touch only the unknowns of its corners' expressions, so its 4 x K block of A
// gives a dense K x K contribution to N, faster than assembling A and forming A^T A with Eigen's
// sparse product (docs/measurements.md). N's pattern is found first (the columns of every face,
// and per column the faces that touch it), so that the values go straight into N: a list of
// triplets for setFromTriplets (16 bytes per face contribution, before duplicates were summed)
// took more than the Poisson factor at the run's peak (benchmarks/README.md, "Peak memory").
void AssembleNormalEquations(const TriMesh& mesh, const MeshGeometry& geometry,
                             const Parameterization& param,
                             const std::vector<std::array<int, 3>>& face_vertices,
                             const Unknowns& unknowns, Eigen::SparseMatrix<double>* N,
                             Eigen::VectorXd* rhs) {
  const int num_faces = static_cast<int>(mesh.n_faces());
  const int n = 2 * unknowns.count;
  FaceRows face;
  // The columns of every face, and the faces of every column.
  std::vector<int> face_start(num_faces + 1, 0), face_cols;
  for (int f = 0; f < num_faces; ++f) {
    ComputeFaceRows(mesh, geometry, param, face_vertices, unknowns, f, &face);
    face_cols.insert(face_cols.end(), face.cols.begin(), face.cols.end());
    face_start[f + 1] = static_cast<int>(face_cols.size());
  }
  std::vector<int> col_start(n + 1, 0), col_faces(face_cols.size());
  for (int c : face_cols) ++col_start[c + 1];
  for (int c = 0; c < n; ++c) col_start[c + 1] += col_start[c];
  {
    std::vector<int> fill(col_start.begin(), col_start.end() - 1);
    for (int f = 0; f < num_faces; ++f)
      for (int e = face_start[f]; e < face_start[f + 1]; ++e) col_faces[fill[face_cols[e]]++] = f;
  }
  // Column j of the upper triangle: the rows i <= j of every face that touches j.
  std::vector<int> column_start(n + 1, 0), rows_of_columns, mark(n, -1);
  for (int j = 0; j < n; ++j) {
    for (int e = col_start[j]; e < col_start[j + 1]; ++e) {
      const int f = col_faces[e];
      for (int k = face_start[f]; k < face_start[f + 1]; ++k) {
        const int i = face_cols[k];
        if (i <= j && mark[i] != j) mark[i] = j, rows_of_columns.push_back(i);
      }
    }
    column_start[j + 1] = static_cast<int>(rows_of_columns.size());
    std::sort(rows_of_columns.begin() + column_start[j], rows_of_columns.end());
  }
  std::vector<int>().swap(face_cols);
  std::vector<int>().swap(col_faces);
  N->resize(n, n);
  N->resizeNonZeros(column_start[n]);
  int* outer = N->outerIndexPtr();
  int* inner = N->innerIndexPtr();
  double* values = N->valuePtr();
  std::copy(column_start.begin(), column_start.end(), outer);
  std::copy(rows_of_columns.begin(), rows_of_columns.end(), inner);
  std::vector<int>().swap(rows_of_columns);
  std::fill(values, values + outer[n], 0.0);
  // The values, face by face. Each face's rows are computed again rather than kept from the
  // first pass (that would be 4 doubles per entry of every face's column list); both passes
  // together are faster than the triplet list and setFromTriplets (docs/measurements.md).
  *rhs = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < num_faces; ++f) {
    ComputeFaceRows(mesh, geometry, param, face_vertices, unknowns, f, &face);
    const std::vector<int>& cols = face.cols;
    const double* bf = face.b;
    const size_t k = cols.size();
    for (size_t a = 0; a < k; ++a) {
      const double* ra = face.rows.data() + 4 * a;
      (*rhs)[cols[a]] += ra[0] * bf[0] + ra[1] * bf[1] + ra[2] * bf[2] + ra[3] * bf[3];
      for (size_t c = 0; c < k; ++c) {
        if (cols[c] < cols[a]) continue;  // upper triangle only
        const double* rc = face.rows.data() + 4 * c;
        int* at = std::lower_bound(inner + outer[cols[c]], inner + outer[cols[c] + 1], cols[a]);
        values[at - inner] += ra[0] * rc[0] + ra[1] * rc[1] + ra[2] * rc[2] + ra[3] * rc[3];
      }
    }
  }
}

// Seam constraints psi_g = i^k psi_f + t and the fixed values, eliminated exactly.
// The eliminator's variables: the copies, then one translation per seam edge, then `one`.
bool EliminateSeams(const Parameterization& param, const IntegrationOptions& options, int one,
                    Eliminator* eliminator_out, std::string* error) {
  Eliminator& eliminator = *eliminator_out;
  const int num_copies = static_cast<int>(param.vertex_of.size());
  const int num_translations = static_cast<int>(param.seams.size());
  for (int i = 0; i < num_translations; ++i) {
    const SeamEdge& s = param.seams[i];
    const Complex R = SeamRotation(param.n, s.shift);
    for (int j = 0; j < 2; ++j)  // psi_g - R psi_f - t = 0
      eliminator.AddConstraint({{s.g_side[j], 1.0}, {s.f_side[j], -R}, {num_copies + i, -1.0}});
  }
  for (const auto& [i, value] : options.fixed_translations) {
    if (i < 0 || i >= num_translations) {
      *error = "integration: fixed translation " + std::to_string(i) + " out of range";
      return false;
    }
    eliminator.AddConstraint({{num_copies + i, 1.0}, {one, -value}});
  }
  for (const auto& [c, value] : options.fixed_vertices) {
    if (c < 0 || c >= num_copies) {
      *error = "integration: fixed vertex " + std::to_string(c) + " out of range";
      return false;
    }
    eliminator.AddConstraint({{c, 1.0}, {one, -value}});
  }
  if (eliminator.inconsistent()) {
    *error = "integration: the fixed values contradict the seam constraints";
    return false;
  }
  return true;
}

// N's Cholesky factor (kept for later solves) and y = N^-1 rhs.
bool FactorAndSolve(const Eigen::SparseMatrix<double>& N, const Eigen::VectorXd& rhs,
                    Cholesky* cholesky_out, Eigen::VectorXd* y, std::string* error) {
  Cholesky& cholesky = *cholesky_out;
  // One AMD ordering: CHOLMOD's default also tries METIS and NESDIS and keeps the best, which
  // costs more than it saves here (docs/measurements.md).
  cholesky.cholmod().nmethods = 1;
  cholesky.cholmod().method[0].ordering = CHOLMOD_AMD;
  cholesky.compute(N);
  if (cholesky.info() != Eigen::Success) {
    *error = "integration: the Poisson system is not positive definite (cut mesh not a disk?)";
    return false;
  }
  *y = cholesky.solve(rhs);
  if (cholesky.info() != Eigen::Success || !y->allFinite()) {
    *error = "integration: the Poisson solve failed";
    return false;
  }
  return true;
}

}  // namespace

struct SeamlessSystem::Factor {
  Cholesky cholesky;
};

SeamlessSystem::~SeamlessSystem() = default;

IntegrationResult IntegrateField(const TriMesh& mesh, const MeshGeometry& geometry,
                                 const FrameField& field, const IntegrationOptions& options) {
  return SeamlessSystem(mesh, geometry, field, options).TakeResult();
}

Eigen::VectorXd SeamlessSystem::Solve(const Eigen::VectorXd& b) const {
  if (num_unknowns_ == 0) return Eigen::VectorXd::Zero(b.size());
  return factor_->cholesky.solve(b);
}

void SeamlessSystem::Evaluate(const Eigen::VectorXd& y, const std::vector<Complex>& component_shift,
                              std::vector<Complex>* uv) const {
  uv->assign(terms_.size(), Complex(0.0, 0.0));
  for (size_t c = 0; c < terms_.size(); ++c) {
    Complex z = constant_[c];
    for (const auto& [k, a] : terms_[c]) z += a * Complex(y[2 * k], y[2 * k + 1]);
    if (!component_shift.empty()) z += component_shift[component_of_copy_[c]];
    (*uv)[c] = z;
  }
}

SeamlessSystem::SeamlessSystem(const TriMesh& mesh, const MeshGeometry& geometry,
                               const FrameField& field, const IntegrationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  IntegrationResult& result = result_;
  const bool six = options.n == 6;
  if (options.n != 4 && !six) {
    result.error = "integration: n = " + std::to_string(options.n) + " (4 or 6 are supported)";
    return;
  }
  result.param.n = options.n;
  result.matchings = six ? ComputeSixFieldMatchings(mesh, geometry, field)
                         : ComputeMatchings(mesh, geometry, field);
  result.singularities = six ? ComputeSixFieldSingularities(mesh, geometry, field, result.matchings)
                             : ComputeSingularities(mesh, geometry, field, result.matchings);
  result.cut = ComputeCutGraph(mesh, result.singularities.vertex);
  auto lap = [last = start]() mutable {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last).count();
    last = now;
    return s;
  };
  result.topology_seconds = lap();
  Parameterization& param = result.param;
  const int num_faces = static_cast<int>(mesh.n_faces());
  std::vector<std::array<int, 3>> face_vertices(num_faces);
  for (const auto& fh : mesh.faces()) {
    int j = 0;
    for (const auto& vh : fh.vertices()) face_vertices[fh.idx()][j++] = vh.idx();
  }
  BuildCutMeshVertices(mesh, result.cut, face_vertices, &param);
  std::vector<int> component, component_seed;
  CombField(mesh, geometry, field, result.matchings, result.cut, options.scale, &param, &component,
            &component_seed);
  CollectSeams(mesh, geometry, result.matchings, result.cut, face_vertices, &param);
  const int num_copies = static_cast<int>(param.vertex_of.size());
  const int one = num_copies + static_cast<int>(param.seams.size());  // the constant 1
  Eliminator eliminator(one + 1, num_copies, one);
  if (!EliminateSeams(param, options, one, &eliminator, &result.error)) return;
  const Unknowns unknowns = ChooseUnknowns(param, eliminator, component,
                                           static_cast<int>(component_seed.size()), options, one);
  result.elimination_seconds = lap();

  Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * unknowns.count);
  if (unknowns.count > 0) {
    Eigen::SparseMatrix<double> N;
    Eigen::VectorXd rhs;
    AssembleNormalEquations(mesh, geometry, param, face_vertices, unknowns, &N, &rhs);
    result.assembly_seconds = lap();
    factor_ = std::make_unique<Factor>();
    if (!FactorAndSolve(N, rhs, &factor_->cholesky, &y, &result.error)) return;
  }
  result.factorization_seconds = lap();

  // Every copy's value, and its expression kept for later solves.
  param.uv.assign(num_copies, Complex(0.0, 0.0));
  terms_.resize(num_copies);
  constant_.assign(num_copies, Complex(0.0, 0.0));
  component_of_copy_.assign(num_copies, 0);
  for (int f = 0; f < num_faces; ++f)
    for (int j = 0; j < 3; ++j) component_of_copy_[param.corner[f][j]] = component[f];
  for (int c = 0; c < num_copies; ++c) {
    Complex constant;
    for (const auto& [m, a] : unknowns.Expression(c, &constant)) {
      param.uv[c] += a * Complex(y[2 * unknowns.column[m]], y[2 * unknowns.column[m] + 1]);
      terms_[c].emplace_back(unknowns.column[m], a);
    }
    param.uv[c] += constant;
    constant_[c] = constant;
  }
  num_unknowns_ = unknowns.count;
  num_components_ = static_cast<int>(component_seed.size());
  solution_ = std::move(y);
  result.ok = true;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ipvf
