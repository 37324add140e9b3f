#include "tracking/track_manager.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <stdexcept>
#include <vector>

namespace foresight {
namespace {

// What the fake predictor and its filters report back to the test.
struct FakeLedger {
  int live_filters = 0;
  int filters_created = 0;
  int filters_alive_when_predictor_died = -1;
  std::vector<ObstacleId> updated;             // obstacle of every update() call, in order
  std::deque<UpdateResult> scripted_outcomes;  // consumed by update(); accepted when empty
};

class FakeFilter final : public TrackFilter {
 public:
  FakeFilter(std::shared_ptr<FakeLedger> ledger, const Measurement& first)
      : ledger_(std::move(ledger)), obstacle_(first.obstacle), last_(first.position) {
    ++ledger_->live_filters;
    ++ledger_->filters_created;
  }
  ~FakeFilter() override { --ledger_->live_filters; }

  UpdateOutcome update(const Measurement& measurement) override {
    ledger_->updated.push_back(measurement.obstacle);
    UpdateOutcome outcome;
    if (!ledger_->scripted_outcomes.empty()) {
      outcome.result = ledger_->scripted_outcomes.front();
      ledger_->scripted_outcomes.pop_front();
    }
    if (outcome.result == UpdateResult::accepted) last_ = measurement.position;
    return outcome;
  }

  // A one-point forecast at the last accepted position, tagged with a wrong id on purpose: the
  // manager must label forecasts itself.
  void forecast(double now, Forecast& out) const override {
    out.obstacle = -1;
    out.start_time = now;
    out.means.assign(1, last_);
    out.covariances.assign(1, Mat3::Identity());
    (void)obstacle_;
  }

  TrackEstimate estimate() const override {
    TrackEstimate estimate;
    estimate.state.head<3>() = last_;
    return estimate;
  }

 private:
  std::shared_ptr<FakeLedger> ledger_;
  ObstacleId obstacle_;
  Vec3 last_;
};

class FakePredictor final : public Predictor {
 public:
  explicit FakePredictor(std::shared_ptr<FakeLedger> ledger) : ledger_(std::move(ledger)) {}
  ~FakePredictor() override { ledger_->filters_alive_when_predictor_died = ledger_->live_filters; }

  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  std::unique_ptr<TrackFilter> create_filter(const Measurement& first) override {
    if (first.obstacle == kThrowingObstacle) throw std::runtime_error("fake predictor failure");
    if (first.obstacle == kUnusableObstacle) return nullptr;
    return std::make_unique<FakeFilter>(ledger_, first);
  }

  static constexpr ObstacleId kThrowingObstacle = 666;
  static constexpr ObstacleId kUnusableObstacle = 404;

 private:
  std::shared_ptr<FakeLedger> ledger_;
};

Measurement at(ObstacleId id, double time, const Vec3& position) {
  Measurement m;
  m.obstacle = id;
  m.time = time;
  m.position = position;
  m.half_extent = Vec3::Constant(0.15);
  return m;
}

class TrackManagerTest : public ::testing::Test {
 protected:
  TrackManagerTest()
      : ledger(std::make_shared<FakeLedger>()),
        manager(std::make_shared<FakePredictor>(ledger), TrackManagerOptions{10.0, 1.0}) {}

