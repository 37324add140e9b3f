#include "config/raw_param.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include "config/yaml_reader.hpp"

namespace foresight::detail {
namespace {

std::string quoted(const std::string& text) { return excerpt(text); }

/// A number as written, cut like excerpt() when it is too long to show.
std::string as_written(const std::string& text) { return text.size() <= 64 ? text : excerpt(text); }

bool is_one_of(const std::string& text, std::initializer_list<const char*> spellings) {
  for (const char* spelling : spellings)
    if (text == spelling) return true;
  return false;
}

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// std::from_chars takes no leading '+', which YAML allows on numbers.
std::string_view without_plus(const std::string& text) {
  std::string_view view(text);
  if (view.size() > 1 && view.front() == '+' && view[1] != '-') view.remove_prefix(1);
  return view;
}

std::optional<bool> parse_boolean(const std::string& text) {
  if (is_one_of(text, {"true", "True", "TRUE"})) return true;
  if (is_one_of(text, {"false", "False", "FALSE"})) return false;
  return std::nullopt;
}

bool looks_like_a_real(const std::string& text) {
  return text.find_first_of(".eE") != std::string::npos &&
         text.find_first_of("0123456789") != std::string::npos;
}

std::optional<std::int64_t> parse_integer(const std::string& text, std::string* problem) {
  const std::string_view view = without_plus(text);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (error == std::errc() && end == view.data() + view.size() && !view.empty()) return value;
  if (error == std::errc::result_out_of_range) {
    *problem = "got " + as_written(text) + " (outside the 64-bit integer range)";
  } else if (looks_like_a_real(text)) {
    *problem =
        "got " + as_written(text) + " (an integer is written without a decimal point or exponent)";
  } else {
    *problem = "got " + quoted(text);
  }
  return std::nullopt;
}

std::optional<double> parse_real(const std::string& text, std::string* problem) {
  const std::string_view view = without_plus(text);
  double value = 0.0;
  const auto [end, error] =
      std::from_chars(view.data(), view.data() + view.size(), value, std::chars_format::general);
  const bool whole_text = end == view.data() + view.size() && !view.empty();
  if (error == std::errc() && whole_text && std::isfinite(value)) return value;
  const std::string lower = lowercase(text);
  if (lower.find("inf") != std::string::npos || lower.find("nan") != std::string::npos) {
    *problem = "got " + quoted(text) + " (numbers must be finite)";
  } else if (error == std::errc::result_out_of_range && whole_text) {
    *problem = "got " + as_written(text) + " (outside the range of a double)";
  } else {
    *problem = "got " + quoted(text);
  }
  return std::nullopt;
}

std::optional<ParamValue> convert_scalar(const std::string& text, ParamType type,
                                         std::string* problem) {
  switch (type) {
    case ParamType::boolean:
      if (const auto value = parse_boolean(text)) return ParamValue(*value);
      *problem = "got " + quoted(text);
      return std::nullopt;
    case ParamType::integer:
      if (const auto value = parse_integer(text, problem)) return ParamValue(*value);
      return std::nullopt;
    case ParamType::real:
      if (const auto value = parse_real(text, problem)) return ParamValue(*value);
      return std::nullopt;
    case ParamType::text:
      return ParamValue(text);
    case ParamType::real_list:
      break;
  }
  *problem = "got " + quoted(text);
  return std::nullopt;
}

std::optional<ParamValue> convert_list(const RawParam& raw, std::string* problem) {
  std::vector<double> values;
  for (std::size_t i = 0; i < raw.items.size(); ++i) {
    std::string element_problem;
    const auto value = parse_real(raw.items[i], &element_problem);
    if (!value) {
      *problem = "got " + format_raw(raw) + " (element " + std::to_string(i) + ", " + raw.items[i] +
                 ", is not a finite number)";
      return std::nullopt;
    }
    values.push_back(*value);
  }
  return ParamValue(std::move(values));
}

/// How to write the single value `item` as a list of a length `sizes` allows (empty: any): "write
/// [10] for a list of one", or "write a list of 3, e.g. [10, 10, 10]" when one is not allowed.
std::string as_list_hint(const std::string& item, const std::vector<std::size_t>& sizes) {
  if (sizes.empty() || std::find(sizes.begin(), sizes.end(), 1) != sizes.end())
    return "write [" + item + "] for a list of one";
  std::size_t length = 0;
  for (std::size_t size : sizes)
    if (size > 0 && (length == 0 || size < length)) length = size;
  if (length == 0) return "write []";
  std::string example = "[";
  for (std::size_t i = 0; i < length; ++i) example += (i ? ", " : "") + item;
  return "write a list of " + std::to_string(length) + ", e.g. " + example + "]";
}

}  // namespace

std::optional<ParamValue> convert_raw_param(const RawParam& raw, const ParamSpec& spec,
                                            std::string* problem) {
  const ParamType type = spec.type;
  if (type == ParamType::real_list) {
    if (raw.is_list) return convert_list(raw, problem);
    const std::string item = raw.items.empty() ? std::string() : raw.items.front();
    *problem = "got the single value " + item + " (" + as_list_hint(item, spec.list_sizes) + ")";
    return std::nullopt;
  }
  if (raw.is_list || raw.items.size() != 1) {
    *problem = "got the list " + format_raw(raw);
    return std::nullopt;
  }
  return convert_scalar(raw.items.front(), type, problem);
}

std::string format_raw(const RawParam& raw) {
  if (!raw.is_list) return raw.items.empty() ? std::string() : raw.items.front();
  std::string text = "[";
  for (std::size_t i = 0; i < raw.items.size(); ++i) text += (i ? ", " : "") + raw.items[i];
  return text + "]";
}

}  // namespace foresight::detail
