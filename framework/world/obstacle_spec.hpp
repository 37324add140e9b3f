// ObstacleSpec: one obstacle of the simulated world, as the pipeline YAML or the layout generator
// describes it. build_world() (world.hpp) turns specs into motions.
//
// The four motions of the paper (section IV-A, eqs. 4-7) are parameterised by `speed`, the mean
// speed along the path (exact and constant for the straight line). Two more let users add motions
// without compiling: a file of sampled truth, and one muparser expression of t per axis, with
// named parameters (given, or drawn per run seed and obstacle) and named sub-expressions. Both
// are "paths": flown on their own clock, retimed to a mean speed and placed by a layout as
// PathTiming says.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "foresight/types.hpp"
#include "world/draw.hpp"

namespace foresight {

enum class MotionKind { straight, sinusoid, vertical_wave, trefoil, samples, expression };

inline constexpr const char* kMotionKindNames[] = {"straight", "sinusoid", "vertical_wave",
                                                   "trefoil",  "samples",  "expression"};

inline const char* motion_kind_name(MotionKind kind) {
  return kMotionKindNames[static_cast<int>(kind)];
}

/// Shape of the paper's periodic motions. Defaults are ours (the paper gives no numbers).
struct MotionShape {
  double sinusoid_amplitude = 1.0;   ///< A of eq. 5 (m), oscillation along world z
  double sinusoid_wavelength = 8.0;  ///< m of travel per oscillation (sets omega against B)
  double vertical_amplitude = 1.5;   ///< A of eq. 7 (m)
  double trefoil_scale = 1.0;        ///< eq. 6 times this (the unit knot spans 5.5 x 5.1 x 2 m)
};

/// A named number of an expression motion: a constant of its formulas, given or drawn.
struct ExpressionParameter {
  std::string name;
  Draw value;
};

/// A named sub-expression of an expression motion: later definitions and the axes use it by name
/// (it stands for its formula in parentheses).
struct ExpressionDefinition {
  std::string name;
  std::string expression;
};

/// How a path (an expression or samples motion) is flown. Its formula or file gives q(u) on the
/// path's own clock u. At run time t the path is at u = path_time + k (t - anchor_time), with
/// k = speed / (the path's mean speed over speed_window) when a speed is given and 1 otherwise;
/// an anchored path is moved and turned about z so that it is at `anchor` at anchor_time:
/// p(t) = anchor + Rz(yaw) (q(u) - q(path_time)). Unanchored, anchor_time is 0 and p(t) = q(u).
struct PathTiming {
  std::optional<double> speed;  ///< m/s, the mean speed over speed_window; none: the own clock
  /// [u0, u1] of the own clock over which the mean speed is measured; none: [0, 10] s for an
  /// expression, the file's span for samples.
  std::optional<std::array<double, 2>> speed_window;
  bool anchored = false;   ///< placed (by a layout): at `anchor` at `anchor_time`
  double path_time = 0.0;  ///< s of the own clock at anchor_time
  double yaw = 0.0;        ///< rad, the turn about world z applied to the path's offsets
};

struct ObstacleSpec {
  ObstacleId id = 0;
  Vec3 half_extent = Vec3::Constant(0.15);  ///< the paper's 0.3 m box
  MotionKind kind = MotionKind::straight;

  // The paper's four motions.
  double speed = 1.0;  ///< mean speed along the path (m/s), > 0; paths take theirs from `path`
  Vec3 anchor = Vec3::Zero();  ///< straight/vertical_wave: position at anchor_time; sinusoid: the
                               ///< centre-line point at anchor_time; trefoil: the knot's centre
  double anchor_time = 0.0;
  Vec3 heading = Vec3::UnitX();  ///< straight and sinusoid: direction of travel (normalised on use)
  double phase = 0.0;  ///< rad: phi of eqs. 5-7; the trefoil's curve parameter at anchor_time
  MotionShape shape;

  // samples: CSV with header t,x,y,z, strictly increasing t, interpolated by a C2 cubic spline.
  std::string samples_file;  ///< absolute, or relative to the pipeline file's directory
  // expression: muparser expressions in t (seconds), one per axis, with the named parameters
  // (constants; a drawn one must be drawn first, draw_parameters() in world.hpp) and the named
  // sub-expressions they may use.
  std::array<std::string, 3> expressions;
  std::vector<ExpressionParameter> parameters;
  std::vector<ExpressionDefinition> definitions;
  // expression and samples: how the path is flown (retimed, placed).
  PathTiming path;
};

}  // namespace foresight
