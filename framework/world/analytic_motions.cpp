#include "world/analytic_motions.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "world/number_text.hpp"

namespace foresight::detail {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// A sinusoid travels horizontally and oscillates along world z; a heading whose vertical part is
// larger than this fraction of its length is refused rather than silently flattened.
constexpr double kMaxSinusoidHeadingVertical = 1e-9;

template <typename Value>
[[noreturn]] void reject(MotionKind kind, const char* field, const char* allowed,
                         const Value& value) {
  throw std::invalid_argument(std::string(motion_kind_name(kind)) + " motion: " + field +
                              " must be " + allowed + " (got " + number_text(value) + ")");
}

void require_positive(MotionKind kind, const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) reject(kind, field, "finite and > 0", value);
}

void require_finite(MotionKind kind, const char* field, double value) {
  if (!std::isfinite(value)) reject(kind, field, "finite", value);
}

void require_finite(MotionKind kind, const char* field, const Vec3& value) {
  if (!value.allFinite()) reject(kind, field, "finite", value);
}

void check_heading(const ObstacleSpec& spec) {
  const Vec3& heading = spec.heading;
  if (!heading.allFinite() || heading.norm() == 0.0) {
    reject(spec.kind, "heading", "a finite, non-zero vector", heading);
  }
  if (spec.kind == MotionKind::sinusoid &&
      std::abs(heading.z()) > kMaxSinusoidHeadingVertical * heading.norm()) {
    reject(spec.kind, "heading",
           "horizontal (z = 0): the sinusoid travels horizontally and oscillates along z", heading);
  }
}

/// Mean of a smooth periodic function over its period by the trapezoidal rule, which converges
/// geometrically for periodic analytic integrands; the number of points doubles until two
/// successive means agree to ~1e-15 (or 2^22 points, for nearly non-smooth integrands).
template <typename Function>
double periodic_mean(const Function& f, double period) {
  constexpr int kFirstPoints = 16;
  constexpr int kMaxPoints = 1 << 22;
  constexpr double kTolerance = 1e-15;
  int points = kFirstPoints;
  double sum = 0.0;
  for (int k = 0; k < points; ++k) sum += f(period * k / points);
  double mean = sum / points;
  while (points < kMaxPoints) {
    for (int k = 0; k < points; ++k) sum += f(period * (k + 0.5) / points);
    points *= 2;
    const double refined = sum / points;
    const bool converged = std::abs(refined - mean) <= kTolerance * std::abs(refined);
    mean = refined;
    if (converged) break;
  }
  return mean;
}

/// Eq. 4: q = anchor + speed * h * (t - anchor_time).
class StraightMotion final : public Motion {
 public:
  explicit StraightMotion(const ObstacleSpec& spec)
      : anchor_(spec.anchor),
        anchor_time_(spec.anchor_time),
        velocity_(spec.speed * spec.heading.normalized()) {}

  Vec3 position(double t) const override { return anchor_ + velocity_ * (t - anchor_time_); }
  Vec3 velocity(double) const override { return velocity_; }

 private:
  Vec3 anchor_;
  double anchor_time_;
  Vec3 velocity_;
};

/// Eq. 5 along any horizontal heading h: q = anchor + B tau h + A sin(omega tau + phi) z, with
/// omega = 2 pi B / lambda and B = speed * lambda / L (L the arc length of one wavelength), so
/// that the mean speed over a period is `speed`.
class SinusoidMotion final : public Motion {
 public:
  explicit SinusoidMotion(const ObstacleSpec& spec)
      : anchor_(spec.anchor),
        anchor_time_(spec.anchor_time),
        phase_(spec.phase),
        amplitude_(spec.shape.sinusoid_amplitude) {
    const double wavelength = spec.shape.sinusoid_wavelength;
    const double along_track_speed =
        spec.speed * wavelength / sine_arc_length(amplitude_, wavelength);
    along_track_velocity_ =
        along_track_speed * Vec3(spec.heading.x(), spec.heading.y(), 0.0).normalized();
    omega_ = kTwoPi * along_track_speed / wavelength;
  }

  Vec3 position(double t) const override {
    const double tau = t - anchor_time_;
    return anchor_ + along_track_velocity_ * tau +
           Vec3(0.0, 0.0, amplitude_ * std::sin(omega_ * tau + phase_));
  }
  Vec3 velocity(double t) const override {
    const double tau = t - anchor_time_;
    return along_track_velocity_ +
           Vec3(0.0, 0.0, amplitude_ * omega_ * std::cos(omega_ * tau + phase_));
  }

 private:
  Vec3 anchor_;
  double anchor_time_;
  double phase_;
  double amplitude_;
  Vec3 along_track_velocity_;
  double omega_ = 0.0;
};

/// Eq. 7: q = anchor + A sin(omega tau + phi) z. The mean speed of a sine is 2 A omega / pi.
class VerticalWaveMotion final : public Motion {
 public:
  explicit VerticalWaveMotion(const ObstacleSpec& spec)
      : anchor_(spec.anchor),
        anchor_time_(spec.anchor_time),
        phase_(spec.phase),
        amplitude_(spec.shape.vertical_amplitude),
        omega_(kPi * spec.speed / (2.0 * amplitude_)) {}

