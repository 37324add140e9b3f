#include "evasion/evasion.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "foresight/minimum_jerk.hpp"

namespace foresight::planners {
namespace {

/// Metres a sampled position may lie outside the room: round-off of the flights' end points.
constexpr double kRoomSlack = 1e-6;
/// How far beside, above, ... the shortest stop an evasion may aim: from a small sidestep to the
/// width of a room's aisle. Farther points take longer to reach than an encounter lasts.
constexpr std::array<double, 4> kOffsets = {0.5, 1.0, 2.0, 3.0};

bool in_room(const std::optional<Eigen::AlignedBox3d>& room, const Vec3& p) {
  if (!room) return true;
  return (p.array() >= room->min().array() - kRoomSlack).all() &&
         (p.array() <= room->max().array() + kRoomSlack).all();
}

bool stays_in_room(const Trajectory& trajectory, const EvasionProblem& problem) {
  if (!problem.room) return true;
  const double start = trajectory.start_time();
  const double end = trajectory.end_time();
  const auto samples = static_cast<int>(std::ceil((end - start) / problem.step));
  for (int k = 0; k <= samples; ++k)
    if (!in_room(problem.room, trajectory.position(std::min(end, start + k * problem.step))))
      return false;
  return true;
}

/// The unit vector from the obstacle that comes nearest to `rest` over the horizon towards it:
/// the direction an agent stopped at `rest` would want to move. Zero when nothing threatens.
Vec3 away_from_threat(const Vec3& rest, double start, const EvasionProblem& problem) {
  if (!problem.obstacles) return Vec3::Zero();
  double nearest = std::numeric_limits<double>::infinity();
  Vec3 away = Vec3::Zero();
  const auto samples = static_cast<int>(std::ceil(problem.horizon / problem.step));
  for (const Forecast& forecast : *problem.obstacles)
    for (int k = 0; k <= samples; ++k) {
      const double t = start + k * problem.step;
      const Vec3 mean = forecast.mean_at(t);
      const double distance = (rest - mean).norm();
      if (distance < nearest && distance > 0.0) {
        nearest = distance;
        away = (rest - mean) / distance;
      }
    }
  return away;
}

struct Direction {
  Vec3 unit;
  const char* name;
};

/// Away from the threat, then left and right of the motion, up, down, back and ahead.
std::vector<Direction> directions(const TrajectoryPoint& start, const Vec3& rest,
                                  const EvasionProblem& problem) {
  const double speed = start.velocity.norm();
  const Vec3 ahead = speed > 1e-6 ? (start.velocity / speed).eval() : Vec3::UnitX();
  Vec3 left = Vec3::UnitZ().cross(ahead);
  left = left.norm() > 1e-6 ? left.normalized() : Vec3::UnitY();
  std::vector<Direction> all;
  const Vec3 away = away_from_threat(rest, start.time, problem);
  if (!away.isZero(0.0)) all.push_back({away, "away from the threat"});
  all.push_back({left, "left"});
  all.push_back({-left, "right"});
  all.push_back({Vec3::UnitZ(), "up"});
  all.push_back({-Vec3::UnitZ(), "down"});
  all.push_back({-ahead, "back"});
  all.push_back({ahead, "ahead"});
  return all;
}

std::string describe_offset(double metres, const char* direction) {
  std::string number = std::to_string(metres);
  number.erase(number.find_last_not_of('0') + 1);
  if (number.back() == '.') number.pop_back();
  return "brake towards " + number + " m " + direction;
}

}  // namespace

double signed_distance(const AxisAlignedBox& box, const Vec3& p) {
  const Vec3 outside = (p - box.center).cwiseAbs() - box.half_extent;
  if ((outside.array() > 0.0).any()) return outside.cwiseMax(0.0).norm();
  return outside.maxCoeff();
}

ClearanceField::ClearanceField(const EvasionProblem& problem, double start)
    : problem_(&problem), start_(start) {
  for (const SharedTrajectory* other : problem.others)
    if (!other->trajectory.empty()) agents_.push_back(other);
  const auto samples = static_cast<int>(std::ceil(problem.horizon / problem.step));
  for (int k = 0; k <= samples; ++k) {
    const double t = start + std::min(problem.horizon, k * problem.step);
    times_.push_back(t);
    if (problem.obstacles)
      for (const Forecast& forecast : *problem.obstacles)
        regions_.push_back(problem.region(forecast, t));
    for (const SharedTrajectory* other : agents_) others_.push_back(other->trajectory.position(t));
  }
  if (problem.static_boxes)
    for (const AxisAlignedBox& box : *problem.static_boxes)
      static_boxes_.push_back(
          {box.center, box.half_extent + Vec3::Constant(problem.static_inflation)});
}

Clearance ClearanceField::of(const Trajectory& trajectory) const {
  if (trajectory.start_time() != start_)
    return ClearanceField(*problem_, trajectory.start_time()).of(trajectory);
  const EvasionProblem& problem = *problem_;
  const std::size_t obstacles = problem.obstacles ? problem.obstacles->size() : 0;
  // What sets the minimum, as (kind, index); the name is built once, at the end.
  double metres = std::numeric_limits<double>::infinity();
  double when = start_;
  const char* what = nullptr;
  std::size_t which = 0;
  const auto lower = [&](double candidate, double t, const char* kind, std::size_t index) {
    if (!(candidate < metres)) return;
    metres = candidate;
    when = t;
    what = kind;
    which = index;
  };
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const double t = times_[k];
    const Vec3 p = trajectory.position(t);
    for (std::size_t o = 0; o < obstacles; ++o)
      lower(signed_distance(regions_[k * obstacles + o], p) - problem.radius, t, "obstacle",
            static_cast<std::size_t>((*problem.obstacles)[o].obstacle));
    for (std::size_t b = 0; b < static_boxes_.size(); ++b)
      lower(signed_distance(static_boxes_[b], p) - problem.radius, t, "static box", b);
    for (std::size_t a = 0; a < agents_.size(); ++a)
      lower((others_[k * agents_.size() + a] - p).norm() - problem.radius - agents_[a]->radius, t,
            "agent", static_cast<std::size_t>(agents_[a]->agent));
  }
  Clearance best{metres, when, {}};
  if (what) best.from = std::string(what) + " " + std::to_string(which);
  return best;
}

