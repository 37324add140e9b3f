// Every numeric parameter of every built-in plugin has a finite range, and every list a bounded
// length (issue 15: a value that validates must not then hang a run, exhaust memory or write
// unbounded data). And the ends of every range work: a short one-agent pipeline with the parameter
// at its least allowed value, and one with it at its largest, either runs to its end or is refused
// by the plugin's configure() with a configuration error that names the parameter. Anything else
// (an exception from the run, a crash, a run that does not end within the test's timeout) fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "config/pipeline_spec.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

namespace fs = boost::filesystem;

// Under AddressSanitizer, which runs 10-20 times slower and is there for memory errors and
// undefined behaviour on the same paths, the runs are shorter (still a few replans each).
#if defined(__SANITIZE_ADDRESS__)
constexpr const char* kSimulatedSeconds = "0.5";
#else
constexpr const char* kSimulatedSeconds = "2";
#endif

const std::vector<std::string> kBuiltIns = {
    "kf_cv", "imm",       "hold_last", "oracle",    "direct",  "mader",     "rmader",
    "ego",   "sim_mocap", "replay",    "udp_mocap", "run_log", "crazyswarm"};

const std::string kRecording =
    std::string(FORESIGHT_SOURCE_DIR) + "/tests/pipeline/configs/recorded.csv";

