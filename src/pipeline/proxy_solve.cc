#include "pipeline/proxy_solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "field/feature_constraints.h"
#include "field/field_resample.h"
#include "integrate/matchings.h"
#include "mesh/mesh_decimation.h"
#include "mesh/triangle_grid.h"

namespace ipvf {
namespace {

int SingularVertices(const TriMesh& mesh, const MeshGeometry& geometry, const FrameField& field) {
  return static_cast<int>(
      ComputeSingularities(mesh, geometry, field, ComputeMatchings(mesh, geometry, field))
          .vertex.size());
}

// What the decimation keeps: the followed chains' edges, their ends (corners, junctions, open
// ends) and one vertex of every closed chain, so that a loop cannot shrink away.
KeptFeatures KeptChains(const Features& features, const TriMesh& mesh) {
  KeptFeatures keep;
  keep.edge = features.feature_edge;
  keep.locked.assign(mesh.n_vertices(), false);
  for (const FeatureChain& chain : features.chains) {
    if (chain.vertices.empty()) continue;
    keep.locked[chain.vertices.front()] = true;
    keep.locked[chain.vertices.back()] = true;
  }
  return keep;
}

// The proxy's feature curves (the mesh's chains as the decimation kept them, with the mesh's
// options; every kept chain, however few edges it has left) and the constraints along them,
// made as on the mesh (AddFeatureConstraints, PrepareConstraints).
bool ProxyFeatures(const FieldInputs& inputs, const ConstraintSet& constraints,
                   const std::vector<bool>& proxy_feature_edge, ProxyResult* result,
                   std::string* error) {
  FeatureOptions options = inputs.features;
  options.window = constraints.features.window;
  options.min_chain_edges = 1;
  options.given_sharp = proxy_feature_edge;
  result->features = DetectFeatures(result->mesh, result->geometry, options);
  std::vector<RawConstraint> raw;
  AddFeatureConstraints(result->mesh, result->features, &raw);
  if (!PrepareConstraints(raw, result->geometry, "the proxy's feature constraints",
                          &result->constraints, error))
    return false;
  result->constrained.assign(result->geometry.num_faces(), false);
  for (const FaceConstraint& c : result->constraints) result->constrained[c.face] = true;
  return true;
}

// The resampled frames carry the mesh's labels, which need not match the proxy's constraints
// (made again on the proxy: AddFeatureConstraints picks the vector that follows the curve per
// face). Each constrained face's frame is relabelled by quarter turns, (alpha, beta) ->
// (beta, -alpha), so that alpha is the vector closest in direction to the constraint's: the
// same cross, only its labels change, so that the constraint term does not turn the frame.
void MatchLabelsToConstraints(const std::vector<FaceConstraint>& constraints, FrameField* field) {
  for (const FaceConstraint& c : constraints) {
    const std::complex<double> a = field->alpha(c.face), b = field->beta(c.face);
    const std::complex<double> turns[4][2] = {{a, b}, {b, -a}, {-a, -b}, {-b, a}};
    int best = 0;
    double best_cos = -INFINITY;
    for (int k = 0; k < 4; ++k) {
      const double cos = std::real(turns[k][0] * std::conj(c.alpha)) /
                         (std::abs(turns[k][0]) * std::abs(c.alpha) + 1e-300);
      if (cos > best_cos) best_cos = cos, best = k;
    }
    field->set(c.face, turns[best][0], turns[best][1]);
  }
}

// Why there is no proxy ("" when there is one); sets result->target_faces.
std::string WhyNoProxy(const ProxyOptions& proxy, const MeshInput& input,
                       const ConstraintSet& constraints, const SolveDomain& domain,
                       const DesignMesh& design, ProxyResult* result) {
  if (!design.active || !(design.length > 0.0)) return "no quad-scale design";
  // Constraints from the feature curves are made again on the proxy, whose decimation keeps the
  // curves (ProxyFeatures); the others do not carry over to a decimated copy well enough yet
  // (docs/quads.md, section 1b): dense frames conflict on the larger faces.
  const ConstraintSources& sources = constraints.sources;
  if (sources.user > 0 || sources.strokes > 0 || sources.curvature > 0)
    return "the solve has constraints from a file, strokes or curvature, which a decimated copy "
           "does not carry";
  // On the input's surface: a smoothed design copy has less area than the mesh.
  double area = 0.0;
  for (double a : input.geometry.face_area) area += a;
  const double quads = area / (design.length * design.length);
  result->target_faces = std::max(std::lround(proxy.faces_per_quad * quads), proxy.min_faces);
  if (static_cast<double>(domain.mesh.n_faces()) < 2.0 * static_cast<double>(result->target_faces))
    return "the mesh has fewer than twice the proxy's faces";
  return "";
}

// The decimated copy, its geometry and, with feature curves, its features and constraints.
bool BuildProxy(const FieldInputs& inputs, const ConstraintSet& constraints,
                const SolveDomain& domain, const DesignMesh& design, ProxyResult* result,
                std::string* error) {
  const bool features = !constraints.features.chains.empty();
  KeptFeatures keep = features ? KeptChains(constraints.features, domain.mesh) : KeptFeatures();
  // Faces no wider than a quad, so that the field along the curves is resolved at the quads'
  // scale (the constraints sit on the faces next to the curves).
  if (features) keep.max_edge_length = design.length;
  std::vector<bool> proxy_feature_edge;
  if (!DecimateMesh(domain.mesh, static_cast<size_t>(result->target_faces), &result->mesh, error,
                    features ? &keep : nullptr, &proxy_feature_edge) ||
      !ComputeMeshGeometry(result->mesh, &result->geometry, error) ||
      (features && !ProxyFeatures(inputs, constraints, proxy_feature_edge, result, error)))
    return false;
  result->constrained.resize(result->geometry.num_faces(), false);  // none without features
  return true;
}

// The staged solve on the proxy from the initial field, each proxy face taking that of the
// mesh face closest to its centroid (an exact search, src/mesh/triangle_grid.h).
void SolveProxy(const SolverOptions& options, const StoppingTest& stopping,
                const SolveDomain& domain, const InitialFieldResult& initial,
                const std::vector<int>& to_mesh,
                const std::function<void(const std::string&)>& progress, ProxyResult* result) {
  const DesignMesh& design = initial.design;
  InitialFieldResult on_proxy;
  on_proxy.design.active = true;
  on_proxy.design.cancel_pairs = design.cancel_pairs;
  on_proxy.design.length = design.length;
  on_proxy.field =
      ResampleField(domain.geometry, initial.field, result->geometry, to_mesh, nullptr);
  MatchLabelsToConstraints(result->constraints, &on_proxy.field);
  const SolveDomain proxy_domain{result->mesh, result->geometry, result->constraints,
                                 result->constrained};
  StoppingTest proxy_stopping = stopping;
  proxy_stopping.curl_max = 0.0;  // the strict test is the mesh's to pass
  auto proxy_progress = [&](const std::string& line) {
    if (progress) progress("proxy " + line);
  };
  result->solve = SolveField(options, proxy_stopping, proxy_domain, on_proxy, proxy_progress);
}

// Proxy -> mesh: each mesh face takes the field of the proxy face closest to its centroid; the
// singularity counts of the report.
void HandBack(const SolverOptions& options, const SolveDomain& domain,
              const InitialFieldResult& initial, const std::vector<int>& to_proxy,
              ProxyResult* result) {
  result->warm_start = ResampleField(result->geometry, result->solve.field, domain.geometry,
                                     to_proxy, &result->repaired_faces);
  result->w_smooth_next = result->solve.report.stages.back().w_smooth * options.smoothness_decay;
  result->singularities_initial = SingularVertices(domain.mesh, domain.geometry, initial.field);
  result->singularities_proxy =
      SingularVertices(result->mesh, result->geometry, result->solve.field);
  result->singularities_warm_start =
      SingularVertices(domain.mesh, domain.geometry, result->warm_start);
}

}  // namespace

ProxyResult SolveOnProxy(const ProxyOptions& proxy, const SolverOptions& options,
                         const StoppingTest& stopping, const FieldInputs& inputs,
                         const MeshInput& input, const ConstraintSet& constraints,
                         const SolveDomain& domain, const InitialFieldResult& initial,
                         const std::function<void(const std::string&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  ProxyResult result;
  if (proxy.faces_per_quad <= 0.0) return result;
  result.skipped = WhyNoProxy(proxy, input, constraints, domain, initial.design, &result);
  if (!result.skipped.empty()) return result;
  std::string error;
  if (!BuildProxy(inputs, constraints, domain, initial.design, &result, &error)) {
    result.skipped = error;
    result.seconds = since(start);
    return result;
  }
  result.decimation_seconds = since(start);
  const TriangleGrid mesh_grid(domain.mesh);
  const TriangleGrid proxy_grid(result.mesh);
  const std::vector<int> to_mesh = ClosestFaces(mesh_grid, result.mesh);
  const std::vector<int> to_proxy = ClosestFaces(proxy_grid, domain.mesh);
  SolveProxy(options, stopping, domain, initial, to_mesh, progress, &result);
  if (!result.solve.report.ok || result.solve.report.stages.empty()) {
    result.skipped = "the solve on the proxy failed (" + result.solve.report.error + ")";
    result.seconds = since(start);  // spent all the same (report.json's field_seconds)
    return result;
  }
  HandBack(options, domain, initial, to_proxy, &result);
  result.used = true;
  result.seconds = since(start);
  return result;
}

SolverOptions OptionsOnMesh(const ProxyResult& proxy, const SolverOptions& options) {
  SolverOptions on_mesh = options;
  if (!proxy.used) return on_mesh;
  on_mesh.w_smooth = proxy.w_smooth_next;
  on_mesh.reuse_factorization = false;
  return on_mesh;
}

}  // namespace ipvf
