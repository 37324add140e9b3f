#include "config/pipeline_override.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>

#include "config/raw_param.hpp"
#include "config/yaml_reader.hpp"

namespace foresight {
namespace {

struct Step {
  std::string name;
  bool indexed = false;
  std::size_t index = 0;
};

bool is_key_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
  });
}

/// The steps of `key`, or empty with *problem set.
std::vector<Step> steps_of(const std::string& key, std::string* problem) {
  std::vector<Step> steps;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t end = std::min(key.find('.', begin), key.size());
    std::string part = key.substr(begin, end - begin);
    Step step;
    const std::size_t bracket = part.find('[');
    if (bracket != std::string::npos) {
      const std::string digits = part.substr(bracket + 1, part.size() - bracket - 2);
      if (part.back() != ']' || digits.empty() ||
          !std::all_of(digits.begin(), digits.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }) ||
          digits.size() > 6) {
        *problem = "'" + part + "' is not NAME[INDEX] with a whole index";
        return {};
      }
      step.indexed = true;
      step.index = std::stoul(digits);
      part = part.substr(0, bracket);
    }
    if (!is_key_name(part)) {
      *problem = "'" + part + "' is not a key name (letters, digits, _ and -)";
      return {};
    }
    step.name = part;
    steps.push_back(step);
    begin = end + 1;
  }
  return steps;
}

std::string keys_of(const YAML::Node& mapping) {
  std::vector<std::string> keys;
  for (auto it = mapping.begin(); it != mapping.end(); ++it)
    if (it->first.IsScalar()) keys.push_back(it->first.Scalar());
  return detail::join_names(keys);
}

YAML::Node value_node(const RawParam& value) {
  if (!value.is_list) return YAML::Node(value.items.empty() ? std::string() : value.items.front());
  YAML::Node list(YAML::NodeType::Sequence);
  for (const std::string& item : value.items) list.push_back(item);
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

/// Sets the path steps[k..] under `node` (reached by `walked`) to `value`; returns the problem.
std::string apply(YAML::Node node, const std::vector<Step>& steps, std::size_t k,
                  const std::string& walked, const YAML::Node& value) {
  const Step& step = steps[k];
  const bool last = k + 1 == steps.size();
  if (node.IsSequence()) {
    // A list reached by a name step: every element takes the rest of the path.
    if (node.size() == 0) return walked + " is an empty list";
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string problem =
          apply(node[i], steps, k, walked + "[" + std::to_string(i) + "]", value);
      if (!problem.empty()) return problem;
    }
    return {};
  }
  if (!node.IsMap())
    return (walked.empty() ? std::string("the file") : walked) +
           " is not a mapping, so it has no '" + step.name + "'";
  const std::string here = detail::key_path(walked, step.name);
  if (last && !step.indexed) {
    node[step.name] = value;
    return {};
  }
  if (!node[step.name])
    return (walked.empty() ? std::string("the file") : walked) + " has no '" + step.name +
           "'; it has: " + keys_of(node);
  YAML::Node child = node[step.name];
  if (!step.indexed) return apply(child, steps, k + 1, here, value);
  if (!child.IsSequence() || step.index >= child.size())
    return here + " has no element " + std::to_string(step.index) +
           (child.IsSequence() ? " (it has " + std::to_string(child.size()) + ")"
                               : " (not a list)");
  if (last) {
    child[step.index] = value;
    return {};
  }
  return apply(child[step.index], steps, k + 1, here + "[" + std::to_string(step.index) + "]",
               value);
}

std::string settings_text(const std::vector<PipelineOverride>& overrides) {
  std::string text;
  for (const PipelineOverride& each : overrides)
    text += (text.empty() ? "" : ", ") + describe_override(each);
  return text;
}

}  // namespace

std::string override_value_text(const RawParam& value) { return detail::format_raw(value); }

std::string describe_override(const PipelineOverride& override_setting) {
  return override_setting.key + " = " + override_value_text(override_setting.value);
}

std::string override_key_problem(const std::string& key) {
  std::string problem;
  if (key.empty()) return "an empty key";
  steps_of(key, &problem);
  return problem;
}

PipelineSpec load_pipeline(const std::string& path,
                           const std::vector<PipelineOverride>& overrides) {
  const std::string text = detail::read_config_file(path, "pipeline file");
  const std::string directory = std::filesystem::path(path).parent_path().string();
  PipelineSpec plain = parse_pipeline(text, path, directory);  // the file's own problems first
  if (overrides.empty()) return plain;
  YAML::Node root = YAML::Load(text);
  std::vector<Diagnostic> problems;
  for (const PipelineOverride& each : overrides) {
    std::string problem;
    const std::vector<Step> steps = steps_of(each.key, &problem);
    if (problem.empty()) problem = apply(root, steps, 0, "", value_node(each.value));
    if (!problem.empty())
      problems.push_back(
          {each.where, "sweep key " + each.key + ": in the pipeline " + path + ", " + problem});
  }
  if (!problems.empty()) throw ConfigError(problems);
  YAML::Emitter out;
  out << root;
  try {
    return parse_pipeline(out.c_str(), path, directory);
  } catch (const ConfigError& error) {
    for (const Diagnostic& refused : error.diagnostics())
      problems.push_back({overrides.front().where,
                          "with " + settings_text(overrides) + ", the pipeline " + path +
                              " is refused: " + refused.where.key + ": " + refused.message});
    throw ConfigError(problems);
  }
}

}  // namespace foresight
