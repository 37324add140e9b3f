// Clearance: how far the agent's sphere is from something it must keep away from, and EGO's
// penalty on too little of it.
//
// Every body the planner avoids is a rounded box at one instant: an axis-aligned box grown by a
// radius. An obstacle's forecast is its box grown by the forecast's uncertainty (radius 0); another
// agent is its centre (a box of size 0) with the radius of its sphere; a static box is itself. The
// agent's own radius is added to the body's, so the agent is a point against the grown body.
//
// Clearance is measured in one of two ways. Without a push direction it is the Euclidean signed
// distance to the grown body, whose gradient points away from the nearest point of the body: in
// front of a body on the path that pushes the path back along itself, not around. With a push
// direction v (EGO's {p, v} pair, rebound.hpp) it is the distance beyond the body's supporting
// plane with normal v, (p - c).v - (sum_i |v_i| h_i + radius): linear, its gradient is v, and
// being on the right side of the plane keeps the point out of the body.
#pragma once

#include "foresight/types.hpp"

namespace foresight::ego {

struct ClearanceTarget {
  Vec3 center = Vec3::Zero();
  Vec3 half_widths = Vec3::Zero();
  double radius = 0.0;       ///< the body's and the agent's radius together
  double clearance = 0.0;    ///< gap to keep beyond the grown body
  Vec3 push = Vec3::Zero();  ///< unit push direction, or zero for the Euclidean measure
};

/// Signed Euclidean distance from p to the box (negative inside: minus the depth below the nearest
/// face). When `gradient` is non-null it receives d/dp (a unit vector; inside, the nearest face's
/// normal; at the centre of a face-tie, the first tied axis, in the direction of +p).
double signed_box_distance(const Vec3& p, const Vec3& center, const Vec3& half_widths,
                           Vec3* gradient);

/// The Euclidean clearance sd(p, box) - radius (negative inside the grown body).
double euclidean_clearance(const Vec3& p, const ClearanceTarget& target, Vec3* gradient);

/// The plane clearance along target.push when it is set, else the Euclidean one.
double clearance_of(const Vec3& p, const ClearanceTarget& target, Vec3* gradient);

/// EGO's penalty on a clearance violation e = wanted - actual, with c = the wanted clearance:
/// 0 for e <= 0, e^3 for 0 < e < c, 3 c e^2 - 3 c^2 e + c^3 beyond (cubic, then quadratic: C2 at
/// e = 0 and C1 at e = c, so the gradient grows linearly inside the body instead of cubically).
/// `derivative` receives d/de.
double clearance_penalty(double violation, double clearance, double* derivative);

}  // namespace foresight::ego
