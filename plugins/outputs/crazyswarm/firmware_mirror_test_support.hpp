// FirmwareMirror (tests only): the Crazyflie's high-level commander as far as uploaded
// trajectories go, written from the firmware's documented behaviour, so that a test can fly the
// bytes the crazyswarm output writes with the Crazyflie's own float32 arithmetic:
//   - a trajectory memory of memory_bytes, written at byte 132 * pieceOffset (Crazyswarm's
//     uploadTrajectory); a trajectory is defined by an id, a piece offset and a piece count;
//   - the firmware's clock is read as float(microseconds / 1e6) (double division, then float);
//     startTrajectory makes a trajectory current with t_begin = that float at its arrival;
//   - evaluation at a later instant computes t = now - t_begin in float32, then walks the pieces,
//     subtracting each piece's float32 duration while t is beyond it, and evaluates the piece it
//     stops in by Horner's rule on its float32 coefficients (derivatives from the float
//     coefficients i * p[i], each a float product); past the last piece it reports that piece's
//     end position with zero velocity and acceleration: the trajectory has ended.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware_limits.hpp"
#include "foresight/types.hpp"

namespace foresight::crazyswarm::testing {

struct FirmwareState {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  bool ended = false;  ///< past the last piece: holding its end at rest
};

class FirmwareMirror {
 public:
  explicit FirmwareMirror(std::size_t memory_bytes = 4096) : memory_(memory_bytes, 0) {}

  /// Crazyswarm's uploadTrajectory: `bytes` (raw pieces) at byte 132 * piece_offset, then the
  /// definition of `id`.
  void upload(int id, std::int64_t piece_offset, const std::vector<std::uint8_t>& bytes) {
    const auto offset = static_cast<std::size_t>(piece_offset) * kRawPieceBytes;
    if (bytes.size() % kRawPieceBytes != 0 || offset + bytes.size() > memory_.size())
      throw std::out_of_range("the upload does not fit the trajectory memory");
    std::memcpy(memory_.data() + offset, bytes.data(), bytes.size());
    definitions_[id] = {offset, bytes.size() / kRawPieceBytes};
  }

  /// startTrajectory(id, relative=False) arriving at firmware time `usec`.
  void start(int id, std::uint64_t usec) {
    if (definitions_.count(id) == 0) throw std::out_of_range("start of an undefined trajectory");
    current_ = id;
    t_begin_ = clock(usec);
  }

  /// The setpoint of the current trajectory at firmware time `usec`.
  FirmwareState evaluate(std::uint64_t usec) const {
    const Definition& definition = definitions_.at(current_);
    float t = clock(usec) - t_begin_;
    for (std::size_t i = 0; i < definition.pieces; ++i) {
      const Piece piece = piece_at(definition.offset + i * kRawPieceBytes);
      if (t <= piece.duration) return evaluate(piece, t, false);
      t -= piece.duration;
    }
    const Piece last = piece_at(definition.offset + (definition.pieces - 1) * kRawPieceBytes);
    FirmwareState held = evaluate(last, last.duration, true);
    held.velocity.setZero();
    held.acceleration.setZero();
    return held;
  }

  static float clock(std::uint64_t usec) {
    return static_cast<float>(static_cast<double>(usec) / 1e6);
  }

 private:
  struct Definition {
    std::size_t offset = 0;  ///< bytes
    std::size_t pieces = 0;
  };
  struct Piece {
    std::array<std::array<float, kPolynomialCoefficients>, 4> p{};
    float duration = 0.0f;
  };

  Piece piece_at(std::size_t offset) const {
    Piece piece;
    const std::uint8_t* bytes = memory_.data() + offset;
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < kPolynomialCoefficients; ++k, bytes += 4)
        piece.p[static_cast<std::size_t>(row)][static_cast<std::size_t>(k)] = float_at(bytes);
    piece.duration = float_at(bytes);
    return piece;
  }

