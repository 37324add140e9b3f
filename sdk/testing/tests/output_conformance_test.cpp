// The SDK's output conformance suite must be able to fail: each deliberately broken output below
// must draw a failure that names what is wrong, and the correct one must draw none.
#include "foresight/testing/output_conformance.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace foresight {
namespace {

enum class OutputFlaw {
  none,
  needs_a_trajectory,  ///< on_plan() reads the candidate of a plan that had none
  counts_runs,         ///< writes how many runs it has seen into its file
  throws_at_the_end,   ///< end_run() throws
};

/// Writes one line per call into <output directory>/calls.txt.
class FlawedOutput final : public Output {
 public:
  explicit FlawedOutput(OutputFlaw flaw) : flaw_(flaw) {}
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext& context) override {
    path_ = context.output_directory + "/calls.txt";
  }
  void begin_run(const RunInfo& info) override {
    ++runs_;
    file_.open(path_, std::ios::trunc);
    file_ << "run of " << info.agents.size() << " agents"
          << (flaw_ == OutputFlaw::counts_runs ? ", number " + std::to_string(runs_) : "") << "\n";
  }
  void on_step(const StepRecord& step) override { file_ << "step " << step.time << "\n"; }
  void on_plan(const PlanRecord& plan) override {
    if (flaw_ == OutputFlaw::needs_a_trajectory && plan.trajectory.empty())
      throw std::logic_error("no trajectory to write");
    file_ << "plan " << plan.time << " " << to_string(plan.status) << "\n";
  }
  void end_run(const RunMetrics& metrics) override {
    if (flaw_ == OutputFlaw::throws_at_the_end) throw std::runtime_error("disk full");
    file_ << "end after " << metrics.duration << " s\n";
    file_.close();
  }

 private:
  OutputFlaw flaw_;
  std::string path_;
  std::ofstream file_;
  int runs_ = 0;
};

std::string failures_of_output(OutputFlaw flaw) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    FlawedOutput output(flaw);
    testing::expect_output_conforms(output);
  }
  std::string messages;
  for (int i = 0; i < results.size(); ++i)
    messages += std::string(results.GetTestPartResult(i).message()) + "\n";
  return messages;
}

TEST(OutputConformance, PassesACorrectOutput) {
  EXPECT_EQ(failures_of_output(OutputFlaw::none), "");
}

TEST(OutputConformance, CatchesEachKindOfBrokenOutput) {
  const struct {
    OutputFlaw flaw;
    const char* expected;
  } cases[] = {
      {OutputFlaw::needs_a_trajectory,
       "on_plan() of a plan infeasible, refused at t = 0.000000 s threw: no trajectory to write"},
      {OutputFlaw::counts_runs, "the same run fed twice left other files in the output directory"},
      {OutputFlaw::throws_at_the_end, "end_run() threw: disk full"},
  };
  for (const auto& c : cases) {
    const std::string failures = failures_of_output(c.flaw);
    EXPECT_NE(failures.find(c.expected), std::string::npos)
        << "flaw " << static_cast<int>(c.flaw) << " should report \"" << c.expected
        << "\"; reported:\n"
        << failures;
  }
}

}  // namespace
}  // namespace foresight
