#include "integrate/matchings.h"

#include <cmath>

#include "field/curl_measure.h"

namespace ipvf {

Matchings ComputeMatchings(const TriMesh& mesh, const MeshGeometry& geometry,
                           const FrameField& field) {
  Matchings m;
  const size_t n = geometry.interior_edges.size();
  m.shift.resize(n);
  m.curl.resize(n);
  m.interior_index.assign(mesh.n_edges(), -1);
  for (size_t i = 0; i < n; ++i) {
    const InteriorEdge& e = geometry.interior_edges[i];
    m.interior_index[e.edge_index] = static_cast<int>(i);
    m.shift[i] = BestOrderPreservingShift(
        EdgeDirection(mesh, e), geometry.ToWorld(e.f, field.alpha(e.f)),
        geometry.ToWorld(e.f, field.beta(e.f)), geometry.ToWorld(e.g, field.alpha(e.g)),
        geometry.ToWorld(e.g, field.beta(e.g)), &m.curl[i]);
  }
  return m;
}

namespace {

// The index of every interior vertex of an n-field (n = 4 frames, n = 6 docs/n_polyvectors.md),
// whose vectors in counter-clockwise order are vector(face, j), j in 0..n-1 (vector j + n/2 is
// -vector j): the ring walk of ComputeSingularities, with the matchings' shifts, adding up the
// field's rotation over the n vectors against the transport.
template <typename Vector>
Singularities RingIndices(const TriMesh& mesh, int n, const MeshGeometry& geometry,
                          const Matchings& matchings, const Vector& vector) {
  Singularities s;
  for (const auto& vh : mesh.vertices()) {
    if (vh.is_boundary() || !vh.halfedge().is_valid()) continue;
    // Walk the one-ring counter-clockwise: the face after face(h) around v is face(opp(prev(h))).
    const auto start = vh.halfedge();
    auto h = start;
    int composed = 0;
    double rotation = 0.0;  // over all n vectors, radians
    double angle_sum = 0.0;
    int guard = 0;
    do {
      const auto next = h.prev().opp();
      const int fi = h.face().idx();
      // Corner angle of face(h) at v: between h (v -> w) and opp(prev(h)) (v -> x).
      const auto p = mesh.point(vh), a = mesh.point(h.to()), b = mesh.point(next.to());
      const TriMesh::Point da = a - p, db = b - p;
      angle_sum += std::atan2(OpenMesh::cross(da, db).norm(), OpenMesh::dot(da, db));
      // Transition face(h) -> face(next) across edge(prev(h)).
      const int ei = matchings.interior_index[h.prev().edge().idx()];
      const InteriorEdge& e = geometry.interior_edges[ei];
      const bool forward = e.f == fi;
      const int from = forward ? e.f : e.g, to = forward ? e.g : e.f;
      const int k = forward ? matchings.shift[ei] : (n - matchings.shift[ei]) % n;
      const std::complex<double> t = forward ? e.constants.t_fg : std::conj(e.constants.t_fg);
      for (int j = 0; j < n / 2; ++j)  // vectors j + n/2 rotate like j
        rotation += 2.0 * std::arg(vector(to, (j + k) % n) * std::conj(vector(from, j) * t));
      composed = (composed + k) % n;
      h = next;
    } while (h != start && ++guard < 1 << 20);
    const double defect = 2.0 * M_PI - angle_sum;
    const int index = static_cast<int>(std::lround((rotation + n * defect) / (2.0 * M_PI)));
    if (((index % n) + n) % n != composed) ++s.inconsistent;
    if (index != 0) {
      s.vertex.push_back(vh.idx());
      s.index.push_back(index);
      s.index_sum += index;
    }
  }
  return s;
}

}  // namespace

Singularities ComputeSingularities(const TriMesh& mesh, const MeshGeometry& geometry,
                                   const FrameField& field, const Matchings& matchings) {
  return RingIndices(mesh, 4, geometry, matchings,
                     [&](int f, int j) { return FrameVector(field, f, j); });
}

Matchings ComputeSixFieldMatchings(const TriMesh& mesh, const MeshGeometry& geometry,
                                   const FrameField& field) {
  Matchings m;
  const size_t n = geometry.interior_edges.size();
  m.shift.resize(n);
  m.curl.assign(n, 0.0);
  m.interior_index.assign(mesh.n_edges(), -1);
  for (size_t i = 0; i < n; ++i) {
    const InteriorEdge& e = geometry.interior_edges[i];
    m.interior_index[e.edge_index] = static_cast<int>(i);
    // The rotation of the cyclic 6-set that moves face f's vectors, transported to g, least
    // (docs/n_polyvectors.md section 6). The distance is the same for g -> f with 6 - k, so
    // the matching does not depend on the edge's direction (up to exact ties).
    double best_distance = INFINITY;
    for (int k = 0; k < 6; ++k) {
      double d = 0.0;
      for (int j = 0; j < 6; ++j)
        d += std::norm(SixFieldVector(field, e.g, (j + k) % 6) -
                       SixFieldVector(field, e.f, j) * e.constants.t_fg);
      if (d < best_distance) {
        best_distance = d;
        m.shift[i] = k;
      }
    }
  }
  return m;
}

Singularities ComputeSixFieldSingularities(const TriMesh& mesh, const MeshGeometry& geometry,
                                           const FrameField& field, const Matchings& matchings) {
  return RingIndices(mesh, 6, geometry, matchings,
                     [&](int f, int j) { return SixFieldVector(field, f, j); });
}

Singularities ComputeSixFieldSingularities(const TriMesh& mesh, const MeshGeometry& geometry,
                                           const FrameField& field) {
  return ComputeSixFieldSingularities(mesh, geometry, field,
                                      ComputeSixFieldMatchings(mesh, geometry, field));
}

SingularityChange CompareSingularities(const Singularities& before, const Singularities& after) {
  // Both vertex lists are increasing: one merge.
  SingularityChange change;
  size_t i = 0, j = 0;
  while (i < before.vertex.size() || j < after.vertex.size()) {
    if (j == after.vertex.size() ||
        (i < before.vertex.size() && before.vertex[i] < after.vertex[j])) {
      ++change.gone;
      ++i;
    } else if (i == before.vertex.size() || after.vertex[j] < before.vertex[i]) {
      ++change.born;
      ++j;
    } else {
      if (before.index[i] != after.index[j]) {
        ++change.gone;
        ++change.born;
      }
      ++i;
      ++j;
    }
  }
  return change;
}

}  // namespace ipvf
