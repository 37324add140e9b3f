// Swap formations: on the circle or sphere, evenly spread, every goal the antipode of its start.
#include "world/formation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace foresight {
namespace {

TEST(Formation, TheCircleIsTheRmaderDelayBenchsSwap) {
  // configs/bench/rmader_delay/*.yaml: 10 agents on a 10 m circle at 1 m height.
  const auto routes = swap_formation(FormationKind::circle, 10, 10.0, Vec3(0.0, 0.0, 1.0));
  ASSERT_EQ(routes.size(), 10u);
  EXPECT_LT((routes[1].start - Vec3(8.0902, 5.8779, 1.0)).norm(), 1e-4);
  EXPECT_LT((routes[1].goal - Vec3(-8.0902, -5.8779, 1.0)).norm(), 1e-4);
  EXPECT_LT((routes[5].start - Vec3(-10.0, 0.0, 1.0)).norm(), 1e-12);
}

TEST(Formation, SpherePointsAreOnTheSphereDistinctAndSwapThroughTheCentre) {
  const Vec3 centre(1.0, -2.0, 12.0);
  for (int count : {1, 4, 8, 16, 32}) {
    const auto routes = swap_formation(FormationKind::sphere, count, 10.0, centre);
    ASSERT_EQ(routes.size(), static_cast<std::size_t>(count));
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = 0; i < routes.size(); ++i) {
      EXPECT_NEAR((routes[i].start - centre).norm(), 10.0, 1e-12);
      EXPECT_LT((routes[i].start + routes[i].goal - 2.0 * centre).norm(), 1e-12);
      mean += routes[i].start - centre;
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GT((routes[i].start - routes[j].start).norm(), 1.0) << count << ": " << i << j;
    }
    // The Fibonacci lattice spreads its points evenly: their mean is near the centre.
    if (count >= 8) {
      EXPECT_LT(mean.norm() / count, 1.0) << count;
    }
  }
}

TEST(Formation, RefusesWhatItCannotPlace) {
  EXPECT_THROW(swap_formation(FormationKind::circle, 0, 10.0, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(swap_formation(FormationKind::sphere, 4, 0.0, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(swap_formation(FormationKind::sphere, 4, 1.0, Vec3::Constant(NAN)),
               std::invalid_argument);
}

}  // namespace
}  // namespace foresight
