#include "view/run_csv.hpp"

#include <csv.h>
#include <fmt/format.h>

#include <array>
#include <charconv>
#include <exception>
#include <fstream>
#include <vector>

#include "view/view_error.hpp"

namespace foresight {
namespace {

enum Column : std::size_t {
  kRecord,
  kTime,
  kAgent,
  kObject,
  kK,
  kX,
  kY,
  kZ,
  kVx,
  kVy,
  kVz,
  kCovXx,
  kCovXy,
  kCovXz,
  kCovYy,
  kCovYz,
  kCovZz,
  kExtra,
  kColumnCount
};

constexpr std::array<std::string_view, kColumnCount> kColumnNames = {
    "record", "t",  "agent",  "object", "k",      "x",      "y",      "z",      "vx",
    "vy",     "vz", "cov_xx", "cov_xy", "cov_xz", "cov_yy", "cov_yz", "cov_zz", "extra"};

/// The CSV state between libcsv's callbacks. Callbacks never throw (they are called from C): the
/// first failure is kept and rethrown once libcsv returns.
class RowAssembler {
 public:
  RowAssembler(const std::string& path, const std::function<void(const RunCsvRow&)>& on_row)
      : path_(path), on_row_(on_row) {}

  void add_field(const char* text, std::size_t size) {
    if (failure_) return;
    if (count_ == fields_.size()) fields_.emplace_back();
    fields_[count_].assign(text, size);
    for (std::size_t i = 0; i < size; ++i) embedded_lines_ += text[i] == '\n' ? 1 : 0;
    ++count_;
  }

  void end_row() {
    if (failure_) return;
    const std::size_t line = next_line_;
    next_line_ += 1 + embedded_lines_;
    embedded_lines_ = 0;
    try {
      if (!header_done_)
        read_header(line);
      else
        dispatch(line);
    } catch (...) {
      failure_ = std::current_exception();
    }
    count_ = 0;
  }

  void rethrow_failure() const {
    if (failure_) std::rethrow_exception(failure_);
  }
  bool has_header() const { return header_done_; }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw ViewError(fmt::format("{}:{}: {}", path_, line, what));
  }

  void read_header(std::size_t line) {
    for (std::size_t c = 0; c < kColumnCount; ++c) {
      std::size_t found = count_;
      for (std::size_t i = 0; i < count_; ++i)
        if (fields_[i] == kColumnNames[c]) found = i;
      if (found == count_)
        fail(line, fmt::format("the header has no column '{}' (is this a run_log run.csv?)",
                               kColumnNames[c]));
      index_[c] = found;
    }
    header_fields_ = count_;
    header_done_ = true;
  }

  const std::string& field(Column c) const { return fields_[index_[c]]; }

  double number(Column c, std::size_t line) const {
    const std::string& text = field(c);
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
      fail(line, fmt::format("{} is '{}', not a number", kColumnNames[c], text));
    return value;
  }

  std::optional<std::int64_t> integer(Column c, std::size_t line) const {
    const std::string& text = field(c);
    if (text.empty()) return std::nullopt;
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size())
      fail(line, fmt::format("{} is '{}', not an integer", kColumnNames[c], text));
    return value;
  }

  /// The columns [first, first + n) as numbers: all empty gives false, all given true.
  bool numbers(Column first, std::size_t n, double* out, std::size_t line) const {
    std::size_t empty = 0;
    for (std::size_t i = 0; i < n; ++i) empty += field(static_cast<Column>(first + i)).empty();
    if (empty == n) return false;
    if (empty != 0)
      fail(line, fmt::format("{} to {} must be all given or all empty", kColumnNames[first],
                             kColumnNames[first + n - 1]));
    for (std::size_t i = 0; i < n; ++i) out[i] = number(static_cast<Column>(first + i), line);
    return true;
  }

  void dispatch(std::size_t line) {
    if (count_ != header_fields_)
      fail(line, fmt::format("{} fields, but the header has {}", count_, header_fields_));
    RunCsvRow row;
    row.line = line;
    row.record = field(kRecord);
    row.time = number(kTime, line);
    row.agent = field(kAgent);
    row.object = integer(kObject, line);
    row.k = integer(kK, line);
    double v[6];
    if (numbers(kX, 3, v, line)) row.position = Vec3(v[0], v[1], v[2]);
    if (numbers(kVx, 3, v, line)) row.velocity = Vec3(v[0], v[1], v[2]);
    if (numbers(kCovXx, 6, v, line)) {
      Mat3 c;
      c << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
      row.covariance = c;
    }
    row.extra = field(kExtra);
    on_row_(row);
  }

  const std::string& path_;
  const std::function<void(const RunCsvRow&)>& on_row_;
  std::vector<std::string> fields_;  ///< reused; the first count_ are the current row's
  std::size_t count_ = 0;
  std::size_t next_line_ = 1;
  std::size_t embedded_lines_ = 0;
  bool header_done_ = false;
  std::size_t header_fields_ = 0;
  std::array<std::size_t, kColumnCount> index_{};
  std::exception_ptr failure_;
};

extern "C" void on_csv_field(void* text, std::size_t size, void* assembler) {
  static_cast<RowAssembler*>(assembler)->add_field(static_cast<const char*>(text), size);
}

extern "C" void on_csv_row_end(int, void* assembler) {
  static_cast<RowAssembler*>(assembler)->end_row();
}

/// libcsv's parser, freed on every path.
class CsvParser {
 public:
  CsvParser() {
    if (csv_init(&parser_, CSV_STRICT | CSV_STRICT_FINI) != 0)
      throw std::runtime_error("cannot initialise libcsv's parser");
  }
  ~CsvParser() { csv_free(&parser_); }
  CsvParser(const CsvParser&) = delete;
  CsvParser& operator=(const CsvParser&) = delete;
  csv_parser* get() { return &parser_; }

 private:
  csv_parser parser_{};
};

}  // namespace

void read_run_csv(const std::string& path, const std::function<void(const RunCsvRow&)>& on_row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ViewError("cannot read " + path + " (no such file, or no permission)");
  CsvParser parser;
  RowAssembler assembler(path, on_row);
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto size = static_cast<std::size_t>(in.gcount());
    const std::size_t parsed =
        csv_parse(parser.get(), block.data(), size, on_csv_field, on_csv_row_end, &assembler);
    assembler.rethrow_failure();
    if (parsed != size)
      throw ViewError(fmt::format("{} is not a well-formed CSV file: {}", path,
                                  csv_strerror(csv_error(parser.get()))));
  }
  if (in.bad()) throw ViewError("cannot read " + path + ": a read failed");
  if (csv_fini(parser.get(), on_csv_field, on_csv_row_end, &assembler) != 0)
    throw ViewError(fmt::format("{} ends inside a quoted field: {}", path,
                                csv_strerror(csv_error(parser.get()))));
  assembler.rethrow_failure();
  if (!assembler.has_header()) throw ViewError(path + " is empty (no header, no rows)");
}

}  // namespace foresight
