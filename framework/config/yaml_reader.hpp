// Reading a YAML document while collecting every problem with its place.
//
// The pipeline parser reads each mapping through a MapReader that knows the mapping's keys: an
// unknown key, a duplicate key, a value of the wrong type or out of range is reported (file, line,
// column, key path, what is allowed) and reading goes on, so that one ConfigError lists everything.
// Values are checked with the SDK's ParamSpec rules, the same ones plugin parameters obey.
// Internal to foresight_config (yaml-cpp is a private dependency).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "config/pipeline_spec.hpp"
#include "foresight/params.hpp"
#include "foresight/types.hpp"

namespace foresight::detail {

/// Every problem found so far in one file.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  /// The place of `mark` (yaml-cpp counts from 0; diagnostics count from 1) under `key`.
  SourceLocation at(const YAML::Mark& mark, std::string key) const;
  void add(SourceLocation where, std::string message);
  bool empty() const { return found_.empty(); }
  /// Throws ConfigError with every problem, in file order, when there is one.
  void throw_if_any();

 private:
  std::string file_;
  std::vector<Diagnostic> found_;
};

/// "parent.key", or "key" at the top level.
std::string key_path(const std::string& parent, const std::string& key);
/// "parent[index]".
std::string index_path(const std::string& parent, std::size_t index);

/// A YAML value with its key path and place; `present` is false for a key that is not there.
struct Field {
  YAML::Node node;
  SourceLocation where;
  bool present = false;
};

/// What a node holds, for "got ..." messages: nothing, a mapping, a list, "text".
std::string describe(const YAML::Node& node);

/// `text` quoted for a message, cut after 64 characters with its length said: a 50 MB name makes
/// a message of 100 characters, not 50 MB.
std::string excerpt(const std::string& text);

/// `field` as a scalar or a list of scalars; otherwise nullopt and *problem ("got a mapping").
std::optional<RawParam> to_raw_param(const Field& field, std::string* problem);

/// The elements of a list, each with the path key[i]. A field that is not a list, or one longer
/// than `max_items`, is reported, with `what` saying what belongs there, and has no elements.
std::vector<Field> sequence_items(Diagnostics& diagnostics, const Field& field,
                                  const std::string& what, std::size_t max_items);

/// Rules for the pipeline's own values, refined with ParamSpec's builders (greater_than, ...).
ParamSpec real_rule(std::string unit = {});
ParamSpec integer_rule();
ParamSpec text_rule();
ParamSpec real_list_rule(std::string unit = {});
ParamSpec vec3_rule(std::string unit = "m");
/// A point of the world: [x, y, z] in m, each within kMaxCoordinate.
ParamSpec point_rule();

/// One YAML mapping. A field that is not a mapping is reported and reads as empty.
class MapReader {
 public:
  struct Entry {
    std::string key;
    SourceLocation key_where;
    Field value;
  };

  /// Keys must be among `known_keys`; others are reported with the closest known key.
  MapReader(Diagnostics& diagnostics, const Field& field, std::vector<std::string> known_keys);
  /// Any key is allowed (plugin parameters, named instances); `description` says what belongs
  /// there when the field is not a mapping, e.g. "a mapping of instance name -> {plugin: ...}".
  struct AnyKeys {};
  MapReader(Diagnostics& diagnostics, const Field& field, AnyKeys, const std::string& description);

  Diagnostics& diagnostics() { return diagnostics_; }
  const SourceLocation& where() const { return where_; }
  bool is_mapping() const { return is_mapping_; }
  /// In file order, without repeated keys (a repeat is reported).
  const std::vector<Entry>& entries() const { return entries_; }

  Field field(const std::string& key) const;
  bool has(const std::string& key) const { return field(key).present; }
  /// The field; when it is missing, a report at the mapping's place saying what belongs there.
  Field required(const std::string& key, const std::string& what);

  /// `key` read by `rule` (type, range, choices): the value, or nullopt when absent or reported.
  std::optional<ParamValue> value(const std::string& key, const ParamSpec& rule);

  // Each stores the value of `key` in `out` when it is present and allowed (and returns true), and
  // leaves `out` (the default) as it is otherwise. The rule's type must match `out`.
  bool read(const std::string& key, const ParamSpec& rule, double& out);
  bool read(const std::string& key, const ParamSpec& rule, std::int64_t& out);
  bool read(const std::string& key, const ParamSpec& rule, std::string& out);
  bool read(const std::string& key, const ParamSpec& rule, Vec3& out);
  bool read(const std::string& key, const ParamSpec& rule, std::vector<double>& out);

  /// Reads a path; a relative one is resolved against `directory`. The file must exist.
  void read_existing_file(const std::string& key, const std::string& directory, std::string& out);

  /// Reads a name from `names` and stores its index as `Enum`. False when the key is there but
  /// its value is not one of the names (reported).
  template <typename Enum>
  bool read_choice(const std::string& key, const std::vector<std::string>& names, Enum& out) {
    if (!has(key)) return true;
    const auto index = choice_index(key, names);
    if (index) out = static_cast<Enum>(*index);
    return index.has_value();
  }

 private:
  std::optional<std::size_t> choice_index(const std::string& key,
                                          const std::vector<std::string>& names);
  const Entry* find_entry(const std::string& key) const;
  void collect_entries(const Field& field, const std::string& description);
  void report_unknown_keys();

  Diagnostics& diagnostics_;
  SourceLocation where_;
  bool is_mapping_ = false;
  std::vector<Entry> entries_;
  std::vector<std::string> known_keys_;  ///< empty: any key
};

/// The text of the configuration file at `path`; ConfigError at the file when it is a directory,
/// missing or unreadable. `what` names it in the message ("pipeline file", "bench file").
std::string read_config_file(const std::string& path, const std::string& what);

/// The single YAML document of `yaml_text` (a null node for an empty text), or nullopt with the
/// reason reported: invalid YAML, nesting too deep, or a second document.
std::optional<YAML::Node> parse_single_document(Diagnostics& diagnostics,
                                                const std::string& yaml_text,
                                                const std::string& what);

/// `directory` ("" meaning the working directory) as an absolute, normalised path.
std::string absolute_directory(const std::string& directory);

/// `path` made absolute: a relative path is taken relative to `directory` (itself absolute).
std::string resolve_path(const std::string& directory, const std::string& path);

/// A comma-separated list for messages: "a, b, c", or "none".
std::string join_names(const std::vector<std::string>& names);

}  // namespace foresight::detail
