// Formations: where a swarm of agents starts and where each must go, for the scale and swap
// benchmarks of MADER and RMADER (agents on a circle or a sphere, each flying to the antipodal
// point, so that all routes cross at the centre).
//
// Circle: agent i of N at angle 2 pi i / N in the horizontal plane through the centre. Sphere:
// the Fibonacci lattice, z_i = 1 - (2 i + 1) / N and azimuth i times the golden angle
// pi (3 - sqrt 5), which spreads N points evenly over the sphere for any N. Every goal is the
// start reflected through the centre.
#pragma once

#include <vector>

#include "foresight/types.hpp"

namespace foresight {

enum class FormationKind { circle, sphere };

struct SwapRoute {
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
};

/// The N routes of a swap; throws std::invalid_argument for count < 1, a radius that is not finite
/// and > 0 or a centre that is not finite.
std::vector<SwapRoute> swap_formation(FormationKind kind, int count, double radius,
                                      const Vec3& centre);

}  // namespace foresight
