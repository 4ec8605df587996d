#include "pipeline/proxy_solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>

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

}  // namespace

ProxyResult SolveOnProxy(const ProxyOptions& proxy, const SolverOptions& options,
                         const StoppingTest& stopping, const MeshInput& input,
                         const SolveDomain& domain, const InitialFieldResult& initial,
                         const std::function<void(const std::string&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  ProxyResult result;
  if (proxy.faces_per_quad <= 0.0) return result;
  const DesignMesh& design = initial.design;
  if (!design.active || !(design.length > 0.0)) {
    result.skipped = "no quad-scale design";
    return result;
  }
  // Constraints do not carry over to a decimated copy well enough (docs/quads.md, section 1b):
  // bands along sharp edges are bevelled away, dense frames conflict on the larger faces.
  if (!domain.constraints.empty()) {
    result.skipped = "the solve has constraints, which a decimated copy does not carry";
    return result;
  }
  // On the input's surface: a smoothed design copy has less area than the mesh.
  double area = 0.0;
  for (double a : input.geometry.face_area) area += a;
  const double quads = area / (design.length * design.length);
  result.target_faces = std::max(std::lround(proxy.faces_per_quad * quads), proxy.min_faces);
  if (static_cast<double>(domain.mesh.n_faces()) < 2.0 * static_cast<double>(result.target_faces)) {
    result.skipped = "the mesh has fewer than twice the proxy's faces";
    return result;
  }
  std::string error;
  if (!DecimateMesh(domain.mesh, static_cast<size_t>(result.target_faces), &result.mesh, &error) ||
      !ComputeMeshGeometry(result.mesh, &result.geometry, &error)) {
    result.skipped = error;
    result.seconds = since(start);
    return result;
  }
  result.decimation_seconds = since(start);

  // Mesh -> proxy: each proxy face takes the initial field of the mesh face closest to its
  // centroid (an exact search, src/mesh/triangle_grid.h).
  const TriangleGrid mesh_grid(domain.mesh);
  const TriangleGrid proxy_grid(result.mesh);
  const std::vector<int> to_mesh = ClosestFaces(mesh_grid, result.mesh);
  const std::vector<int> to_proxy = ClosestFaces(proxy_grid, domain.mesh);
  InitialFieldResult on_proxy;
  on_proxy.design.active = true;
  on_proxy.design.cancel_pairs = design.cancel_pairs;
  on_proxy.design.length = design.length;
  on_proxy.field = ResampleField(domain.geometry, initial.field, result.geometry, to_mesh, nullptr);

  // No constraints on the proxy (there is no proxy with constraints, above).
  const std::vector<FaceConstraint> no_constraints;
  const std::vector<bool> free_faces(result.geometry.num_faces(), false);
  const SolveDomain proxy_domain{result.mesh, result.geometry, no_constraints, free_faces};
  StoppingTest proxy_stopping = stopping;
  proxy_stopping.curl_max = 0.0;  // the strict test is the mesh's to pass
  auto proxy_progress = [&](const std::string& line) {
    if (progress) progress("proxy " + line);
  };
  result.solve = SolveField(options, proxy_stopping, proxy_domain, on_proxy, proxy_progress);
  if (!result.solve.report.ok || result.solve.report.stages.empty()) {
    result.skipped = "the solve on the proxy failed (" + result.solve.report.error + ")";
    result.seconds = since(start);  // spent all the same (report.json's field_seconds)
    return result;
  }

  // Proxy -> mesh: each mesh face takes the field of the proxy face closest to its centroid.
  result.warm_start = ResampleField(result.geometry, result.solve.field, domain.geometry, to_proxy,
                                    &result.repaired_faces);
  result.w_smooth_next = result.solve.report.stages.back().w_smooth * options.smoothness_decay;
  result.singularities_initial = SingularVertices(domain.mesh, domain.geometry, initial.field);
  result.singularities_proxy = SingularVertices(result.mesh, result.geometry, result.solve.field);
  result.singularities_warm_start =
      SingularVertices(domain.mesh, domain.geometry, result.warm_start);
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
