// The `foresight` program as a user runs it: commands, listing, exit codes, messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

namespace {

using ::testing::HasSubstr;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

/// Runs the program with `arguments`, after `environment` ("NAME=value ..."), from `directory`.
Result foresight_in(const std::string& directory, const std::string& environment,
                    const std::string& arguments) {
  const std::string command = (directory.empty() ? "" : "cd '" + directory + "' && ") + "env " +
                              environment + " " + FORESIGHT_PROGRAM + " " + arguments + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr)
    result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

Result foresight(const std::string& arguments) { return foresight_in("", "", arguments); }

const std::string kSource = FORESIGHT_SOURCE_DIR;

TEST(Cli, ListsEveryBuiltInPluginWithItsVersionFromItsLibrary) {
  const Result result = foresight("plugins");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* name :
       {"kf_cv", "hold_last", "oracle", "direct", "sim_mocap", "replay", "run_log"}) {
    EXPECT_THAT(result.output,
                testing::ContainsRegex(std::string(" ") + name + " +[0-9]+\\.[0-9]+\\.[0-9]+ "))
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
  EXPECT_THAT(result.output,
              testing::ContainsRegex("foresight [0-9]+\\.[0-9]+\\.[0-9]+ \\(plugin ABI [0-9]+\\)"));
}

TEST(Cli, ValidatesTheDefaultPipeline) {
  const Result result = foresight("validate " + kSource + "/configs/default.yaml");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("valid"));
}

TEST(Cli, ConfigurationErrorsExitWithThreeAndNameTheLine) {
  const Result result =
      foresight("validate " + kSource + "/tests/pipeline/configs/typo_plugin.yaml");
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_THAT(result.output, HasSubstr("typo_plugin.yaml:5"));
  EXPECT_THAT(result.output, HasSubstr("did you mean 'kf_cv'?"));
}

TEST(Cli, ARunBeyondTheLimitsIsAConfigurationErrorNamingTheLimit) {
  const std::string config = kSource + "/tests/cli/configs/endless_run.yaml";
  for (const char* command : {"validate ", "run "}) {
    const Result result = foresight(command + config);
    EXPECT_EQ(result.exit_code, 3) << result.output;
    EXPECT_THAT(result.output, HasSubstr("endless_run.yaml:3:"));
    EXPECT_THAT(result.output, HasSubstr("clock.max_duration: a run of 1e+07 s in steps of 0.01 s "
                                         "has 1000000000 steps, more than limits.max_steps"));
  }
}

TEST(Cli, RunPrintsTheMetricsAndWritesTheRunLog) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_run";
  const Result result = foresight(
      "run " + kSource + "/tests/pipeline/configs/short_crossing.yaml --seed 2 --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("(seed 2)"));
  EXPECT_THAT(result.output, HasSubstr("forecast accuracy"));
  EXPECT_THAT(result.output, HasSubstr("replan latency"));
  EXPECT_THAT(result.output, HasSubstr("thread CPU median"));
  // The referee's three causes have a column each.
  EXPECT_THAT(result.output, HasSubstr("obstacle     agent    bounds"));
  EXPECT_THAT(result.output, HasSubstr(out));
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(foresight("").exit_code, 2);
  EXPECT_EQ(foresight("run").exit_code, 2);
  EXPECT_EQ(foresight("run /no/such/file.yaml").exit_code, 2);
  EXPECT_EQ(foresight("fly configs/default.yaml").exit_code, 2);
}

// The sweep bench of the command-line tests: 48 runs of milliseconds each (tests/cli/configs).
const std::string kSweepBench = kSource + "/tests/cli/configs/sweep_bench.yaml";

TEST(Cli, BenchRunsASweepAndPrintsTheTotals) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_bench";
  std::filesystem::remove_all(out);
  const Result result = foresight("bench " + kSweepBench + " --jobs 2 --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("48 runs (2 algorithms x 2 motions x 2 speeds x 2 noise x 3 seeds)"));
  EXPECT_THAT(result.output,
              HasSubstr("bench: 48/48 runs done (100%)"));  // plain lines: not a terminal
  EXPECT_THAT(result.output, testing::ContainsRegex(
                                 "POF vs HOLD: [-+][0-9.]+ points of success on 24 paired seeds"));
  for (const char* table : {"runs.csv", "timing.csv", "summary.csv", "summary.md", "pairs.csv"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + table)) << table;
  const Result again = foresight("bench " + kSweepBench + " --out " + out);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("48 runs were already in"));
}

