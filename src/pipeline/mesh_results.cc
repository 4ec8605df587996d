#include "field/field_transfer.h"
#include "pipeline/field_pipeline.h"

namespace ipvf {

const TriMesh& ResultsMesh(const FieldRun& run) {
  return run.quads_on_proxy ? run.proxy.mesh : run.input.mesh;
}

const MeshGeometry& ResultsGeometry(const FieldRun& run) {
  return run.quads_on_proxy ? run.proxy.geometry : run.input.geometry;
}

MeshResults ResultsOnMesh(const FieldRun& run) {
  const MeshInput& input = run.input;
  MeshResults r;
  r.on_proxy = run.quads_on_proxy;
  r.field = run.solve.field;
  r.integration = run.solve.integration;
  r.measures = run.solve.measures;
  if (run.quad.ok) r.grid = run.quad.grid;
  if (run.quads_on_proxy) {  // the proxy's own results: nothing to carry
    r.diagnostics = DiagnoseOn(run.proxy.mesh, run.proxy.geometry, run.proxy.constrained, r.field,
                               run.initial.n);
    return r;
  }
  if (run.initial.has_copy()) {
    const FaceTransfer back(run.initial.design.mesh, run.initial.design.geometry, input.mesh,
                            input.geometry);
    r.field = back.Gradients(r.field);
    if (r.integration.ok) {
      r.integration.param.combed = back.Gradients(r.integration.param.combed);
      r.measures = MeasureParameterization(input.mesh, input.geometry, r.integration.param);
    }
    if (run.quad.ok) {
      r.grid.seamless.param.combed = back.Gradients(r.grid.seamless.param.combed);
      r.grid.rounded.param.combed = back.Gradients(r.grid.rounded.param.combed);
      r.grid.seamless_measures =
          MeasureParameterization(input.mesh, input.geometry, r.grid.seamless.param);
      r.grid.rounded_measures =
          MeasureParameterization(input.mesh, input.geometry, r.grid.rounded.param);
    }
  }
  r.diagnostics =
      DiagnoseOn(input.mesh, input.geometry, run.constraints.constrained, r.field, run.initial.n);
  return r;
}

}  // namespace ipvf
