// Separator: a plane between two small point sets (the vertices of two convex hulls), in MADER's
// form: n . a + d >= 1 for every obstacle vertex a and n . b + d <= -1 for every own vertex b.
// Such a plane exists exactly when the two hulls are disjoint; the margin 1 only fixes the scale
// of the unnormalised n.
//
// It is the hot loop of the initial-guess search (one test per candidate segment and obstacle),
// so a call allocates nothing. The plane returned is the maximum-margin one (the bisector of the
// hulls' closest points), which leaves the optimiser the most room.
//
// Method: GJK distance between the hulls (support function = the column with the largest dot
// product; signed-volume sub-algorithm after Montanari et al. 2017), chosen over a Seidel LP
// because it also gives the distance and the maximum-margin direction at a similar cost (well
// under 2 us for 4 vs 128 points), and over libccd because libccd reports intersection and
// penetration but not the closest points of separated sets, and allocates. Closest points on a
// face are taken along its normal, and on an edge re-projected, so the direction stays accurate
// when the gap is tiny next to the sets' size.
//
// The plane is built from the support values along GJK's direction v (from the own hull towards
// the obstacle): lo = min over obstacle of v_hat . a, hi = max over own of v_hat . b. At GJK's
// optimum that is the bisector of the closest points (n_hat . x + c, c = -n_hat . (a* + b*) / 2,
// scaled by 2 / gap), and it is a certificate by construction: every vertex meets its +-1
// inequality whatever GJK's accuracy. The scale gives up a few ulps of the coordinates (~1e-12 m
// at 100 m) so the inequalities hold exactly as Plane::value evaluates them in floating point.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>

#include "foresight/types.hpp"

namespace foresight::mader {

struct Plane {
  Vec3 normal = Vec3::Zero();
  double offset = 0.0;
  double value(const Vec3& x) const { return normal.dot(x) + offset; }
};

/// m: bounding boxes further apart than this on an axis hold hulls that separate() separates
/// (their gap is at least this, far above kMinimumGap and the plane's rounding allowance, about
/// 2e-8 m at 1e6 m), so a caller that needs only the verdict may skip GJK.
inline constexpr double kBoxGap = 1e-6;
/// m: apart() takes the box shortcut only for points within this of the origin (the world's
/// coordinates); beyond it the plane's rounding allowance nears kBoxGap.
inline constexpr double kBoxGapCoordinates = 1e6;

/// The bounding box of a point set (columns).
inline Eigen::AlignedBox3d bounding_box(const Eigen::Ref<const Eigen::Matrix3Xd>& points) {
  return {points.rowwise().minCoeff(), points.rowwise().maxCoeff()};
}

/// True when boxes `a` and `b` are more than kBoxGap apart on some axis.
inline bool boxes_apart(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return ((a.min().array() > b.max().array() + kBoxGap) ||
          (b.min().array() > a.max().array() + kBoxGap))
      .any();
}

class Separator {
 public:
  using Points = Eigen::Ref<const Eigen::Matrix3Xd>;

  /// The separating plane, or nullopt when the hulls of `obstacle` and `own` (columns are points)
  /// intersect or touch (closer than `kMinimumGap`), or when a point is not finite. Throws
  /// std::invalid_argument when a set has no points.
  std::optional<Plane> separate(const Points& obstacle, const Points& own);

  /// Whether separate() finds a plane, without running GJK when the bounding boxes are apart
  /// (within kBoxGapCoordinates of the origin): it never gives another answer.
  bool apart(const Points& obstacle, const Points& own);

  /// Distance between the hulls (0 when they intersect); the same computation as separate().
  /// Meaningless for points that are not finite.
  double distance(const Points& obstacle, const Points& own);

  std::size_t calls() const { return calls_; }

  static constexpr double kMinimumGap = 1e-9;

 private:
  std::size_t calls_ = 0;
};

}  // namespace foresight::mader
