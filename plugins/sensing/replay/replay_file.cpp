#include "replay_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

#include "foresight/errors.hpp"
#include "foresight/measurement.hpp"

namespace foresight {
namespace {

constexpr std::array<std::string_view, 5> kColumns = {"t", "id", "x", "y", "z"};
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

/// `text` with every byte that does not print as itself (control characters, bytes of non-ASCII
/// characters) written as \xHH, so that a message shows what differs.
std::string visible(std::string_view text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string shown;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7F) {
      shown += c;
    } else {
      shown += "\\x";
      shown += kHex[byte >> 4];
      shown += kHex[byte & 0xF];
    }
  }
  return shown;
}

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

/// The fields of one line, trimmed.
std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(trimmed(line.substr(begin, comma - begin)));
    if (comma == std::string_view::npos) return fields;
    begin = comma + 1;
  }
}

/// The whole of `text` as a T, or nothing. A leading '+' is accepted.
template <typename T>
std::optional<T> parsed(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

class FileReader {
 public:
  FileReader(std::string path, std::int64_t max_rows)
      : path_(std::move(path)), max_rows_(max_rows) {}

  std::vector<RecordedPosition> read() {
    check_readable();
    std::ifstream in(path_);
    if (!in) fail_file("cannot be opened for reading");
    bool have_header = false;
    std::string raw;
    while (std::getline(in, raw)) {
      ++line_;
      // Editors on Windows start a UTF-8 file with a byte-order mark; it is not part of the header.
      if (line_ == 1 && raw.compare(0, kUtf8ByteOrderMark.size(), kUtf8ByteOrderMark) == 0)
        raw.erase(0, kUtf8ByteOrderMark.size());
      const std::string_view content = without_comment(raw);
      if (content.empty()) continue;
      if (!have_header) {
        check_header(content);
        have_header = true;
      } else {
        if (static_cast<std::int64_t>(rows_.size()) >= max_rows_)
          fail_line("more than " + std::to_string(max_rows_) +
                    " measurements, the run's limits.max_measurements");
        rows_.push_back(row(content));
      }
    }
    if (in.bad()) fail_file("could not be read to the end");
    if (!have_header) fail_file("has no header line `t,id,x,y,z` (it has no data lines at all)");
    if (rows_.empty()) fail_file("has a header but no measurements");
    return std::move(rows_);
  }

 private:
  void check_readable() const {
    std::error_code error;
    const auto status = std::filesystem::status(path_, error);
    if (!std::filesystem::exists(status)) fail_file("does not exist");
    if (std::filesystem::is_directory(status)) fail_file("is a directory, not a file");
  }

  static std::string_view without_comment(const std::string& raw) {
    std::string_view line(raw);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return trimmed(line.substr(0, line.find('#')));
  }

  void check_header(std::string_view content) const {
    const std::vector<std::string_view> fields = fields_of(content);
    const bool matches = fields.size() == kColumns.size() &&
                         std::equal(fields.begin(), fields.end(), kColumns.begin());
    if (!matches) fail_line("expected the header `t,id,x,y,z`, found `" + visible(content) + "`");
  }

  RecordedPosition row(std::string_view content) {
    const std::vector<std::string_view> fields = fields_of(content);
    if (fields.size() != kColumns.size())
      fail_line("expected 5 columns (t,id,x,y,z), found " + std::to_string(fields.size()));
    RecordedPosition r;
    r.line = line_;
    r.time = real(fields[0], "t");
    r.obstacle = identifier(fields[1]);
    r.position = Vec3(real(fields[2], "x"), real(fields[3], "y"), real(fields[4], "z"));
    if (!rows_.empty() && r.time < rows_.back().time)
      fail_line("time " + std::string(fields[0]) + " is earlier than the time on line " +
                std::to_string(rows_.back().line) + "; rows must be in non-decreasing time order");
    Measurement m;
    m.time = r.time;
    m.position = r.position;
    if (const char* defect = measurement_defect(m)) fail_line(defect);
    return r;
  }

  double real(std::string_view text, std::string_view column) const {
    const std::optional<double> value = parsed<double>(text);
    if (!value) fail_line(in_column(column) + "`" + visible(text) + "` is not a number");
    if (!std::isfinite(*value))
      fail_line(in_column(column) + "`" + visible(text) + "` is not finite");
    return *value;
  }

  ObstacleId identifier(std::string_view text) const {
    const std::optional<ObstacleId> value = parsed<ObstacleId>(text);
    if (!value) fail_line(in_column("id") + "`" + visible(text) + "` is not an integer");
    return *value;
  }

  static std::string in_column(std::string_view column) {
    return "column `" + std::string(column) + "`: ";
  }

  [[noreturn]] void fail_line(const std::string& what) const {
    throw ConfigurationError(path_ + ":" + std::to_string(line_) + ": " + what);
  }

  [[noreturn]] void fail_file(const std::string& what) const {
    throw ConfigurationError("replay file " + path_ + " " + what);
  }

  std::string path_;
  std::int64_t max_rows_;
  int line_ = 0;
  std::vector<RecordedPosition> rows_;
};

}  // namespace

std::vector<RecordedPosition> read_replay_file(const std::string& path, std::int64_t max_rows) {
  return FileReader(path, max_rows).read();
}

}  // namespace foresight
