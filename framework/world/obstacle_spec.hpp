// ObstacleSpec: one obstacle of the simulated world, as the pipeline YAML or the layout generator
// describes it. build_world() (world.hpp) turns specs into motions.
//
// The four motions of the paper (section IV-A, eqs. 4-7) are parameterised by `speed`, the mean
// speed along the path (exact and constant for the straight line). Two more let users add motions
// without compiling: a file of sampled truth, and one muparser expression of t per axis.
#pragma once

#include <array>
#include <string>

#include "foresight/types.hpp"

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

struct ObstacleSpec {
  ObstacleId id = 0;
  Vec3 half_extent = Vec3::Constant(0.15);  ///< the paper's 0.3 m box
  MotionKind kind = MotionKind::straight;

  // The paper's four motions.
  double speed = 1.0;          ///< mean speed along the path (m/s), > 0; unused by the last two
  Vec3 anchor = Vec3::Zero();  ///< straight/vertical_wave: position at anchor_time; sinusoid: the
                               ///< centre-line point at anchor_time; trefoil: the knot's centre
  double anchor_time = 0.0;
  Vec3 heading = Vec3::UnitX();  ///< straight and sinusoid: direction of travel (normalised on use)
  double phase = 0.0;  ///< rad: phi of eqs. 5-7; the trefoil's curve parameter at anchor_time
  MotionShape shape;

  // samples: CSV with header t,x,y,z, strictly increasing t, interpolated by a C2 cubic spline.
  std::string samples_file;  ///< absolute, or relative to the pipeline file's directory
  // expression: muparser expressions in t (seconds), one per axis.
  std::array<std::string, 3> expressions;
};

}  // namespace foresight
