#include "search/sample_order.hpp"

#include <numeric>
#include <utility>

namespace foresight::mader::detail {

std::uint64_t draw_below(std::mt19937_64& engine, std::uint64_t bound) {
  // Values below `threshold` would make the low residues more likely; 2^64 mod bound of them.
  const std::uint64_t threshold = (0 - bound) % bound;
  std::uint64_t value = engine();
  while (value < threshold) value = engine();
  return value % bound;
}

void shuffled_order(std::uint32_t count, std::uint64_t seed, std::vector<std::uint32_t>& order) {
  order.resize(count);
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  std::mt19937_64 engine(seed);
  for (std::uint32_t i = count; i > 1; --i) {
    const auto j = static_cast<std::uint32_t>(draw_below(engine, i));
    std::swap(order[i - 1], order[j]);
  }
}

}  // namespace foresight::mader::detail
