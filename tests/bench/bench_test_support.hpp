// Test-only: what the bench command's end-to-end suites share (bench_command_test and
// bench_threads_test): a folder of their own under the temporary directory for the benches they
// write, the registry of the plugins they load, and readers of the files a bench writes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_plan.hpp"
#include "bench/bench_runner.hpp"
#include "config/bench_spec.hpp"
#include "loader/plugin_registry.hpp"

namespace foresight::bench_testing {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// A CSV file as rows of cells by column name; the tests' own reader (no quoted cells expected).
inline std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::string line;
  std::getline(file, line);
  const auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream stream(text);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (!text.empty() && text.back() == ',') cells.emplace_back();
    return cells;
  };
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(file, line)) {
    const std::vector<std::string> cells = split(line);
    EXPECT_EQ(cells.size(), header.size()) << path << ": " << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

/// A fresh folder per test (named after the test and the process), removed at its end, and a
/// registry of the build's plugins plus those in `fixture_plugin_directories`.
class BenchFolder : public ::testing::Test {
 protected:
  explicit BenchFolder(const std::vector<std::string>& fixture_plugin_directories) {
    root_ = std::filesystem::temp_directory_path() /
            ("foresight_bench_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    registry_.scan(plugin_search_path(fixture_plugin_directories));
  }
  ~BenchFolder() override {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }

  /// The bench `text`, written to `name` in the test's folder and loaded from there.
  BenchPlan plan_of(const std::string& text, const std::string& name = "bench.yaml") {
    const std::filesystem::path file = root_ / name;
    std::ofstream(file) << text;
    return BenchPlan(load_bench(file.string()));
  }

  /// Runs `plan` into `directory` of the test's folder.
  BenchRunSummary run(const BenchPlan& plan, const std::string& directory, int jobs,
                      Shard shard = {}, std::ostream* progress = nullptr,
                      const std::atomic<bool>* stop = nullptr, int threads = 1) {
    BenchRunOptions options;
    options.directory = (root_ / directory).string();
    options.jobs = jobs;
    options.threads = threads;
    options.shard = shard;
    options.progress = progress;
    options.stop = stop;
    return run_bench(plan, registry_, options);
  }

  std::filesystem::path root_;
  PluginRegistry registry_;
};

}  // namespace foresight::bench_testing
