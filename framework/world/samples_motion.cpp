#include "world/samples_motion.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

#include "world/natural_cubic_spline.hpp"

namespace foresight::detail {
namespace {

constexpr std::array<std::string_view, 4> kColumns = {"t", "x", "y", "z"};
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";
/// Rows a samples file may hold: the spline keeps 7 numbers a row, so 10^6 rows are ~60 MB.
constexpr std::size_t kMaxSampleRows = 1'000'000;

std::string_view trim(std::string_view text) {
  constexpr std::string_view kBlank = " \t\r\n";
  const auto first = text.find_first_not_of(kBlank);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kBlank) - first + 1);
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t begin = 0;
  while (true) {
    const auto comma = line.find(',', begin);
    cells.push_back(trim(line.substr(begin, comma - begin)));
    if (comma == std::string_view::npos) return cells;
    begin = comma + 1;
  }
}

/// A whole cell as a finite double, independent of the C locale.
bool parse_finite(std::string_view cell, double* value) {
  if (cell.size() > 1 && cell.front() == '+') cell.remove_prefix(1);
  const char* end = cell.data() + cell.size();
  const auto [stop, error] = std::from_chars(cell.data(), end, *value);
  return error == std::errc() && stop == end && std::isfinite(*value);
}

bool is_header(const std::vector<std::string_view>& cells) {
  return std::equal(cells.begin(), cells.end(), kColumns.begin(), kColumns.end());
}

class SamplesReader {
 public:
  explicit SamplesReader(std::string path) : path_(std::move(path)) {}

  SampleTable read() {
    std::error_code ignored;
    if (std::filesystem::is_directory(path_, ignored)) {
      throw std::invalid_argument(path_ + ": is a directory, not a samples file");
    }
    std::ifstream in(path_);
    if (!in) throw std::invalid_argument(path_ + ": cannot open the samples file");
    std::string line;
    while (std::getline(in, line)) {
      ++line_number_;
      std::string_view text = line;
      if (line_number_ == 1 && text.substr(0, kUtf8ByteOrderMark.size()) == kUtf8ByteOrderMark) {
        text.remove_prefix(kUtf8ByteOrderMark.size());
      }
      text = trim(text);
      if (text.empty() || text.front() == '#') continue;
      read_line(text);
    }
    if (in.bad()) fail("read error");
    if (!header_seen_) fail("no header line 't,x,y,z' (the file is empty or only comments)");
    if (table_.times.size() < 2) {
      fail("found " + std::to_string(table_.times.size()) +
           " data row(s) after the header; a samples file needs at least 2");
    }
    return std::move(table_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(path_ + ":" + std::to_string(std::max(line_number_, 1)) + ": " +
                                what);
  }

  void read_line(std::string_view text) {
    const std::vector<std::string_view> cells = split_cells(text);
    if (!header_seen_) {
      if (!is_header(cells)) {
        fail("expected the header 't,x,y,z', found '" + std::string(text) + "'");
      }
      header_seen_ = true;
      return;
    }
    if (table_.times.size() >= kMaxSampleRows) {
      fail("more than " + std::to_string(kMaxSampleRows) +
           " data rows, the most a samples file holds");
    }
    if (cells.size() != kColumns.size()) {
      fail("expected 4 cells (t,x,y,z), found " + std::to_string(cells.size()));
    }
    std::array<double, 4> row{};
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      if (!parse_finite(cells[c], &row[c])) {
        fail("column " + std::string(kColumns[c]) + ": '" + std::string(cells[c]) +
             "' is not a finite number");
      }
    }
    if (!table_.times.empty() && !(row[0] > table_.times.back())) {
      fail("t = " + std::string(cells[0]) + " is not greater than the previous row's t (line " +
           std::to_string(previous_row_line_) + "); t must be strictly increasing");
    }
    table_.times.push_back(row[0]);
    table_.positions.emplace_back(row[1], row[2], row[3]);
    previous_row_line_ = line_number_;
  }

  std::string path_;
  int line_number_ = 0;
  int previous_row_line_ = 0;
  bool header_seen_ = false;
  SampleTable table_;
};

class SamplesMotion final : public Motion {
 public:
  explicit SamplesMotion(SampleTable table)
      : spline_(std::move(table.times), std::move(table.positions)) {}

  Vec3 position(double t) const override {
    return spline_.value(std::clamp(t, spline_.first_time(), spline_.last_time()));
  }
  Vec3 velocity(double t) const override {
    if (t < spline_.first_time() || t > spline_.last_time()) return Vec3::Zero();
    return spline_.derivative(t);
  }
  std::optional<std::array<double, 2>> data_span() const override {
    return std::array<double, 2>{spline_.first_time(), spline_.last_time()};
  }

 private:
  NaturalCubicSpline spline_;
};

}  // namespace

SampleTable read_samples_csv(const std::string& path) { return SamplesReader(path).read(); }

std::unique_ptr<Motion> make_samples_motion(const std::string& file,
                                            const std::string& base_directory) {
  if (file.empty()) {
    throw std::invalid_argument(
        "samples motion: file is empty (give the path of a CSV file with header t,x,y,z)");
  }
  std::filesystem::path path(file);
  if (path.is_relative() && !base_directory.empty())
    path = std::filesystem::path(base_directory) / path;
  return std::make_unique<SamplesMotion>(read_samples_csv(path.lexically_normal().string()));
}

}  // namespace foresight::detail
