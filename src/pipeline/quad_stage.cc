#include <algorithm>
#include <chrono>
#include <cstdio>
#include <tuple>

#include "pipeline/field_pipeline.h"
#include "quad/quad_relaxation.h"

namespace ipvf {

namespace {

// One run of ComputeQuads: the first rounding, then the retries while the written mesh has
// defects, then the stage's times.
class QuadStage {
 public:
  QuadStage(const IntegerGridOptions& grid_options, const MeshInput& input,
            const Features& features, const SolveDomain& domain, const FrameField& field,
            const std::function<void(const std::string&)>& progress, const QuadPlacement& placement)
      : start_(std::chrono::steady_clock::now()),
        input_(input),
        features_(features),
        domain_(domain),
        field_(field),
        progress_(progress),
        placement_(placement),
        placed_(placement.design != nullptr && placement.surface != nullptr),
        mesh_(placed_ ? *placement.surface : input.mesh),
        options_(MeshOptions(grid_options, input, features)) {}

  QuadResult Run() {
    result_.ran = true;
    result_.error = Attempt(options_);
    if (!result_.ok) return std::move(result_);
    Retry();
    // Everything of the stage but the kept tracing and relaxation
    // (QuadExtractionReport::seconds, QuadRelaxReport::seconds), which report.json gives apart.
    result_.grid.seconds = Elapsed() - result_.report.seconds - result_.relax.seconds;
    result_.grid.solves = solves_;
    result_.grid.roundings = roundings_;
    if (progress_) progress_(RelaxationLine());
    return std::move(result_);
  }

 private:
  // Rounded where the field was solved; the quad size is in the mesh's lengths, and the quads
  // are traced on the mesh (same faces, same UVs).
  static IntegerGridOptions MeshOptions(const IntegerGridOptions& grid_options,
                                        const MeshInput& input, const Features& features) {
    IntegerGridOptions options = grid_options;
    if (!(options.mean_edge_length > 0.0))
      options.mean_edge_length = input.geometry.mean_edge_length;
    for (const FeatureChain& chain : features.chains) options.aligned_chains.push_back(chain.edges);
    if (!(options.surface_area > 0.0))
      for (double a : input.geometry.face_area) options.surface_area += a;
    return options;
  }

  // The quad edge asked for, in the mesh's lengths (ChooseScale in integer_grid_map.cc).
  static double QuadEdge(const IntegerGridOptions& o) {
    return QuadEdgeLength(o.target_quads, o.quad_size, o.mean_edge_length, o.surface_area);
  }

  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  int InputEulerCharacteristic() const {
    return static_cast<int>(mesh_.n_vertices()) - static_cast<int>(mesh_.n_edges()) +
           static_cast<int>(mesh_.n_faces());
  }

  // One rounding and the quad mesh it gives, finished as it would be written: traced, placed
  // (on placement.surface, when given), relaxed and checked (QuadDefects). The kept one is the
  // first with the fewest defects in the written mesh, then in the tracing away from the
  // boundary (a coarser scale has fewer boundary polygons on an open mesh, which is no reason
  // to take it), then in all: the tracing's own count (QuadExtractionReport::Defects) includes
  // what its clean-up removed before writing (dangling lines, pillows, digons). Each rounding
  // gets what is left of the safety cap as its own. `sizing`: the field is first scaled by its
  // factors (finer quads around the defects). Returns the rounding's error, or "".
  std::string Attempt(const IntegerGridOptions& o, const DetailSizing* sizing = nullptr) {
    IntegerGridOptions capped = o;
    if (o.time_limit_s > 0.0) capped.time_limit_s = std::max(o.time_limit_s - Elapsed(), 1e-9);
    IntegerGridMap grid =
        ComputeIntegerGridMap(domain_.mesh, domain_.geometry,
                              sizing ? ScaleField(field_, sizing->factor) : field_, capped);
    solves_ += grid.solves;
    ++roundings_;
    if (sizing) {
      grid.finer_faces = sizing->refined_faces;
      grid.finer_max_factor = sizing->max_factor;
    }
    result_.time_limit_hit |= grid.time_limit_hit;
    if (!grid.ok) return grid.error;
    QuadMesh quads;
    const QuadExtractionReport report = ExtractQuads(input_.mesh, grid.rounded.param, &quads);
    QuadProjectionReport projection;
    if (placed_) projection = Place(&quads);
    const QuadRelaxReport relax = RelaxQuads(mesh_, SurfaceFeatureEdges(), options_.relax, &quads);
    const QuadDefects defects = MeasureQuadDefects(quads, InputEulerCharacteristic());
    if (progress_) progress_(RoundingLine(o, sizing, report, defects));
    const auto key = [](const QuadDefects& d, const QuadExtractionReport& r) {
      return std::make_tuple(d.Count(), r.Defects(/*interior_only=*/true), r.Defects());
    };
    if (!result_.ok || key(defects, report) < key(result_.defects, result_.report)) {
      result_.ok = true;
      result_.grid = std::move(grid);
      result_.quads = std::move(quads);
      result_.report = report;
      result_.projection = projection;
      result_.relax = relax;
      result_.defects = defects;
    }
    return std::string();
  }