Clearance clearance(const Trajectory& trajectory, const EvasionProblem& problem) {
  return ClearanceField(problem, trajectory.start_time()).of(trajectory);
}

namespace {

/// best_evasion(), scored against `field` (the problem's, from start.time).
std::optional<Evasion> best_flight(const TrajectoryPoint& start, const EvasionProblem& problem,
                                   const ClearanceField& field, const Deadline& deadline) {
  const std::optional<Trajectory> stop = stop_at_rest(start, problem.limits, deadline);
  if (!stop) return std::nullopt;
  std::optional<Evasion> best;
  const auto consider = [&](Trajectory trajectory, std::string manoeuvre) {
    if (!stays_in_room(trajectory, problem)) return;
    Clearance kept = field.of(trajectory);
    if (best && !(kept.metres > best->clearance.metres)) return;
    best = Evasion{std::move(trajectory), std::move(kept), std::move(manoeuvre)};
  };
  consider(*stop, "brake");
  const Vec3 rest = stop->position(stop->end_time());
  for (const Direction& direction : directions(start, rest, problem))
    for (const double offset : kOffsets) {
      if (deadline.expired()) return best;
      const Vec3 target = rest + offset * direction.unit;
      if (!in_room(problem.room, target)) continue;
      std::optional<Trajectory> flight = flight_to_rest(start, target, problem.limits, deadline);
      if (flight) consider(std::move(*flight), describe_offset(offset, direction.name));
    }
  return best;
}

}  // namespace

std::optional<Evasion> best_evasion(const TrajectoryPoint& start, const EvasionProblem& problem,
                                    const Deadline& deadline) {
  return best_flight(start, problem, ClearanceField(problem, start.time), deadline);
}

std::optional<Fallback> evasion_instead_of(const Trajectory& committed,
                                           const TrajectoryPoint& start,
                                           const EvasionProblem& problem,
                                           const Deadline& deadline) {
  // Other agents plan too: a conflict with one is theirs to resolve as well (MADER's commitments,
  // RMADER's delay check, EGO-Swarm's shared trajectories). They count in the score, not in the
  // trigger. Most committed trajectories keep clear: the trigger alone leaves the agents out.
  EvasionProblem uncooperative = problem;
  uncooperative.others.clear();
  const Clearance meets = clearance(committed, uncooperative);
  if (meets.metres > 0.0) return std::nullopt;
  const ClearanceField field(problem, start.time);
  std::optional<Evasion> best = best_flight(start, problem, field, deadline);
  if (!best || !(best->clearance.metres > field.of(committed).metres)) return std::nullopt;
  return Fallback{meets, std::move(*best)};
}

std::vector<Forecast> capped_uncertainty(const std::vector<Forecast>& forecasts, double cap) {
  std::vector<Forecast> capped = forecasts;
  for (Forecast& forecast : capped)
    for (Mat3& p : forecast.covariances) {
      const double largest = Forecast::largest_eigenvalue(p);
      if (largest > cap * cap) p *= cap * cap / largest;
    }
  return capped;
}

double forecast_horizon(const std::vector<Forecast>& forecasts, double from) {
  double horizon = 0.0;
  for (const Forecast& forecast : forecasts)
    horizon = std::max(horizon, forecast.end_time() - from);
  return horizon;
}

PlanResult evasion_plan(const PlanResult& failed, const Fallback& fallback) {
  PlanResult result;
  result.status = PlanStatus::approximate;
  result.trajectory = fallback.evasion.trajectory;
  result.stats = failed.stats;
  std::ostringstream message;
  message << failed.message << "; the committed trajectory meets " << fallback.committed.from
          << " at t = " << fallback.committed.time << " (clearance " << fallback.committed.metres
          << " m), so the agent evades: " << fallback.evasion.manoeuvre << " (clearance "
          << fallback.evasion.clearance.metres << " m)";
  result.message = message.str();
  return result;
}

}  // namespace foresight::planners
