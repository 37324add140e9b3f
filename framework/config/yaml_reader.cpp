#include "config/yaml_reader.hpp"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "config/raw_param.hpp"
#include "config/value_ranges.hpp"

namespace foresight::detail {
namespace {

int one_based(int zero_based) { return zero_based >= 0 ? zero_based + 1 : 0; }

}  // namespace

SourceLocation Diagnostics::at(const YAML::Mark& mark, std::string key) const {
  return SourceLocation{file_, one_based(mark.line), one_based(mark.column), std::move(key)};
}

void Diagnostics::add(SourceLocation where, std::string message) {
  found_.push_back(Diagnostic{std::move(where), std::move(message)});
}

void Diagnostics::throw_if_any() {
  if (found_.empty()) return;
  std::stable_sort(found_.begin(), found_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::make_pair(a.where.line, a.where.column) <
           std::make_pair(b.where.line, b.where.column);
  });
  throw ConfigError(std::move(found_));
}

std::string key_path(const std::string& parent, const std::string& key) {
  // A key too long to be one the file means is cut, as excerpt() cuts values.
  const std::string shown = key.size() <= 64 ? key : key.substr(0, 64) + "...";
  return parent.empty() ? shown : parent + "." + shown;
}

std::string index_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return excerpt(node.Scalar());
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

std::string excerpt(const std::string& text) {
  constexpr std::size_t kShown = 64;
  if (text.size() <= kShown) return '"' + text + '"';
  return '"' + text.substr(0, kShown) + "...\" (" + std::to_string(text.size()) + " characters)";
}

std::optional<RawParam> to_raw_param(const Field& field, std::string* problem) {
  RawParam raw;
  raw.where = field.where;
  if (field.node.IsScalar()) {
    raw.items.push_back(field.node.Scalar());
    return raw;
  }
  if (!field.node.IsSequence()) {
    *problem = "got " + describe(field.node);
    return std::nullopt;
  }
  raw.is_list = true;
  if (field.node.size() > kMaxListItems) {
    *problem = "got a list of " + std::to_string(field.node.size()) + " elements (at most " +
               std::to_string(kMaxListItems) + ")";
    return std::nullopt;
  }
  for (const YAML::Node& element : field.node) {
    if (!element.IsScalar()) {
      *problem = "got a list holding " + describe(element);
      return std::nullopt;
    }
    raw.items.push_back(element.Scalar());
  }
  return raw;
}

std::vector<Field> sequence_items(Diagnostics& diagnostics, const Field& field,
                                  const std::string& what, std::size_t max_items) {
  std::vector<Field> items;
  if (!field.present) return items;
  if (!field.node.IsSequence()) {
    diagnostics.add(field.where, "expected a list of " + what + ", got " + describe(field.node));
    return items;
  }
  if (field.node.size() > max_items) {
    diagnostics.add(field.where, "a list of at most " + std::to_string(max_items) + " " + what +
                                     ", got " + std::to_string(field.node.size()));
    return items;
  }
  for (const YAML::Node& element : field.node) {
    const std::string path = index_path(field.where.key, items.size());
    items.push_back(Field{element, diagnostics.at(element.Mark(), path), true});
  }
  return items;
}

ParamSpec real_rule(std::string unit) { return ParamSpec::real("", 0.0, "").in(std::move(unit)); }
ParamSpec integer_rule() { return ParamSpec::integer("", 0, ""); }
ParamSpec text_rule() { return ParamSpec::text("", "", ""); }
ParamSpec real_list_rule(std::string unit) {
  return ParamSpec::real_list("", {}, "").in(std::move(unit));
}
ParamSpec vec3_rule(std::string unit) { return real_list_rule(std::move(unit)).sizes({3}); }
ParamSpec point_rule() { return vec3_rule().at_least(-kMaxCoordinate).at_most(kMaxCoordinate); }

MapReader::MapReader(Diagnostics& diagnostics, const Field& field,
                     std::vector<std::string> known_keys)
    : diagnostics_(diagnostics), where_(field.where), known_keys_(std::move(known_keys)) {
  collect_entries(field, "a mapping (keys: " + join_names(known_keys_) + ")");
  report_unknown_keys();
}

MapReader::MapReader(Diagnostics& diagnostics, const Field& field, AnyKeys,
                     const std::string& description)
    : diagnostics_(diagnostics), where_(field.where) {
  collect_entries(field, description);
}

