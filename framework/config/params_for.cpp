#include <set>

#include "config/pipeline_spec.hpp"
#include "config/raw_param.hpp"
#include "config/yaml_reader.hpp"

namespace foresight {

Params params_for(const PluginInstanceSpec& instance, const ParamSchema& schema) {
  detail::Diagnostics diagnostics(instance.where.file);
  std::map<std::string, ParamValue> given;
  std::set<std::string> unconvertible;
  for (const auto& [name, raw] : instance.params) {
    const ParamSpec* spec = schema.find(name);
    if (spec == nullptr) {
      given.emplace(name, detail::format_raw(raw));  // resolve() reports it, with a suggestion
      continue;
    }
    std::string problem;
    if (auto value = detail::convert_raw_param(raw, *spec, &problem)) {
      given.emplace(name, std::move(*value));
      continue;
    }
    diagnostics.add(raw.where,
                    "parameter '" + name + "': expected " + spec->allowed() + ", " + problem);
    unconvertible.insert(name);
  }
  std::vector<ParamIssue> issues;
  std::optional<Params> params = resolve(schema, given, &issues);
  for (const ParamIssue& issue : issues) {
    // An unconvertible value is reported already; resolve() only saw it as missing.
    if (unconvertible.count(issue.name) != 0) continue;
    const auto raw = instance.params.find(issue.name);
    SourceLocation where = raw != instance.params.end() ? raw->second.where : instance.where;
    where.key = detail::key_path(instance.where.key, issue.name);
    diagnostics.add(std::move(where), issue.message);
  }
  diagnostics.throw_if_any();
  return std::move(*params);
}

}  // namespace foresight
