#include "uav_trajectory_csv.hpp"

#include <fmt/format.h>

namespace foresight::crazyswarm {

std::string uav_trajectory_csv_header() {
  std::string header = "duration";
  for (const char* axis : {"x", "y", "z", "yaw"})
    for (int k = 0; k < kPolynomialCoefficients; ++k) header += fmt::format(",{}^{}", axis, k);
  return header;
}

std::string uav_trajectory_csv(const std::vector<UploadPiece>& pieces, std::size_t first,
                               std::size_t count) {
  std::string text = uav_trajectory_csv_header() + "\n";
  for (std::size_t i = first; i < first + count; ++i) {
    const UploadPiece& piece = pieces.at(i);
    text += fmt::format("{:.17g}", piece.duration);
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < kPolynomialCoefficients; ++k)
        text += fmt::format(",{:.17g}", piece.coefficients(row, k));
    text += "\n";
  }
  return text;
}

}  // namespace foresight::crazyswarm
