// ipvf: integrable frame field on a triangle mesh (Diamanti et al. 2015).
//   ipvf --mesh=M --output_dir=D [--constraints=C | --constraints_dmat=B,BC]
//        [--init_field=F.rawfield] [--flagfile=configs/paper.flags]
// Flags -> PipelineOptions (each flag's default is the library's, src/pipeline/run_pipeline.h)
// -> RunPipeline -> the files of src/report/run_outputs.h (initial_field.rawfield first, then
// field.rawfield, param.obj/.ply, singularities.sings, seams.txt, igm.obj and quads.obj/.ply
// with the quad flags, constraints.txt, run.flags, report.json) and, with --render, the
// pictures -> the exit code (ExitCode in src/pipeline/run_pipeline.h; the README's table):
// 0 success; 1 bad input or flags (nothing written); 2 the solve or integration failed
// numerically (the field so far is written); 3 the stopping test not met; 4 the quad stage hit
// --quad_time_limit_s; 5 the quad stage failed or its quad mesh has defects.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pipeline/run_pipeline.h"
#include "render/render_results.h"
#include "render/render_scene.h"
#include "report/run_outputs.h"
#include "solve/solver_options.h"
#include "tools/flag_help.h"
#include "util/blas_threads.h"

// Every flag's default is the library's (src/pipeline/run_pipeline.h): one place defines each.
namespace {
const ipvf::PipelineOptions kPipeline;
const ipvf::FieldInputs& kInputs = kPipeline.inputs;
const ipvf::SolverOptions& kSolver = kPipeline.solver;
}  // namespace

// ---- Inputs and outputs ----
DEFINE_string(mesh, "", "Input triangle mesh (.obj, .off, .ply, .stl).");
DEFINE_string(output_dir, "", "Folder for the results (created if missing).");
DEFINE_string(constraints, "",
              "Constraint file: per line 'face_id ax ay az [bx by bz]', world coordinates, the "
              "directions iso-lines should follow; '#' comments; 0-based face ids.");
DEFINE_string(constraints_dmat, "",
              "libigl DMAT pair 'B.dmat,BC.dmat' (#b x 1 face ids, #b x 6 vectors), or one "
              "#b x 7 DMAT [face id, a, b] (or #F x 7 [constrained 0/1, a, b]).");
DEFINE_int32(constraints_dmat_level, kInputs.constraints_dmat_level,
             "2: a DMAT row constrains both vectors; 1: only the first (libigl tutorial 510).");
DEFINE_string(init_field, "",
              "Field to start from instead of the computed initial field: a Directional .rawfield, "
              "or a Myles et al. 2014 benchmark .ffield.");
DEFINE_string(init_field_convention, kInputs.init_field_convention,
              "gradient: --init_field holds gradient vectors (as ipvf writes them); isoline: it "
              "holds iso-line directions and is rotated by pi/2 like constraints.");
DEFINE_bool(quiet, false, "No progress lines.");
DEFINE_bool(repair, false,
            "Repair a defective mesh instead of rejecting it: remove faces that repeat a vertex, "
            "zero-area and duplicate faces, split non-manifold vertices, drop components with "
            "fewer than --repair_min_component_faces faces; one warning line per repair.");
DEFINE_int32(repair_min_component_faces, kInputs.repair.min_component_faces,
             "--repair: components with fewer faces are dropped (0: none).");
DEFINE_double(quad_size, kInputs.quad_size,
              "Integer-grid map (igm.obj): quad edge length in mean edge lengths (0: none).");
DEFINE_int64(target_quads, kInputs.target_quads,
             "Integer-grid map (igm.obj) with about this many quads (0: none).");
DEFINE_string(design_smoothing, "auto",
              "With --quad_size or --target_quads: design the field on a copy of the mesh "
              "smoothed for the quad edge length L (smoothing time c L^2, this c); auto: the "
              "smallest of 0, 0.25, 0.5, 1 whose initial field has no two singularities closer "
              "than L/2; 0: on the mesh itself.");
DEFINE_string(strokes, "",
              "Strokes drawn on the surface (text: 'p x y z' or 'b face u v' per point, 'stroke' "
              "between strokes): partial constraints along them on every face they cross.");
DEFINE_double(init_noise, kInputs.init_noise,
              "Noise in the initial guess (paper Fig. 10): each free face's vectors move by this "
              "fraction of their length in a random direction; in [0, 1), 0 none.");
