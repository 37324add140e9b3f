#include "view/ellipsoid.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

/// R diag(r^2) R': the covariance whose 1-sigma ellipsoid this is.
Mat3 covariance_of(const Ellipsoid& e) {
  const Mat3 r = e.orientation.toRotationMatrix();
  return r * e.radii.cwiseProduct(e.radii).asDiagonal() * r.transpose();
}

TEST(OneSigmaEllipsoid, DiagonalCovarianceGivesTheStandardDeviations) {
  const Mat3 p = Vec3(0.09, 0.01, 0.04).asDiagonal();
  const Ellipsoid e = one_sigma_ellipsoid(p);
  EXPECT_NEAR(e.radii.x(), 0.1, 1e-12);  // ascending
  EXPECT_NEAR(e.radii.y(), 0.2, 1e-12);
  EXPECT_NEAR(e.radii.z(), 0.3, 1e-12);
  // The longest axis (body z) lies along world x.
  const Vec3 longest = e.orientation * Vec3::UnitZ();
  EXPECT_NEAR(std::abs(longest.x()), 1.0, 1e-12);
}

TEST(OneSigmaEllipsoid, ReproducesAGeneralCovariance) {
  Mat3 p;
  p << 0.5, 0.1, -0.2, 0.1, 0.3, 0.05, -0.2, 0.05, 0.4;
  const Ellipsoid e = one_sigma_ellipsoid(p);
  EXPECT_TRUE(covariance_of(e).isApprox(p, 1e-12)) << covariance_of(e);
  EXPECT_NEAR(e.orientation.norm(), 1.0, 1e-12);
  EXPECT_NEAR(e.orientation.toRotationMatrix().determinant(), 1.0, 1e-12);  // a rotation
  // A point on the ellipsoid's surface along body x satisfies x' P^-1 x = 1.
  const Vec3 surface = e.orientation * Vec3(e.radii.x(), 0, 0);
  EXPECT_NEAR(surface.dot(p.inverse() * surface), 1.0, 1e-10);
}

TEST(OneSigmaEllipsoid, DegenerateCovariancesGiveZeroRadii) {
  EXPECT_EQ(one_sigma_ellipsoid(Mat3::Zero()).radii, Vec3::Zero());
  Mat3 almost = Vec3(1e-18, 0.25, 1.0).asDiagonal();
  almost(0, 0) = -1e-18;  // round-off below zero
  const Ellipsoid e = one_sigma_ellipsoid(almost);
  EXPECT_EQ(e.radii.x(), 0.0);
  EXPECT_NEAR(e.radii.y(), 0.5, 1e-12);
}

}  // namespace
}  // namespace foresight
