#include "runtime/input_digest.hpp"

#include <cstring>
#include <stdexcept>

#include "runtime/fnv1a.hpp"

namespace foresight {

void InputDigest::add(std::uint64_t value) {
  char bytes[8];  // least significant first, whatever the machine's byte order
  for (int byte = 0; byte < 8; ++byte)
    bytes[byte] = static_cast<char>((value >> (8 * byte)) & 0xffU);
  hash_ = fnv1a(hash_, bytes, sizeof bytes);
}

void InputDigest::add(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  add(bits);
}

void InputDigest::add(const Vec3& value) {
  for (int axis = 0; axis < 3; ++axis) add(value[axis]);
}

void InputDigest::add_world(const GroundTruth& world, const std::vector<AxisAlignedBox>& boxes,
                            double duration) {
  add(static_cast<std::uint64_t>(world.obstacle_count()));
  for (int k = 0; k < kWorldDigestSamples; ++k) {
    const double t = duration * k / (kWorldDigestSamples - 1);
    try {
      for (std::size_t i = 0; i < world.obstacle_count(); ++i) {
        const ObstacleTruth truth = world.obstacle(i, t);
        add(static_cast<std::uint64_t>(truth.id));
        add(truth.position);
        add(truth.half_extent);
      }
    } catch (const std::domain_error&) {
      // A path that leaves its domain at t: the run fails there if it gets that far (run_loop);
      // the digest holds the world up to then.
      add(t);
      break;
    }
  }
  add(static_cast<std::uint64_t>(boxes.size()));
  for (const AxisAlignedBox& box : boxes) {
    add(box.center);
    add(box.half_extent);
  }
}

void InputDigest::add_measurements(const std::vector<Measurement>& measurements) {
  for (const Measurement& measurement : measurements) {
    add(static_cast<std::uint64_t>(measurement.obstacle));
    add(measurement.time);
    add(measurement.position);
  }
}

}  // namespace foresight
