// Helpers shared by the config tests: parse a pipeline that must fail and find the diagnostic
// about one key; a temporary directory for file-level tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "config/pipeline_spec.hpp"

namespace foresight::config_testing {

/// The file name and directory the string-parsing tests pretend their YAML comes from.
inline const std::string kTestFile = "test.yaml";
inline const std::string kTestDirectory = "/configs";

/// The smallest valid pipeline (5 lines); tests put the lines under test before or after it.
inline const std::string kMinimalPipeline =
    "sensing: {plugin: sim_mocap}\n"
    "predictors: {pof: {plugin: kf_cv}}\n"
    "planners: {straight: {plugin: direct}}\n"
    "agents:\n"
    "  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], predictor: pof, planner: straight}\n";

inline PipelineSpec parse(const std::string& yaml) {
  return parse_pipeline(yaml, kTestFile, kTestDirectory);
}

/// The diagnostics of parsing `yaml`; a test failure when it parses.
inline std::vector<Diagnostic> diagnostics_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const ConfigError& error) {
    return error.diagnostics();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return {};
}

inline std::string all_messages(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics) text += format_diagnostic(diagnostic) + "\n";
  return text;
}

/// Checks that one diagnostic is about `key`, at `line`, and that its formatted text (file:line:
/// column: key: message) contains each of `parts`.
inline void expect_diagnostic(const std::vector<Diagnostic>& diagnostics, const std::string& key,
                              int line, const std::vector<std::string>& parts) {
  for (const Diagnostic& diagnostic : diagnostics) {
    if (diagnostic.where.key != key) continue;
    const std::string text = format_diagnostic(diagnostic);
    EXPECT_EQ(diagnostic.where.line, line) << text;
    if (line > 0) {
      EXPECT_NE(text.find(diagnostic.where.file + ":" + std::to_string(line) + ":"),
                std::string::npos)
          << text;
    }
    for (const std::string& part : parts)
      EXPECT_NE(text.find(part), std::string::npos) << "missing '" << part << "' in: " << text;
    return;
  }
  ADD_FAILURE() << "no diagnostic about '" << key << "' among:\n" << all_messages(diagnostics);
}

/// The only diagnostic of parsing `yaml`, which must be about `key` at `line` and contain `parts`.
inline void expect_only_diagnostic(const std::string& yaml, const std::string& key, int line,
                                   const std::vector<std::string>& parts) {
  const std::vector<Diagnostic> diagnostics = diagnostics_of(yaml);
  EXPECT_EQ(diagnostics.size(), 1u) << all_messages(diagnostics);
  expect_diagnostic(diagnostics, key, line, parts);
}

/// A fresh directory under the system's temporary directory, removed with its contents.
class TempDirectory {
 public:
  TempDirectory() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("foresight_config_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// Writes `text` to `name` inside the directory and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

}  // namespace foresight::config_testing
