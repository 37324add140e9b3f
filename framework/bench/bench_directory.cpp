#include "bench/bench_directory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "bench/bench_error.hpp"
#include "bench/bench_summary.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kManifestVersion = 1;
constexpr const char* kManifest = "bench.json";
constexpr const char* kJournal = "journal.jsonl";

json speeds_to_json(const std::vector<double>& speeds) {
  json list = json::array();
  for (double speed : speeds) list.push_back(std::isnan(speed) ? json("nan") : json(speed));
  return list;
}

std::vector<double> speeds_from_json(const json& list) {
  std::vector<double> speeds;
  for (const json& speed : list)
    speeds.push_back(speed.is_string() ? std::nan("") : speed.get<double>());
  return speeds;
}

json manifest(const BenchAxes& axes, const std::string& fingerprint,
              const std::string& bench_file) {
  json pairs = json::array();
  for (const auto& [a, b] : axes.pairs) pairs.push_back({a, b});
  json out = {{"version", kManifestVersion},   {"fingerprint", fingerprint},
              {"bench", bench_file},           {"algorithms", axes.algorithms},
              {"motions", axes.motions},       {"speeds", speeds_to_json(axes.speeds)},
              {"noises", axes.noises},         {"first_seed", axes.first_seed},
              {"seed_count", axes.seed_count}, {"pairs", pairs},
              {"lookaheads", axes.lookaheads}};
  // Only a bench with a sweep has these, so the manifests of the others stay as they were.
  if (!axes.sweep_keys.empty()) {
    out["sweep_keys"] = axes.sweep_keys;
    out["sweep_points"] = axes.sweep_points;
  }
  return out;
}

BenchAxes axes_from_manifest(const json& in) {
  BenchAxes axes;
  axes.algorithms = in.at("algorithms").get<std::vector<std::string>>();
  axes.motions = in.at("motions").get<std::vector<std::string>>();
  axes.speeds = speeds_from_json(in.at("speeds"));
  axes.noises = in.at("noises").get<std::vector<std::string>>();
  axes.first_seed = in.at("first_seed").get<std::uint64_t>();
  axes.seed_count = in.at("seed_count").get<std::uint64_t>();
  for (const json& pair : in.at("pairs"))
    axes.pairs.emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
  axes.lookaheads = in.at("lookaheads").get<std::vector<double>>();
  if (in.contains("sweep_keys")) {
    axes.sweep_keys = in.at("sweep_keys").get<std::vector<std::string>>();
    axes.sweep_points = in.at("sweep_points").get<std::vector<std::vector<std::string>>>();
  }
  return axes;
}

std::string read_text(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw BenchError("cannot read " + path.string());
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  // Written beside and renamed, so an interrupted write never leaves half a table.
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    file << text;
    if (!file.flush()) throw BenchError("cannot write " + partial.string());
  }
  std::error_code error;
  fs::rename(partial, path, error);
  if (error) throw BenchError("cannot write " + path.string() + ": " + error.message());
}

/// A journal that does not end in a line break was cut off mid-line; the next record starts on
/// a line of its own.
void end_last_line(const fs::path& journal) {
  std::error_code error;
  if (!fs::exists(journal, error) || fs::file_size(journal, error) == 0) return;
  std::ifstream file(journal, std::ios::binary);
  file.seekg(-1, std::ios::end);
  char last = '\n';
  file.get(last);
  file.close();
  if (last != '\n') std::ofstream(journal, std::ios::binary | std::ios::app) << '\n';
}

}  // namespace

BenchDirectory::BenchDirectory(std::string path, BenchAxes axes, std::string fingerprint,
                               std::string bench_file)
    : path_(std::move(path)),
      axes_(std::move(axes)),
      fingerprint_(std::move(fingerprint)),
      bench_file_(std::move(bench_file)) {}

BenchDirectory BenchDirectory::for_bench(const std::string& path, const BenchPlan& plan) {
  return for_manifest(path, plan.axes(), plan.fingerprint(),
                      fs::absolute(plan.spec().path).lexically_normal().string());
}

