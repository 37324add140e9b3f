#include "world/path_motion.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "world/number_text.hpp"

namespace foresight::detail {
namespace {

[[noreturn]] void reject(const std::string& what) { throw std::invalid_argument("path: " + what); }

Vec3 turned(const Vec3& v, double cos_yaw, double sin_yaw) {
  return Vec3(cos_yaw * v.x() - sin_yaw * v.y(), sin_yaw * v.x() + cos_yaw * v.y(), v.z());
}

/// p(t) = offset + Rz(yaw) q(u), u = path_time + rate (t - anchor_time); anchored, the offset is
/// anchor - Rz(yaw) q(path_time), so that p(anchor_time) = anchor.
class TimedPath final : public Motion {
 public:
  TimedPath(std::unique_ptr<Motion> path, double rate, double anchor_time, double path_time,
            double yaw)
      : path_(std::move(path)),
        rate_(rate),
        anchor_time_(anchor_time),
        path_time_(path_time),
        cos_yaw_(std::cos(yaw)),
        sin_yaw_(std::sin(yaw)) {}

  void anchor_at(const Vec3& anchor) {
    offset_ = anchor - turned(path_->position(path_time_), cos_yaw_, sin_yaw_);
  }

  Vec3 position(double t) const override {
    return offset_ + turned(path_->position(own_time(t)), cos_yaw_, sin_yaw_);
  }
  Vec3 velocity(double t) const override {
    return rate_ * turned(path_->velocity(own_time(t)), cos_yaw_, sin_yaw_);
  }

 private:
  double own_time(double t) const { return path_time_ + rate_ * (t - anchor_time_); }

  std::unique_ptr<Motion> path_;
  double rate_;
  double anchor_time_;
  double path_time_;
  double cos_yaw_;
  double sin_yaw_;
  Vec3 offset_ = Vec3::Zero();
};

void check_timing(const PathTiming& timing, const Vec3& anchor, double anchor_time) {
  if (timing.speed && !(std::isfinite(*timing.speed) && *timing.speed > 0.0))
    reject("speed must be finite and > 0 m/s (got " + number_text(*timing.speed) + ")");
  if (!timing.anchored) return;
  if (!anchor.allFinite()) reject("anchor must be finite (got " + number_text(anchor) + ")");
  for (const auto& [name, value] : {std::pair<const char*, double>{"anchor_time", anchor_time},
                                    {"path_time", timing.path_time},
                                    {"yaw", timing.yaw}})
    if (!std::isfinite(value)) reject(std::string(name) + " must be finite");
}

}  // namespace

double mean_path_speed(const Motion& path, double u0, double u1) {
  if (!(std::isfinite(u0) && std::isfinite(u1) && u1 > u0))
    reject("speed_window must be two finite times [u0, u1] with u1 > u0 (got [" + number_text(u0) +
           ", " + number_text(u1) + "])");
  const double step = (u1 - u0) / kPathSpeedSamples;
  double length = 0.0;
  try {
    Vec3 previous = path.position(u0);
    for (int k = 1; k <= kPathSpeedSamples; ++k) {
      const Vec3 next = path.position(k == kPathSpeedSamples ? u1 : u0 + k * step);
      length += (next - previous).norm();
      previous = next;
    }
  } catch (const std::domain_error& error) {
    reject("its mean speed over [" + number_text(u0) + ", " + number_text(u1) +
           "] s cannot be measured: " + error.what());
  }
  return length / (u1 - u0);
}

std::unique_ptr<Motion> timed_path(std::unique_ptr<Motion> path, const PathTiming& timing,
                                   const Vec3& anchor, double anchor_time) {
  check_timing(timing, anchor, anchor_time);
  if (!timing.speed && !timing.anchored) return path;
  double rate = 1.0;
  if (timing.speed) {
    const std::array<double, 2> window =
        timing.speed_window.value_or(path->data_span().value_or(kDefaultExpressionSpeedWindow));
    const double own_speed = mean_path_speed(*path, window[0], window[1]);
    if (!(own_speed > 1e-12))
      reject("it does not move during its speed_window [" + number_text(window[0]) + ", " +
             number_text(window[1]) + "] s, so it cannot be flown at a speed");
    rate = *timing.speed / own_speed;
  }
  if (!timing.anchored) return std::make_unique<TimedPath>(std::move(path), rate, 0.0, 0.0, 0.0);
  auto placed =
      std::make_unique<TimedPath>(std::move(path), rate, anchor_time, timing.path_time, timing.yaw);
  try {
    placed->anchor_at(anchor);
  } catch (const std::domain_error& error) {
    reject("it cannot be placed: its position at path_time " + number_text(timing.path_time) +
           " s cannot be evaluated: " + error.what());
  }
  return placed;
}

}  // namespace foresight::detail
