#include "config/bench_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>
#include <set>
#include <string_view>

#include "config/pipeline_override.hpp"
#include "config/raw_param.hpp"
#include "config/value_ranges.hpp"
#include "config/yaml_reader.hpp"

namespace foresight {
namespace {

using detail::Diagnostics;
using detail::Field;
using detail::MapReader;

const std::vector<std::string> kBenchKeys = {"pipeline", "algorithms", "motions", "speeds",
                                             "noise",    "sweep",      "seeds",   "run_time_limit",
                                             "pairs",    "limits"};
constexpr std::size_t kMaxSweepValues = 1000;

/// Names end up in CSV cells and Markdown tables: letters, digits, space and _ + - . ( ).
bool is_table_name(const std::string& name) {
  const auto allowed = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
           std::string_view(" _+-.()").find(c) != std::string_view::npos;
  };
  return !name.empty() && name.size() <= detail::kMaxNameLength && name.front() != ' ' &&
         name.back() != ' ' && std::all_of(name.begin(), name.end(), allowed);
}

void check_table_name(Diagnostics& diagnostics, const SourceLocation& where,
                      const std::string& name, const std::string& what) {
  if (!is_table_name(name))
    diagnostics.add(where,
                    what + " names are letters, digits, spaces and _ + - . ( ) (no leading " +
                        "or trailing space, at most " + std::to_string(detail::kMaxNameLength) +
                        " characters), got " + detail::excerpt(name));
}

BenchAlgorithm read_algorithm(Diagnostics& diagnostics, const MapReader::Entry& entry,
                              const std::string& directory, const std::string& default_pipeline,
                              bool default_given) {
  BenchAlgorithm algorithm;
  algorithm.name = entry.key;
  algorithm.where = entry.key_where;
  check_table_name(diagnostics, entry.key_where, entry.key, "algorithm");
  const Field& value = entry.value;
  bool names_a_pipeline = false;
  if (!value.node.IsNull()) {
    MapReader mapping(diagnostics, value, {"pipeline", "predictor", "planner"});
    names_a_pipeline = mapping.has("pipeline");
    mapping.read_existing_file("pipeline", directory, algorithm.pipeline);
    mapping.read("predictor", detail::text_rule(), algorithm.predictor);
    mapping.read("planner", detail::text_rule(), algorithm.planner);
  }
  if (!names_a_pipeline) algorithm.pipeline = default_pipeline;
  // A default that was given but does not exist has been reported already.
  if (!names_a_pipeline && !default_given)
    diagnostics.add(
        value.where,
        "algorithm '" + entry.key +
            "' has no pipeline: give the bench a top-level `pipeline` or the algorithm its own");
  return algorithm;
}

std::vector<BenchAlgorithm> read_algorithms(Diagnostics& diagnostics, MapReader& top,
                                            const std::string& directory,
                                            const std::string& default_pipeline) {
  const bool default_given = top.has("pipeline");
  const Field field =
      top.required("algorithms", "a mapping of algorithm name -> {predictor, planner, pipeline}");
  std::vector<BenchAlgorithm> algorithms;
  if (!field.present) return algorithms;
  MapReader mapping(
      diagnostics, field, MapReader::AnyKeys{},
      "a mapping of algorithm name -> {predictor: INSTANCE, planner: INSTANCE, pipeline: FILE}");
  if (mapping.entries().size() > detail::kMaxBenchAlgorithms) {
    diagnostics.add(field.where,
                    "a bench has at most " + std::to_string(detail::kMaxBenchAlgorithms) +
                        " algorithms, got " + std::to_string(mapping.entries().size()));
    return algorithms;
  }
  for (const MapReader::Entry& entry : mapping.entries())
    algorithms.push_back(
        read_algorithm(diagnostics, entry, directory, default_pipeline, default_given));
  if (mapping.is_mapping() && algorithms.empty())
    diagnostics.add(field.where, "a bench needs at least one algorithm");
  return algorithms;
}

/// Motion names; whether each pipeline knows them is checked when the bench is planned.
std::vector<std::string> read_motions(Diagnostics& diagnostics, const Field& field) {
  std::vector<std::string> motions;
  for (const Field& item :
       detail::sequence_items(diagnostics, field, "motion names", detail::kMaxBenchMotions)) {
    const std::string name = item.node.IsScalar() ? item.node.Scalar() : "";
    if (!item.node.IsScalar()) {
      diagnostics.add(item.where,
                      "expected a motion name (straight, sinusoid, vertical_wave, "
                      "trefoil, or one of the pipelines' world.motions), got " +
                          detail::describe(item.node));
      continue;
    }
    check_table_name(diagnostics, item.where, name, "motion");
    if (std::find(motions.begin(), motions.end(), name) != motions.end())
      diagnostics.add(item.where, "motion " + name + " is listed twice");
    else
      motions.push_back(name);
  }
  if (field.present && field.node.IsSequence() && field.node.size() == 0)
    diagnostics.add(field.where,
                    "an empty list; leave `motions` out to keep each pipeline's own motion");
  return motions;
}

/// A sweep key that one of the bench's own axes sets already, or empty.
std::string axis_owning(const std::string& key, const BenchSpec& spec) {
  if (!spec.motions.empty() && key == "world.layout.motion") return "motions";
  if (!spec.speeds.empty() && key == "world.layout.speed") return "speeds";
  const std::string sensing = "sensing.";
  if (key.compare(0, sensing.size(), sensing) == 0)
    for (const BenchNoise& noise : spec.noises)
      if (noise.sensing.count(key.substr(sensing.size())) != 0) return "noise";
  return {};
}

std::vector<BenchSweep> read_sweeps(Diagnostics& diagnostics, const Field& field,
                                    const BenchSpec& spec) {
  std::vector<BenchSweep> sweeps;
  MapReader mapping(diagnostics, field, MapReader::AnyKeys{},
                    "a mapping of pipeline key -> [values], e.g. {agents.perception_range: [5, "
                    "10]}");
  for (const MapReader::Entry& entry : mapping.entries()) {
    BenchSweep sweep{entry.key, {}, entry.key_where};
    if (const std::string problem = override_key_problem(entry.key); !problem.empty()) {
      diagnostics.add(entry.key_where,
                      "a sweep key is a dotted pipeline path such as "
                      "planners.mader.planning_radius or agents[0].radius: " +
                          problem);
      continue;
    }
    if (const std::string axis = axis_owning(entry.key, spec); !axis.empty()) {
      diagnostics.add(entry.key_where, "the bench's `" + axis + "` already sets " + entry.key +
                                           "; sweep it there or leave `" + axis + "` out");
      continue;
    }
    const Field& values = entry.value;
    if (!values.node.IsSequence() || values.node.size() == 0) {
      diagnostics.add(values.where, "expected a non-empty list of the values " + entry.key +
                                        " takes, got " + detail::describe(values.node));
      continue;
    }
    std::set<std::string> seen;
    for (const Field& item :
         detail::sequence_items(diagnostics, values, "values", kMaxSweepValues)) {
      std::string problem;
      const std::optional<RawParam> raw = detail::to_raw_param(item, &problem);
      if (!raw) {
        diagnostics.add(item.where, "a sweep value is a scalar or a list of scalars, " + problem);
        continue;
      }
      const std::string text = detail::format_raw(*raw);
      if (!seen.insert(text).second) {
        diagnostics.add(item.where, "value " + text + " of " + entry.key + " is listed twice");
        continue;
      }
      if (text.find_first_of("|\"\r\n") != std::string::npos) {
        diagnostics.add(item.where,
                        "sweep values label the tables' rows, so they hold no |, "
                        "quote or line break, got " +
                            text);
        continue;
      }
      sweep.values.push_back(*raw);
    }
    if (!sweep.values.empty()) sweeps.push_back(std::move(sweep));
  }
  if (mapping.is_mapping() && mapping.entries().empty())
    diagnostics.add(field.where, "an empty mapping; leave `sweep` out to sweep no other key");
  return sweeps;
}

std::vector<double> read_speeds(MapReader& top) {
  std::vector<double> speeds;
  top.read("speeds", detail::real_list_rule("m/s").greater_than(0.0).at_most(detail::kMaxSpeed),
           speeds);
  const Field field = top.field("speeds");
  if (speeds.size() > detail::kMaxBenchSpeeds) {
    top.diagnostics().add(field.where, "a bench sweeps at most " +
                                           std::to_string(detail::kMaxBenchSpeeds) +
                                           " speeds, got " + std::to_string(speeds.size()));
    return {};
  }
  for (std::size_t i = 0; i < speeds.size(); ++i)
    if (std::find(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(i), speeds[i]) !=
        speeds.begin() + static_cast<std::ptrdiff_t>(i))
      top.diagnostics().add(field.where, "speed " + format_value(speeds[i]) + " is listed twice");
  if (field.present && field.node.IsSequence() && field.node.size() == 0)
    top.diagnostics().add(field.where,
                          "an empty list; leave `speeds` out to keep each pipeline's own speed");
  return speeds;
}

BenchNoise read_noise(Diagnostics& diagnostics, const Field& item) {
  BenchNoise noise;
  noise.where = item.where;
  MapReader mapping(diagnostics, item, MapReader::AnyKeys{},
                    "a mapping {name: TEXT, and the sensing parameters to set, e.g. sigma: 0.3}");
  if (!mapping.is_mapping()) return noise;
  mapping.required("name", "the setting's name in the tables, e.g. \"sigma 0.3\"");
  mapping.read("name", detail::text_rule(), noise.name);
  if (!noise.name.empty())
    check_table_name(diagnostics, mapping.field("name").where, noise.name, "noise");
  for (const MapReader::Entry& entry : mapping.entries()) {
    if (entry.key == "name") continue;
    std::string problem;
    if (auto raw = detail::to_raw_param(entry.value, &problem))
      noise.sensing.emplace(entry.key, std::move(*raw));
    else
      diagnostics.add(entry.value.where,
                      "a sensing parameter is a scalar or a list of scalars, " + problem);
  }
  return noise;
}

std::vector<BenchNoise> read_noises(Diagnostics& diagnostics, const Field& field) {
  std::vector<BenchNoise> noises;
  std::set<std::string> names;
  for (const Field& item :
       detail::sequence_items(diagnostics, field, "noise settings", detail::kMaxBenchNoises)) {
    BenchNoise noise = read_noise(diagnostics, item);
    if (!noise.name.empty() && !names.insert(noise.name).second)
      diagnostics.add(item.where, "noise setting \"" + noise.name + "\" is defined twice");
    noises.push_back(std::move(noise));
  }
  if (field.present && field.node.IsSequence() && field.node.size() == 0)
    diagnostics.add(field.where,
                    "an empty list; leave `noise` out to keep each pipeline's sensing as it is");
  return noises;
}

void read_seeds(Diagnostics& diagnostics, MapReader& top, BenchSpec& spec) {
  const Field field = top.field("seeds");
  if (!field.present) return;
  std::int64_t first = static_cast<std::int64_t>(spec.first_seed);
  std::int64_t count = static_cast<std::int64_t>(spec.seed_count);
  if (field.node.IsScalar()) {
    top.read("seeds", detail::integer_rule().at_least(1), count);
  } else {
    MapReader mapping(diagnostics, field, {"first", "count"});
    mapping.read("first", detail::integer_rule().at_least(0), first);
    mapping.read("count", detail::integer_rule().at_least(1), count);
  }
  // A run's seed is a pipeline seed, at most 2^63 - 1.
  if (count - 1 > std::numeric_limits<std::int64_t>::max() - first) {
    diagnostics.add(field.where,
                    "the last seed, first + count - 1, must be at most 2^63 - 1, got " +
                        std::to_string(first) + " + " + std::to_string(count) + " - 1");
    return;
  }
  spec.first_seed = static_cast<std::uint64_t>(first);
  spec.seed_count = static_cast<std::uint64_t>(count);
}

std::int64_t read_max_runs(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field, {"max_runs"});
  std::int64_t max_runs = detail::kDefaultMaxBenchRuns;
  mapping.read("max_runs", detail::integer_rule().at_least(1).at_most(1e12), max_runs);
  return max_runs;
}