TEST(Cli, BenchMergeCombinesShards) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_bench_shards";
  std::filesystem::remove_all(out);
  for (const char* shard : {"1/2", "2/2"}) {
    const Result result = foresight("bench " + kSweepBench + " --shard " + shard + " --out " + out +
                                    "/" + std::string(shard).substr(0, 1));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_THAT(result.output, HasSubstr("24 runs"));
  }
  const Result merged = foresight("bench merge " + out + "/1 " + out + "/2 --out " + out + "/all");
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_THAT(merged.output, HasSubstr("merged 48 runs of 48 from 2 directories"));
}

TEST(Cli, BenchMistakesExitWithTheirCodes) {
  EXPECT_EQ(foresight("bench").exit_code, 2);
  const Result shard = foresight("bench " + kSource + "/configs/bench/smoke.yaml --shard 3/2");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_THAT(shard.output, HasSubstr("--shard takes k/N with 1 <= k <= N"));
  const Result slurm = foresight("bench " + kSource + "/configs/bench/smoke.yaml --shard slurm");
  EXPECT_EQ(slurm.exit_code, 2);
  EXPECT_THAT(slurm.output, HasSubstr("SLURM_ARRAY_TASK_ID"));
  const Result pipeline = foresight("bench " + kSource + "/configs/default.yaml");
  EXPECT_EQ(pipeline.exit_code, 3);
  EXPECT_THAT(pipeline.output, HasSubstr("default.yaml:8:1: seed: unknown key 'seed'"));
  EXPECT_EQ(foresight("bench merge /no/such/directory").exit_code, 2);
  const Result not_results = foresight("bench merge " + kSource + "/configs");
  EXPECT_EQ(not_results.exit_code, 3);
  EXPECT_THAT(not_results.output, HasSubstr("is not a bench results directory"));
}

