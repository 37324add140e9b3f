#include "bench/kept_logs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace foresight {
namespace {

namespace fs = std::filesystem;

/// Truth every this many seconds of simulated time: the replay interpolates between them.
constexpr double kTruthInterval = 0.05;

RawParam scalar(std::string value, const std::string& bench_file) {
  return RawParam{false, {std::move(value)}, SourceLocation{bench_file, 0, 0, "--keep-logs"}};
}

}  // namespace

std::map<std::string, RawParam> kept_log_params(double step, const std::string& bench_file) {
  const auto every = static_cast<long long>(std::max(1.0, std::round(kTruthInterval / step)));
  return {{"truth_every", scalar(std::to_string(every), bench_file)},
          {"measurements", scalar("false", bench_file)},
          {"candidates", scalar("all", bench_file)}};
}

PipelineSpec with_kept_log(PipelineSpec pipeline, const std::string& bench_file) {
  const bool has_run_log =
      std::any_of(pipeline.outputs.begin(), pipeline.outputs.end(),
                  [](const PluginInstanceSpec& output) { return output.plugin == "run_log"; });
  if (has_run_log) return pipeline;
  PluginInstanceSpec log;
  log.instance = "kept_log";
  log.plugin = "run_log";
  log.params = kept_log_params(pipeline.clock.step, bench_file);
  log.where = log.plugin_where = SourceLocation{bench_file, 0, 0, "--keep-logs"};
  pipeline.outputs.push_back(std::move(log));
  return pipeline;
}

std::uint64_t directory_bytes(const std::string& path) {
  std::error_code error;
  if (!fs::is_directory(path, error)) return 0;
  std::uint64_t bytes = 0;
  for (auto it = fs::recursive_directory_iterator(path, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    std::error_code size_error;
    if (it->is_regular_file(size_error)) {
      const std::uintmax_t size = it->file_size(size_error);
      if (!size_error) bytes += size;
    }
  }
  return bytes;
}

}  // namespace foresight