DEFINE_uint32(init_noise_seed, kInputs.init_noise_seed, "Seed of --init_noise.");
DEFINE_double(curvature_constraints, kInputs.curvature_fraction,
              "Full-frame constraints along the principal curvature directions on this fraction "
              "of the most anisotropic faces (paper Fig. 8; 0: none).");
DEFINE_double(curvature_min_anisotropy, kInputs.curvature_min_anisotropy,
              "--curvature_constraints: only faces with |k1 - k2| / (|k1| + |k2|) above this.");
DEFINE_double(align_sharp_edges, kInputs.features.sharp_angle_deg,
              "Sharp edges (dihedral angle above this many degrees; 0: off) become iso-lines: "
              "constraints on the faces next to them, and with quads, quad edges along them.");
DEFINE_bool(align_boundary, kInputs.features.boundary,
            "Boundary edges become iso-lines (constraints on the boundary faces, and with quads, "
            "quad edges along the boundary).");
DEFINE_int32(feature_min_chain_edges, kInputs.features.min_chain_edges,
             "--align_sharp_edges: sharp chains with fewer edges are ignored (counted).");
DEFINE_double(feature_corner_angle, kInputs.features.corner_angle_deg,
              "A feature curve turning by more than this many degrees at a vertex ends there "
              "(a corner).");
DEFINE_bool(cancel_singularity_pairs, kInputs.cancel_pairs,
            "With --quad_size or --target_quads: cancel +/- singularity pairs closer than a quad "
            "edge in the field designed for the quad scale, and clusters closer than a quad edge "
            "whose indices sum to -1/4, 0 or +1/4.");
DEFINE_double(proxy_faces_per_quad, kPipeline.proxy.faces_per_quad,
              "With --quad_size or --target_quads on a mesh with more than twice this many "
              "faces per quad: the field is first solved on a decimated copy with this many "
              "faces per quad, and the solve on the mesh starts from its field (0: off).");
DEFINE_bool(quads_on_proxy, kPipeline.quads_on_proxy,
            "With a proxy: make the integer-grid map and the quads on the proxy and place the "
            "quads on the mesh (param.obj, igm.obj and field.rawfield are then the proxy's); "
            "false: solve on the mesh from the proxy's field and make them on the mesh.");
DEFINE_int64(proxy_min_faces, kPipeline.proxy.min_faces,
             "--proxy_faces_per_quad: the proxy has at least this many faces.");
DEFINE_double(quad_time_limit_s, kPipeline.quad_time_limit_s,
              "Safety cap of the quad stage in seconds, not a budget (<= 0: none): when hit, "
              "what is left of the rounding is rounded to the nearest integers at once, no "
              "retry starts, and the run says so and exits with 4.");
DEFINE_int32(
    quad_relax_sweeps, kPipeline.grid.relax.sweeps,
    "With the quad flags: at most this many sweeps of the relaxation that squares the quads' "
    "corners over the surface after extraction (0: the integer-grid map's positions).");
DEFINE_bool(quad_refine_at_defects, kPipeline.grid.sizing.enabled,
            "With the quad flags: when every other rounding leaves defects, round once more "
            "with finer quads: at least 2x within two quad edges of them, and up to 3x wherever "
            "the surface normal turns by more than 60 degrees within a quad edge.");
DEFINE_bool(write_ply, true,
            "Also write param.ply (and quads.ply with the quad flags): the same meshes as ASCII "
            "PLY with per-corner texture coordinates, which MeshLab reads.");
DEFINE_bool(render, false,
            "Also write pictures (field.png, param.png, uv.png, uv.svg, thumbnail.png; "
            "OSMesa, no display needed).");
DEFINE_int32(render_size, 800, "--render: pixels per square 3D view (16 to 8192).");
DEFINE_string(render_view, "",
              "--render: one view instead of front and back: front, back, left, right, top, "
              "bottom, or the direction x,y,z the camera looks along.");

// ---- Energy weights (paper Eq. 16-23; defaults = paper §5) ----
DEFINE_int32(n, kSolver.n,
             "The field's symmetry: 4, a frame field (the paper); 6, a 6-field, three line fields "
             "summing to zero (docs/n_polyvectors.md): field.rawfield with N = 6, param.obj with "
             "Cartesian UVs of the triangular lattice, indices in sixths. For now --n=6 takes "
             "--constraints (a constraint's first vector fixes a line family; a second one, the "
             "next) but not strokes, curvature or feature constraints, --init_field, quads or "
             "--render.");