BenchDirectory BenchDirectory::for_manifest(const std::string& path, const BenchAxes& axes,
                                            const std::string& fingerprint,
                                            const std::string& bench_file) {
  std::error_code error;
  fs::create_directories(path, error);
  if (error)
    throw BenchError("cannot create the results directory " + path + ": " + error.message());
  const fs::path manifest_path = fs::path(path) / kManifest;
  if (fs::exists(manifest_path)) {
    const BenchDirectory found = existing(path);
    if (found.fingerprint() != fingerprint)
      throw BenchError(fmt::format(
          "{} holds the results of another bench (fingerprint {}, this bench is {}): the bench "
          "file or one of its "
          "pipelines has changed since. Use another --out, or delete the directory to start over.",
          path, found.fingerprint(), fingerprint));
  } else {
    write_text(manifest_path, manifest(axes, fingerprint, bench_file).dump(2) + "\n");
  }
  end_last_line(fs::path(path) / kJournal);
  BenchDirectory directory(path, axes, fingerprint, bench_file);
  directory.journal_.open(fs::path(path) / kJournal, std::ios::binary | std::ios::app);
  if (!directory.journal_)
    throw BenchError("cannot open " + (fs::path(path) / kJournal).string() + " for writing");
  return directory;
}

BenchDirectory BenchDirectory::existing(const std::string& path) {
  const fs::path manifest_path = fs::path(path) / kManifest;
  if (!fs::is_regular_file(manifest_path))
    throw BenchError(path + " is not a bench results directory (it has no " + kManifest + ")");
  try {
    const json in = json::parse(read_text(manifest_path));
    if (in.at("version").get<int>() != kManifestVersion)
      throw BenchError("manifest version " + in.at("version").dump() + ", this program reads " +
                       std::to_string(kManifestVersion));
    return BenchDirectory(path, axes_from_manifest(in), in.at("fingerprint").get<std::string>(),
                          in.at("bench").get<std::string>());
  } catch (const json::exception& error) {
    throw BenchError(manifest_path.string() + " is not a bench manifest: " + error.what());
  }
}

std::vector<RunRecord> BenchDirectory::records(std::vector<std::string>* warnings) const {
  std::vector<RunRecord> found;
  std::ifstream journal(fs::path(path_) / kJournal, std::ios::binary);
  std::string line;
  for (int number = 1; std::getline(journal, line); ++number) {
    if (line.empty()) continue;
    try {
      found.push_back(record_from_json_line(line));
    } catch (const std::runtime_error& error) {
      if (warnings != nullptr)
        warnings->push_back(
            fmt::format("{}:{}: not a whole run record ({}); that run will be run again",
                        (fs::path(path_) / kJournal).string(), number, error.what()));
    }
  }
  return found;
}

void BenchDirectory::append(const RunRecord& record) {
  journal_ << to_json_line(record) << '\n';
  if (!journal_.flush())
    throw BenchError("cannot append to " + (fs::path(path_) / kJournal).string());
}

void write_bench_tables(const std::string& directory, const BenchAxes& axes,
                        std::vector<RunRecord> records) {
  std::vector<std::pair<std::uint64_t, const RunRecord*>> ordered;
  for (const RunRecord& record : records)
    ordered.emplace_back(locate_run(axes, record.algorithm, record.motion, record.speed,
                                    record.noise, record.seed, record.sweep)
                             .index,
                         &record);
  std::sort(ordered.begin(), ordered.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string runs = runs_csv_header(axes.lookaheads, axes.sweep_keys);
  std::string timing = timing_csv_header(axes.sweep_keys);
  std::vector<RunRecord> sorted;
  for (const auto& [index, record] : ordered) {
    runs += runs_csv_row(*record, axes.lookaheads);
    timing += timing_csv_row(*record);
    sorted.push_back(*record);
  }
  const BenchSummary summary = summarise_bench(axes, sorted);
  const fs::path root(directory);
  write_text(root / "runs.csv", runs);
  write_text(root / "timing.csv", timing);
  write_text(root / "summary.csv", summary_csv(summary));
  write_text(root / "pairs.csv", pairs_csv(summary));
  write_text(root / "summary.md", summary_markdown(summary));
}

}  // namespace foresight
