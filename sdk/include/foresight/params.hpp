// Params: a plugin's declared parameters (the schema) and the values it is configured with.
//
// A plugin declares each parameter once: name, type, default (or "required"), range or choices,
// unit and a one-line doc. The host validates the pipeline YAML against that schema before the
// plugin's configure() runs, so a plugin only ever sees values of the declared type, inside the
// declared range, with defaults filled in. `foresight plugins --describe NAME` prints the schema.
// resolve() below is that validation, usable without the host (for plugin authors' own tests).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace foresight {

enum class ParamType { boolean, integer, real, text, real_list };

inline const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::boolean:
      return "bool";
    case ParamType::integer:
      return "integer";
    case ParamType::real:
      return "real";
    case ParamType::text:
      return "string";
    case ParamType::real_list:
      return "list of reals";
  }
  return "?";
}

/// The alternatives are in ParamType order.
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

inline ParamType type_of(const ParamValue& value) { return static_cast<ParamType>(value.index()); }

inline std::string format_value(const ParamValue& value) {
  std::ostringstream out;
  switch (type_of(value)) {
    case ParamType::boolean:
      out << (std::get<bool>(value) ? "true" : "false");
      break;
    case ParamType::integer:
      out << std::get<std::int64_t>(value);
      break;
    case ParamType::real:
      out << std::get<double>(value);
      break;
    case ParamType::text:
      out << '"' << std::get<std::string>(value) << '"';
      break;
    case ParamType::real_list: {
      out << '[';
      const auto& list = std::get<std::vector<double>>(value);
      for (std::size_t i = 0; i < list.size(); ++i) out << (i ? ", " : "") << list[i];
      out << ']';
      break;
    }
  }
  return out.str();
}

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::optional<ParamValue> default_value;                    ///< empty: the parameter is required
  double minimum = -std::numeric_limits<double>::infinity();  ///< numbers and list elements
  double maximum = std::numeric_limits<double>::infinity();
  bool minimum_exclusive = false;
  std::vector<std::string> choices;     ///< allowed strings; empty: any
  std::vector<std::size_t> list_sizes;  ///< allowed list lengths; empty: any
  std::string unit;
  std::string doc;

  /// A spec of `type` defaulting to `value` (which must hold that type); the typed factories
  /// below are the usual spelling, this one serves code that has the type as a value
  /// (ParamBinding).
  static ParamSpec of_type(std::string name, ParamType type, ParamValue value, std::string doc) {
    ParamSpec spec;
    spec.name = std::move(name);
    spec.type = type;
    spec.default_value = std::move(value);
    spec.doc = std::move(doc);
    return spec;
  }
  static ParamSpec boolean(std::string name, bool value, std::string doc) {
    return of_type(std::move(name), ParamType::boolean, value, std::move(doc));
  }
  static ParamSpec integer(std::string name, std::int64_t value, std::string doc) {
    return of_type(std::move(name), ParamType::integer, value, std::move(doc));
  }
  static ParamSpec real(std::string name, double value, std::string doc) {
    return of_type(std::move(name), ParamType::real, value, std::move(doc));
  }
  static ParamSpec text(std::string name, std::string value, std::string doc) {
    return of_type(std::move(name), ParamType::text, std::move(value), std::move(doc));
  }
  static ParamSpec real_list(std::string name, std::vector<double> value, std::string doc) {
    return of_type(std::move(name), ParamType::real_list, std::move(value), std::move(doc));
  }

  ParamSpec& required() {
    default_value.reset();
    return *this;
  }
  ParamSpec& at_least(double v) {
    minimum = v;
    minimum_exclusive = false;
    return *this;
  }
  ParamSpec& greater_than(double v) {
    minimum = v;
    minimum_exclusive = true;
    return *this;
  }
  ParamSpec& at_most(double v) {
    maximum = v;
    return *this;
  }
  ParamSpec& one_of(std::vector<std::string> allowed) {
    choices = std::move(allowed);
    return *this;
  }
  ParamSpec& sizes(std::vector<std::size_t> allowed) {
    list_sizes = std::move(allowed);
    return *this;
  }
  /// Any length from 0 to `longest`: a bound on the work a list can cause.
  ParamSpec& sizes_up_to(std::size_t longest) {
    list_sizes.clear();
    for (std::size_t n = 0; n <= longest; ++n) list_sizes.push_back(n);
    return *this;
  }
  ParamSpec& in(std::string unit_name) {
    unit = std::move(unit_name);
    return *this;
  }

  bool is_required() const { return !default_value.has_value(); }

  /// What values are allowed, e.g. "real in (0, 100] m" or "one of: a, b".
  std::string allowed() const {
    std::ostringstream out;
    out << to_string(type);
    if (type == ParamType::integer || type == ParamType::real || type == ParamType::real_list) {
      if (std::isfinite(minimum) || std::isfinite(maximum)) {
        out << (type == ParamType::real_list ? ", each in " : " in ")
            << (minimum_exclusive ? '(' : '[');
        if (std::isfinite(minimum))
          out << bound_text(minimum);
        else
          out << "-inf";
        out << ", ";
        if (std::isfinite(maximum))
          out << bound_text(maximum) << ']';
        else
          out << "inf)";
      }
    }
    if (!list_sizes.empty()) out << ", of length " << allowed_sizes();
    if (!choices.empty()) {
      out << ", one of: ";
      for (std::size_t i = 0; i < choices.size(); ++i) out << (i ? ", " : "") << choices[i];
    }
    if (!unit.empty()) out << " (" << unit << ')';
    return out.str();
  }

  /// A finite bound as written in messages: an integer's in full (1000000), a real's to 12
  /// significant digits (a stream's default 6 would print 4294967295 as 4.29497e+09).
  std::string bound_text(double bound) const {
    std::ostringstream out;
    if (type == ParamType::integer && std::abs(bound) < 1e18)
      out << static_cast<std::int64_t>(bound);
    else
      out << std::setprecision(12) << bound;
    return out.str();
  }

  /// The allowed list lengths, e.g. "0 or 3"; three or more consecutive ones as "0 to 256".
  std::string allowed_sizes() const {
    std::ostringstream out;
    for (std::size_t i = 0; i < list_sizes.size();) {
      std::size_t last = i;
      while (last + 1 < list_sizes.size() && list_sizes[last + 1] == list_sizes[last] + 1) ++last;
      out << (i ? " or " : "") << list_sizes[i];
      if (last >= i + 2) {
        out << " to " << list_sizes[last];
        i = last + 1;
      } else {
        ++i;
      }
    }
    return out.str();
  }

  /// Why `value` is not allowed, or an empty string when it is.
  std::string problem_with(const ParamValue& value) const {
    if (type_of(value) != type)
      return "expected " + allowed() + ", got " + to_string(type_of(value)) + " " +
             format_value(value);
    auto out_of_range = [this](double v) {
      return !std::isfinite(v) || v > maximum || (minimum_exclusive ? v <= minimum : v < minimum);
    };
    switch (type) {
      case ParamType::integer:
        if (out_of_range(static_cast<double>(std::get<std::int64_t>(value))))
          return "out of range: expected " + allowed() + ", got " + format_value(value);
        break;
      case ParamType::real:
        if (out_of_range(std::get<double>(value)))
          return "out of range: expected " + allowed() + ", got " + format_value(value);
        break;
      case ParamType::real_list: {
        const auto& list = std::get<std::vector<double>>(value);
        if (!list_sizes.empty() &&
            std::find(list_sizes.begin(), list_sizes.end(), list.size()) == list_sizes.end())
          return "wrong length: expected " + allowed() + ", got " + std::to_string(list.size()) +
                 " elements";
        if (std::any_of(list.begin(), list.end(), out_of_range))
          return "out of range: expected " + allowed() + ", got " + format_value(value);
        break;
      }
      case ParamType::text:
        if (!choices.empty() && std::find(choices.begin(), choices.end(),
                                          std::get<std::string>(value)) == choices.end())
          return "not allowed: expected " + allowed() + ", got " + format_value(value);
        break;
      case ParamType::boolean:
        break;
    }
    return {};
  }
};

