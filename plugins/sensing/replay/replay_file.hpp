// Reading a recorded measurement file for the `replay` sensing plugin.
//
// The format is CSV with the header `t,id,x,y,z` (spaces around fields allowed) and one row per
// measurement: time in seconds, integer obstacle id, position in metres. `#` starts a comment that
// runs to the end of the line; blank lines are ignored; CRLF line ends and a UTF-8 byte-order mark
// are accepted. Messages show a byte that does not print as itself as \xHH. Rows must be
// in non-decreasing time order: reordering them silently would hide a recorder's bug, so a time
// going backwards is an error, like every other defect. The whole file is checked before the run
// starts, and each error names the file and line and says what is wrong.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "foresight/types.hpp"

namespace foresight {

struct RecordedPosition {
  double time = 0.0;
  ObstacleId obstacle = 0;
  Vec3 position = Vec3::Zero();
  int line = 0;  ///< where it is in the file
};

/// Every row of the file at `path`, in file order. Throws ConfigurationError naming path:line,
/// also when it holds more than `max_rows` rows (the run's limits.max_measurements).
std::vector<RecordedPosition> read_replay_file(
    const std::string& path, std::int64_t max_rows = std::numeric_limits<std::int64_t>::max());

}  // namespace foresight
