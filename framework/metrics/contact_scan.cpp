#include "metrics/contact_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "foresight/geometry.hpp"

namespace foresight::detail {

namespace {

struct Sample {
  double time = 0.0;
  RelativeState state;
  double separation = 0.0;
  double clearance = 0.0;

  bool touching() const { return clearance <= 0.0; }
};

class ContactScan {
 public:
  ContactScan(const RelativeMotion& motion, const ContactShape& shape, ScanMinima minima,
              std::vector<TimeInterval>& contacts)
      : motion_(motion),
        box_{Vec3::Zero(), shape.half_extent},
        radius_(shape.radius),
        minima_(minima),
        contacts_(contacts) {}

  void run(double t0, double t1) {
    const Sample a = sample(t0);
    if (t1 <= t0) {
      if (a.touching()) add(t0, t0);
      return;
    }
    refine(a, sample(t1), 0);
  }

 private:
  Sample sample(double time) {
    Sample s;
    s.time = time;
    s.state = motion_(time);
    if (!s.state.offset.allFinite() || !s.state.velocity.allFinite())
      throw std::invalid_argument("non-finite position or velocity at t = " + std::to_string(time));
    s.separation = s.state.offset.norm();
    s.clearance = box_.distance_to(s.state.offset) - radius_;
    lower(minima_.separation, s.separation);
    lower(minima_.clearance, s.clearance);
    return s;
  }

  static void lower(double* minimum, double value) {
    if (minimum != nullptr) *minimum = std::min(*minimum, value);
  }

  static double displacement_bound(const Sample& a, const Sample& b) {
    return motion_reach(a.state.offset, a.state.velocity, b.state.offset, b.state.velocity,
                        b.time - a.time);
  }

  /// Whether a running minimum could drop by more than the tolerance inside [a, b].
  static bool could_beat(const double* minimum, double at_a, double at_b, double displacement) {
    return minimum != nullptr &&
           (at_a + at_b - displacement) / 2.0 < *minimum - kRelativeMotionTolerance;
  }

  void refine(const Sample& a, const Sample& b, int depth) {
    const double displacement = displacement_bound(a, b);
    const double sum = a.clearance + b.clearance;
    const bool contact_undecided = !(sum > displacement) && !(sum + displacement <= 0.0);
    const bool worth_halving =
        contact_undecided ||
        could_beat(minima_.separation, a.separation, b.separation, displacement) ||
        could_beat(minima_.clearance, a.clearance, b.clearance, displacement);
    if (worth_halving && displacement > kRelativeMotionTolerance &&
        b.time - a.time > kShortestSubinterval && depth < kMaxRefinementDepth) {
      const Sample middle = sample(0.5 * (a.time + b.time));
      refine(a, middle, depth + 1);
      refine(middle, b, depth + 1);
      return;
    }
    if (a.touching() && b.touching()) {
      add(a.time, b.time);
    } else if (a.touching()) {
      add(a.time, crossing(a, b));
    } else if (b.touching()) {
      add(crossing(a, b), b.time);
    }
  }

  /// The time in [a, b] where touching changes, by bisection (a and b differ in touching).
  double crossing(const Sample& a, const Sample& b) const {
    const bool touching_at_a = a.touching();
    double lo = a.time;
    double hi = b.time;
    while (hi - lo > kCrossingTimeTolerance) {
      const double mid = 0.5 * (lo + hi);
      const bool touching_at_mid = box_.distance_to(motion_(mid).offset) - radius_ <= 0.0;
      (touching_at_mid == touching_at_a ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

  void add(double begin, double end) {
    if (!contacts_.empty() && contacts_.back().end >= begin) {
      contacts_.back().end = std::max(contacts_.back().end, end);
      return;
    }
    contacts_.push_back({begin, end});
  }

  const RelativeMotion& motion_;
  AxisAlignedBox box_;
  double radius_;
  ScanMinima minima_;
  std::vector<TimeInterval>& contacts_;
};

}  // namespace

double motion_reach(const Vec3& p0, const Vec3& v0, const Vec3& p1, const Vec3& v1,
                    double duration) {
  if (!(duration > 0.0)) return 0.0;
  const double chord_speed = (p1 - p0).norm() / duration;
  const double speed = std::max({v0.norm(), v1.norm(), chord_speed});
  return kDisplacementSafety * speed * duration;
}

void scan_contacts(const RelativeMotion& motion, const ContactShape& shape, double t0, double t1,
                   ScanMinima minima, std::vector<TimeInterval>& contacts) {
  ContactScan(motion, shape, minima, contacts).run(t0, t1);
}

int new_contacts(const std::vector<TimeInterval>& contacts, double t0, bool touching_before) {
  const bool continues = touching_before && !contacts.empty() && contacts.front().begin <= t0;
  return static_cast<int>(contacts.size()) - (continues ? 1 : 0);
}

double union_length(std::vector<TimeInterval> intervals) {
  std::sort(intervals.begin(), intervals.end(),
            [](const TimeInterval& x, const TimeInterval& y) { return x.begin < y.begin; });
  double length = 0.0;
  double covered_until = -std::numeric_limits<double>::infinity();
  for (const TimeInterval& interval : intervals) {
    const double begin = std::max(interval.begin, covered_until);
    if (interval.end > begin) length += interval.end - begin;
    covered_until = std::max(covered_until, interval.end);
  }
  return length;
}

std::vector<TimeInterval> merged_intervals(std::vector<TimeInterval> intervals) {
  std::sort(intervals.begin(), intervals.end(),
            [](const TimeInterval& x, const TimeInterval& y) { return x.begin < y.begin; });
  std::vector<TimeInterval> merged;
  for (const TimeInterval& interval : intervals) {
    if (!merged.empty() && interval.begin <= merged.back().end)
      merged.back().end = std::max(merged.back().end, interval.end);
    else
      merged.push_back(interval);
  }
  return merged;
}

}  // namespace foresight::detail
