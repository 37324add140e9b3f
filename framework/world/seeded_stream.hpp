// SeededStream: the simulated world's random draws (layout placements, drawn motion parameters,
// forests), the same on every platform for one seed.
//
// std::mt19937_64 is specified to the bit, but the standard distributions are
// implementation-defined (libstdc++ and libc++ turn one engine output into different numbers). So
// the draws are made here: a uniform in [0, 1) from the top 53 bits of one engine output,
// (x >> 11) * 2^-53, and normals by the Box-Muller transform of two uniforms, both of the pair used
// (the second is kept for the next normal). The world's streams are seeded by the runtime from the
// run seed and a role (runtime/seeds.hpp), so each consumer has a stream of its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

#include "foresight/types.hpp"

namespace foresight {

class SeededStream {
 public:
  explicit SeededStream(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), every value a multiple of 2^-53; one engine output.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [-1, 1); one engine output.
  double symmetric() { return 2.0 * uniform() - 1.0; }
  /// Standard normal (mean 0, variance 1): two engine outputs every second call.
  double normal();
  /// One of 0 .. count - 1 with equal odds (count > 0); one engine output.
  std::size_t index(std::size_t count);
  /// Uniform in the unit ball, by rejection from the cube (three outputs per attempt; arithmetic
  /// only, so exact everywhere).
  Vec3 in_unit_ball();

 private:
  std::mt19937_64 engine_;
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

}  // namespace foresight
