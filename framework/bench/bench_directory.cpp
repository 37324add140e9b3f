#include "bench/bench_directory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "bench/bench_error.hpp"
#include "bench/bench_summary.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kManifestVersion = 2;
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

json manifest(const BenchAxes& axes, const BenchIdentity& identity) {
  json pairs = json::array();
  for (const auto& [a, b] : axes.pairs) pairs.push_back({a, b});
  json plugins = json::array();
  for (const BenchPlugin& plugin : identity.plugins)
    plugins.push_back({{"name", plugin.name},
                       {"version", plugin.version},
                       {"library", plugin.library},
                       {"hash", plugin.hash}});
  json out = {{"version", kManifestVersion},
              {"fingerprint", identity.fingerprint},
              {"bench", identity.bench_file},
              {"shard", {identity.shard.number, identity.shard.count}},
              {"plugins", plugins},
              {"algorithms", axes.algorithms},
              {"motions", axes.motions},
              {"speeds", speeds_to_json(axes.speeds)},
              {"noises", axes.noises},
              {"first_seed", axes.first_seed},
              {"seed_count", axes.seed_count},
              {"pairs", pairs},
              {"lookaheads", axes.lookaheads}};
  // Only a bench with a sweep has these, so the manifests of the others stay as they were.
  if (!axes.sweep_keys.empty()) {
    out["sweep_keys"] = axes.sweep_keys;
    out["sweep_points"] = axes.sweep_points;
  }
  return out;
}

BenchIdentity identity_from_manifest(const json& in) {
  BenchIdentity identity;
  identity.fingerprint = in.at("fingerprint").get<std::string>();
  identity.bench_file = in.at("bench").get<std::string>();
  identity.shard =
      Shard{in.at("shard").at(0).get<std::uint64_t>(), in.at("shard").at(1).get<std::uint64_t>()};
  for (const json& plugin : in.at("plugins"))
    identity.plugins.push_back(
        {plugin.at("name").get<std::string>(), plugin.at("version").get<std::string>(),
         plugin.at("library").get<std::string>(), plugin.at("hash").get<std::string>()});
  return identity;
}

std::string describe_plugin(const BenchPlugin& plugin) {
  return fmt::format("{} {} ({}, hash {})", plugin.name, plugin.version, plugin.library,
                     plugin.hash);
}

/// What differs between the plugins a directory's runs used and this bench's, or empty.
std::string plugin_changes(const std::vector<BenchPlugin>& recorded,
                           const std::vector<BenchPlugin>& now) {
  std::string changes;
  const auto add = [&changes](const std::string& change) {
    changes += (changes.empty() ? "" : "; ") + change;
  };
  for (const BenchPlugin& plugin : now) {
    const auto old = std::find_if(recorded.begin(), recorded.end(),
                                  [&](const BenchPlugin& p) { return p.name == plugin.name; });
    if (old == recorded.end())
      add("plugin " + plugin.name + " was not used then");
    else if (!(*old == plugin))
      add("plugin " + describe_plugin(*old) + " is now " + describe_plugin(plugin));
  }
  for (const BenchPlugin& plugin : recorded)
    if (std::none_of(now.begin(), now.end(),
                     [&](const BenchPlugin& p) { return p.name == plugin.name; }))
      add("plugin " + plugin.name + " is no longer used");
  return changes;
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

BenchDirectory::BenchDirectory(std::string path, BenchAxes axes, BenchIdentity identity)
    : path_(std::move(path)), axes_(std::move(axes)), identity_(std::move(identity)) {}

BenchDirectory BenchDirectory::for_bench(const std::string& path, const BenchAxes& axes,
                                         const BenchIdentity& identity) {
  std::error_code error;
  fs::create_directories(path, error);
  if (error)
    throw BenchError("cannot create the results directory " + path + ": " + error.message());
  const fs::path manifest_path = fs::path(path) / kManifest;
  if (fs::exists(manifest_path)) {
    const BenchIdentity found = existing(path).identity();
    const std::string start_over = " Use another --out, or delete the directory to start over.";
    if (found.fingerprint != identity.fingerprint)
      throw BenchError(fmt::format(
          "{} holds the results of another bench (fingerprint {}, this bench is {}): the bench "
          "file or one of its pipelines has changed since.{}",
          path, found.fingerprint, identity.fingerprint, start_over));
    if (found.shard.number != identity.shard.number || found.shard.count != identity.shard.count)
      throw BenchError(fmt::format(
          "{} holds shard {}/{} of this bench, and this is shard {}/{}: give the shard it holds "
          "(--shard {}/{}), or another --out.",
          path, found.shard.number, found.shard.count, identity.shard.number, identity.shard.count,
          found.shard.number, found.shard.count));
    if (const std::string changes = plugin_changes(found.plugins, identity.plugins);
        !changes.empty())
      throw BenchError(fmt::format(
          "{} holds results made with other plugins than this bench would use: {}. Its runs "
          "would not be comparable with new ones.{}",
          path, changes, start_over));
  } else {
    write_text(manifest_path, manifest(axes, identity).dump(2) + "\n");
  }
  end_last_line(fs::path(path) / kJournal);
  BenchDirectory directory(path, axes, identity);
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
      throw BenchError(manifest_path.string() + ": manifest version " + in.at("version").dump() +
                       ", this program reads version " + std::to_string(kManifestVersion) +
                       " (the results of an older foresight: rerun the bench into another --out)");
    return BenchDirectory(path, axes_from_manifest(in), identity_from_manifest(in));
  } catch (const json::exception& error) {
    throw BenchError(manifest_path.string() + " is not a bench manifest: " + error.what());
  }
}

std::vector<RunRecord> BenchDirectory::records(std::vector<std::string>* warnings) const {
  std::vector<RunRecord> found;
  const std::string journal_path = (fs::path(path_) / kJournal).string();
  std::ifstream journal(journal_path, std::ios::binary);
  std::map<std::tuple<std::string, std::string, double, std::string, std::uint64_t,
                      std::vector<std::string>>,
           int>
      line_of_run;
  std::string line;
  for (int number = 1; std::getline(journal, line); ++number) {
    if (line.empty()) continue;
    RunRecord record;
    try {
      record = record_from_json_line(line);
    } catch (const std::runtime_error& error) {
      if (warnings != nullptr)
        warnings->push_back(
            fmt::format("{}:{}: not a whole run record ({}); that run will be run again",
                        journal_path, number, error.what()));
      continue;
    }
    const auto [first, inserted] =
        line_of_run.emplace(std::make_tuple(record.algorithm, record.motion, record.speed,
                                            record.noise, record.seed, record.sweep),
                            number);
    if (!inserted) {
      const std::string point = sweep_label(axes_.sweep_keys, record.sweep);
      throw BenchError(fmt::format(
          "{}:{}: run {} / {} / {} m/s / {} / seed {}{} is recorded twice (first on line {}); a "
          "journal holds each run once: remove one of the two lines",
          journal_path, number, record.algorithm, record.motion, record.speed, record.noise,
          record.seed, point.empty() ? "" : " / " + point, first->second));
    }
    found.push_back(std::move(record));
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
