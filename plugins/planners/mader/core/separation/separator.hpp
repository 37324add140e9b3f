// Separator: a plane between two small point sets (the vertices of two convex hulls), in MADER's
// form: n . a + d >= 1 for every obstacle vertex a and n . b + d <= -1 for every own vertex b.
// Such a plane exists exactly when the two hulls are disjoint; the margin 1 only fixes the scale
// of the unnormalised n.
//
// It is the hot loop of the initial-guess search (one test per candidate segment and obstacle),
// so a call allocates nothing. The plane returned is the maximum-margin one (the bisector of the
// hulls' closest points), which leaves the optimiser the most room.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "foresight/types.hpp"

namespace foresight::mader {

struct Plane {
  Vec3 normal = Vec3::Zero();
  double offset = 0.0;
  double value(const Vec3& x) const { return normal.dot(x) + offset; }
};

class Separator {
 public:
  /// The separating plane, or nullopt when the hulls of `obstacle` and `own` (columns are points)
  /// intersect or touch (closer than `kMinimumGap`).
  std::optional<Plane> separate(const Eigen::Ref<const Eigen::Matrix3Xd>& obstacle,
                                const Eigen::Ref<const Eigen::Matrix3Xd>& own);

  /// Distance between the hulls (0 when they intersect); the same computation as separate().
  double distance(const Eigen::Ref<const Eigen::Matrix3Xd>& obstacle, const Eigen::Ref<const Eigen::Matrix3Xd>& own);

  std::size_t calls() const { return calls_; }

  static constexpr double kMinimumGap = 1e-9;

 private:
  std::size_t calls_ = 0;
};

}  // namespace foresight::mader
