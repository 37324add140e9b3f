// pack_raw_pieces(): pieces in the byte layout of the firmware's trajectory memory.
//
// One raw piece (firmware struct poly4d, cflib Poly4D.pack) is 132 bytes: 8 little-endian IEEE-754
// float32 coefficients each of x, y, z and yaw (ascending powers), then the float32 duration (last,
// where the CSV puts it first). These are the bytes Crazyswarm writes at byte offset
// 132 * pieceOffset; having them lets a test evaluate exactly what the Crazyflie will evaluate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "upload_pieces.hpp"

namespace foresight::crazyswarm {

struct PackedPieces {
  std::vector<std::uint8_t> bytes;  ///< 132 per piece; empty when `error` is set
  std::string error;                ///< a value that is not finite as a float32
};

/// pieces[first, first + count) packed back to back.
PackedPieces pack_raw_pieces(const std::vector<UploadPiece>& pieces, std::size_t first,
                             std::size_t count);

}  // namespace foresight::crazyswarm
