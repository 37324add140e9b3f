#include "surroundings.hpp"

#include <algorithm>
#include <cmath>

namespace foresight::ego {

void Surroundings::add_forecasts(const std::vector<Forecast>& forecasts, double clearance) {
  for (const Forecast& forecast : forecasts)
    if (!forecast.means.empty()) bodies_.push_back({&forecast, nullptr, nullptr, 0, clearance});
}

void Surroundings::add_agents(const std::vector<SharedTrajectory>& agents, double clearance) {
  for (const SharedTrajectory& agent : agents)
    if (!agent.trajectory.empty()) bodies_.push_back({nullptr, &agent, nullptr, 0, clearance});
}

void Surroundings::add_boxes(const std::vector<AxisAlignedBox>& boxes, double clearance) {
  for (std::size_t i = 0; i < boxes.size(); ++i)
    bodies_.push_back({nullptr, nullptr, &boxes[i], i, clearance});
}

void Surroundings::add_bounds(const WorldBounds& bounds, double clearance) {
  // Twice the largest coordinate: a wall's face is exact to 1e-9 m and it covers every position.
  const double depth = 2.0 * kMaxCoordinate;
  walls_.reserve(6);  // bodies point at the walls: no reallocation after the first is added
  for (int axis = 0; axis < 3; ++axis)
    for (const bool upper : {false, true}) {
      const double face = upper ? bounds.max[axis] : bounds.min[axis];
      if (!std::isfinite(face)) continue;
      AxisAlignedBox& wall =
          walls_.emplace_back(AxisAlignedBox{Vec3::Zero(), Vec3::Constant(depth)});
      wall.center[axis] = upper ? face + depth : face - depth;
      const auto side = static_cast<std::size_t>(2 * axis + (upper ? 1 : 0));
      bodies_.push_back({nullptr, nullptr, &wall, side, clearance, true});
    }
}

ClearanceTarget Surroundings::at(const Body& body, double t) const {
  ClearanceTarget target;
  target.clearance = body.clearance;
  target.radius = own_radius_;
  if (body.forecast != nullptr) {
    const Forecast& f = *body.forecast;
    target.center = f.mean_at(t);
    target.half_widths = f.half_extent + (inflation_ == UncertaintyInflation::axes
                                              ? f.inflation_half_widths_at(t)
                                              : Vec3::Constant(f.inflation_radius_at(t)));
  } else if (body.agent != nullptr) {
    target.center = body.agent->trajectory.position(t);
    target.radius += body.agent->radius;
  } else {
    target.center = body.box->center;
    target.half_widths = body.box->half_extent;
  }
  return target;
}

std::vector<std::size_t> Surroundings::static_bodies() const {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].box != nullptr) indices.push_back(i);
  return indices;
}

std::vector<AxisAlignedBox> Surroundings::static_boxes() const {
  std::vector<AxisAlignedBox> boxes;
  for (const Body& body : bodies_)
    if (body.box != nullptr) boxes.push_back(*body.box);
  return boxes;
}

void Surroundings::append_at(double t, std::vector<ClearanceTarget>& out) const {
  for (const Body& body : bodies_) out.push_back(at(body, t));
}

std::string Surroundings::describe(std::size_t body) const {
  const Body& b = bodies_[body];
  if (b.forecast != nullptr) return "obstacle " + std::to_string(b.forecast->obstacle);
  if (b.agent != nullptr) return "agent " + std::to_string(b.agent->agent);
  if (b.wall)
    return std::string("the world's bound ") + "xyz"[b.index / 2] + (b.index % 2 ? " max" : " min");
  return "static box " + std::to_string(b.index);
}

std::optional<std::string> first_collision(const Trajectory& trajectory,
                                           const Surroundings& surroundings, double step) {
  if (surroundings.size() == 0) return std::nullopt;
  std::vector<ClearanceTarget> bodies;
  bodies.reserve(surroundings.size());
  const double span = trajectory.end_time() - trajectory.start_time();
  const auto samples = static_cast<long>(std::ceil(span / step));
  for (long k = 0; k <= samples; ++k) {
    const double t =
        std::min(trajectory.start_time() + static_cast<double>(k) * step, trajectory.end_time());
    const Vec3 p = trajectory.position(t);
    bodies.clear();
    surroundings.append_at(t, bodies);
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (euclidean_clearance(p, bodies[i], nullptr) <= 0.0)
        return surroundings.describe(i) + " at t = " + std::to_string(t) + " s";
  }
  return std::nullopt;
}

}  // namespace foresight::ego