TEST(Cli, CtrlCStopsABenchAndKeepsItsFinishedRuns) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_bench_interrupted";
  std::filesystem::remove_all(out);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string bench = kSource + "/configs/bench/smoke.yaml";
    execl(FORESIGHT_PROGRAM, FORESIGHT_PROGRAM, "bench", bench.c_str(), "--jobs", "1", "--out",
          out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto journal_lines = [&out] {
    std::ifstream journal(out + "/journal.jsonl");
    std::string line;
    int lines = 0;
    while (std::getline(journal, line)) ++lines;
    return lines;
  };
  int status = 0;
  bool exited = false;  // before it was stopped: the test fails below instead of waiting forever
  while (journal_lines() < 3 && !exited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  ASSERT_FALSE(exited) << "the bench ended before it could be interrupted";
  kill(pid, SIGINT);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::ifstream runs(out + "/runs.csv");
  std::string line;
  int rows = -1;  // the header
  while (std::getline(runs, line)) ++rows;
  EXPECT_EQ(rows, journal_lines());
  EXPECT_LT(rows, 48);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// A fresh folder for one test, under the build tree.
std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(FORESIGHT_BINARY_DIR) / "tests" / name;
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

/// Writes a one-agent pipeline (30 m to fly, these outputs; none if empty) into `folder` and
/// returns its path.
std::string write_pipeline(const std::filesystem::path& folder, const std::string& name,
                           const std::string& clock, const std::string& sensing,
                           const std::string& predictor, const std::string& planner,
                           const std::string& outputs = "log: {plugin: run_log}") {
  const std::filesystem::path path = folder / name;
  std::ofstream(path) << "plugin_paths: [" FORESIGHT_PIPELINE_FIXTURES "]\n"
                      << "clock: {" << clock << "}\n"
                      << "world:\n  layout: {count: 2, motion: straight, speed: 1.0}\n"
                      << "sensing: {" << sensing << "}\n"
                      << "predictors:\n  pof: {" << predictor << "}\n"
                      << "planners:\n  p: {" << planner << "}\n"
                      << (outputs.empty() ? "" : "outputs:\n  " + outputs + "\n")
                      << "agents:\n  - {name: uav0, start: [0, 0, 1], goal: [30, 0, 1], "
                         "predictor: pof, planner: p}\n";
  return path.string();
}

std::size_t count_rows(const std::string& csv, const std::string& record) {
  std::istringstream lines(csv);
  std::size_t rows = 0;
  for (std::string line; std::getline(lines, line);)
    rows += line.rfind(record + ",", 0) == 0 ? 1 : 0;
  return rows;
}

TEST(Cli, SigtermStopsARunThatKeepsEveryRowAndSaysWhy) {
  const auto folder = scratch("cli_sigterm");
  const std::string config =
      write_pipeline(folder, "realtime.yaml", "mode: realtime, step: 0.01, max_duration: 60",
                     "plugin: sim_mocap", "plugin: kf_cv", "plugin: direct, v_max: 1.0");
  const std::string out = (folder / "out").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execl(FORESIGHT_PROGRAM, FORESIGHT_PROGRAM, "run", config.c_str(), "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // The run has begun once its log is open in the staging folder.
  const auto staged = std::filesystem::path(out) / (".staging-" + std::to_string(pid)) / "run.csv";
  int status = 0;
  bool exited = false;
  while (!std::filesystem::exists(staged) && !exited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  ASSERT_FALSE(exited) << "the run ended before it could be stopped";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a few steps, typically
  kill(pid, SIGTERM);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string summary = read_text(out + "/summary.json");
  EXPECT_THAT(summary, HasSubstr("\"completed\": false"));
  EXPECT_THAT(summary, HasSubstr("stopped by signal 15"));
  // Every step before the stop has its row: steps 0 .. k-1 when it stopped at k (duration k*step).
  const std::smatch duration = [&] {
    std::smatch match;
    std::regex_search(summary, match, std::regex("\"duration\": ([0-9.e+-]+)"));
    return match;
  }();
  ASSERT_EQ(duration.size(), 2u) << summary;
  EXPECT_EQ(count_rows(read_text(out + "/run.csv"), "agent"),
            static_cast<std::size_t>(std::lround(std::stod(duration[1]) / 0.01)));
  EXPECT_FALSE(std::filesystem::exists(staged.parent_path()));
}

TEST(Cli, ARefusedRunIntoAnEarlierRunsFolderLeavesOnlyItsOwnFiles) {
  const auto folder = scratch("cli_refused");
  const std::string out = (folder / "out").string();
  const std::string good = write_pipeline(
      folder, "good.yaml", "step: 0.01, max_duration: 2", "plugin: sim_mocap", "plugin: kf_cv",
      "plugin: direct",
      "log: {plugin: run_log}\n  extra: {plugin: run_log, csv_file: extra.csv, summary_file: "
      "extra.json, timing_file: extra_timing.json}");
  ASSERT_EQ(foresight("run " + good + " --out " + out).exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(out + "/extra.csv"));
  const std::string refused =
      write_pipeline(folder, "refused.yaml", "step: 0.01, max_duration: 2",
                     "plugin: throwing_sensing, fail_at: 1.0", "plugin: kf_cv", "plugin: direct");
  const Result result = foresight("run " + refused + " --out " + out);
  EXPECT_EQ(result.exit_code, 4) << result.output;
  EXPECT_THAT(result.output, HasSubstr("the motion-capture link dropped"));
  EXPECT_THAT(result.output, HasSubstr("the run's outputs up to then are in " + out));
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(out))
    files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{".foresight-run", "run.csv", "run_info.json",
                                             "summary.json", "timing.json"}));
  EXPECT_THAT(read_text(out + "/summary.json"), HasSubstr("\"completed\": false"));
  EXPECT_EQ(count_rows(read_text(out + "/run.csv"), "agent"), 100u);  // t = 0 .. 0.99 s
}

TEST(Cli, APluginThatSegfaultsIsNamedWithItsCallAndTheLogIsKept) {
  const auto folder = scratch("cli_segfault");
  const std::string config = write_pipeline(folder, "crash.yaml", "step: 0.01, max_duration: 5",
                                            "plugin: sim_mocap, noise: none",
                                            "plugin: crashing_predictor", "plugin: direct");
  const std::string out = (folder / "out").string();
  const Result result = foresight("run " + config + " --out " + out);
  EXPECT_EQ(result.exit_code, 4) << result.output;
  const std::string crash =
      "predictor 'pof' (crashing_predictor) of agent uav0 crashed in forecast(): signal 11";
  EXPECT_THAT(result.output, HasSubstr("the run failed: " + crash)) << result.output;
  EXPECT_THAT(read_text(out + "/summary.json"), HasSubstr(crash));
  EXPECT_GT(count_rows(read_text(out + "/run.csv"), "measurement"), 0u);
}

TEST(Cli, LibrariesThatCrashWhenOpenedAreListedAsProblems) {
  const std::string crashing = FORESIGHT_LOADER_FIXTURES "/crashing_init";
  const Result listed = foresight("plugins --plugin-path " + crashing);
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_THAT(listed.output,
              HasSubstr("problem: plugin library " + crashing +
                        "/libaborting_initialiser.so: crashed while being opened (signal 6"));
  EXPECT_THAT(listed.output, HasSubstr("libsegfaulting_initialiser.so: crashed while being "
                                       "opened (signal 11"));
  EXPECT_THAT(listed.output, HasSubstr(" kf_cv "));
  const Result validated = foresight_in("", "FORESIGHT_PLUGIN_PATH=" + crashing,
                                        "validate " + kSource + "/configs/default.yaml");
  EXPECT_EQ(validated.exit_code, 0) << validated.output;
}

TEST(Cli, ADirectoryInBothThePipelineAndTheEnvironmentIsSearchedOnce) {
  const std::string fixtures = FORESIGHT_PIPELINE_FIXTURES;
  const Result result =
      foresight_in("", "FORESIGHT_PLUGIN_PATH=" + fixtures, "plugins --plugin-path " + fixtures);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string searched = result.output.substr(result.output.find("searched:"));
  EXPECT_EQ(searched.find(fixtures), searched.rfind(fixtures)) << searched;
}

TEST(Cli, ASeedTheFileWouldRefuseIsRefusedOnTheCommandLine) {
  for (const char* seed : {"-1", "99999999999999999999999", "9223372036854775808", "3x"}) {
    const Result result = foresight("run " + kSource + "/configs/default.yaml --seed " + seed);
    EXPECT_EQ(result.exit_code, 2) << seed << ": " << result.output;
    EXPECT_THAT(result.output, HasSubstr("takes a whole number in [0, 2^63 - 1]")) << seed;
  }
}

TEST(Cli, JobsOutOfRangeSaysWhatIsAllowed) {
  const Result result = foresight("bench " + kSweepBench + " --jobs 0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("takes the number of runs at once, 1 to 1024; got \"0\""));
}

