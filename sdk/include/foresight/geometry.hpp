// Geometry shared by the world, the metrics and planners: axis-aligned boxes and the exact
// distance between a point (a sphere's centre) and a box.
//
// The paper models obstacles as 0.3 m boxes and agents as spheres (r = 0.15 m). A sphere of radius
// r and a box collide exactly when the distance from the sphere's centre to the box is <= r.
#pragma once

#include <algorithm>

#include "foresight/types.hpp"

namespace foresight {

struct AxisAlignedBox {
  Vec3 center = Vec3::Zero();
  Vec3 half_extent = Vec3::Zero();

  Vec3 min_corner() const { return center - half_extent; }
  Vec3 max_corner() const { return center + half_extent; }

  /// The point of the box nearest to p (p itself when p is inside).
  Vec3 closest_point(const Vec3& p) const {
    return p.cwiseMax(min_corner()).cwiseMin(max_corner());
  }

  /// Euclidean distance from p to the box; 0 inside.
  double distance_to(const Vec3& p) const { return (p - closest_point(p)).norm(); }

  bool contains(const Vec3& p) const { return distance_to(p) == 0.0; }
};

/// Exact sphere-box collision test (touching counts as collision).
inline bool sphere_intersects_box(const Vec3& center, double radius, const AxisAlignedBox& box) {
  return box.distance_to(center) <= radius;
}

}  // namespace foresight