  // While the written quad mesh has defects, round again, at most options.max_retries times (a
  // count, never a clock: the same quads on every machine):
  //  - first to the nearest integers, without the flip check, which is greedy too and on some
  //    meshes ends with more defects than the nearest rounding (benchmarks/README.md);
  //  - then at a scale 2% or 4% off the one asked for (at most 8% more or fewer quads; the
  //    count is approximate anyway), which rounds every quantity from another fraction and
  //    often folds less (ours: the paper, §6 "Integer rounding", applies Bommes et al. 2009's
  //    rounding once), in the order of the distance from the asked scale;
  //  - last, with quads finer around the defects of the best so far (detail_sizing.h), where
  //    the surface has detail smaller than a quad (docs/quads.md section 8). Last, so that a
  //    run that any of the others makes clean is the same as without it.
  // The safety cap (options.time_limit_s, from the quad stage's start) stops the retries too,
  // and says so (time_limit_hit).
  void Retry() {
    std::vector<IntegerGridOptions> retries;
    if (options_.avoid_flips) {
      IntegerGridOptions nearest = options_;
      nearest.avoid_flips = false;
      retries.push_back(nearest);
    }
    for (double factor : {1.02, 0.98, 1.04, 0.96}) {
      IntegerGridOptions other = options_;
      other.scale_factor = factor;
      retries.push_back(other);
    }
    for (size_t k = 0; k <= retries.size() && static_cast<int>(k) < options_.max_retries; ++k) {
      if (result_.defects.Count() == 0) break;
      if (options_.time_limit_s > 0.0 && Elapsed() >= options_.time_limit_s) {
        result_.time_limit_hit = true;
        break;
      }
      if (k < retries.size()) {
        Attempt(retries[k]);
      } else if (options_.sizing.enabled) {
        std::vector<Eigen::Vector3d> points;
        for (const QuadDefect& d : result_.defects.where) points.push_back(d.position);
        const DetailSizing sizing = ComputeDetailSizing(
            domain_.mesh, domain_.geometry, QuadEdge(options_), points, options_.sizing);
        if (sizing.refined_faces > 0) Attempt(options_, &sizing);
      }
    }
  }

  // Quads made on the proxy go onto the surface, those on its feature curves onto the surface's.
  QuadProjectionReport Place(QuadMesh* quads) const {
    std::vector<bool> on_feature(quads->vertices.size(), false);
    for (size_t v = 0; v < on_feature.size(); ++v)
      on_feature[v] = OnFeatureCurve(input_.mesh, features_.feature_edge, *quads, v);
    return ProjectQuadsOnto(*placement_.design, *placement_.surface, quads, on_feature,
                            SurfaceFeatureEdges());
  }

  const std::vector<bool>& SurfaceFeatureEdges() const {
    static const std::vector<bool> kNone;
    if (!placed_) return features_.feature_edge;
    return placement_.feature_edge ? *placement_.feature_edge : kNone;
  }

  std::string RoundingLine(const IntegerGridOptions& o, const DetailSizing* sizing,
                           const QuadExtractionReport& report, const QuadDefects& defects) const {
    char finer[96] = "";
    if (sizing)
      std::snprintf(finer, sizeof(finer), ", finer by up to x%.2f on %d faces", sizing->max_factor,
                    sizing->refined_faces);
    char line[384];
    std::snprintf(line, sizeof(line),
                  "quads: rounding %d (%s, scale x%.2f%s): %d quads, %d defects in the written "
                  "mesh (%d in the tracing, %d away from the boundary), %.2fs",
                  roundings_, o.avoid_flips ? "flip check" : "nearest", o.scale_factor, finer,
                  report.quads, defects.Count(), report.Defects(),
                  report.Defects(/*interior_only=*/true), Elapsed());
    return line;
  }

  std::string RelaxationLine() const {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "quads: %s%d relaxation sweeps (%.2fs), mean corner-angle deviation %.2f deg",
                  placed_ ? "placed on the mesh, " : "", result_.relax.sweeps,
                  result_.relax.seconds, result_.relax.angle_deviation_after);
    return line;
  }

  const std::chrono::steady_clock::time_point start_;
  const MeshInput& input_;
  const Features& features_;
  const SolveDomain& domain_;
  const FrameField& field_;
  const std::function<void(const std::string&)>& progress_;
  const QuadPlacement& placement_;
  const bool placed_;
  const TriMesh& mesh_;  // where the quads end: input.mesh, or placement.surface
  const IntegerGridOptions options_;
  QuadResult result_;
  int solves_ = 0, roundings_ = 0;
};

}  // namespace

QuadResult ComputeQuads(const IntegerGridOptions& grid_options, const MeshInput& input,
                        const Features& features, const SolveDomain& domain,
                        const FrameField& field,
                        const std::function<void(const std::string&)>& progress,
                        const QuadPlacement& placement) {
  return QuadStage(grid_options, input, features, domain, field, progress, placement).Run();
}

}  // namespace ipvf