DEFINE_double(w_smooth, kSolver.w_smooth, "w_s, smoothness (Eq. 18), initial value.");
DEFINE_double(w_polycurl, kSolver.w_polycurl,
              "w_p, PolyCurl (Eq. 19): dc0 weighted w_p^2, dc2 w_p.");
DEFINE_double(w_polyquotient, kSolver.w_polyquotient, "w_q, PolyQuotient (Eq. 21).");
DEFINE_double(w_barrier, kSolver.w_barrier, "w_b, geometric-order barrier (Eq. 22).");
DEFINE_double(barrier_s, kSolver.barrier_s,
              "s, where the barrier starts to act (Eq. 22); with --quad_size or --target_quads "
              "and not given: 0.7 (squarer quads, paper Fig. 11).");
DEFINE_double(w_matched_curl, kSolver.w_matched_curl,
              "w_m: the curl under the field's order-preserving matchings, switched on late in "
              "the run once the matchings have settled (a departure from the paper, which has "
              "no such term; needs the stopping test). 0 = off (configs/paper.flags). With "
              "--quad_size or --target_quads and not given: 0.");
DEFINE_int32(matched_curl_settle, kSolver.matched_curl_settle,
             "Stages in a row with no flipped face and an unchanged singularity count before "
             "the matched curl is switched on (or the paper's test holds).");
DEFINE_bool(matched_curl_flip_free, kSolver.matched_curl_flip_free,
            "Only stages with no flipped face count as settled for the matched curl; false: "
            "earlier where flips stay long, sometimes with more singularities (benchmarks).");
DEFINE_double(w_constraint, kSolver.w_constraint, "w_cn, constraint closeness (Eq. 23).");
DEFINE_string(partial_constraints, ipvf::Name(kSolver.partial_constraints),
              "What a partial constraint holds: vector (alpha pulled to the constraint vector, "
              "length included: Eq. 23 and the authors' code) or direction (alpha's direction "
              "only; its length regularized like a free face's).");
DEFINE_double(w_regularization, kSolver.w_regularization,
              "w_r, regularization of free faces (Eq. 23).");
DEFINE_double(
    w_regularization_unconstrained, kSolver.w_regularization_unconstrained,
    "w_r when no face is constrained (paper §5 uses 1; see solver_options.h for why 1e-5).");

// ---- Schedule ----
DEFINE_int32(iterations_per_stage, kSolver.iterations_per_stage,
             "Accepted steps per stage (one Ceres Solve).");
DEFINE_double(smoothness_decay, kSolver.smoothness_decay,
              "w_s is multiplied by this between stages (paper: 0.5).");
DEFINE_int32(max_iterations, kSolver.max_iterations,
             "Accepted steps in total (the stopping test usually ends a run sooner).");
DEFINE_bool(stopping_test, kPipeline.stopping.enabled,
            "Integrate after every stage and stop when no face is flipped and the mean Poisson "
            "error is below --stop_poisson_error (paper §5).");
// DEPARTURE FROM THE PAPER (§5 "Implementation details": stop when nothing is flipped and the
// mean Poisson error is below 1e-3): by default the largest curl must be below 1e-3 too, with
// the matched curl (README departure 11; benchmarks/README.md, "The matched curl and the strict
// test by default").
DEFINE_double(stop_curl, kPipeline.stopping.curl_max,
              "Strict stopping test: also the largest relative order-preserving curl (edges "
              "between two constrained faces left out) below this; 0: the paper's test alone "
              "(configs/paper.flags). With --quad_size or --target_quads and not given: 0.");
DEFINE_double(stop_poisson_error, kPipeline.stopping.poisson_error,
              "Mean Poisson error threshold of the stopping test (paper: 1e-3; 5e-3 = no visible "
              "misalignment).");

// ---- Ceres ----
DEFINE_string(minimizer, ipvf::Name(kSolver.minimizer),
              "dogleg or levenberg_marquardt (Ceres' trust region), or gauss_newton (the paper's "
              "Gauss-Newton with backtracking line search, on CHOLMOD with one symbolic analysis "
              "per run).");