  Vec3 position(double t) const override {
    return anchor_ + Vec3(0.0, 0.0, amplitude_ * std::sin(omega_ * (t - anchor_time_) + phase_));
  }
  Vec3 velocity(double t) const override {
    return Vec3(0.0, 0.0, amplitude_ * omega_ * std::cos(omega_ * (t - anchor_time_) + phase_));
  }

 private:
  Vec3 anchor_;
  double anchor_time_;
  double phase_;
  double amplitude_;
  double omega_;
};

/// Eq. 6 scaled by s and centred on the anchor: q = anchor + s c(omega tau + phi), with
/// omega = speed / (s mean|c'|).
class TrefoilMotion final : public Motion {
 public:
  explicit TrefoilMotion(const ObstacleSpec& spec)
      : anchor_(spec.anchor),
        anchor_time_(spec.anchor_time),
        phase_(spec.phase),
        scale_(spec.shape.trefoil_scale),
        omega_(spec.speed / (scale_ * trefoil_mean_unit_speed())) {}

  Vec3 position(double t) const override { return anchor_ + scale_ * trefoil_curve(parameter(t)); }
  Vec3 velocity(double t) const override { return scale_ * omega_ * trefoil_tangent(parameter(t)); }

 private:
  double parameter(double t) const { return omega_ * (t - anchor_time_) + phase_; }

  Vec3 anchor_;
  double anchor_time_;
  double phase_;
  double scale_;
  double omega_;
};

}  // namespace

void check_analytic_spec(const ObstacleSpec& spec) {
  const MotionKind kind = spec.kind;
  if (kind != MotionKind::straight && kind != MotionKind::sinusoid &&
      kind != MotionKind::vertical_wave && kind != MotionKind::trefoil) {
    throw std::invalid_argument(std::string(motion_kind_name(kind)) +
                                " is not one of the analytic motions (straight, sinusoid, "
                                "vertical_wave, trefoil)");
  }
  require_positive(kind, "speed", spec.speed);
  require_finite(kind, "anchor", spec.anchor);
  require_finite(kind, "anchor_time", spec.anchor_time);
  if (kind != MotionKind::straight) require_finite(kind, "phase", spec.phase);
  switch (kind) {
    case MotionKind::straight:
      check_heading(spec);
      break;
    case MotionKind::sinusoid:
      check_heading(spec);
      require_positive(kind, "shape.sinusoid_amplitude", spec.shape.sinusoid_amplitude);
      require_positive(kind, "shape.sinusoid_wavelength", spec.shape.sinusoid_wavelength);
      break;
    case MotionKind::vertical_wave:
      require_positive(kind, "shape.vertical_amplitude", spec.shape.vertical_amplitude);
      break;
    default:
      require_positive(kind, "shape.trefoil_scale", spec.shape.trefoil_scale);
      break;
  }
}

std::unique_ptr<Motion> make_analytic_motion(const ObstacleSpec& spec) {
  check_analytic_spec(spec);
  switch (spec.kind) {
    case MotionKind::straight:
      return std::make_unique<StraightMotion>(spec);
    case MotionKind::sinusoid:
      return std::make_unique<SinusoidMotion>(spec);
    case MotionKind::vertical_wave:
      return std::make_unique<VerticalWaveMotion>(spec);
    default:
      return std::make_unique<TrefoilMotion>(spec);
  }
}

double sine_arc_length(double amplitude, double wavelength) {
  // L = lambda * mean over x of sqrt(1 + (A k cos(k x))^2), k = 2 pi / lambda; in the variable
  // theta = k x the integrand has period 2 pi whatever lambda is.
  const double slope = amplitude * kTwoPi / wavelength;
  const double mean_stretch = periodic_mean(
      [slope](double theta) {
        const double d = slope * std::cos(theta);
        return std::sqrt(1.0 + d * d);
      },
      kTwoPi);
  return wavelength * mean_stretch;
}

Vec3 trefoil_curve(double u) {
  return Vec3(std::sin(u) + 2.0 * std::sin(2.0 * u), std::cos(u) - 2.0 * std::cos(2.0 * u),
              -std::sin(3.0 * u));
}

Vec3 trefoil_tangent(double u) {
  return Vec3(std::cos(u) + 4.0 * std::cos(2.0 * u), -std::sin(u) + 4.0 * std::sin(2.0 * u),
              -3.0 * std::cos(3.0 * u));
}

double trefoil_mean_unit_speed() {
  // |c'(u)|^2 = 17 + 8 cos 3u + 9 cos^2 3u (>= 137/9, so the knot never stops), of period 2 pi / 3.
  static const double mean = periodic_mean(
      [](double u) {
        const double c = std::cos(3.0 * u);
        return std::sqrt(17.0 + 8.0 * c + 9.0 * c * c);
      },
      kTwoPi / 3.0);
  return mean;
}

}  // namespace foresight::detail
