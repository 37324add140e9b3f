// Clearance: how far the agent's sphere is from something it must keep away from, and EGO's
// penalty on too little of it.
//
// Every body the planner avoids is a rounded box at one instant: an axis-aligned box grown by a
// radius. An obstacle's forecast is its box grown by the forecast's uncertainty (radius 0); another
// agent is its centre (a box of size 0) with the radius of its sphere; a static box is itself. The
// agent's own radius is added to the body's, so the agent is a point against the grown body.
#pragma once

#include "foresight/types.hpp"

namespace foresight::ego {

struct ClearanceTarget {
  Vec3 center = Vec3::Zero();
  Vec3 half_widths = Vec3::Zero();
  double radius = 0.0;     ///< the body's and the agent's radius together
  double clearance = 0.0;  ///< gap to keep beyond the grown body
};

/// Signed Euclidean distance from p to the box (negative inside: minus the depth below the nearest
/// face). When `gradient` is non-null it receives d/dp (a unit vector; inside, the nearest face's
/// normal; at the centre of a face-tie, the first tied axis, in the direction of +p).
double signed_box_distance(const Vec3& p, const Vec3& center, const Vec3& half_widths, Vec3* gradient);

/// sd(p, box) - radius: negative when p is inside the grown body.
double clearance_of(const Vec3& p, const ClearanceTarget& target, Vec3* gradient);

/// EGO's penalty on a clearance violation e = wanted - actual, with c = the wanted clearance:
/// 0 for e <= 0, e^3 for 0 < e < c, 3 c e^2 - 3 c^2 e + c^3 beyond (cubic, then quadratic: C2 at
/// e = 0 and C1 at e = c, so the gradient grows linearly inside the body instead of cubically).
/// `derivative` receives d/de.
double clearance_penalty(double violation, double clearance, double* derivative);

}  // namespace foresight::ego