DEFINE_string(linear_solver, ipvf::Name(kSolver.linear_solver),
              "sparse_normal_cholesky, cgnr, dense_qr or dense_normal_cholesky (tiny meshes).");
DEFINE_string(sparse_linear_algebra_library, ipvf::Name(kSolver.sparse_linear_algebra_library),
              "suite_sparse, eigen_sparse or cx_sparse.");
DEFINE_string(ordering, ipvf::Name(kSolver.ordering),
              "Fill-reducing order for sparse Cholesky: amd (Ceres' default) or metis (nested "
              "dissection of the face graph, one ordering group per face).");
DEFINE_double(initial_trust_region_radius, kSolver.initial_trust_region_radius,
              "Large: Gauss-Newton steps.");
DEFINE_int32(num_threads, kSolver.num_threads, "Threads for Jacobian evaluation (0 = all cores).");
DEFINE_bool(hand_coded_jacobians, kSolver.hand_coded_jacobians,
            "false: autodiff Jacobians (slower, same values).");
DEFINE_double(function_tolerance, kSolver.function_tolerance,
              "Ceres' relative cost-change convergence test.");
DEFINE_bool(reuse_factorization, kSolver.reuse_factorization,
            "--minimizer=gauss_newton: seek each step by CG preconditioned with the last "
            "Cholesky factor; refactorize only when CG needs more than --max_cg_iterations.");
DEFINE_int32(max_cg_iterations, kSolver.max_cg_iterations,
             "--minimizer=gauss_newton: CG iterations before refactorizing.");
DEFINE_double(cg_tolerance, kSolver.cg_tolerance,
              "--minimizer=gauss_newton: CG stops at |N d + g| <= cg_tolerance |g|.");
DEFINE_double(max_step_growth, kSolver.max_step_growth,
              "--minimizer=gauss_newton: after a full step accepted at once, try 2x, 4x, ... up "
              "to this factor while the cost falls (1 = off).");
DEFINE_bool(release_factor_between_stages, kSolver.release_factor_between_stages,
            "--minimizer=gauss_newton: free the factor of J^T J during each stage's integration "
            "(lower peak memory; each stage then starts with an exact step, a new "
            "factorization).");
DEFINE_int32(blas_threads, 1,
             "Threads of CHOLMOD's dense kernels: OpenBLAS, and with 1 also CHOLMOD's OpenMP "
             "loops (0 = the libraries' defaults). 1 measured fastest on 2 cores: see "
             "benchmarks/README.md.");

