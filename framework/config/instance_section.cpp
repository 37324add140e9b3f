#include "config/instance_section.hpp"

#include <algorithm>
#include <cctype>

#include "config/value_ranges.hpp"

namespace foresight::detail {
namespace {

bool is_identifier_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}

bool is_identifier_part(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
}

bool is_lower_snake_part(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

void read_plugin_name(MapReader& mapping, PluginInstanceSpec& spec) {
  mapping.required("plugin", "the name of the plugin this instance runs, e.g. kf_cv");
  std::string plugin;
  mapping.read("plugin", text_rule(), plugin);
  if (plugin.empty()) return;
  if (!is_lower_snake(plugin)) {
    mapping.diagnostics().add(mapping.field("plugin").where,
                              "plugin names are lower_snake ([a-z][a-z0-9_]*, at most " +
                                  std::to_string(kMaxNameLength) + " characters), got " +
                                  excerpt(plugin) +
                                  "; `foresight plugins` lists the installed ones");
    return;
  }
  spec.plugin = plugin;
  spec.plugin_where = mapping.field("plugin").where;
}

void read_raw_param(Diagnostics& diagnostics, const MapReader::Entry& entry,
                    PluginInstanceSpec& spec) {
  std::string problem;
  if (auto raw = to_raw_param(entry.value, &problem)) {
    spec.params.emplace(entry.key, std::move(*raw));
    return;
  }
  diagnostics.add(entry.value.where,
                  "a plugin parameter is a scalar or a list of scalars, " + problem);
}

}  // namespace

bool is_identifier(const std::string& name) {
  return !name.empty() && name.size() <= kMaxNameLength && is_identifier_start(name.front()) &&
         std::all_of(name.begin(), name.end(), is_identifier_part);
}

std::string identifier_rule() {
  return "identifiers ([A-Za-z_][A-Za-z0-9_-]*, at most " + std::to_string(kMaxNameLength) +
         " characters)";
}

bool is_lower_snake(const std::string& name) {
  return !name.empty() && name.size() <= kMaxNameLength && name.front() >= 'a' &&
         name.front() <= 'z' && std::all_of(name.begin(), name.end(), is_lower_snake_part);
}

PluginInstanceSpec read_instance(Diagnostics& diagnostics, const std::string& instance,
                                 const Field& field, const std::string& directory) {
  PluginInstanceSpec spec;
  spec.instance = instance;
  spec.where = field.where;
  MapReader mapping(diagnostics, field, MapReader::AnyKeys{},
                    "a plugin instance mapping, e.g. {plugin: kf_cv}");
  if (!mapping.is_mapping()) return spec;
  read_plugin_name(mapping, spec);
  mapping.read_existing_file("library", directory, spec.library);
  for (const MapReader::Entry& entry : mapping.entries())
    if (entry.key != "plugin" && entry.key != "library") read_raw_param(diagnostics, entry, spec);
  return spec;
}

std::vector<PluginInstanceSpec> read_instances(Diagnostics& diagnostics, const Field& field,
                                               const std::string& directory) {
  std::vector<PluginInstanceSpec> instances;
  MapReader mapping(diagnostics, field, MapReader::AnyKeys{},
                    "a mapping of instance name -> {plugin: NAME, ...}");
  if (mapping.entries().size() > kMaxInstances) {
    diagnostics.add(mapping.where(), "at most " + std::to_string(kMaxInstances) +
                                         " instances, got " +
                                         std::to_string(mapping.entries().size()));
    return instances;
  }
  for (const MapReader::Entry& entry : mapping.entries()) {
    if (!is_identifier(entry.key)) {
      diagnostics.add(entry.key_where,
                      "instance names are " + identifier_rule() + ", got " + excerpt(entry.key));
      continue;
    }
    instances.push_back(read_instance(diagnostics, entry.key, entry.value, directory));
  }
  return instances;
}

}  // namespace foresight::detail
