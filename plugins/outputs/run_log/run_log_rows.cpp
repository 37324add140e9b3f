#include "run_log_rows.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

namespace foresight::detail {
namespace {

void append_text(std::string_view text, std::string& out) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out.append(text);
    return;
  }
  out.push_back('"');
  for (const char c : text) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
}

template <typename T>
void append_number(const T& value, std::string& out) {
  fmt::format_to(std::back_inserter(out), "{}", value);
}

template <typename T>
void append_optional(const std::optional<T>& value, std::string& out) {
  out.push_back(',');
  if (value) append_number(*value, out);
}

void append_vector(const Vec3* v, std::string& out) {
  for (int i = 0; i < 3; ++i) {
    out.push_back(',');
    if (v != nullptr) append_number((*v)(i), out);
  }
}

void append_covariance(const Mat3* c, std::string& out) {
  static constexpr int kUpperTriangle[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (const auto& [row, column] : kUpperTriangle) {
    out.push_back(',');
    if (c != nullptr) append_number((*c)(row, column), out);
  }
}

}  // namespace

void append_row(const RunLogRow& row, std::string& out) {
  out.append(row.record);
  out.push_back(',');
  append_number(row.time, out);
  out.push_back(',');
  append_text(row.agent, out);
  append_optional(row.object, out);
  append_optional(row.k, out);
  append_vector(row.position, out);
  append_vector(row.velocity, out);
  append_covariance(row.covariance, out);
  out.push_back(',');
  if (row.extra_number)
    append_number(*row.extra_number, out);
  else
    append_text(row.extra_text, out);
  out.push_back('\n');
}

double estimated_truth_bytes(const RunBounds& run, std::size_t obstacles,
                             std::int64_t truth_every) {
  const double truth_steps =
      std::floor(static_cast<double>(run.steps) / static_cast<double>(truth_every)) + 1.0;
  return truth_steps * (static_cast<double>(run.agents) + static_cast<double>(obstacles)) *
         kTruthRowBytes;
}

}  // namespace foresight::detail