namespace {

// False with the message of the first flag that is not one of its choices.
bool OptionsFromFlags(ipvf::SolverOptions* options, std::string* error) {
  ipvf::SolverOptions& o = *options;
  o.w_smooth = FLAGS_w_smooth;
  o.w_polycurl = FLAGS_w_polycurl;
  o.w_polyquotient = FLAGS_w_polyquotient;
  o.w_barrier = FLAGS_w_barrier;
  o.barrier_s = FLAGS_barrier_s;
  o.w_constraint = FLAGS_w_constraint;
  o.w_matched_curl = FLAGS_w_matched_curl;
  o.matched_curl_settle = FLAGS_matched_curl_settle;
  o.matched_curl_flip_free = FLAGS_matched_curl_flip_free;
  o.w_regularization = FLAGS_w_regularization;
  o.w_regularization_unconstrained = FLAGS_w_regularization_unconstrained;
  o.iterations_per_stage = FLAGS_iterations_per_stage;
  o.smoothness_decay = FLAGS_smoothness_decay;
  o.max_iterations = FLAGS_max_iterations;
  if (!ipvf::Parse(FLAGS_minimizer, &o.minimizer, error) ||
      !ipvf::Parse(FLAGS_linear_solver, &o.linear_solver, error) ||
      !ipvf::Parse(FLAGS_sparse_linear_algebra_library, &o.sparse_linear_algebra_library, error) ||
      !ipvf::Parse(FLAGS_ordering, &o.ordering, error) ||
      !ipvf::Parse(FLAGS_partial_constraints, &o.partial_constraints, error))
    return false;
  o.initial_trust_region_radius = FLAGS_initial_trust_region_radius;
  o.num_threads = FLAGS_num_threads;
  o.hand_coded_jacobians = FLAGS_hand_coded_jacobians;
  o.function_tolerance = FLAGS_function_tolerance;
  o.reuse_factorization = FLAGS_reuse_factorization;
  o.max_cg_iterations = FLAGS_max_cg_iterations;
  o.cg_tolerance = FLAGS_cg_tolerance;
  o.max_step_growth = FLAGS_max_step_growth;
  o.release_factor_between_stages = FLAGS_release_factor_between_stages;
  return true;
}

// The flags this file defines, with their effective values.
std::map<std::string, std::string> EffectiveFlags() {
  std::vector<gflags::CommandLineFlagInfo> all;
  gflags::GetAllFlags(&all);
  std::map<std::string, std::string> flags;
  for (const auto& f : all)
    if (f.filename.find("tools/ipvf.cc") != std::string::npos) flags[f.name] = f.current_value;
  return flags;
}

int Fail(const std::string& message) {
  std::fprintf(stderr, "ipvf: %s\n", message.c_str());
  return 1;
}

// The stopping-test, render and quad flags (the solver's are in OptionsFromFlags).
bool CheckRunFlags(std::string* error) {
  auto fail = [&](const std::string& message) {
    *error = message;
    return false;
  };
  if (FLAGS_mesh.empty()) return fail("--mesh is required");
  if (FLAGS_output_dir.empty()) return fail("--output_dir is required");
  if (FLAGS_n != 4 && FLAGS_n != 6)
    return fail("--n must be 4 (frames) or 6 (6-fields) (got " + std::to_string(FLAGS_n) + ")");
  if (FLAGS_n == 6) {
    // What the 6-field path does not have yet (docs/n_polyvectors.md, "Status").
    const std::pair<bool, const char*> unsupported[] = {
        {!FLAGS_strokes.empty(), "--strokes"},
        {!FLAGS_init_field.empty(), "--init_field"},
        {FLAGS_curvature_constraints > 0.0, "--curvature_constraints"},
        {FLAGS_align_sharp_edges > 0.0 || FLAGS_align_boundary,
         "--align_sharp_edges/--align_boundary"},
        {FLAGS_quad_size > 0.0 || FLAGS_target_quads > 0, "--quad_size/--target_quads"},
        {FLAGS_render, "--render"}};
    for (const auto& [given, flag] : unsupported)
      if (given) return fail(std::string("--n=6 does not support ") + flag + " yet");
  }
  if (!(FLAGS_stop_curl >= 0.0) || !std::isfinite(FLAGS_stop_curl))
    return fail("--stop_curl must be >= 0 (got " + std::to_string(FLAGS_stop_curl) + ")");
  if (!(FLAGS_stop_poisson_error > 0.0) || !std::isfinite(FLAGS_stop_poisson_error))
    return fail("--stop_poisson_error must be > 0 (got " +
                std::to_string(FLAGS_stop_poisson_error) + ")");
  if (FLAGS_blas_threads < 0)
    return fail("--blas_threads must be >= 0 (got " + std::to_string(FLAGS_blas_threads) + ")");
  if (!(FLAGS_quad_size >= 0.0) || !std::isfinite(FLAGS_quad_size))
    return fail("--quad_size must be >= 0 (got " + std::to_string(FLAGS_quad_size) + ")");
  if (FLAGS_target_quads < 0)
    return fail("--target_quads must be >= 0 (got " + std::to_string(FLAGS_target_quads) + ")");
  if (std::isnan(FLAGS_quad_time_limit_s)) return fail("--quad_time_limit_s must be a number");
  if (!(FLAGS_proxy_faces_per_quad == 0.0 ||
        (FLAGS_proxy_faces_per_quad >= 1.0 && std::isfinite(FLAGS_proxy_faces_per_quad))))
    return fail("--proxy_faces_per_quad must be 0 (off) or a number >= 1");
  if (FLAGS_proxy_min_faces < 4)
    return fail("--proxy_min_faces must be >= 4 (got " + std::to_string(FLAGS_proxy_min_faces) +
                ")");
  if (FLAGS_quad_relax_sweeps < 0)
    return fail("--quad_relax_sweeps must be >= 0 (got " + std::to_string(FLAGS_quad_relax_sweeps) +
                ")");
  return true;
}

// The inputs of the field stage (mesh, constraints, initial field, quad design, features).
bool InputsFromFlags(ipvf::FieldInputs* inputs, std::string* error) {
  auto fail = [&](const std::string& message) {
    *error = message;
    return false;
  };
  if (FLAGS_constraints_dmat_level != 1 && FLAGS_constraints_dmat_level != 2)
    return fail("--constraints_dmat_level must be 1 or 2 (got " +
                std::to_string(FLAGS_constraints_dmat_level) + ")");
  if (FLAGS_init_field_convention != "gradient" && FLAGS_init_field_convention != "isoline")
    return fail("--init_field_convention must be gradient or isoline (got '" +
                FLAGS_init_field_convention + "')");
  double design_smoothing = -1.0;  // auto
  if (FLAGS_design_smoothing != "auto") {
    char* end = nullptr;
    design_smoothing = std::strtod(FLAGS_design_smoothing.c_str(), &end);
    if (end == FLAGS_design_smoothing.c_str() || *end != '\0' || !(design_smoothing >= 0.0) ||
        !std::isfinite(design_smoothing))
      return fail("--design_smoothing must be auto or a number >= 0 (got '" +
                  FLAGS_design_smoothing + "')");
  }
  inputs->mesh_path = FLAGS_mesh;
  if (FLAGS_repair_min_component_faces < 0)
    return fail("--repair_min_component_faces must be >= 0");
  inputs->repair.enabled = FLAGS_repair;
  inputs->repair.min_component_faces = FLAGS_repair_min_component_faces;
  inputs->constraints_path = FLAGS_constraints;
  if (!FLAGS_constraints_dmat.empty()) {
    const size_t comma = FLAGS_constraints_dmat.find(',');
    if (comma == std::string::npos) {
      inputs->constraints_b_path = FLAGS_constraints_dmat;  // one #b x 7 table
    } else if (comma == 0 || comma + 1 == FLAGS_constraints_dmat.size()) {
      return fail("--constraints_dmat must be 'B.dmat,BC.dmat' or one 'C.dmat' (got '" +
                  FLAGS_constraints_dmat + "')");
    } else {
      inputs->constraints_b_path = FLAGS_constraints_dmat.substr(0, comma);
      inputs->constraints_bc_path = FLAGS_constraints_dmat.substr(comma + 1);
    }
  }
  inputs->constraints_dmat_level = FLAGS_constraints_dmat_level;
  inputs->init_field_path = FLAGS_init_field;
  inputs->init_field_convention = FLAGS_init_field_convention;
  inputs->quad_size = FLAGS_quad_size;
  inputs->target_quads = FLAGS_target_quads;
  inputs->design_smoothing = design_smoothing;
  inputs->cancel_pairs = FLAGS_cancel_singularity_pairs;
  if (!(FLAGS_align_sharp_edges >= 0.0 && FLAGS_align_sharp_edges < 180.0))
    return fail("--align_sharp_edges must be in [0, 180) degrees (got " +
                std::to_string(FLAGS_align_sharp_edges) + ")");
  if (FLAGS_feature_min_chain_edges < 1) return fail("--feature_min_chain_edges must be >= 1");
  if (!(FLAGS_feature_corner_angle > 0.0 && FLAGS_feature_corner_angle <= 180.0))
    return fail("--feature_corner_angle must be in (0, 180] degrees");
  inputs->strokes_path = FLAGS_strokes;
  if (FLAGS_curvature_constraints != 0.0 &&
      !(FLAGS_curvature_constraints > 0.0 && FLAGS_curvature_constraints <= 1.0))
    return fail("--curvature_constraints must be in (0, 1] (got " +
                std::to_string(FLAGS_curvature_constraints) + ")");
  if (!(FLAGS_curvature_min_anisotropy >= 0.0 && FLAGS_curvature_min_anisotropy < 1.0))
    return fail("--curvature_min_anisotropy must be in [0, 1)");
  inputs->curvature_fraction = FLAGS_curvature_constraints;
  if (!(FLAGS_init_noise >= 0.0 && FLAGS_init_noise < 1.0))
    return fail("--init_noise must be in [0, 1) (got " + std::to_string(FLAGS_init_noise) + ")");
  inputs->init_noise = FLAGS_init_noise;
  inputs->init_noise_seed = FLAGS_init_noise_seed;
  inputs->curvature_min_anisotropy = FLAGS_curvature_min_anisotropy;
  inputs->features.sharp_angle_deg = FLAGS_align_sharp_edges;
  inputs->features.boundary = FLAGS_align_boundary;
  inputs->features.min_chain_edges = FLAGS_feature_min_chain_edges;
  inputs->features.corner_angle_deg = FLAGS_feature_corner_angle;
  return true;
}

// --help's groups (tools/flag_help.h); a flag of this file in none is listed under "Other".
const std::vector<ipvf::FlagGroup> kHelpGroups = {
    {"Input",
     {"mesh", "constraints", "constraints_dmat", "constraints_dmat_level", "strokes",
      "curvature_constraints", "curvature_min_anisotropy", "align_sharp_edges", "align_boundary",
      "feature_min_chain_edges", "feature_corner_angle", "init_field", "init_field_convention",
      "init_noise", "init_noise_seed", "repair", "repair_min_component_faces"}},
    {"Field (the energy of paper Eq. 16-23)",
     {"n", "w_smooth", "w_polycurl", "w_polyquotient", "w_barrier", "barrier_s", "w_constraint",
      "partial_constraints", "w_regularization", "w_regularization_unconstrained", "w_matched_curl",
      "matched_curl_settle", "matched_curl_flip_free"}},
    {"Solve (schedule and minimizer)",
     {"iterations_per_stage", "smoothness_decay", "max_iterations", "minimizer", "linear_solver",
      "sparse_linear_algebra_library", "ordering", "initial_trust_region_radius",
      "hand_coded_jacobians", "function_tolerance", "reuse_factorization", "max_cg_iterations",
      "cg_tolerance", "max_step_growth", "release_factor_between_stages"}},
    {"Integration and the stopping test", {"stopping_test", "stop_curl", "stop_poisson_error"}},
    {"Quads",
     {"target_quads", "quad_size", "design_smoothing", "cancel_singularity_pairs",
      "proxy_faces_per_quad", "proxy_min_faces", "quads_on_proxy", "quad_relax_sweeps",
      "quad_refine_at_defects", "quad_time_limit_s"}},
    {"Output", {"output_dir", "write_ply", "render", "render_size", "render_view", "quiet"}},
    {"Runtime", {"num_threads", "blas_threads"}},
};

// Flags -> the pipeline's options; false with one line naming the flag.
bool PipelineOptionsFromFlags(ipvf::PipelineOptions* options, std::string* error) {
  if (!CheckRunFlags(error) || !InputsFromFlags(&options->inputs, error)) return false;
  if (!OptionsFromFlags(&options->solver, error)) {
    *error = "--" + *error;
    return false;
  }
  options->solver.n = FLAGS_n;
  options->stopping.enabled = FLAGS_stopping_test;
  options->stopping.poisson_error = FLAGS_stop_poisson_error;
  options->stopping.curl_max = FLAGS_stop_curl;
  options->proxy.faces_per_quad = FLAGS_proxy_faces_per_quad;
  options->proxy.min_faces = FLAGS_proxy_min_faces;
  options->quads_on_proxy = FLAGS_quads_on_proxy;
  options->grid.relax.sweeps = FLAGS_quad_relax_sweeps;
  options->grid.sizing.enabled = FLAGS_quad_refine_at_defects;
  options->quad_time_limit_s = FLAGS_quad_time_limit_s;
  // Given on the command line or in a flag file: quad mode leaves them as they are.
  auto given = [](const char* flag) {
    return !gflags::GetCommandLineFlagInfoOrDie(flag).is_default;
  };
  options->given.barrier_s = given("barrier_s");
  options->given.stop_curl = given("stop_curl");
  options->given.w_matched_curl = given("w_matched_curl");
  return true;
}

// The flags of this file with the values the run used (quad mode's defaults applied), for
// run.flags and report.json: rerunning with --flagfile=run.flags gives the same run.
std::map<std::string, std::string> RunFlags(const ipvf::PipelineOptions& options) {
  const ipvf::PipelineOptions used = ipvf::EffectiveOptions(options);
  std::map<std::string, std::string> flags = EffectiveFlags();
  auto number = [](double v) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.17g", v);
    return std::string(text);
  };
  flags["barrier_s"] = number(used.solver.barrier_s);
  flags["stop_curl"] = number(used.stopping.curl_max);
  flags["w_matched_curl"] = number(used.solver.w_matched_curl);
  return flags;
}