  static float float_at(const std::uint8_t* bytes) {
    const std::uint32_t bits =
        static_cast<std::uint32_t>(bytes[0]) | (static_cast<std::uint32_t>(bytes[1]) << 8) |
        (static_cast<std::uint32_t>(bytes[2]) << 16) | (static_cast<std::uint32_t>(bytes[3]) << 24);
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

  static float horner(const std::array<float, kPolynomialCoefficients>& p, float t) {
    float x = 0.0f;
    for (int i = kPolynomialCoefficients - 1; i >= 0; --i)
      x = x * t + p[static_cast<std::size_t>(i)];
    return x;
  }

  static std::array<float, kPolynomialCoefficients> derivative(
      const std::array<float, kPolynomialCoefficients>& p) {
    std::array<float, kPolynomialCoefficients> d{};
    for (int i = 1; i < kPolynomialCoefficients; ++i)
      d[static_cast<std::size_t>(i - 1)] = static_cast<float>(i) * p[static_cast<std::size_t>(i)];
    return d;
  }

  static FirmwareState evaluate(const Piece& piece, float t, bool ended) {
    FirmwareState state;
    state.ended = ended;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const auto first = derivative(piece.p[axis]);
      state.position(static_cast<int>(axis)) = horner(piece.p[axis], t);
      state.velocity(static_cast<int>(axis)) = horner(first, t);
      state.acceleration(static_cast<int>(axis)) = horner(derivative(first), t);
    }
    return state;
  }

  std::vector<std::uint8_t> memory_;
  std::map<int, Definition> definitions_;
  int current_ = -1;
  float t_begin_ = 0.0f;
};

/// One firmware tick of a flight played through the mirror.
struct FlownSample {
  double time = 0.0;        ///< run time by the bridge's clock
  std::size_t segment = 0;  ///< the segment current in the firmware
  double lateness = 0.0;    ///< how late (s; negative: early) that segment was started
  FirmwareState state;
};

/// Flies one Crazyflie's entry of upload_plan.json (its segments' .raw files under `directory`)
/// through the mirror as bridge.py does: segments 0 and 1 uploaded first; segment k started at its
/// planned run time plus lateness[k] (the firmware's clock reads boot_seconds + run time);
/// segment k + 1 uploaded as soon as k >= 1 has started. Sampled every 10 ms of firmware time (the
/// high-level commander's rate) from the first start until `until` (run time).
inline std::vector<FlownSample> fly_segments(const nlohmann::json& entry,
                                             const std::filesystem::path& directory,
                                             const std::vector<double>& lateness,
                                             double boot_seconds, double until) {
  const nlohmann::json& segments = entry.at("segments");
  auto raw = [&](std::size_t k) {
    std::ifstream in(directory / segments.at(k).at("raw").get<std::string>(), std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
  };
  auto upload = [&](FirmwareMirror& mirror, std::size_t k) {
    mirror.upload(segments[k].at("trajectory_id").get<int>(),
                  segments[k].at("piece_offset").get<std::int64_t>(), raw(k));
  };
  auto usec = [&](double run_time) {
    return static_cast<std::uint64_t>(std::llround((boot_seconds + run_time) * 1e6));
  };
  FirmwareMirror mirror;
  for (std::size_t k = 0; k < segments.size() && k < 2; ++k) upload(mirror, k);
  std::vector<double> starts;
  for (std::size_t k = 0; k < segments.size(); ++k)
    starts.push_back(segments[k].at("start_time").get<double>() + lateness.at(k));
  std::vector<FlownSample> samples;
  std::size_t started = 0;  // segments started so far
  const std::uint64_t first_tick = (usec(starts[0]) + 9999) / 10000 * 10000;
  for (std::uint64_t tick = first_tick; tick <= usec(until); tick += 10000) {
    while (started < segments.size() && usec(starts[started]) <= tick) {
      mirror.start(segments[started].at("trajectory_id").get<int>(), usec(starts[started]));
      if (started >= 1 && started + 1 < segments.size()) upload(mirror, started + 1);
      ++started;
    }
    FlownSample sample;
    sample.time = static_cast<double>(tick) / 1e6 - boot_seconds;
    sample.segment = started - 1;
    sample.lateness = lateness[started - 1];
    sample.state = mirror.evaluate(tick);
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace foresight::crazyswarm::testing
