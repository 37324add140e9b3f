#include "spline/clamped_bspline.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "spline/bspline_reference.hpp"

namespace foresight::planners::detail {
namespace {

Eigen::VectorXd powers(int degree, double u) {
  Eigen::VectorXd p(degree + 1);
  p(0) = 1.0;
  for (int k = 1; k <= degree; ++k) p(k) = p(k - 1) * u;
  return p;
}

TEST(ClampedBspline, KnotsRepeatTheEndsDegreePlusOneTimes) {
  EXPECT_EQ(clamped_uniform_knots(3, 4), (std::vector<double>{0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}));
  EXPECT_EQ(clamped_uniform_knots(1, 2), (std::vector<double>{0, 0, 1, 2, 2}));
  EXPECT_THROW(clamped_uniform_knots(3, 0), std::invalid_argument);
}

TEST(ClampedBspline, FirstCubicSegmentHasTheExactFractions) {
  // Knots 0, 0, 0, 0, 1, 2, ...: N_0 = (1 - u)^3, N_1 = 3u - 9/2 u^2 + 7/4 u^3,
  // N_2 = 3/2 u^2 - 11/12 u^3, N_3 = u^3 / 6 (by hand from the recursion).
  Eigen::Matrix4d expected;
  expected << 1, -3, 3, -1,     //
      0, 3, -4.5, 7.0 / 4.0,    //
      0, 0, 1.5, -11.0 / 12.0,  //
      0, 0, 0, 1.0 / 6.0;
  EXPECT_LT((clamped_segment_basis(3, 5, 0) - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(ClampedBspline, InteriorCubicSegmentsAreTheUniformBspline) {
  Eigen::Matrix4d uniform;
  uniform << 1, -3, 3, -1,  //
      4, 0, -6, 3,          //
      1, 3, 3, -3,          //
      0, 0, 0, 1;
  uniform /= 6.0;
  for (int segment = 2; segment <= 4; ++segment)
    EXPECT_LT((clamped_segment_basis(3, 7, segment) - uniform).cwiseAbs().maxCoeff(), 1e-15)
        << "segment " << segment;
}

TEST(ClampedBspline, LastSegmentMirrorsTheFirst) {
  // Reversing time maps the knot vector onto itself, so N_{j+r}(u) on the last segment equals
  // N_{3-r}(1 - u) on the first.
  for (int num_segments = 3; num_segments <= 6; ++num_segments) {
    const Eigen::MatrixXd first = clamped_segment_basis(3, num_segments, 0);
    const Eigen::MatrixXd last = clamped_segment_basis(3, num_segments, num_segments - 1);
    for (double u : {0.0, 0.3, 0.77, 1.0}) {
      const Eigen::VectorXd forward = first * powers(3, 1.0 - u);
      const Eigen::VectorXd backward = last * powers(3, u);
      EXPECT_LT((forward.reverse() - backward).cwiseAbs().maxCoeff(), 1e-14)
          << "num_segments " << num_segments << " u " << u;
    }
  }
}

TEST(ClampedBspline, MatchesPointwiseCoxDeBoorForEveryDegreeAndLength) {
  for (int degree = 0; degree <= 5; ++degree) {
    for (int num_segments = 1; num_segments <= 8; ++num_segments) {
      const std::vector<double> knots = clamped_uniform_knots(degree, num_segments);
      for (int segment = 0; segment < num_segments; ++segment) {
        const Eigen::MatrixXd basis = clamped_segment_basis(degree, num_segments, segment);
        for (int s = 0; s < 16; ++s) {
          const double u = s / 16.0;  // [0, 1): the half-open span the reference uses
          const Eigen::VectorXd values = basis * powers(degree, u);
          for (int r = 0; r <= degree; ++r)
            EXPECT_NEAR(values(r), reference::cox_de_boor(knots, segment + r, degree, segment + u),
                        1e-13)
                << "degree " << degree << " segments " << num_segments << " segment " << segment
                << " r " << r << " u " << u;
        }
      }
    }
  }
}

TEST(ClampedBspline, RejectsASegmentOutOfRange) {
  EXPECT_THROW(clamped_segment_basis(3, 4, 4), std::invalid_argument);
  EXPECT_THROW(clamped_segment_basis(3, 4, -1), std::invalid_argument);
  EXPECT_THROW(clamped_segment_basis(-1, 4, 0), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::planners::detail