void MapReader::collect_entries(const Field& field, const std::string& description) {
  if (!field.present) return;
  if (!field.node.IsMap()) {
    diagnostics_.add(where_, "expected " + description + ", got " + describe(field.node));
    return;
  }
  is_mapping_ = true;
  if (field.node.size() > kMaxMappingEntries) {
    diagnostics_.add(where_, "a mapping of at most " + std::to_string(kMaxMappingEntries) +
                                 " keys, got " + std::to_string(field.node.size()));
    return;
  }
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    const SourceLocation key_where = diagnostics_.at(key.Mark(), where_.key);
    if (!key.IsScalar()) {
      diagnostics_.add(key_where, "a key must be a plain name, got " + describe(key));
      continue;
    }
    const std::string path = key_path(where_.key, key.Scalar());
    if (const Entry* earlier = find_entry(key.Scalar())) {
      diagnostics_.add(diagnostics_.at(key.Mark(), path),
                       "duplicate key '" + key.Scalar() + "' (first given at line " +
                           std::to_string(earlier->key_where.line) + ")");
      continue;
    }
    // A key with no value has no place of its own (yaml-cpp marks the next token), and a block
    // mapping or list starts on the lines below its key: both are placed at the key.
    const bool at_key = value.IsNull() || value.Style() == YAML::EmitterStyle::Block;
    const YAML::Mark& value_mark = at_key ? key.Mark() : value.Mark();
    entries_.push_back(Entry{key.Scalar(), diagnostics_.at(key.Mark(), path),
                             Field{value, diagnostics_.at(value_mark, path), true}});
  }
}

void MapReader::report_unknown_keys() {
  for (const Entry& entry : entries_) {
    if (std::find(known_keys_.begin(), known_keys_.end(), entry.key) != known_keys_.end()) continue;
    diagnostics_.add(entry.key_where, "unknown key '" + entry.key + "'" +
                                          did_you_mean(entry.key, known_keys_) +
                                          "; known keys: " + join_names(known_keys_));
  }
}

const MapReader::Entry* MapReader::find_entry(const std::string& key) const {
  for (const Entry& entry : entries_)
    if (entry.key == key) return &entry;
  return nullptr;
}

Field MapReader::field(const std::string& key) const {
  if (!known_keys_.empty() &&
      std::find(known_keys_.begin(), known_keys_.end(), key) == known_keys_.end())
    throw std::logic_error("MapReader: '" + key + "' is not among the keys of " + where_.key);
  if (const Entry* entry = find_entry(key)) return entry->value;
  return Field{YAML::Node(),
               SourceLocation{where_.file, where_.line, where_.column, key_path(where_.key, key)},
               false};
}

Field MapReader::required(const std::string& key, const std::string& what) {
  const Field found = field(key);
  if (!found.present && is_mapping_)
    diagnostics_.add(found.where, "missing required key '" + key + "' (" + what + ")");
  return found;
}

std::optional<ParamValue> MapReader::value(const std::string& key, const ParamSpec& rule) {
  const Field found = field(key);
  if (!found.present) return std::nullopt;
  std::string problem;
  std::optional<ParamValue> value;
  if (const auto raw = to_raw_param(found, &problem))
    value = convert_raw_param(*raw, rule, &problem);
  if (!value) {
    diagnostics_.add(found.where, "expected " + rule.allowed() + ", " + problem);
    return std::nullopt;
  }
  if (rule.type == ParamType::text && std::get<std::string>(*value).empty()) {
    diagnostics_.add(found.where, "expected a non-empty " + rule.allowed() + ", got \"\"");
    return std::nullopt;
  }
  if (rule.type == ParamType::text && std::get<std::string>(*value).size() > kMaxPathLength) {
    diagnostics_.add(found.where, "expected a string of at most " + std::to_string(kMaxPathLength) +
                                      " characters, got " +
                                      std::to_string(std::get<std::string>(*value).size()));
    return std::nullopt;
  }
  if (std::string not_allowed = rule.problem_with(*value); !not_allowed.empty()) {
    if (!rule.choices.empty()) not_allowed += did_you_mean(found.node.Scalar(), rule.choices);
    diagnostics_.add(found.where, not_allowed);
    return std::nullopt;
  }
  return value;
}

bool MapReader::read(const std::string& key, const ParamSpec& rule, double& out) {
  const auto found = value(key, rule);
  if (found) out = std::get<double>(*found);
  return found.has_value();
}

bool MapReader::read(const std::string& key, const ParamSpec& rule, std::int64_t& out) {
  const auto found = value(key, rule);
  if (found) out = std::get<std::int64_t>(*found);
  return found.has_value();
}