/// The runs the axes ask for against limits.max_runs (a list left out is one value).
void check_run_count(Diagnostics& diagnostics, const SourceLocation& where, const BenchSpec& spec,
                     std::int64_t max_runs) {
  const auto axis = [](std::size_t size) {
    return static_cast<double>(std::max<std::size_t>(size, 1));
  };
  double sweep_points = 1.0;
  for (const BenchSweep& sweep : spec.sweeps) sweep_points *= axis(sweep.values.size());
  const double runs = static_cast<double>(spec.algorithms.size()) * axis(spec.motions.size()) *
                      axis(spec.speeds.size()) * axis(spec.noises.size()) * sweep_points *
                      static_cast<double>(spec.seed_count);
  if (runs <= static_cast<double>(max_runs)) return;
  diagnostics.add(where, "the bench asks for " + format_value(runs) +
                             " runs (algorithms x motions x speeds x noise x sweep points x "
                             "seeds), more than "
                             "limits.max_runs (" +
                             std::to_string(max_runs) + "): use fewer seeds or raise the limit");
}

std::vector<BenchPair> read_pairs(Diagnostics& diagnostics, const Field& field,
                                  const std::vector<BenchAlgorithm>& algorithms) {
  std::vector<std::string> names;
  for (const BenchAlgorithm& algorithm : algorithms) names.push_back(algorithm.name);
  std::vector<BenchPair> pairs;
  for (const Field& item :
       detail::sequence_items(diagnostics, field, "pairs [A, B] of algorithm names",
                              detail::kMaxBenchAlgorithms * detail::kMaxBenchAlgorithms)) {
    if (!item.node.IsSequence() || item.node.size() != 2 || !item.node[0].IsScalar() ||
        !item.node[1].IsScalar()) {
      diagnostics.add(item.where, "expected a pair [A, B] of algorithm names, got " +
                                      detail::describe(item.node));
      continue;
    }
    BenchPair pair{item.node[0].Scalar(), item.node[1].Scalar(), item.where};
    bool known = true;
    for (const std::string& name : {pair.a, pair.b})
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        diagnostics.add(item.where, "no algorithm named '" + name + "'" +
                                        did_you_mean(name, names) + "; the algorithms are " +
                                        detail::join_names(names));
        known = false;
      }
    if (known && pair.a == pair.b)
      diagnostics.add(item.where,
                      "a pair compares two different algorithms, got " + pair.a + " twice");
    else if (known)
      pairs.push_back(std::move(pair));
  }
  return pairs;
}

