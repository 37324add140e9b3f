// append_little_endian(): numbers as the little-endian bytes the Crazyflie firmware and the bridge
// script's struct formats ('<') expect, whatever the host's byte order.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace foresight::crazyswarm {

static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "the wire formats are IEEE-754 float32 and float64");

template <typename T>
void append_little_endian(T value, std::vector<std::uint8_t>& out) {
  static_assert(std::is_arithmetic_v<T> && (sizeof(T) == 4 || sizeof(T) == 8),
                "32- or 64-bit numbers only");
  using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  Bits bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  for (std::size_t byte = 0; byte < sizeof bits; ++byte)
    out.push_back(static_cast<std::uint8_t>((bits >> (8 * byte)) & 0xFFu));
}

}  // namespace foresight::crazyswarm
