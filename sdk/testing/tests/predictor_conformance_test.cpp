// The SDK's predictor conformance check must be able to fail: each deliberately broken predictor
// below must draw a failure that names what is wrong, and the correct one must draw none.
#include "foresight/testing/predictor_conformance.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "foresight/measurement_screen.hpp"

namespace foresight {
namespace {

enum class PredictorFlaw {
  none,
  accepts_unusable,        ///< takes NaN and implausible measurements
  accepts_late,            ///< takes measurements older than its state
  shifted_start,           ///< forecasts from the last update instead of `now`
  asymmetric_covariance,   ///< a covariance that is not symmetric
  indefinite_covariance,   ///< a covariance with a negative eigenvalue
  keeps_old_grid,          ///< does not resize a reused Forecast
  reconfigure_fails,       ///< configure() throws on the second lifecycle cycle
  undocumented_parameter,  ///< a parameter without a doc line
  takes_any_obstacle,      ///< takes another obstacle's measurements
  refuses_same_time,       ///< refuses a measurement at the time of the last one
  shares_state,            ///< forecasts from a position every instance writes (a static)
};

/// The flaw shares_state: the last position any filter of any instance took, behind a lock (no
/// data race: the flaw is the order effect).
class SharedPosition {
 public:
  static void write(const Vec3& p) {
    const std::lock_guard<std::mutex> lock(guard());
    value() = p;
  }
  static Vec3 read() {
    // A pause, as real work would take, so that instances running at once interleave here.
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    const std::lock_guard<std::mutex> lock(guard());
    return value();
  }

 private:
  static std::mutex& guard() {
    static std::mutex m;
    return m;
  }
  static Vec3& value() {
    static Vec3 v = Vec3::Zero();
    return v;
  }
};

class FlawedFilter final : public TrackFilter {
 public:
  FlawedFilter(PredictorFlaw flaw, const Measurement& first) : flaw_(flaw), last_(first) {}

  UpdateOutcome update(const Measurement& m) override {
    if (flaw_ == PredictorFlaw::refuses_same_time && m.time <= last_.time)
      return {UpdateResult::rejected_out_of_order};
    const ObstacleId track =
        flaw_ == PredictorFlaw::takes_any_obstacle ? m.obstacle : last_.obstacle;
    const auto rejection = screen_measurement(m, track, last_.time);
    const bool take =
        !rejection ||
        (*rejection == UpdateResult::rejected_invalid &&
         flaw_ == PredictorFlaw::accepts_unusable) ||
        (*rejection == UpdateResult::rejected_out_of_order && flaw_ == PredictorFlaw::accepts_late);
    if (!take) return {*rejection};
    last_ = m;
    if (flaw_ == PredictorFlaw::shares_state) SharedPosition::write(m.position);
    return {UpdateResult::accepted};
  }

  void forecast(double now, Forecast& out) const override {
    out.obstacle = last_.obstacle;
    out.start_time = flaw_ == PredictorFlaw::shifted_start ? last_.time : now;
    out.step = 0.1;
    if (flaw_ != PredictorFlaw::keeps_old_grid || out.means.empty()) {
      out.means.assign(
          5, flaw_ == PredictorFlaw::shares_state ? SharedPosition::read() : last_.position);
      out.covariances.assign(5, Mat3::Identity());
    }
    if (flaw_ == PredictorFlaw::asymmetric_covariance) out.covariances[2](0, 1) = 0.5;
    if (flaw_ == PredictorFlaw::indefinite_covariance) out.covariances[3](2, 2) = -1.0;
    out.half_extent = last_.half_extent;
    out.margin = 0.0;
  }

  TrackEstimate estimate() const override {
    TrackEstimate e;
    e.time = last_.time;
    e.state.head<3>() = last_.position;
    return e;
  }

 private:
  PredictorFlaw flaw_;
  Measurement last_;
};

class FlawedPredictor final : public Predictor {
 public:
  explicit FlawedPredictor(PredictorFlaw flaw) : flaw_(flaw) {}
  ParamSchema parameters() const override {
    ParamSchema schema;
    schema.add(ParamSpec::real("gain", 1.0,
                               flaw_ == PredictorFlaw::undocumented_parameter ? "" : "a gain"));
    return schema;
  }
  void configure(const Params&, const PluginContext&) override {
    if (flaw_ == PredictorFlaw::reconfigure_fails && configured_once_)
      throw std::runtime_error("cannot configure twice");
    configured_once_ = true;
  }
  std::unique_ptr<TrackFilter> create_filter(const Measurement& first) override {
    return std::make_unique<FlawedFilter>(flaw_, first);
  }

 private:
  PredictorFlaw flaw_;
  bool configured_once_ = false;
};

/// The messages of the failures the conformance check reports for `flaw`.
std::string failures_of_predictor(PredictorFlaw flaw) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    FlawedPredictor predictor(flaw);
    testing::PredictorConformanceOptions options;
    options.another_instance = [flaw] { return std::make_unique<FlawedPredictor>(flaw); };
    testing::expect_predictor_conforms(predictor, options);
  }
  std::string messages;
  for (int i = 0; i < results.size(); ++i)
    messages += std::string(results.GetTestPartResult(i).message()) + "\n";
  return messages;
}

TEST(PredictorConformance, PassesACorrectPredictor) {
  EXPECT_EQ(failures_of_predictor(PredictorFlaw::none), "");
}

TEST(PredictorConformance, CatchesEachKindOfBrokenPredictor) {
  const struct {
    PredictorFlaw flaw;
    const char* expected;
  } cases[] = {
      {PredictorFlaw::accepts_unusable, "a measurement with a NaN position was accepted"},
      {PredictorFlaw::accepts_late,
       "a measurement with a time before the last update was accepted"},
      {PredictorFlaw::shifted_start, "does not start at `now`"},
      {PredictorFlaw::asymmetric_covariance, "covariance 2 is not symmetric"},
      {PredictorFlaw::indefinite_covariance, "covariance 3 is not positive semi-definite"},
      {PredictorFlaw::keeps_old_grid, "held other data gave a different result"},
      {PredictorFlaw::reconfigure_fails, "configure() threw: cannot configure twice"},
      {PredictorFlaw::undocumented_parameter, "parameter 'gain' has no doc line"},
      {PredictorFlaw::takes_any_obstacle, "a measurement with another obstacle's id was accepted"},
      {PredictorFlaw::refuses_same_time, "a measurement at the time of the last one was refused"},
      {PredictorFlaw::shares_state,
       "forecast otherwise than one instance alone: does the predictor share state"},
  };
  for (const auto& c : cases) {
    const std::string failures = failures_of_predictor(c.flaw);
    EXPECT_NE(failures.find(c.expected), std::string::npos)
        << "flaw " << static_cast<int>(c.flaw) << " should report \"" << c.expected
        << "\"; reported:\n"
        << failures;
  }
}

}  // namespace
}  // namespace foresight
