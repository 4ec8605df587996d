// The proxy solve: a design on a decimated copy of the mesh, for a whole quad run in a fraction
// of the time. With quads asked for at a size much coarser than the triangles (a few tens of
// faces per quad), most of the run is the field solve on faces far finer than the field needs.
// The staged solve runs to the stopping test on a decimated copy of the solve mesh with a few
// faces per quad (src/mesh/mesh_decimation.h): max(faces_per_quad x quads asked for, min_faces)
// faces (ProxyOptions). By default (PipelineOptions::quads_on_proxy) the quads are made on it
// and placed on the input (src/quad/quad_projection.h); else its field, resampled to the solve
// mesh (src/field/field_resample.h), is where the solve on the mesh starts, at the next stage's
// smoothness weight, with the mesh's own stopping test.
//
// Feature curves (--align_sharp_edges, --align_boundary): the decimation keeps the followed
// chains (a chain vertex collapses only along its chain; the chains' ends never go; no edge
// longer than a quad edge, so that the faces along a curve resolve it at the quads' scale), and
// the proxy's feature constraints are made on it as on the mesh. Constraints from a file,
// strokes or curvature frames are not carried (docs/quads.md section 1b): with them, without
// the quad flags, or when the solve mesh has fewer than twice the proxy's faces, there is no
// proxy and the run is as before.
#ifndef IPVF_PIPELINE_PROXY_SOLVE_H_
#define IPVF_PIPELINE_PROXY_SOLVE_H_

#include <functional>
#include <string>

#include "pipeline/field_pipeline.h"

namespace ipvf {

// The proxy stage for the solve on `domain` from initial.field (see above); `progress` gets the
// proxy's stage lines, prefixed "proxy ". Skipped (used = false, `skipped` says why) without a
// quad-scale design, with constraints other than the feature curves', when the mesh is already
// that coarse, or when the proxy fails (a decimated face too degenerate for a frame, a failed
// solve).
// The quads asked for are counted on input's surface (area / L^2, L the design's quad edge).
ProxyResult SolveOnProxy(const ProxyOptions& proxy, const SolverOptions& options,
                         const StoppingTest& stopping, const FieldInputs& inputs,
                         const MeshInput& input, const ConstraintSet& constraints,
                         const SolveDomain& domain, const InitialFieldResult& initial,
                         const std::function<void(const std::string&)>& progress);

// The options of the solve on the mesh after a proxy: `options` with w_s at
// proxy.w_smooth_next, and exact Gauss-Newton steps (SolverOptions::reuse_factorization off).
// From the resampled field the first steps change J^T J too much for CG with the last factor:
// every CG attempt of the first stage on the mesh failed, and exact steps were faster
// (docs/quads.md section 1b). The proxy's own solve
// keeps the option as given. Without a proxy: `options`.
SolverOptions OptionsOnMesh(const ProxyResult& proxy, const SolverOptions& options);

}  // namespace ipvf

#endif  // IPVF_PIPELINE_PROXY_SOLVE_H_
