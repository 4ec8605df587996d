#include "pipeline/run_pipeline.h"

#include <gtest/gtest.h>

namespace ipvf {
namespace {

// A finished run with the stopping test met and, when `quads`, a quad mesh without defects.
FieldRun GoodRun(bool quads) {
  FieldRun run;
  run.solve.report.ok = true;
  run.solve.integration.ok = true;
  run.solve.stopping_test_met = true;
  if (quads) {
    run.quad.ran = true;
    run.quad.ok = true;
    run.quad.defects.empty = false;
  }
  return run;
}

TEST(RunPipelineTest, OutcomeTakesTheSmallestCodeThatApplies) {
  EXPECT_EQ(Outcome(GoodRun(false)).code, ExitCode::kSuccess);
  EXPECT_EQ(Outcome(GoodRun(true)).code, ExitCode::kSuccess);

  FieldRun defects = GoodRun(true);
  defects.quad.defects.inverted_quads = 1;
  EXPECT_EQ(Outcome(defects).code, ExitCode::kQuadDefects);
  FieldRun empty = GoodRun(true);
  empty.quad.defects.empty = true;
  EXPECT_EQ(Outcome(empty).code, ExitCode::kQuadDefects);
  FieldRun failed = GoodRun(true);
  failed.quad.ok = false;
  failed.quad.error = "integer grid: no scale";
  EXPECT_EQ(Outcome(failed).code, ExitCode::kQuadDefects);
  EXPECT_NE(Outcome(failed).reason.find("no scale"), std::string::npos);

  FieldRun capped = defects;  // the cap explains the defects: 4 before 5
  capped.quad.time_limit_hit = true;
  EXPECT_EQ(Outcome(capped).code, ExitCode::kTimeLimit);
  FieldRun unmet = capped;  // the field comes first
  unmet.solve.stopping_test_met = false;
  EXPECT_EQ(Outcome(unmet).code, ExitCode::kStoppingTestNotMet);
  FieldRun fault = unmet;
  fault.solve.report.ok = false;
  fault.solve.report.error = "NaN in the energy";
  EXPECT_EQ(Outcome(fault).code, ExitCode::kSolverFault);
  EXPECT_EQ(Outcome(fault).reason, "NaN in the energy");
}

TEST(RunPipelineTest, ExitCodeNamesAreTheBatchStatuses) {
  EXPECT_STREQ(ExitCodeName(0), "ok");
  EXPECT_STREQ(ExitCodeName(1), "bad input");
  EXPECT_STREQ(ExitCodeName(2), "solver fault");
  EXPECT_STREQ(ExitCodeName(3), "not converged");
  EXPECT_STREQ(ExitCodeName(4), "time limit");
  EXPECT_STREQ(ExitCodeName(5), "quad defects");
  EXPECT_STREQ(ExitCodeName(77), "failed");
}

TEST(RunPipelineTest, QuadModeDefaultsApplyToWhatWasNotGiven) {
  PipelineOptions options;
  options.quad_time_limit_s = 12.0;
  // Without quads, the tool's defaults as they are.
  PipelineOptions field_only = EffectiveOptions(options);
  EXPECT_EQ(field_only.solver.barrier_s, SolverOptions().barrier_s);
  EXPECT_EQ(field_only.stopping.curl_max, StoppingTest().curl_max);
  EXPECT_GT(field_only.stopping.curl_max, 0.0);  // the strict test by default
  EXPECT_GT(field_only.solver.w_matched_curl, 0.0);
  // With quads: quad mode's values, the grid's size and the cap from the options.
  options.inputs.target_quads = 500;
  const PipelineOptions quads = EffectiveOptions(options);
  EXPECT_EQ(quads.solver.barrier_s, QuadModeDefaults().barrier_s);
  EXPECT_EQ(quads.stopping.curl_max, QuadModeDefaults().stop_curl);
  EXPECT_EQ(quads.solver.w_matched_curl, QuadModeDefaults().w_matched_curl);
  EXPECT_EQ(quads.grid.target_quads, 500);
  EXPECT_EQ(quads.grid.time_limit_s, 12.0);
  // What the user gave stays.
  options.solver.barrier_s = 0.3;
  options.given.barrier_s = true;
  EXPECT_EQ(EffectiveOptions(options).solver.barrier_s, 0.3);
  // Applying them twice changes nothing.
  const PipelineOptions twice = EffectiveOptions(EffectiveOptions(options));
  EXPECT_EQ(twice.solver.barrier_s, 0.3);
  EXPECT_EQ(twice.stopping.curl_max, QuadModeDefaults().stop_curl);
  // The partial constraints' mode reaches the field's scale.
  options.solver.partial_constraints = PartialConstraint::kVector;
  EXPECT_TRUE(EffectiveOptions(options).inputs.partial_holds_length);
}

}  // namespace
}  // namespace ipvf
