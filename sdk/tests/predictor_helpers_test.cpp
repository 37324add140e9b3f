// The SDK's predictor helpers: the measurement screen, the NIS gate, the forecast grid and the
// update counts.
#include <gtest/gtest.h>

#include <limits>

#include "foresight/forecast_grid.hpp"
#include "foresight/measurement_screen.hpp"
#include "foresight/nis_gate.hpp"
#include "foresight/update_counts.hpp"

namespace foresight {
namespace {

Measurement fix(ObstacleId id, double t) {
  Measurement m;
  m.obstacle = id;
  m.time = t;
  m.position = Vec3(1.0, 2.0, 3.0);
  return m;
}

TEST(MeasurementScreen, RefusesAnotherObstacleADefectAndThePast) {
  EXPECT_EQ(screen_measurement(fix(4, 1.0), 4, 1.0), std::nullopt) << "the same instant is usable";
  EXPECT_EQ(screen_measurement(fix(4, 1.5), 4, 1.0), std::nullopt);
  EXPECT_EQ(screen_measurement(fix(5, 1.5), 4, 1.0), UpdateResult::rejected_invalid);
  Measurement broken = fix(4, 1.5);
  broken.position.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(screen_measurement(broken, 4, 1.0), UpdateResult::rejected_invalid);
  EXPECT_EQ(screen_measurement(fix(4, 0.5), 4, 1.0), UpdateResult::rejected_out_of_order);
}

TEST(NisGate, AcceptsBelowTheThresholdAndRestartsAfterTheOutliersAllowed) {
  NisGate gate(10.0, 2);
  EXPECT_EQ(gate.judge(3.0), UpdateResult::accepted);
  EXPECT_EQ(gate.judge(10.0), UpdateResult::accepted) << "the threshold itself passes";
  EXPECT_EQ(gate.judge(11.0), UpdateResult::rejected_outlier);
  EXPECT_EQ(gate.judge(std::numeric_limits<double>::quiet_NaN()), UpdateResult::rejected_outlier)
      << "a NaN NIS is an outlier";
  EXPECT_EQ(gate.judge(50.0), UpdateResult::reinitialised) << "the third outlier in a row";
  EXPECT_EQ(gate.consecutive_outliers(), 0);
  EXPECT_EQ(gate.judge(50.0), UpdateResult::rejected_outlier);
  EXPECT_EQ(gate.judge(1.0), UpdateResult::accepted);
  EXPECT_EQ(gate.consecutive_outliers(), 0) << "an accepted measurement ends the run";
}

TEST(NisGate, AnInfiniteThresholdIsNoGateAndABadOneIsRefused) {
  NisGate off(std::numeric_limits<double>::infinity(), 0);
  EXPECT_EQ(off.judge(1e300), UpdateResult::accepted);
  EXPECT_THROW(NisGate(0.0, 1), std::invalid_argument);
  EXPECT_THROW(NisGate(5.0, -1), std::invalid_argument);
}

TEST(ForecastGrid, PreparesTheHeaderAndSizesTheGrid) {
  Forecast f;
  f.means.assign(40, Vec3::Ones());
  prepare_forecast(f, 9, 1.5, 0.1, 21, Vec3::Constant(0.2), 0.05);
  EXPECT_EQ(f.obstacle, 9);
  EXPECT_EQ(f.start_time, 1.5);
  EXPECT_EQ(f.step, 0.1);
  EXPECT_EQ(f.size(), 21u);
  EXPECT_EQ(f.covariances.size(), 21u);
  EXPECT_EQ(f.half_extent, Vec3::Constant(0.2));
  EXPECT_EQ(f.margin, 0.05);
  EXPECT_EQ(points_covering(2.0, 0.1), 21u) << "a whole number of steps gains no point";
  EXPECT_EQ(points_covering(2.05, 0.1), 22u);
  EXPECT_EQ(points_covering(0.0, 0.1), 1u);
}

TEST(UpdateCounts, TalliesEachResult) {
  UpdateCounts counts;
  EXPECT_EQ(counts.record({UpdateResult::accepted, 1.0}).nis, 1.0);
  counts.record({UpdateResult::accepted});
  counts.record({UpdateResult::rejected_out_of_order});
  EXPECT_EQ(counts.of(UpdateResult::accepted), 2u);
  EXPECT_EQ(counts.of(UpdateResult::rejected_out_of_order), 1u);
  EXPECT_EQ(counts.of(UpdateResult::reinitialised), 0u);
  EXPECT_EQ(counts.total(), 3u);
}

}  // namespace
}  // namespace foresight
