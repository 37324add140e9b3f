// The SDK's sensing conformance suite must be able to fail: each deliberately broken source below
// must draw a failure that names what is wrong, and the correct one must draw none.
#include "foresight/testing/sensing_conformance.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace foresight {
namespace {

enum class SourceFlaw {
  none,
  clears_out,       ///< empties `out` before appending
  repeats,          ///< delivers every measurement again at the next poll
  from_the_future,  ///< delivers a measurement taken after `now`
  out_of_order,     ///< delivers each batch newest first
  keeps_its_clock,  ///< does not restart when configured again
  silent,           ///< delivers nothing
  throws,           ///< poll() throws
};

/// One obstacle moving along x, measured at 100 Hz from t = 0.
class FlawedSource final : public Sensing {
 public:
  explicit FlawedSource(SourceFlaw flaw) : flaw_(flaw) {}
  ParamSchema parameters() const override {
    ParamSchema schema;
    schema.add(ParamSpec::real("rate", 100.0, "measurements per second").greater_than(0.0));
    return schema;
  }
  void configure(const Params& params, const PluginContext&) override {
    rate_ = params.real("rate");
    if (flaw_ != SourceFlaw::keeps_its_clock) next_ = 0;
  }
  void poll(double now, std::vector<Measurement>& out) override {
    if (flaw_ == SourceFlaw::throws) throw std::runtime_error("the source broke");
    if (flaw_ == SourceFlaw::clears_out) out.clear();
    if (flaw_ == SourceFlaw::silent) return;
    const std::size_t first = out.size();
    if (flaw_ == SourceFlaw::repeats && next_ > 0) out.push_back(measurement(next_ - 1));
    while (time_of(next_) <= now) out.push_back(measurement(next_++));
    if (flaw_ == SourceFlaw::from_the_future) out.push_back(measurement(next_ + 5));
    if (flaw_ == SourceFlaw::out_of_order)
      std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  }

 private:
  double time_of(long k) const { return static_cast<double>(k) / rate_; }
  Measurement measurement(long k) const {
    Measurement m;
    m.obstacle = 1;
    m.time = time_of(k);
    m.position = Vec3(2.0 * m.time, 0.0, 1.0);
    return m;
  }

  SourceFlaw flaw_;
  double rate_ = 100.0;
  long next_ = 0;
};

std::string failures_of_sensing(SourceFlaw flaw) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    FlawedSource source(flaw);
    testing::SensingConformanceOptions options;
    options.polls = 20;
    testing::expect_sensing_conforms(source, options);
  }
  std::string messages;
  for (int i = 0; i < results.size(); ++i)
    messages += std::string(results.GetTestPartResult(i).message()) + "\n";
  return messages;
}

TEST(SensingConformance, PassesACorrectSource) {
  EXPECT_EQ(failures_of_sensing(SourceFlaw::none), "");
}

TEST(SensingConformance, CatchesEachKindOfBrokenSource) {
  const struct {
    SourceFlaw flaw;
    const char* expected;
  } cases[] = {
      {SourceFlaw::clears_out, "poll() changed what `out` held before the call"},
      {SourceFlaw::repeats, "a second poll at the same `now` delivered 1 measurements"},
      {SourceFlaw::from_the_future, "outside (-inf, 0]"},
      {SourceFlaw::out_of_order, "measurements out of time order"},
      {SourceFlaw::keeps_its_clock, "the second cycle delivered other measurements than the first"},
      {SourceFlaw::silent, "no measurement in 20 polls"},
      {SourceFlaw::throws, "poll() threw: the source broke"},
  };
  for (const auto& c : cases) {
    const std::string failures = failures_of_sensing(c.flaw);
    EXPECT_NE(failures.find(c.expected), std::string::npos)
        << "flaw " << static_cast<int>(c.flaw) << " should report \"" << c.expected
        << "\"; reported:\n"
        << failures;
  }
}

}  // namespace
}  // namespace foresight
