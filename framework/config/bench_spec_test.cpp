// Bench files: what a good one parses to, and a located diagnostic for each kind of mistake.
#include "config/bench_spec.hpp"

#include <gtest/gtest.h>

#include "config/config_test_support.hpp"

namespace foresight {
namespace {

using config_testing::all_messages;
using config_testing::expect_diagnostic;
using config_testing::TempDirectory;

class BenchFile : public ::testing::Test {
 protected:
  BenchFile() { pipeline_ = directory_.write("base.yaml", config_testing::kMinimalPipeline); }

  BenchSpec parse(const std::string& yaml) const {
    return parse_bench(yaml, "bench.yaml", directory_.path().string());
  }
  std::vector<Diagnostic> problems(const std::string& yaml) const {
    try {
      parse(yaml);
    } catch (const ConfigError& error) {
      return error.diagnostics();
    }
    ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
    return {};
  }

  TempDirectory directory_;
  std::string pipeline_;
};

TEST_F(BenchFile, AGoodBenchParsesToItsAxes) {
  const BenchSpec spec = parse(
      "pipeline: base.yaml\n"
      "algorithms:\n"
      "  MADER: {predictor: hold}\n"
      "  POF+MADER: {predictor: pof, planner: mader}\n"
      "motions: [straight, trefoil]\n"
      "speeds: [1, 3.5]\n"
      "noise:\n"
      "  - {name: sigma 0.3, noise: isotropic, sigma: 0.3}\n"
      "seeds: {first: 4, count: 6}\n"
      "run_time_limit: 30\n"
      "pairs: [[POF+MADER, MADER]]\n");
  ASSERT_EQ(spec.algorithms.size(), 2U);
  EXPECT_EQ(spec.algorithms[1].name, "POF+MADER");
  EXPECT_EQ(spec.algorithms[1].pipeline, pipeline_);
  EXPECT_EQ(spec.algorithms[1].planner, "mader");
  EXPECT_EQ(spec.algorithms[0].planner, "");
  EXPECT_EQ(spec.motions, (std::vector<std::string>{"straight", "trefoil"}));
  EXPECT_EQ(spec.speeds, (std::vector<double>{1.0, 3.5}));
  ASSERT_EQ(spec.noises.size(), 1U);
  EXPECT_EQ(spec.noises[0].name, "sigma 0.3");
  EXPECT_EQ(spec.noises[0].sensing.at("sigma").items, std::vector<std::string>{"0.3"});
  EXPECT_EQ(spec.first_seed, 4U);
  EXPECT_EQ(spec.seed_count, 6U);
  EXPECT_DOUBLE_EQ(spec.run_time_limit, 30.0);
  ASSERT_EQ(spec.pairs.size(), 1U);
  EXPECT_EQ(spec.pairs[0].b, "MADER");
}

TEST_F(BenchFile, SeedsMayBeJustACountAndAxesMayBeLeftOut) {
  const BenchSpec spec = parse("pipeline: base.yaml\nalgorithms: {A: }\nseeds: 3\n");
  EXPECT_EQ(spec.first_seed, 1U);
  EXPECT_EQ(spec.seed_count, 3U);
  EXPECT_TRUE(spec.motions.empty());
  EXPECT_TRUE(spec.noises.empty());
  EXPECT_EQ(spec.algorithms[0].pipeline, pipeline_);
}

TEST_F(BenchFile, EveryMistakeIsReportedAtItsPlace) {
  const auto found = problems(
      "pipeline: base.yaml\n"                   // 1
      "algorithms:\n"                           // 2
      "  A: {predicter: hold}\n"                // 3
      "  B|C: {}\n"                             // 4
      "motions: [straight, sin|e, straight]\n"  // 5
      "speeds: [1, 1]\n"                        // 6
      "noise:\n"                                // 7
      "  - {sigma: 0.2}\n"                      // 8
      "pairs: [[A, D], [A, A]]\n"               // 9
      "seed: 3\n");                             // 10
  const std::string all = all_messages(found);
  expect_diagnostic(found, "algorithms.A.predicter", 3, {"did you mean 'predictor'"});
  expect_diagnostic(found, "algorithms.B|C", 4, {"algorithm names are letters", "\"B|C\""});
  expect_diagnostic(found, "motions[1]", 5, {"motion names are letters", "\"sin|e\""});
  expect_diagnostic(found, "motions[2]", 5, {"motion straight is listed twice"});
  expect_diagnostic(found, "speeds", 6, {"speed 1 is listed twice"});
  expect_diagnostic(found, "noise[0].name", 8, {"missing required key 'name'"});
  expect_diagnostic(found, "pairs[0]", 9, {"no algorithm named 'D'"});
  expect_diagnostic(found, "pairs[1]", 9, {"two different algorithms"});
  expect_diagnostic(found, "seed", 10, {"did you mean 'seeds'"});
}

// Issue 15: every number of a bench file is bounded, and so is the run count.
TEST_F(BenchFile, TheRunCountIsCheckedAgainstMaxRuns) {
  EXPECT_NO_THROW(parse("pipeline: base.yaml\nalgorithms: {A: , B: }\nseeds: 500000\n"));
  const auto found =
      problems("pipeline: base.yaml\nalgorithms: {A: , B: }\nspeeds: [1, 2]\nseeds: 500000\n");
  ASSERT_EQ(found.size(), 1U) << all_messages(found);
  expect_diagnostic(found, "seeds", 4,
                    {"the bench asks for 2e+06 runs", "more than limits.max_runs (1000000)"});
  EXPECT_NO_THROW(
      parse("pipeline: base.yaml\nalgorithms: {A: , B: }\nspeeds: [1, 2]\n"
            "seeds: 500000\nlimits: {max_runs: 2000000}\n"));
}

TEST_F(BenchFile, NumbersAreBounded) {
  const auto found = problems(
      "pipeline: base.yaml\n"                            // 1
      "algorithms: {A: }\n"                              // 2
      "speeds: [1e308]\n"                                // 3
      "seeds: {first: 9223372036854775807, count: 2}\n"  // 4
      "run_time_limit: 1e308\n"                          // 5
      "limits: {max_runs: 0}\n");                        // 6
  expect_diagnostic(found, "speeds", 3, {"each in (0, 1000] (m/s)"});
  expect_diagnostic(found, "seeds", 4, {"the last seed, first + count - 1, must be at most"});
  expect_diagnostic(found, "run_time_limit", 5, {"(0, 604800] (s)"});
  expect_diagnostic(found, "limits.max_runs", 6, {"[1, 1000000000000]"});
}

TEST_F(BenchFile, AnAlgorithmNeedsAPipeline) {
  const auto found = problems("algorithms: {A: {predictor: hold}}\n");
  expect_diagnostic(found, "algorithms.A", 1, {"has no pipeline"});
}

TEST_F(BenchFile, AMissingPipelineFileIsNamed) {
  const auto found = problems("pipeline: nowhere.yaml\nalgorithms: {A: }\n");
  ASSERT_EQ(found.size(), 1U) << all_messages(found);
  expect_diagnostic(found, "pipeline", 1, {"no such file", "nowhere.yaml"});
}

TEST_F(BenchFile, AFileThatIsNotABenchSaysWhatABenchIs) {
  const auto found = problems("- a\n- b\n");
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("a bench file is a mapping of keys (pipeline, algorithms"),
            std::string::npos)
      << found[0].message;
  EXPECT_THROW(load_bench((directory_.path() / "absent.yaml").string()), ConfigError);
}

}  // namespace
}  // namespace foresight
