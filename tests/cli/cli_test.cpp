// The `foresight` program as a user runs it: commands, listing, exit codes, messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace {

using ::testing::HasSubstr;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result foresight(const std::string& arguments) {
  const std::string command = std::string(FORESIGHT_PROGRAM) + " " + arguments + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

const std::string kSource = FORESIGHT_SOURCE_DIR;

TEST(Cli, ListsEveryBuiltInPluginWithItsVersionFromItsLibrary) {
  const Result result = foresight("plugins");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* name : {"kf_cv", "hold_last", "oracle", "direct", "sim_mocap", "replay", "run_log"}) {
    EXPECT_THAT(result.output, testing::ContainsRegex(std::string(" ") + name + " +[0-9]+\\.[0-9]+\\.[0-9]+ "))
        << name;
    EXPECT_THAT(result.output, HasSubstr(std::string("libforesight_") + name + ".so")) << name;
  }
  EXPECT_THAT(result.output, Not(HasSubstr("problem:")));
}

TEST(Cli, DescribesAPluginsParameters) {
  const Result result = foresight("plugins --describe kf_cv");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("predictor kf_cv"));
  EXPECT_THAT(result.output, HasSubstr("default"));
}

TEST(Cli, DescribeUnknownPluginSuggests) {
  const Result result = foresight("plugins --describe kf_vc");
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_THAT(result.output, HasSubstr("did you mean 'kf_cv'?"));
}

TEST(Cli, PrintsVersionAndAbi) {
  const Result result = foresight("--version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output, testing::ContainsRegex("foresight [0-9]+\\.[0-9]+\\.[0-9]+ \\(plugin ABI [0-9]+\\)"));
}

TEST(Cli, ValidatesTheDefaultPipeline) {
  const Result result = foresight("validate " + kSource + "/configs/default.yaml");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("valid"));
}

TEST(Cli, ConfigurationErrorsExitWithThreeAndNameTheLine) {
  const Result result = foresight("validate " + kSource + "/tests/pipeline/configs/typo_plugin.yaml");
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_THAT(result.output, HasSubstr("typo_plugin.yaml:5"));
  EXPECT_THAT(result.output, HasSubstr("did you mean 'kf_cv'?"));
}

TEST(Cli, RunPrintsTheMetricsAndWritesTheRunLog) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_run";
  const Result result = foresight("run " + kSource + "/tests/pipeline/configs/short_crossing.yaml --seed 2 --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("(seed 2)"));
  EXPECT_THAT(result.output, HasSubstr("forecast accuracy"));
  EXPECT_THAT(result.output, HasSubstr("replan latency"));
  EXPECT_THAT(result.output, HasSubstr(out));
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(foresight("").exit_code, 2);
  EXPECT_EQ(foresight("run").exit_code, 2);
  EXPECT_EQ(foresight("run /no/such/file.yaml").exit_code, 2);
  EXPECT_EQ(foresight("fly configs/default.yaml").exit_code, 2);
}

}  // namespace