  std::shared_ptr<FakeLedger> ledger;
  TrackManager manager;
  const Vec3 origin = Vec3::Zero();
};

TEST_F(TrackManagerTest, MeasurementInsideRangeCreatesOneTrack) {
  manager.process({at(3, 0.0, Vec3(9.9, 0, 0))}, origin, 0.0);
  EXPECT_EQ(manager.tracked(), std::vector<ObstacleId>{3});
  EXPECT_EQ(ledger->filters_created, 1);
  EXPECT_EQ(manager.counts().tracks_created, 1u);
  EXPECT_EQ(manager.counts().measurements, 1u);
  EXPECT_EQ(manager.counts().accepted, 1u);
  EXPECT_TRUE(ledger->updated.empty()) << "the first measurement initialises, it is no update";

  manager.process({at(3, 0.1, Vec3(9.8, 0, 0))}, origin, 0.1);
  EXPECT_EQ(ledger->filters_created, 1);
  EXPECT_EQ(ledger->updated, std::vector<ObstacleId>{3});
  EXPECT_EQ(manager.counts().accepted, 2u);
}

TEST_F(TrackManagerTest, RecordsEveryMeasurementGivenToATrackWithTheEstimateAfterIt) {
  ledger->scripted_outcomes = {UpdateResult::rejected_outlier};
  std::vector<TrackUpdate> updates;
  manager.process(
      {at(3, 0.0, Vec3(1, 0, 0)), at(3, 0.1, Vec3(2, 0, 0)), at(3, 0.2, Vec3(3, 0, 0)),
       at(4, 0.2, Vec3(20, 0, 0)), at(FakePredictor::kUnusableObstacle, 0.2, Vec3(1, 1, 0))},
      origin, 0.2, &updates);
  // Outside the range (4) and refused by the predictor (404): no track, nothing recorded.
  ASSERT_EQ(updates.size(), 3u);
  EXPECT_EQ(updates[0].obstacle, 3);
  EXPECT_EQ(updates[0].time, 0.0);
  EXPECT_EQ(updates[0].outcome.result, UpdateResult::accepted) << "the first creates the filter";
  EXPECT_EQ(updates[0].estimate.state.head<3>(), Vec3(1, 0, 0));
  EXPECT_EQ(updates[1].outcome.result, UpdateResult::rejected_outlier);
  EXPECT_EQ(updates[1].estimate.state.head<3>(), Vec3(1, 0, 0)) << "left unchanged";
  EXPECT_EQ(updates[2].time, 0.2);
  EXPECT_EQ(updates[2].estimate.state.head<3>(), Vec3(3, 0, 0));
  manager.process({at(3, 0.3, Vec3(4, 0, 0))}, origin, 0.3);  // without a list: nothing recorded
  EXPECT_EQ(updates.size(), 3u);
}

TEST_F(TrackManagerTest, MeasurementThePredictorCannotStartFromIsCountedInvalid) {
  manager.process({at(FakePredictor::kUnusableObstacle, 0.0, Vec3(1, 0, 0))}, origin, 0.0);
  EXPECT_TRUE(manager.tracked().empty());
  EXPECT_EQ(manager.counts().measurements, 1u);
  EXPECT_EQ(manager.counts().rejected_invalid, 1u);
  EXPECT_EQ(manager.counts().tracks_created, 0u);
  EXPECT_EQ(manager.counts().accepted, 0u);
}

TEST_F(TrackManagerTest, MeasurementOutsideRangeNeverCreatesATrack) {
  manager.process({at(3, 0.0, Vec3(10.01, 0, 0))}, origin, 0.0);
  EXPECT_TRUE(manager.tracked().empty());
  EXPECT_EQ(manager.counts().measurements, 0u);
  EXPECT_EQ(manager.counts().tracks_dropped, 0u);
}

TEST_F(TrackManagerTest, GateIsAroundTheAgentPosition) {
  const Vec3 agent(100, 0, 0);
  manager.process({at(1, 0.0, Vec3(0, 0, 0)), at(2, 0.0, Vec3(95, 0, 0))}, agent, 0.0);
  EXPECT_EQ(manager.tracked(), std::vector<ObstacleId>{2});
}

TEST_F(TrackManagerTest, LeavingTheRangeDropsTheTrackAndDestroysItsFilter) {
  manager.process({at(3, 0.0, Vec3(5, 0, 0))}, origin, 0.0);
  ASSERT_EQ(ledger->live_filters, 1);
  manager.process({at(3, 0.1, Vec3(10.5, 0, 0))}, origin, 0.1);
  EXPECT_TRUE(manager.tracked().empty());
  EXPECT_EQ(ledger->live_filters, 0);
  EXPECT_EQ(manager.counts().tracks_dropped, 1u);
  EXPECT_TRUE(ledger->updated.empty()) << "the exit measurement is not fed to the filter";

  // Re-entering starts a fresh filter.
  manager.process({at(3, 0.2, Vec3(9, 0, 0))}, origin, 0.2);
  EXPECT_EQ(ledger->filters_created, 2);
  EXPECT_EQ(manager.counts().tracks_created, 2u);
}

TEST_F(TrackManagerTest, UnmeasuredTrackIsDroppedAfterTheGracePeriod) {
  manager.process({at(3, 0.0, Vec3(5, 0, 0))}, origin, 0.0);
  manager.process({}, origin, 1.0);  // exactly the grace period: still alive
  EXPECT_EQ(manager.tracked(), std::vector<ObstacleId>{3});
  manager.process({}, origin, 1.01);
  EXPECT_TRUE(manager.tracked().empty());
  EXPECT_EQ(manager.counts().tracks_dropped, 1u);
  EXPECT_EQ(ledger->live_filters, 0);
}

TEST_F(TrackManagerTest, RejectedMeasurementsDoNotKeepATrackAlive) {
  manager.process({at(3, 0.0, Vec3(5, 0, 0))}, origin, 0.0);
  ledger->scripted_outcomes.assign(20, UpdateResult::rejected_outlier);
  for (int k = 1; k <= 11; ++k) {
    const double t = 0.1 * k;
    manager.process({at(3, t, Vec3(5, 0, 0))}, origin, t);
  }
  EXPECT_TRUE(manager.tracked().empty()) << "a filter rejecting everything must be dropped";
  // Eleven rejections: none renewed the track measured at 0 s, so at 1.1 s it is past the grace
  // period; the next measurement starts a fresh filter.
  EXPECT_EQ(manager.counts().rejected_outlier, 11u);
  manager.process({at(3, 1.2, Vec3(5, 0, 0))}, origin, 1.2);
  EXPECT_EQ(manager.tracked(), std::vector<ObstacleId>{3});
  EXPECT_EQ(ledger->filters_created, 2);
}

TEST_F(TrackManagerTest, ReinitialisedMeasurementKeepsTheTrackAlive) {
  manager.process({at(3, 0.0, Vec3(5, 0, 0))}, origin, 0.0);
  ledger->scripted_outcomes.assign(1, UpdateResult::reinitialised);
  manager.process({at(3, 0.9, Vec3(5, 0, 0))}, origin, 0.9);
  manager.process({}, origin, 1.5);
  EXPECT_EQ(manager.tracked(), std::vector<ObstacleId>{3});
}

TEST_F(TrackManagerTest, InvalidMeasurementsAreCountedAndNeverCreateATrack) {
  Measurement nan_position = at(4, 0.0, Vec3(1, 0, 0));
  nan_position.position.x() = std::numeric_limits<double>::quiet_NaN();
  Measurement negative_variance = at(5, 0.0, Vec3(1, 0, 0));
  negative_variance.covariance(1, 1) = -1.0;
  manager.process({nan_position, negative_variance}, origin, 0.0);
  EXPECT_TRUE(manager.tracked().empty());
  EXPECT_EQ(manager.counts().rejected_invalid, 2u);
  EXPECT_EQ(manager.counts().measurements, 0u);
  EXPECT_EQ(ledger->filters_created, 0);

  // An invalid measurement of a tracked obstacle is not given to its filter either.
  manager.process({at(4, 0.1, Vec3(1, 0, 0))}, origin, 0.1);
  nan_position.time = 0.2;
  manager.process({nan_position}, origin, 0.2);
  EXPECT_TRUE(ledger->updated.empty());
  EXPECT_EQ(manager.counts().rejected_invalid, 3u);
}

TEST_F(TrackManagerTest, EveryUpdateOutcomeIsCounted) {
  manager.process({at(3, 0.0, Vec3(5, 0, 0))}, origin, 0.0);
  ledger->scripted_outcomes = {UpdateResult::accepted,         UpdateResult::reinitialised,
                               UpdateResult::rejected_invalid, UpdateResult::rejected_outlier,
                               UpdateResult::rejected_outlier, UpdateResult::rejected_out_of_order};
  std::vector<Measurement> batch;
  for (int k = 1; k <= 6; ++k) batch.push_back(at(3, 0.01 * k, Vec3(5, 0, 0)));
  manager.process(batch, origin, 0.06);
  const TrackingCounts& c = manager.counts();
  EXPECT_EQ(c.measurements, 7u);
  EXPECT_EQ(c.accepted, 2u);  // the initialising one and one update
  EXPECT_EQ(c.reinitialised, 1u);
  EXPECT_EQ(c.rejected_invalid, 1u);
  EXPECT_EQ(c.rejected_outlier, 2u);
  EXPECT_EQ(c.rejected_out_of_order, 1u);
  EXPECT_EQ(c.accepted + c.reinitialised + c.rejected_invalid + c.rejected_outlier +
                c.rejected_out_of_order,
            c.measurements);
}

TEST_F(TrackManagerTest, ForecastsAreOrderedByIdLabelledAndReuseStorage) {
  manager.process({at(9, 0.0, Vec3(1, 0, 0)), at(2, 0.0, Vec3(2, 0, 0)), at(5, 0.0, Vec3(3, 0, 0))},
                  origin, 0.0);
  std::vector<Forecast> out(7);  // too many: must shrink
  manager.forecasts(0.5, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].obstacle, 2);
  EXPECT_EQ(out[1].obstacle, 5);
  EXPECT_EQ(out[2].obstacle, 9);
  EXPECT_EQ(out[0].means.front(), Vec3(2, 0, 0));
  EXPECT_EQ(out[2].start_time, 0.5);

