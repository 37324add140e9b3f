// Reading a run log's run.csv back, row by row, for foresight view.
//
// The file is the run_log output's long-format CSV (its columns and records are documented with
// the plugin, plugins/outputs/run_log/run_log_rows.hpp). Columns are found by name in the header,
// so a file with more columns still reads; records this reader does not know are passed on like
// the others and left to the caller to skip. Quoting follows RFC 4180 (libcsv). The file streams
// through in blocks: a long run's log is never held in memory as text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "foresight/types.hpp"

namespace foresight {

/// One row, typed. Optional fields are empty where the row leaves them empty.
struct RunCsvRow {
  std::size_t line = 0;  ///< where the row starts in the file (the header is line 1)
  std::string_view record;
  double time = 0.0;
  std::string_view agent;
  std::optional<std::int64_t> object;
  std::optional<std::int64_t> k;
  std::optional<Vec3> position;
  std::optional<Vec3> velocity;
  std::optional<Mat3> covariance;  ///< from the upper triangle, symmetric
  std::string_view extra;
};

/// Calls `on_row` for every row of the run.csv at `path`, in file order. Throws ViewError naming
/// the file (and line) when it cannot be read, its header lacks a column, a row has another number
/// of fields than the header, or a field that must be a number is not one (a vector or covariance
/// must be all given or all empty). Exceptions from `on_row` pass through.
void read_run_csv(const std::string& path, const std::function<void(const RunCsvRow&)>& on_row);

}  // namespace foresight
