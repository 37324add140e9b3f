#include "raw_piece_packer.hpp"

#include <cmath>

#include "little_endian.hpp"

namespace foresight::crazyswarm {

PackedPieces pack_raw_pieces(const std::vector<UploadPiece>& pieces, std::size_t first,
                             std::size_t count) {
  PackedPieces packed;
  packed.bytes.reserve(count * static_cast<std::size_t>(kRawPieceBytes));
  for (std::size_t i = first; i < first + count; ++i) {
    const UploadPiece& piece = pieces.at(i);
    std::vector<double> values(piece.coefficients.size() + 1);
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < kPolynomialCoefficients; ++k)
        values[static_cast<std::size_t>(row * kPolynomialCoefficients + k)] =
            piece.coefficients(row, k);
    values.back() = piece.duration;
    for (double value : values) {
      const auto single = static_cast<float>(value);
      if (!std::isfinite(single)) {
        packed.bytes.clear();
        packed.error = "piece " + std::to_string(i) + ": " + std::to_string(value) +
                       " is not a finite float32";
        return packed;
      }
      append_little_endian(single, packed.bytes);
    }
  }
  return packed;
}

}  // namespace foresight::crazyswarm
