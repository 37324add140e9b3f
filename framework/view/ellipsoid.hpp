// The 1-sigma ellipsoid of a position covariance, {x : x' P^-1 x <= 1}, as a replay draws it: a
// unit sphere scaled by the radii along its own axes, then rotated.
//
// The radii are the square roots of P's eigenvalues and the axes its eigenvectors (P is symmetric,
// so they are orthonormal); the rotation is the one whose columns are the axes, made right-handed.
// A negative eigenvalue (round-off in a nearly singular P) counts as 0.
#pragma once

#include <Eigen/Geometry>

#include "foresight/types.hpp"

namespace foresight {

struct Ellipsoid {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body axes to world
  Vec3 radii = Vec3::Zero();  ///< along the body x, y, z axes, ascending
};

Ellipsoid one_sigma_ellipsoid(const Mat3& covariance);

}  // namespace foresight