/// A numeral the config reader reads back as exactly `value`.
std::string numeral(double value, ParamType type) {
  if (type == ParamType::integer) return std::to_string(static_cast<long long>(value));
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

/// The least allowed value: the minimum, or just above it when it is excluded (the smallest
/// normal double above an excluded 0).
double least_allowed(const ParamSpec& spec) {
  if (!spec.minimum_exclusive) return spec.minimum;
  if (spec.type == ParamType::integer) return std::floor(spec.minimum) + 1.0;
  if (spec.minimum == 0.0) return std::numeric_limits<double>::min();
  return std::nextafter(spec.minimum, std::numeric_limits<double>::infinity());
}

/// `value` as the YAML of the parameter: the number, or a list of the shortest non-empty length
/// the spec allows with every element at it.
std::string yaml_value(const ParamSpec& spec, double value) {
  if (spec.type != ParamType::real_list) return numeral(value, spec.type);
  std::size_t length = 0;
  for (std::size_t size : spec.list_sizes)
    if (size > 0 && (length == 0 || size < length)) length = size;
  std::string list = "[";
  for (std::size_t i = 0; i < length; ++i)
    list += (i ? ", " : "") + numeral(value, ParamType::real);
  return list + "]";
}

/// Same name, allowed values, default and doc: a parameter taken over from another plugin.
bool same_spec(const ParamSpec& a, const ParamSpec& b) {
  return a.name == b.name && a.allowed() == b.allowed() && a.default_value == b.default_value &&
         a.doc == b.doc;
}

bool is_numeric(const ParamSpec& spec) {
  return spec.type == ParamType::integer || spec.type == ParamType::real ||
         spec.type == ParamType::real_list;
}

/// The corners of a box are given together: each is tried with the other at the far end of its
/// range (the largest box), besides alone.
const std::map<std::string, std::string> kLowerCorners = {{"workspace_min", "workspace_max"},
                                                          {"arena_min", "arena_max"}};

/// Parameters the pipeline below gives every instance of a plugin (unless `key` is under test).
std::string fixed_parameters(const std::string& plugin, const std::string& key) {
  if (plugin == "replay") return ", file: \"" + kRecording + "\"";
  // A free port: tests may run side by side.
  if (plugin == "udp_mocap" && key != "port") return ", port: 0";
  return "";
}

/// A one-agent, one-obstacle crossing of kSimulatedSeconds in which `plugin` (of `kind`) has
/// `parameters`
/// ("key: value, ..."), the first of them `key`.
std::string pipeline_with(PluginKind kind, const std::string& plugin, const std::string& key,
                          const std::string& parameters) {
  auto instance = [&](PluginKind slot, const std::string& fallback) {
    if (slot != kind) return "{plugin: " + fallback + "}";
    return "{plugin: " + plugin + fixed_parameters(plugin, key) + ", " + parameters + "}";
  };
  return "clock: {step: 0.01, max_duration: " + std::string(kSimulatedSeconds) +
         "}\n"
         "world:\n"
         "  layout: {count: 1, motion: straight, speed: 2.0}\n"
         "sensing: " +
         instance(PluginKind::sensing, "sim_mocap") +
         "\n"
         "predictors:\n"
         "  p: " +
         instance(PluginKind::predictor, "kf_cv") +
         "\n"
         "planners:\n"
         "  q: " +
         instance(PluginKind::planner, "direct") + "\n" +
         (kind == PluginKind::output ? "outputs:\n  o: " + instance(kind, "") + "\n" : "") +
         "agents:\n"
         "  - {name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: p, planner: q}\n";
}

class ParameterRanges : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry();
    registry_->scan(plugin_search_path({}));
  }
  static void TearDownTestSuite() {
    delete registry_;
    registry_ = nullptr;
  }

  void SetUp() override {
    scratch_ = fs::temp_directory_path() / fs::unique_path("foresight-ranges-%%%%-%%%%");
    fs::create_directories(scratch_);
    info_ = registry_->find(GetParam());
    ASSERT_NE(info_, nullptr) << GetParam() << " is not among the built-in plugins";
    schema_ = registry_->create(info_->kind, info_->name)->parameters();
    for (const std::string& earlier : kBuiltIns) {
      if (earlier == GetParam()) break;
      const PluginInfo* other = registry_->find(earlier);
      if (other == nullptr || other->library != info_->library) continue;
      const ParamSchema schema = registry_->create(other->kind, earlier)->parameters();
      earlier_specs_.insert(earlier_specs_.end(), schema.specs().begin(), schema.specs().end());
    }
  }

  /// A parameter taken over from an earlier plugin of the same library (rmader's of mader): its
  /// ends are run under the plugin that declares it, on the same code.
  bool taken_over(const ParamSpec& spec) const {
    return std::any_of(earlier_specs_.begin(), earlier_specs_.end(),
                       [&](const ParamSpec& earlier) { return same_spec(earlier, spec); });
  }
  void TearDown() override { fs::remove_all(scratch_); }

  /// Runs the pipeline with `key: value` and `more` ("key: value, ..."); an empty string when it
  /// ran or was refused naming the key (by configure(), or by begin_run()), else what went wrong.
  std::string outcome(const std::string& key, const std::string& value,
                      const std::string& more = "") {
    const std::string parameters = key + ": " + value + (more.empty() ? "" : ", " + more);
    const std::string yaml = pipeline_with(info_->kind, info_->name, key, parameters);
    try {
      const PipelineSpec spec = parse_pipeline(yaml, "ranges.yaml", scratch_.string());
      RunOptions options;
      options.seed = 1;
      options.output_directory = (scratch_ / "out").string();
      Pipeline pipeline = build_pipeline(spec, *registry_, options);
      run_pipeline(pipeline);
      return {};
    } catch (const ConfigError& error) {
      const std::string message = error.what();
      const bool refused_by_configure =
          message.find("refused its configuration") != std::string::npos;
      if (refused_by_configure && message.find(key) != std::string::npos) return {};
      return "a configuration error that is not configure()'s naming " + key + ": " + message;
    } catch (const std::exception& error) {
      // begin_run() is where a plugin first sees the agents: a value that only the run's size
      // makes impossible (a radio id past 255) is refused there, before the first step.
      const std::string message = error.what();
      if (message.find("failed in begin_run()") != std::string::npos &&
          message.find(key) != std::string::npos)
        return {};
      return "an exception: " + message;
    }
  }

  static PluginRegistry* registry_;
  fs::path scratch_;
  const PluginInfo* info_ = nullptr;
  ParamSchema schema_;
  std::vector<ParamSpec> earlier_specs_;  ///< of the plugins of the same library listed before
};

PluginRegistry* ParameterRanges::registry_ = nullptr;

TEST_P(ParameterRanges, EveryNumericParameterHasAFiniteRangeAndEveryListABoundedLength) {
  for (const ParamSpec& spec : schema_.specs()) {
    if (!is_numeric(spec)) continue;
    EXPECT_TRUE(std::isfinite(spec.minimum) && std::isfinite(spec.maximum))
        << GetParam() << "." << spec.name << ": " << spec.allowed();
    if (spec.type == foresight::ParamType::real_list) {
      EXPECT_FALSE(spec.list_sizes.empty())
          << GetParam() << "." << spec.name << ": " << spec.allowed();
    }
  }
}

TEST_P(ParameterRanges, BothEndsOfEveryRangeRunOrAreRefusedByConfigureNamingTheKey) {
  for (const ParamSpec& spec : schema_.specs()) {
    if (!is_numeric(spec) || taken_over(spec)) continue;
    for (const double end : {least_allowed(spec), spec.maximum}) {
      const std::string value = yaml_value(spec, end);
      const std::string problem = outcome(spec.name, value);
      EXPECT_TRUE(problem.empty())
          << GetParam() << "." << spec.name << ": " << value << " gave " << problem;
    }
  }
}

