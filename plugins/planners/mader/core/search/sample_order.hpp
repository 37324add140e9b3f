// Sample order: the seeded permutation in which the search visits its velocity samples.
//
// MADER shuffles its samples at random; we shuffle them with a seed so that a replan can be
// repeated exactly. std::shuffle and std::uniform_int_distribution are implementation-defined,
// so the permutation is a Fisher-Yates shuffle over std::mt19937_64 (whose output sequence the
// standard fixes) with an unbiased rejection draw: the same seed gives the same order everywhere.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace foresight::mader::detail {

/// A uniform integer in [0, bound) from `engine`, the same on every standard library (bound > 0).
std::uint64_t draw_below(std::mt19937_64& engine, std::uint64_t bound);

/// Fills `order` with a permutation of 0 .. count - 1 determined by `seed` (reuses its storage).
void shuffled_order(std::uint32_t count, std::uint64_t seed, std::vector<std::uint32_t>& order);

}  // namespace foresight::mader::detail