bool MapReader::read(const std::string& key, const ParamSpec& rule, std::string& out) {
  const auto found = value(key, rule);
  if (found) out = std::get<std::string>(*found);
  return found.has_value();
}

bool MapReader::read(const std::string& key, const ParamSpec& rule, Vec3& out) {
  const auto found = value(key, rule);
  if (!found) return false;
  const auto& list = std::get<std::vector<double>>(*found);
  if (list.size() != 3) throw std::logic_error("MapReader: a Vec3 rule must have size 3");
  out = Vec3(list[0], list[1], list[2]);
  return true;
}

bool MapReader::read(const std::string& key, const ParamSpec& rule, std::vector<double>& out) {
  const auto found = value(key, rule);
  if (found) out = std::get<std::vector<double>>(*found);
  return found.has_value();
}

void MapReader::read_existing_file(const std::string& key, const std::string& directory,
                                   std::string& out) {
  std::string written;
  read(key, text_rule(), written);
  if (written.empty()) return;
  const std::string path = resolve_path(directory, written);
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    diagnostics_.add(field(key).where, path + " is a directory, not a file");
    return;
  }
  if (!std::filesystem::is_regular_file(path, error)) {
    diagnostics_.add(field(key).where, "no such file: " + path +
                                           " (a relative path is taken from the directory of " +
                                           "the pipeline file, " + directory + ")");
    return;
  }
  out = path;
}

std::optional<std::size_t> MapReader::choice_index(const std::string& key,
                                                   const std::vector<std::string>& names) {
  const auto found = value(key, text_rule().one_of(names));
  if (!found) return std::nullopt;
  const auto it = std::find(names.begin(), names.end(), std::get<std::string>(*found));
  return static_cast<std::size_t>(it - names.begin());
}

std::string resolve_path(const std::string& directory, const std::string& path) {
  const std::filesystem::path given(path);
  if (given.is_absolute()) return given.lexically_normal().string();
  return (std::filesystem::path(directory) / given).lexically_normal().string();
}

std::string join_names(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string read_config_file(const std::string& path, const std::string& what) {
  const auto fail = [&path](const std::string& message) {
    throw ConfigError({Diagnostic{SourceLocation{path, 0, 0, ""}, message}});
  };
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) fail("is a directory, not a " + what);
  std::ifstream file(path, std::ios::binary);
  if (!file) fail("cannot open the " + what + ": " + std::generic_category().message(errno));
  // Read one byte more than allowed, so that a larger file (or a stream such as /dev/zero) is
  // refused without reading it all.
  std::string text(kMaxConfigFileBytes + 1, '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (file.bad()) fail("cannot read the " + what + ": " + std::generic_category().message(errno));
  text.resize(static_cast<std::size_t>(file.gcount()));
  if (text.size() > kMaxConfigFileBytes)
    fail("is larger than " + std::to_string(kMaxConfigFileBytes) + " bytes (1 MiB), the most a " +
         what + " may hold");
  return text;
}

std::optional<YAML::Node> parse_single_document(Diagnostics& diagnostics,
                                                const std::string& yaml_text,
                                                const std::string& what) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(yaml_text);
  } catch (const YAML::DeepRecursion& error) {
    // yaml-cpp 0.7 gives this one the message "bad file". Its guard counts nested parser calls
    // and stops at 2000, which is 498 to 500 levels of lists and mappings depending on their style.
    diagnostics.add(diagnostics.at(error.mark, ""),
                    "invalid YAML: nested too deeply (yaml-cpp reads about 500 levels of lists "
                    "and mappings; a pipeline needs 5)");
    return std::nullopt;
  } catch (const YAML::Exception& error) {
    diagnostics.add(diagnostics.at(error.mark, ""), "invalid YAML: " + error.msg);
    return std::nullopt;
  }
  if (documents.size() > 1) {
    diagnostics.add(
        diagnostics.at(documents[1].Mark(), ""),
        "a " + what +
            " holds one YAML document; this is a second one (after `---`), which would be ignored");
    return std::nullopt;
  }
  return documents.empty() ? YAML::Node() : documents.front();
}

std::string absolute_directory(const std::string& directory) {
  std::error_code error;
  const std::filesystem::path absolute =
      std::filesystem::absolute(directory.empty() ? "." : directory, error);
  return (error ? std::filesystem::path(directory) : absolute).lexically_normal().string();
}

}  // namespace foresight::detail