TEST_P(ParameterRanges, TheLargestBoxOfTwoCornersRuns) {
  for (const auto& [lower, upper] : kLowerCorners) {
    const ParamSpec* low = schema_.find(lower);
    const ParamSpec* high = schema_.find(upper);
    if (low == nullptr || high == nullptr) continue;
    const std::string problem = outcome(lower, yaml_value(*low, low->minimum),
                                        upper + ": " + yaml_value(*high, high->maximum));
    EXPECT_TRUE(problem.empty()) << GetParam() << "." << lower << " and " << upper << ": "
                                 << problem;
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, ParameterRanges, ::testing::ValuesIn(kBuiltIns),
                         [](const ::testing::TestParamInfo<std::string>& plugin) {
                           return plugin.param;
                         });

const std::string kReference = std::string(FORESIGHT_SOURCE_DIR) + "/docs/config-reference.md";
const std::string kBegin =
    "<!-- plugin parameters: made from the plugins' declarations by tests/params "
    "(FORESIGHT_UPDATE_DOCS=1 build/tests/parameter_ranges_test rewrites it) -->\n";
const std::string kEnd = "<!-- end of plugin parameters -->\n";

struct Listed {
  PluginKind kind;
  std::string plugin;
  ParamSpec spec;
};

/// One table per built-in plugin: each parameter's allowed values and default. The parameters an
/// earlier plugin of the same kind declares identically (taken over from it) are named after the
/// table instead.
std::string parameter_tables(const PluginRegistry& registry) {
  std::string text;
  std::vector<Listed> listed;
  for (const std::string& name : kBuiltIns) {
    const PluginInfo* info = registry.find(name);
    if (info == nullptr) throw std::logic_error(name + " is not among the built-in plugins");
    const ParamSchema schema = registry.create(info->kind, name)->parameters();
    text += "\n#### " + std::string(to_string(info->kind)) + " `" + name + "`\n\n";
    std::string rows;
    std::vector<std::pair<std::string, std::string>> taken_over;  // (plugin, its keys)
    for (const ParamSpec& spec : schema.specs()) {
      const auto earlier = std::find_if(listed.begin(), listed.end(), [&](const Listed& entry) {
        return entry.kind == info->kind && same_spec(entry.spec, spec);
      });
      if (earlier != listed.end()) {
        auto from = std::find_if(taken_over.begin(), taken_over.end(),
                                 [&](const auto& entry) { return entry.first == earlier->plugin; });
        if (from == taken_over.end()) from = taken_over.insert(from, {earlier->plugin, ""});
        from->second += (from->second.empty() ? "`" : ", `") + spec.name + "`";
        continue;
      }
      rows += "| `" + spec.name + "` | " + spec.allowed() + " | " +
              (spec.is_required() ? std::string("required") : format_value(*spec.default_value)) +
              " |\n";
    }
    if (!rows.empty()) text += "| parameter | allowed | default |\n|---|---|---|\n" + rows;
    if (!taken_over.empty()) {
      text += rows.empty() ? "Also" : "\nAlso";
      for (std::size_t i = 0; i < taken_over.size(); ++i)
        text +=
            (i ? "; as in `" : ", as in `") + taken_over[i].first + "`: " + taken_over[i].second;
      text += ".\n";
    }
    for (const ParamSpec& spec : schema.specs()) listed.push_back({info->kind, name, spec});
  }
  return text;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ConfigReference, ListsEveryParameterOfEveryBuiltInPluginWithItsRange) {
  PluginRegistry registry;
  registry.scan(plugin_search_path({}));
  const std::string tables = parameter_tables(registry);
  std::string reference = read_file(kReference);
  const std::size_t begin = reference.find(kBegin);
  const std::size_t end = reference.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << kReference << " has no line " << kBegin;
  ASSERT_NE(end, std::string::npos) << kReference << " has no line " << kEnd;
  const std::size_t from = begin + kBegin.size();
  const std::string current = reference.substr(from, end - from);
  if (current == tables) return;
  if (std::getenv("FORESIGHT_UPDATE_DOCS") != nullptr) {
    reference.replace(from, end - from, tables);
    std::ofstream(kReference, std::ios::binary) << reference;
    return;
  }
  ADD_FAILURE() << kReference << " does not list the plugins' parameters as they declare them; "
                << "rerun with FORESIGHT_UPDATE_DOCS=1 to rewrite it. They declare:\n"
                << tables;
}

}  // namespace
}  // namespace foresight
