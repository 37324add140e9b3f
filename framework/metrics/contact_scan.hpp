// Time-refined contact scan: where, inside one time interval, two moving bodies touch, and how
// close they come, found exactly in space and to a stated tolerance in time.
//
// A pair is seen through its relative motion: offset(t) = (centre of A) - (centre of B) and its
// rate. B is an axis-aligned box of fixed half-extent (zero for a sphere centre or a point), A a
// sphere; they touch when the box is within `radius` of the offset. Both the clearance
// (distance from the offset to the box, minus radius) and the separation |offset| change no faster
// than the offset moves, so over [a, b], with D the distance the offset travels:
//   min c >= (c(a) + c(b) - D) / 2   and   max c <= (c(a) + c(b) + D) / 2.
// A sub-interval is therefore known contact-free when c(a) + c(b) > D, known in contact when
// c(a) + c(b) + D <= 0, and otherwise halved; it is also halved while its lower bound on the
// separation or clearance could beat the running minimum by more than the tolerance. Halving stops
// when D <= kRelativeMotionTolerance (1 mm); contact boundaries inside such a sub-interval are
// located by bisection to kCrossingTimeTolerance.
//
// Halving also stops kMaxRefinementDepth (14) halvings down, so a scan of one interval costs at
// most 2^14 + 1 samples whatever the motion: a relative speed of 1e200 m/s would otherwise halve
// until kShortestSubinterval, 2^23 samples for each pair at every step of 0.01 s. The bound is far
// from binding: at a step of 0.01 s a leaf of 1 mm is reached at that depth for relative speeds up
// to 1000 m/s (the simulation's obstacles fly at most 1000 m/s; the paper's scenarios reach 15 m/s,
// depth 8). Beyond it, a leaf's contact boundaries are still located by bisection, and a contact
// shallower than the leaf's motion can go unseen.
//
// D is not known exactly (the motion is only sampled), so it is estimated as
// kDisplacementSafety * (b - a) * max(|rate(a)|, |rate(b)|, |offset(b) - offset(a)| / (b - a)):
// safe whenever the relative speed inside a sub-interval stays below kDisplacementSafety times the
// largest of its end-point speeds and its mean chord speed, which holds for the smooth motions of
// the simulation over one step. A contact shallower than about half the tolerance, lasting less
// than one refined sub-interval, can go unseen; nothing deeper can.
#pragma once

#include <functional>
#include <vector>

#include "foresight/types.hpp"

namespace foresight::detail {

inline constexpr double kRelativeMotionTolerance = 1e-3;  ///< m of relative motion per leaf
inline constexpr double kCrossingTimeTolerance = 1e-9;    ///< s, contact boundary accuracy
inline constexpr double kDisplacementSafety = 1.5;        ///< see the header comment
inline constexpr double kShortestSubinterval = 1e-9;      ///< s: stop halving (discontinuous input)
inline constexpr int kMaxRefinementDepth = 14;            ///< halvings of one scanned interval

struct RelativeState {
  Vec3 offset = Vec3::Zero();    ///< centre of A minus centre of B (m)
  Vec3 velocity = Vec3::Zero();  ///< d offset / dt (m/s)
};

using RelativeMotion = std::function<RelativeState(double time)>;

struct ContactShape {
  Vec3 half_extent = Vec3::Zero();  ///< B's box half-size
  double radius = 0.0;              ///< contact when the box is within this distance of the offset
};

struct TimeInterval {
  double begin = 0.0;
  double end = 0.0;
};

/// Running minima the scan refines and lowers; nullptr: not wanted.
struct ScanMinima {
  double* separation = nullptr;
  double* clearance = nullptr;
};

/// D of the header comment: how far a motion from (p0, v0) to (p1, v1) in `duration` s moves at
/// most, kDisplacementSafety * max(|v0|, |v1|, |p1 - p0| / duration) * duration; 0 for an empty
/// interval. The scan bounds each sub-interval's relative motion by it, and the sweep of agent
/// pairs (agent_pairs.hpp) each agent's own.
double motion_reach(const Vec3& p0, const Vec3& v0, const Vec3& p1, const Vec3& v1,
                    double duration);

/// Appends the contact intervals inside [t0, t1] to `contacts` in time order, merged where they
/// touch, and lowers the minima. Throws std::invalid_argument on a non-finite offset or rate.
void scan_contacts(const RelativeMotion& motion, const ContactShape& shape, double t0, double t1,
                   ScanMinima minima, std::vector<TimeInterval>& contacts);

/// Contacts in `contacts` that began inside the scanned interval: all of them, except a first one
/// that starts at t0 while the pair was already touching at the end of the previous interval.
int new_contacts(const std::vector<TimeInterval>& contacts, double t0, bool touching_before);

/// Length of the union of the intervals (overlaps counted once).
double union_length(std::vector<TimeInterval> intervals);

/// The union of the intervals as disjoint intervals in time order (overlapping or touching ones
/// merged): the contacts of several bodies with one agent as one contact indicator.
std::vector<TimeInterval> merged_intervals(std::vector<TimeInterval> intervals);

}  // namespace foresight::detail