  const Vec3* storage = out[1].means.data();
  manager.forecasts(0.6, out);
  EXPECT_EQ(out[1].means.data(), storage) << "steady-state forecasts must not reallocate";
}

TEST(TrackManager, KeepsThePredictorAliveUntilTheLastFilterIsDestroyed) {
  auto ledger = std::make_shared<FakeLedger>();
  {
    TrackManager manager(std::make_shared<FakePredictor>(ledger), {});
    manager.process({at(1, 0.0, Vec3(1, 0, 0)), at(2, 0.0, Vec3(2, 0, 0))}, Vec3::Zero(), 0.0);
    ASSERT_EQ(ledger->live_filters, 2);
    EXPECT_EQ(ledger->filters_alive_when_predictor_died, -1) << "the manager holds the predictor";
  }
  EXPECT_EQ(ledger->filters_alive_when_predictor_died, 0);
}

TEST(TrackManager, PredictorExceptionsPropagate) {
  auto ledger = std::make_shared<FakeLedger>();
  TrackManager manager(std::make_shared<FakePredictor>(ledger), {});
  EXPECT_THROW(manager.process({at(FakePredictor::kThrowingObstacle, 0.0, Vec3(1, 0, 0))},
                               Vec3::Zero(), 0.0),
               std::runtime_error);
  EXPECT_TRUE(manager.tracked().empty());
}

TEST(TrackManager, RejectsBadOptionsAndInputs) {
  auto ledger = std::make_shared<FakeLedger>();
  EXPECT_THROW(TrackManager(nullptr, {}), std::invalid_argument);
  EXPECT_THROW(TrackManager(std::make_shared<FakePredictor>(ledger), {0.0, 1.0}),
               std::invalid_argument);
  EXPECT_THROW(TrackManager(std::make_shared<FakePredictor>(ledger), {10.0, -0.1}),
               std::invalid_argument);
  EXPECT_THROW(TrackManager(std::make_shared<FakePredictor>(ledger),
                            {std::numeric_limits<double>::infinity(), 1.0}),
               std::invalid_argument);
  TrackManager manager(std::make_shared<FakePredictor>(ledger), {});
  EXPECT_THROW(manager.process({}, Vec3(std::nan(""), 0, 0), 0.0), std::invalid_argument);
  EXPECT_THROW(manager.process({}, Vec3::Zero(), std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace foresight
