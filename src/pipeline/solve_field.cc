#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "integrate/singularity_pairs.h"
#include "pipeline/field_pipeline.h"

namespace ipvf {

SolveDomain DomainOf(const MeshInput& input, const ConstraintSet& constraints,
                     const InitialFieldResult& initial) {
  const bool copy = initial.has_copy();
  return {copy ? initial.design.mesh : input.mesh, copy ? initial.design.geometry : input.geometry,
          initial.solve_constraints, constraints.constrained, initial.n};
}

FieldDiagnostics DiagnoseOn(const TriMesh& mesh, const MeshGeometry& geometry,
                            const std::vector<bool>& constrained, const FrameField& field, int n) {
  FieldDiagnostics d;
  if (n == 6) {
    d.curl = SummarizeCurl(geometry, SixFieldCurl(mesh, geometry, field), constrained);
    d.has_terms = false;
  } else {
    d.curl = SummarizeCurl(geometry, OrderPreservingCurl(mesh, geometry, field), constrained);
    d.terms = ComputeTermMeasures(geometry, field);
  }
  d.length = FieldLengthStats(field, constrained);
  d.min_orientation = INFINITY;
  for (int f = 0; f < field.num_faces(); ++f) {
    d.min_orientation = std::min(d.min_orientation, field.orientation(f));
    d.reversed_faces += field.orientation(f) <= 0.0;
  }
  return d;
}

FieldDiagnostics Diagnose(const SolveDomain& domain, const FrameField& field) {
  return DiagnoseOn(domain.mesh, domain.geometry, domain.constrained, field, domain.n);
}

IntegrationSummary IntegrateAndMeasure(const SolveDomain& domain, const FrameField& field,
                                       IntegrationResult* result, ParamMeasures* measures) {
  IntegrationSummary summary;
  IntegrationOptions options;
  options.n = domain.n;
  *result = IntegrateField(domain.mesh, domain.geometry, field, options);
  summary.ok = result->ok;
  summary.seconds = result->seconds;
  summary.topology_seconds = result->topology_seconds;
  summary.elimination_seconds = result->elimination_seconds;
  summary.assembly_seconds = result->assembly_seconds;
  summary.factorization_seconds = result->factorization_seconds;
  summary.singularities = static_cast<int>(result->singularities.vertex.size());
  summary.index_sum = result->singularities.index_sum;
  if (result->ok) {
    const auto t0 = std::chrono::steady_clock::now();
    *measures = MeasureParameterization(domain.mesh, domain.geometry, result->param);
    summary.measures = *measures;
    summary.measure_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return summary;
}

namespace {

// Paper §5 "Implementation details": no inversions and a small mean Poisson residual.
bool MeetsPaperTest(const IntegrationSummary& integration, const StoppingTest& stopping) {
  return integration.ok && integration.measures.flipped_faces == 0 &&
         integration.measures.poisson_mean < stopping.poisson_error;
}
// With --stop_curl, also a curl-free field on every edge (constrained pairs left out).
bool MeetsStoppingTest(const IntegrationSummary& integration, const CurlStats& curl,
                       const StoppingTest& stopping) {
  return MeetsPaperTest(integration, stopping) &&
         (stopping.curl_max <= 0.0 || curl.max_unconstrained_pairs < stopping.curl_max);
}

// One run of SolveField: the staged solver, with the stopping test after every stage
// (OnStage) and the schedule's switches between stages (BetweenStages).
class FieldSolve {
 public:
  FieldSolve(const SolverOptions& options, const StoppingTest& stopping, const SolveDomain& domain,
             const InitialFieldResult& initial,
             const std::function<void(const std::string&)>& progress, const FrameField& first)
      : options_(options),
        stopping_(stopping),
        domain_(domain),
        initial_(initial),
        progress_(progress),
        first_(first),
        matched_curl_(options.w_matched_curl > 0.0 && stopping.enabled && domain.n == 4),
        cancel_pairs_(initial.design.active && initial.design.cancel_pairs) {}

  SolveResult Run() {
    result_.field = first_;
    result_.stop_curl = stopping_.curl_max;
    // The singularities of the stage before (of the starting field before the first stage),
    // for the births and cancellations of each stage.
    if (stopping_.enabled)
      previous_ =
          domain_.n == 6
              ? ComputeSixFieldSingularities(domain_.mesh, domain_.geometry, first_)
              : ComputeSingularities(domain_.mesh, domain_.geometry, first_,
                                     ComputeMatchings(domain_.mesh, domain_.geometry, first_));
    StageEditor editor;
    if (cancel_pairs_ || matched_curl_)
      editor = [this](int next_stage, FrameField* field, StageControl* control) {
        BetweenStages(next_stage, field, control);
      };
    result_.report = StagedSolver(options_).Solve(
        domain_.geometry, domain_.constraints, &result_.field,
        [this](const StageReport& s, const FrameField& field) { return OnStage(s, field); },
        editor);
    // The returned field is the starting one when no stage ran.
    if (result_.report.stages.empty()) result_.field = first_;
    IntegrateLastIfNotYet();
    return std::move(result_);
  }

 private:
  // After every stage: its diagnostics and, with the stopping test, its integration, births
  // and the settling of the matchings; one progress line. Returns whether to go on.
  bool OnStage(const StageReport& s, const FrameField& field) {
    result_.stage_diagnostics.push_back(Diagnose(domain_, field));
    FieldDiagnostics& d = result_.stage_diagnostics.back();
    bool met = false;
    if (stopping_.enabled) {
      IntegrateStage(field, &d.integration);
      met = MeetsStoppingTest(d.integration, d.curl, stopping_);
      TrackSettling(d.integration);
    }
    if (progress_) progress_(StageLine(s, d));
    result_.stopping_test_met = met;
    return !met;
  }

  void IntegrateStage(const FrameField& field, IntegrationSummary* summary) {
    *summary = IntegrateAndMeasure(domain_, field, &result_.integration, &result_.measures);
    if (!summary->ok) return;
    const SingularityChange change =
        CompareSingularities(previous_, result_.integration.singularities);
    summary->singularities_born = change.born;
    summary->singularities_gone = change.gone;
    previous_ = result_.integration.singularities;
  }

  // The matched curl (SolverOptions::w_matched_curl) is switched on once the matchings have
  // settled: a stage ended with no flipped face (unless matched_curl_flip_free is false) and
  // the same singularity count as the stage before, `matched_curl_settle` times in a row; or
  // the paper's test holds (and --stop_curl does not, or the run would have ended).
  void TrackSettling(const IntegrationSummary& integration) {
    const bool flip_free = integration.ok && integration.measures.flipped_faces == 0;
    paper_test_met_ = MeetsPaperTest(integration, stopping_);
    settled_stages_ = (flip_free || !options_.matched_curl_flip_free) &&
                              integration.singularities == last_singularities_
                          ? settled_stages_ + 1
                          : 0;
    last_singularities_ = integration.singularities;
  }

  std::string StageLine(const StageReport& s, const FieldDiagnostics& d) const {
    char line[512];
    int n = std::snprintf(line, sizeof(line),
                          "stage %2d  w_s %.3g  steps %d (total %d)  energy %.4e -> %.4e  "
                          "max curl %.2e  %.2fs",
                          s.stage, s.w_smooth, s.accepted_steps, s.total_accepted_steps,
                          s.start.Total(), s.end.Total(), d.curl.max, s.seconds);
    if (stopping_.enabled && n > 0 && n < static_cast<int>(sizeof(line)))
      std::snprintf(line + n, sizeof(line) - n, "  | flips %d  Poisson %.2e  sings %d (+%d -%d)",
                    d.integration.measures.flipped_faces, d.integration.measures.poisson_mean,
                    d.integration.singularities, d.integration.singularities_born,
                    d.integration.singularities_gone);
    return line;
  }

  // Between stages: with the quad-scale design, the close +/- pairs and clusters that the
  // smoothness term brought back are cancelled again; the matched curl goes on once the
  // matchings settled.
  void BetweenStages(int next_stage, FrameField* field, StageControl* control) {
    if (cancel_pairs_) {
      const SolveDomain& d = domain_;
      const double length = initial_.design.length;
      result_.pair_cancellations +=
          CancelSingularityPairs(d.mesh, d.geometry, d.constrained, length, field).cancelled +
          CancelSingularityClusters(d.mesh, d.geometry, d.constrained, length, field)
              .cancelled_clusters;
    }
    if (matched_curl_ && !control->matched_curl &&
        (paper_test_met_ || settled_stages_ >= options_.matched_curl_settle)) {
      control->matched_curl = true;
      result_.matched_curl_stage = next_stage;
    }
  }

  // The field returned must be the one integrated: integrate again only if the last stage was
  // not (stopping test off, or no stage ran).
  void IntegrateLastIfNotYet() {
    if (stopping_.enabled && result_.stage_diagnostics.size() == result_.report.stages.size() &&
        !result_.report.stages.empty())
      return;
    const IntegrationSummary integration =
        IntegrateAndMeasure(domain_, result_.field, &result_.integration, &result_.measures);
    result_.stopping_test_met =
        MeetsStoppingTest(integration, Diagnose(domain_, result_.field).curl, stopping_);
  }

  const SolverOptions& options_;
  const StoppingTest& stopping_;
  const SolveDomain& domain_;
  const InitialFieldResult& initial_;
  const std::function<void(const std::string&)>& progress_;
  const FrameField& first_;
  const bool matched_curl_, cancel_pairs_;
  SolveResult result_;
  Singularities previous_;
  int settled_stages_ = 0, last_singularities_ = -1;
  bool paper_test_met_ = false;
};

}  // namespace

SolveResult SolveField(const SolverOptions& options, const StoppingTest& stopping,
                       const SolveDomain& domain, const InitialFieldResult& initial,
                       const std::function<void(const std::string&)>& progress,
                       const FrameField* start) {
  return FieldSolve(options, stopping, domain, initial, progress, start ? *start : initial.field)
      .Run();
}

}  // namespace ipvf
