// Path motion: an expression or samples path flown as its PathTiming says (obstacle_spec.hpp):
// retimed so that its mean speed is the one asked for, and, when a layout places it, moved and
// turned about z so that it passes a chosen point at a chosen time.
//
// The mean speed of a path over a window [u0, u1] of its own clock is the length of the polyline
// through kPathSpeedSamples + 1 equally spaced points of the window divided by u1 - u0 (for a
// smooth path the polyline is shorter than the arc by about (h kappa)^2 / 24 of it, h the spacing:
// below 1e-6 for paths that turn on time scales above 0.01 of the window). Internal to
// framework/world; make_motion() builds paths through it.
#pragma once

#include <array>
#include <memory>

#include "world/motion.hpp"

namespace foresight::detail {

inline constexpr int kPathSpeedSamples = 4096;
/// Own-clock window of an expression's mean speed when its spec gives none (s).
inline constexpr std::array<double, 2> kDefaultExpressionSpeedWindow = {0.0, 10.0};

/// Mean speed of `path` over [u0, u1] (see the file comment). Throws std::invalid_argument for a
/// window that is not finite and ordered, or when the path cannot be evaluated in it.
double mean_path_speed(const Motion& path, double u0, double u1);

/// `path` flown as `timing` says, anchored (when timing.anchored) at `anchor` at `anchor_time`.
/// The speed window defaults to the path's data span, else kDefaultExpressionSpeedWindow. Returns
/// `path` itself when the timing changes nothing. Throws std::invalid_argument naming the field
/// (speed, speed_window, anchor, ...) when it cannot, e.g. for a path that does not move in its
/// window but is given a speed.
std::unique_ptr<Motion> timed_path(std::unique_ptr<Motion> path, const PathTiming& timing,
                                   const Vec3& anchor, double anchor_time);

}  // namespace foresight::detail
