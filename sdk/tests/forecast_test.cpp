#include "foresight/forecast.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

Forecast linear_forecast() {
  Forecast f;
  f.start_time = 1.0;
  f.step = 0.5;
  for (int k = 0; k < 3; ++k) {
    f.means.push_back(Vec3(k, 2.0 * k, 0.0));
    f.covariances.push_back(Mat3::Identity() * (1.0 + k));
  }
  f.margin = 0.1;
  return f;
}

TEST(Forecast, InterpolatesLinearlyBetweenGridPoints) {
  const Forecast f = linear_forecast();
  EXPECT_DOUBLE_EQ(f.end_time(), 2.0);
  EXPECT_TRUE(f.mean_at(1.25).isApprox(Vec3(0.5, 1.0, 0.0)));
  EXPECT_TRUE(f.covariance_at(1.75).isApprox(Mat3::Identity() * 2.5));
}

TEST(Forecast, HoldsEndValuesOutsideTheGrid) {
  const Forecast f = linear_forecast();
  EXPECT_EQ(f.mean_at(0.0), f.means.front());
  EXPECT_EQ(f.mean_at(9.0), f.means.back());
}

TEST(Forecast, InflationIsMarginPlusLargestStandardDeviation) {
  Forecast f = linear_forecast();
  f.covariances[1] = Vec3(0.04, 0.09, 0.01).asDiagonal();
  EXPECT_NEAR(f.inflation_radius(1), 0.1 + 0.3, 1e-12);
  // A rotated covariance: eigenvalues of [[a, b], [b, a]] are a +- b.
  f.covariances[1] << 0.05, 0.04, 0, 0.04, 0.05, 0, 0, 0, 0.01;
  EXPECT_NEAR(f.inflation_radius(1), 0.1 + 0.3, 1e-12);
}

}  // namespace
}  // namespace foresight