/// The declared parameters of one plugin, in declaration order.
class ParamSchema {
 public:
  ParamSchema() = default;
  ParamSchema(std::initializer_list<ParamSpec> specs) : specs_(specs) {}

  ParamSchema& add(ParamSpec spec) {
    if (find(spec.name) != nullptr)
      throw std::logic_error("ParamSchema: '" + spec.name + "' declared twice");
    specs_.push_back(std::move(spec));
    return *this;
  }
  const ParamSpec* find(const std::string& name) const {
    for (const ParamSpec& spec : specs_)
      if (spec.name == name) return &spec;
    return nullptr;
  }
  const std::vector<ParamSpec>& specs() const { return specs_; }
  std::vector<std::string> names() const {
    std::vector<std::string> names;
    for (const ParamSpec& spec : specs_) names.push_back(spec.name);
    return names;
  }

 private:
  std::vector<ParamSpec> specs_;
};

/// Validated parameter values. Reading an undeclared name or with the wrong type is a programming
/// error in the plugin (std::logic_error), not a configuration error.
class Params {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const std::map<std::string, ParamValue>& values() const { return values_; }

  bool boolean(const std::string& name) const { return get<bool>(name); }
  std::int64_t integer(const std::string& name) const { return get<std::int64_t>(name); }
  double real(const std::string& name) const { return get<double>(name); }
  const std::string& text(const std::string& name) const { return get<std::string>(name); }
  const std::vector<double>& real_list(const std::string& name) const {
    return get<std::vector<double>>(name);
  }

