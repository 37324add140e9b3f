// InputDigest: a hash of what a run is given that its seed decides (the world's obstacle truth,
// static boxes and the sensing's measurements), so that a bench can tell when two of its seeds are
// one sample: a pipeline whose obstacles do not depend on the seed and whose sensing is noise-free
// flies the same run for every seed, and reporting it N times is N fake replicates.
//
// The world part samples every obstacle at kWorldDigestSamples instants spread over the run's
// time limit, and every static box; the sensing part takes the measurements of the run's first
// kSensingDigestSeconds. Both are independent of what the agents do (a world that cannot be
// evaluated at some time is digested up to then). 64-bit FNV-1a over the values' bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "foresight/geometry.hpp"
#include "foresight/ground_truth.hpp"
#include "foresight/measurement.hpp"
#include "runtime/fnv1a.hpp"

namespace foresight {

inline constexpr int kWorldDigestSamples = 1000;
inline constexpr double kSensingDigestSeconds = 1.0;

class InputDigest {
 public:
  void add(double value);
  void add(std::uint64_t value);
  void add(const Vec3& value);
  /// Every obstacle at kWorldDigestSamples instants of [0, duration], and every box.
  void add_world(const GroundTruth& world, const std::vector<AxisAlignedBox>& boxes,
                 double duration);
  void add_measurements(const std::vector<Measurement>& measurements);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = kFnv1aOffset;
};

}  // namespace foresight