// The pipeline's hooks: progress lines on stdout (unless --quiet), warnings on stderr, and the
// output folder with the initial field once the inputs are known to be good.
ipvf::PipelineHooks MakeHooks(const std::string& dir) {
  ipvf::PipelineHooks hooks;
  hooks.progress = [](const std::string& line) {
    if (!FLAGS_quiet) std::printf("ipvf: %s\n", line.c_str()), std::fflush(stdout);
  };
  hooks.warning = [](const std::string& line) {
    std::fprintf(stderr, "ipvf: warning: %s\n", line.c_str());
  };
  hooks.prepared = [dir](const ipvf::FieldRun& run, std::string* message) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
      *message = dir + ": cannot create the output folder (" + ec.message() + ")";
      return false;
    }
    return ipvf::WriteInitialField(run.input, run.initial, dir, message);
  };
  return hooks;
}

// The output files, and with --render the pictures; their names go to `files`.
bool WriteOutputs(const ipvf::PipelineOptions& options, const ipvf::RenderOptions& render,
                  const ipvf::FieldRun& run, double seconds, const std::string& dir,
                  std::vector<std::string>* files, std::string* error) {
  ipvf::OutputOptions output;
  output.write_ply = FLAGS_write_ply;
  if (!ipvf::WriteRunOutputs(ipvf::EffectiveOptions(options).inputs, run, output, RunFlags(options),
                             seconds, dir, files, error))
    return false;
  if (!FLAGS_render) return true;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> pictures;
  if (!ipvf::RenderResults(ipvf::SceneFromRun(run), render, dir, &pictures, error)) return false;
  files->insert(files->end(), pictures.begin(), pictures.end());
  if (!FLAGS_quiet)
    std::printf("ipvf: pictures in %.2fs\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return true;
}

// The summary lines, where the results went, and the outcome; returns the exit code.
int Finish(const ipvf::FieldRun& run, double seconds, const std::string& dir,
           const std::vector<std::string>& files) {
  for (const ipvf::SummaryLine& line : ipvf::RunSummaryLines(run, seconds, FLAGS_quad_time_limit_s))
    std::fprintf(line.to_stderr ? stderr : stdout, "ipvf: %s\n", line.text.c_str());
  std::string names;
  for (const std::string& f : files) names += (names.empty() ? "" : ", ") + f;
  std::printf("ipvf: results in %s (%s)\n",
              std::filesystem::absolute(dir).lexically_normal().c_str(), names.c_str());
  const ipvf::RunOutcome outcome = ipvf::Outcome(run);
  if (outcome.code != ipvf::ExitCode::kSuccess)
    std::fprintf(stderr, "ipvf: %s (exit code %d)\n", outcome.reason.c_str(),
                 static_cast<int>(outcome.code));
  return static_cast<int>(outcome.code);
}

const char kUsage[] =
    "ipvf: integrable frame fields on triangle meshes, their seamless parameterization and quads\n"
    "  ipvf --mesh=M --output_dir=D [--constraints=C | --constraints_dmat=B,BC] "
    "[--target_quads=N | --quad_size=S] [--flagfile=configs/paper.flags]";

}  // namespace

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  gflags::SetUsageMessage(kUsage);
  // Ceres logs a 20-line dump of the residual block at WARNING when an evaluation gives NaN;
  // ipvf reports the fault itself in one line, so only glog ERRORs are shown unless the user
  // passes --minloglevel=0.
  FLAGS_minloglevel = google::GLOG_ERROR;
  if (ipvf::ParseFlagsWithHelp(&argc, &argv, "tools/ipvf.cc", kUsage, kHelpGroups)) return 0;
  google::InitGoogleLogging(argv[0]);
  FLAGS_logtostderr = true;
  if (argc > 1)
    return Fail(std::string("unexpected argument '") + argv[1] + "' (flags are --name=value)");

  std::string error;
  ipvf::RenderOptions render;
  ipvf::PipelineOptions options;
  if (!PipelineOptionsFromFlags(&options, &error) ||
      !ipvf::MakeRenderOptions(FLAGS_render_size, FLAGS_render_view, &render, &error))
    return Fail(error);
  ipvf::SetBlasThreads(FLAGS_blas_threads);

  ipvf::FieldRun run;
  if (!ipvf::RunPipeline(options, MakeHooks(FLAGS_output_dir), &run, &error)) return Fail(error);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<std::string> files;
  if (!WriteOutputs(options, render, run, seconds, FLAGS_output_dir, &files, &error))
    return Fail(error);
  return Finish(run, seconds, FLAGS_output_dir, files);
}