 private:
  template <typename T>
  const T& get(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) throw std::logic_error("Params: no parameter '" + name + "'");
    if (const T* value = std::get_if<T>(&it->second)) return *value;
    throw std::logic_error("Params: parameter '" + name + "' is a " +
                           to_string(type_of(it->second)));
  }

  std::map<std::string, ParamValue> values_;
};

/// Edit distances (insert, delete, substitute, and swap of neighbours) from `a` to `b`'s prefixes:
/// element j is the distance between `a` and the first j characters of `b`.
inline std::vector<std::size_t> distances_to_prefixes(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()];
}

inline std::size_t name_distance(const std::string& a, const std::string& b) {
  return distances_to_prefixes(a, b).back();
}

/// The candidate closest to `name` if it is close enough to be a plausible typo, else empty. A
/// mistyped abbreviation counts too: "acel_noise" suggests "accel_noise_density".
inline std::string closest_name(const std::string& name,
                                const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  std::string best_prefix;
  std::size_t best_prefix_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& candidate : candidates) {
    const std::vector<std::size_t> to_prefixes = distances_to_prefixes(name, candidate);
    if (to_prefixes.back() < best_distance) {
      best_distance = to_prefixes.back();
      best = candidate;
    }
    const std::size_t prefix_distance = *std::min_element(to_prefixes.begin(), to_prefixes.end());
    if (prefix_distance < best_prefix_distance) {
      best_prefix_distance = prefix_distance;
      best_prefix = candidate;
    }
  }
  if (best_distance <= std::max<std::size_t>(2, name.size() / 3)) return best;
  if (name.size() >= 4 && best_prefix_distance <= std::max<std::size_t>(1, name.size() / 4))
    return best_prefix;
  return {};
}

/// " (did you mean 'x'?)" or "", for error messages.
inline std::string did_you_mean(const std::string& name,
                                const std::vector<std::string>& candidates) {
  const std::string best = closest_name(name, candidates);
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

struct ParamIssue {
  std::string name;     ///< the parameter the issue is about
  std::string message;  ///< complete sentence naming what is allowed
};

/// Checks `given` against `schema` (unknown names, types, ranges, required) and fills defaults.
/// Every issue is reported, not just the first. Returns the values when there are none.
inline std::optional<Params> resolve(const ParamSchema& schema,
                                     const std::map<std::string, ParamValue>& given,
                                     std::vector<ParamIssue>* issues) {
  std::vector<ParamIssue> found;
  Params params;
  for (const auto& [name, value] : given) {
    const ParamSpec* spec = schema.find(name);
    if (spec == nullptr) {
      std::string known;
      for (const std::string& n : schema.names()) known += (known.empty() ? "" : ", ") + n;
      found.push_back({name, "unknown parameter '" + name + "'" +
                                 did_you_mean(name, schema.names()) +
                                 "; known parameters: " + (known.empty() ? "none" : known)});
      continue;
    }
    const std::string problem = spec->problem_with(value);
    if (!problem.empty()) {
      found.push_back({name, "parameter '" + name + "': " + problem});
      continue;
    }
    params.set(name, value);
  }
  for (const ParamSpec& spec : schema.specs()) {
    if (given.count(spec.name) != 0) continue;
    if (spec.is_required())
      found.push_back({spec.name, "missing required parameter '" + spec.name + "' (" +
                                      spec.allowed() + "): " + spec.doc});
    else
      params.set(spec.name, *spec.default_value);
  }
  if (issues != nullptr) *issues = found;
  if (!found.empty()) return std::nullopt;
  return params;
}

}  // namespace foresight