void read_bench(Diagnostics& diagnostics, MapReader& top, const std::string& directory,
                BenchSpec& spec) {
  std::string default_pipeline;
  top.read_existing_file("pipeline", directory, default_pipeline);
  spec.algorithms = read_algorithms(diagnostics, top, directory, default_pipeline);
  spec.motions = read_motions(diagnostics, top.field("motions"));
  spec.motions_where = top.field("motions").where;
  spec.speeds = read_speeds(top);
  spec.speeds_where = top.field("speeds").where;
  spec.noises = read_noises(diagnostics, top.field("noise"));
  if (top.has("sweep")) spec.sweeps = read_sweeps(diagnostics, top.field("sweep"), spec);
  read_seeds(diagnostics, top, spec);
  top.read("run_time_limit",
           detail::real_rule("s").greater_than(0.0).at_most(detail::kMaxRunTimeLimit),
           spec.run_time_limit);
  spec.pairs = read_pairs(diagnostics, top.field("pairs"), spec.algorithms);
  const std::int64_t max_runs = read_max_runs(diagnostics, top.field("limits"));
  check_run_count(diagnostics, top.field("seeds").where, spec, max_runs);
}

}  // namespace

BenchSpec parse_bench(const std::string& yaml_text, const std::string& name,
                      const std::string& directory) {
  Diagnostics diagnostics(name);
  BenchSpec spec;
  spec.path = name;
  spec.text = yaml_text;
  const std::optional<YAML::Node> document =
      detail::parse_single_document(diagnostics, yaml_text, "bench file");
  if (document && !document->IsMap()) {
    diagnostics.add(
        document->IsNull() ? SourceLocation{name, 0, 0, ""} : diagnostics.at(document->Mark(), ""),
        "a bench file is a mapping of keys (" + detail::join_names(kBenchKeys) + "), got " +
            detail::describe(*document));
  } else if (document) {
    MapReader top(diagnostics, Field{*document, diagnostics.at(document->Mark(), ""), true},
                  kBenchKeys);
    read_bench(diagnostics, top, detail::absolute_directory(directory), spec);
  }
  diagnostics.throw_if_any();
  return spec;
}

BenchSpec load_bench(const std::string& path) {
  return parse_bench(detail::read_config_file(path, "bench file"), path,
                     std::filesystem::path(path).parent_path().string());
}

}  // namespace foresight
