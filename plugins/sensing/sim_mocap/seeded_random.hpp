// SeededRandom: uniform and standard normal numbers that are the same on every platform for one
// seed.
//
// std::mt19937_64 is specified to the bit, but std::uniform_real_distribution and
// std::normal_distribution are implementation-defined: libstdc++ and libc++ turn the same engine
// output into different numbers. So this class makes its own: a uniform in [0, 1) from the top 53
// bits of one engine output, (x >> 11) * 2^-53, and normals by the Box-Muller transform of two such
// uniforms, both of the pair used (the second is kept for the next call). The transcendental
// functions (log, sqrt, cos, sin) come from the C library; glibc's are the same on every machine
// that runs these benchmarks.
#pragma once

#include <cstdint>
#include <random>

namespace foresight::detail {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed = 0) : engine_(seed) {}

  /// Uniform in [0, 1), every value a multiple of 2^-53.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// Standard normal (mean 0, variance 1).
  double normal();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace foresight::detail