TEST(Cli, ValidateCreatesNoOutputFolder) {
  const auto folder = scratch("cli_validate");
  const Result result =
      foresight_in(folder.string(), "", "validate " + kSource + "/configs/default.yaml");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_FALSE(std::filesystem::exists(folder / "out"));
}

TEST(Cli, RunSaysWhyReplansWereNotCommitted) {
  const auto folder = scratch("cli_refusals");
  for (const auto& [planner, reason] :
       {std::pair<std::string, std::string>{"teleporting_planner", "discontinuous"},
        {"throwing_planner", "failed in plan(): solver exploded"}}) {
    const std::string config =
        write_pipeline(folder, planner + ".yaml", "step: 0.01, max_duration: 2",
                       "plugin: sim_mocap", "plugin: kf_cv", "plugin: " + planner,
                       "");  // no outputs: the reasons need no run log
    const Result result = foresight("run " + config + " --out " + (folder / planner).string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_THAT(result.output,
                testing::ContainsRegex("replans of uav0 not committed: [0-9]+ of [0-9]+"))
        << result.output;
    bool counted = false;  // a line "    <count> x <the reason>"
    std::istringstream lines(result.output);
    for (std::string line; std::getline(lines, line);)
      counted = counted || (std::regex_search(line, std::regex("^    [0-9]+ x ")) &&
                            line.find(reason) != std::string::npos);
    EXPECT_TRUE(counted) << result.output;
    EXPECT_THAT(result.output, testing::ContainsRegex("warning: none of the [0-9]+ replans of uav0 "
                                                      "was committed \\(planner 'p'\\)"))
        << result.output;
  }
}

TEST(Cli, SlurmArraysWithAStepOrAnOffsetGetTheirShardOrAClearRefusal) {
  const std::string array =
      "SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=7 SLURM_ARRAY_TASK_STEP=2 "
      "SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_ID=5";
  const auto folder = scratch("cli_slurm");
  const Result stepped = foresight_in(
      "", array, "bench " + kSweepBench + " --shard slurm --out " + (folder / "stepped").string());
  EXPECT_EQ(stepped.exit_code, 0) << stepped.output;
  EXPECT_THAT(stepped.output, HasSubstr("12 runs (2 algorithms x 2 motions x 2 speeds x 2 noise x "
                                        "3 seeds) in shard 3/4"));
  const Result rerun =
      foresight_in("",
                   "SLURM_ARRAY_TASK_MIN=3 SLURM_ARRAY_TASK_MAX=3 SLURM_ARRAY_TASK_COUNT=1 "
                   "SLURM_ARRAY_TASK_ID=3",
                   "bench " + kSweepBench + " --shard slurm");
  EXPECT_EQ(rerun.exit_code, 2);
  EXPECT_THAT(rerun.output, HasSubstr("give its shard: --shard 3/N"));
  const Result listed =
      foresight_in("",
                   "SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=10 SLURM_ARRAY_TASK_COUNT=3 "
                   "SLURM_ARRAY_TASK_ID=3",
                   "bench " + kSweepBench + " --shard slurm");
  EXPECT_EQ(listed.exit_code, 2);
  EXPECT_THAT(listed.output, HasSubstr("is not one range of task ids"));
  const Result garbled = foresight_in("", array + " SLURM_ARRAY_TASK_ID=five",
                                      "bench " + kSweepBench + " --shard slurm");
  EXPECT_EQ(garbled.exit_code, 2);
  EXPECT_THAT(garbled.output, HasSubstr("SLURM_ARRAY_TASK_ID is \"five\", not a task index"));
}

TEST(Cli, AMergeMissingShardsFailsNamingThem) {
  const auto folder = scratch("cli_merge_missing");
  const Result first =
      foresight("bench " + kSweepBench + " --shard 1/3 --out " + (folder / "1").string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, Not(HasSubstr("nan")));  // a shard may hold no paired seeds
  const Result merged = foresight("bench merge " + (folder / "1").string() + " --out " +
                                  (folder / "merged").string());
  EXPECT_EQ(merged.exit_code, 3) << merged.output;
  EXPECT_THAT(merged.output, HasSubstr("shards 2, 3 of 3 are missing"));
}

TEST(Cli, TheExitCodesOfTheHelpAreTheReadmes) {
  const auto words = [](const std::string& text) {
    std::istringstream in(text);
    std::string all, word;
    while (in >> word) all += (all.empty() ? "" : " ") + word;
    return all;
  };
  const std::string help = foresight("--help").output;
  const std::size_t from = help.find("Exit codes:");
  ASSERT_NE(from, std::string::npos) << help;
  const std::string in_help = words(help.substr(from, help.find(" Plugins are searched") - from));
  const std::string readme = read_text(kSource + "/README.md");
  const std::size_t at = readme.find("Exit codes:");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(words(readme.substr(at, readme.find("\n\n", at) - at)), in_help);
  const std::string architecture = read_text(kSource + "/docs/architecture.md");
  const std::size_t in_docs = architecture.find("Exit codes:");
  ASSERT_NE(in_docs, std::string::npos);
  EXPECT_EQ(words(architecture.substr(in_docs, architecture.find("\n\n", in_docs) - in_docs)),
            in_help);
}

}  // namespace
