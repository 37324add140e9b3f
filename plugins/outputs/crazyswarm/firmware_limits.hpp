// FirmwareLimits: what a Crazyflie accepts, as the adapter checks it before anything is written.
//
// The defaults are those of current crazyflie-firmware (2024.10 and later): a 4096-byte trajectory
// memory (TRAJECTORY_MEMORY_SIZE), 31 trajectory definitions (ids 0..30), raw pieces of 132 bytes
// (8 float32 coefficients for each of x, y, z, yaw, then the float32 duration), so at most 31 raw
// pieces in memory at once. Firmware older than 2024.10 (the one Crazyswarm pins) has 10 ids: set
// `trajectory_ids: 10`. Full-state setpoints travel as int16 millimetres (mm, mm/s, mm/s^2) and
// milliradians per second, so every streamed value must stay within +-32.767 of its SI unit.
#pragma once

#include <cstdint>

namespace foresight::crazyswarm {

constexpr int kPolynomialCoefficients = 8;  ///< degree 7, ascending powers
constexpr int kRawPieceBytes = 4 * (4 * kPolynomialCoefficients + 1);  ///< 132
constexpr double kInt16PackingLimit =
    32.767;  ///< m, m/s, m/s^2, rad/s once packed as int16 milli-units

struct FirmwareLimits {
  std::int64_t memory_bytes = 4096;
  std::int64_t max_pieces = 31;      ///< raw pieces the memory holds in total
  std::int64_t trajectory_ids = 31;  ///< ids 0 .. trajectory_ids - 1 are definable

  /// Raw pieces that fit in memory at once: the smaller of max_pieces and memory_bytes / 132.
  std::int64_t piece_capacity() const {
    const std::int64_t by_bytes = memory_bytes / kRawPieceBytes;
    return by_bytes < max_pieces ? by_bytes : max_pieces;
  }
};

}  // namespace foresight::crazyswarm
