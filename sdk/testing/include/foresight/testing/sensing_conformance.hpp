// Sensing conformance: the contract of sensing.hpp checked on a sensing plugin, for plugin authors
// to run from their own GoogleTest suites.
//
//   TEST(MySource, Conforms) {
//     my::MySource source;
//     foresight::testing::SensingConformanceOptions options;
//     options.params = {{"file", std::string("recorded.csv")}};
//     foresight::testing::expect_sensing_conforms(source, options);
//   }
//
// Over two lifecycle cycles (configure, activate, `polls` polls at now = k * period, deactivate,
// cleanup) it checks that poll() appends to what `out` already holds without touching it; that
// each poll delivers only measurements taken in (previous now, now], in time order; that a second
// poll at the same `now` delivers nothing (each measurement is delivered once); that the source
// delivers something at all (unless told not to); and, for a deterministic source, that both
// cycles deliver the same measurements. Set `before_poll` to feed a live source (send it packets)
// before each poll. Failures go through GoogleTest and name the poll concerned.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foresight/measurement.hpp"
#include "foresight/sensing.hpp"
#include "foresight/testing/plugin_checks.hpp"

namespace foresight::testing {

struct SensingConformanceOptions {
  /// Parameter values given to the plugin; resolve() fills in the defaults of the rest.
  std::map<std::string, ParamValue> params;
  /// Handed to configure(); set `world` for simulated sources. A logger is supplied when it has
  /// none.
  PluginContext context;
  double period = 0.02;  ///< s between polls
  int polls = 100;
  /// Called before each poll with its `now` (e.g. to send a live source its packets).
  std::function<void(double now)> before_poll;
  bool expect_measurements = true;  ///< the source must deliver at least one measurement
  bool deterministic = true;        ///< both cycles must deliver the same measurements
};

namespace detail::sensing_conformance {

inline bool identical(const Measurement& a, const Measurement& b) {
  return a.obstacle == b.obstacle && a.time == b.time && a.position == b.position &&
         a.covariance == b.covariance && a.half_extent == b.half_extent;
}

inline Measurement sentinel() {
  Measurement m;
  m.obstacle = -12345;
  m.time = -1.0;
  m.position = Vec3(1.0, 2.0, 3.0);
  return m;
}

/// One poll into a vector that already holds a sentinel; the new measurements, or nullopt (with a
/// failure) when poll() threw or touched what was there.
inline std::optional<std::vector<Measurement>> poll(Sensing& sensing, double now,
                                                    const std::string& name) {
  std::vector<Measurement> out{sentinel()};
  try {
    sensing.poll(now, out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << ": poll() threw: " << e.what();
    return std::nullopt;
  }
  if (out.empty() || !identical(out.front(), sentinel())) {
    ADD_FAILURE() << name
                  << ": poll() changed what `out` held before the call; it must only append";
    return std::nullopt;
  }
  return std::vector<Measurement>(out.begin() + 1, out.end());
}

/// One cycle's polls; everything delivered, in order.
inline std::vector<Measurement> exercise(Sensing& sensing, const SensingConformanceOptions& o) {
  std::vector<Measurement> delivered;
  double previous = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < o.polls; ++k) {
    const double now = k * o.period;
    const std::string name =
        "poll " + std::to_string(k + 1) + " (now = " + std::to_string(now) + " s)";
    if (o.before_poll) o.before_poll(now);
    const std::optional<std::vector<Measurement>> batch = poll(sensing, now, name);
    if (!batch) return delivered;
    double last = delivered.empty() ? previous : delivered.back().time;
    for (const Measurement& m : *batch) {
      EXPECT_TRUE(m.time > previous && m.time <= now)
          << name << ": a measurement of obstacle " << m.obstacle << " taken at t = " << m.time
          << " s, outside (" << previous << ", " << now << "]";
      EXPECT_GE(m.time, last) << name << ": measurements out of time order (t = " << m.time
                              << " s after t = " << last << " s)";
      last = m.time;
      delivered.push_back(m);
    }
    const std::optional<std::vector<Measurement>> again = poll(sensing, now, name + ", again");
    if (!again) return delivered;
    EXPECT_TRUE(again->empty()) << name << ": a second poll at the same `now` delivered "
                                << again->size() << " measurements; each is delivered once";
    previous = now;
  }
  return delivered;
}

}  // namespace detail::sensing_conformance

/// Runs every check on `sensing` (a freshly constructed, unconfigured instance).
inline void expect_sensing_conforms(Sensing& sensing, SensingConformanceOptions options = {}) {
  namespace check = detail::sensing_conformance;
  EXPECT_EQ(sensing.kind(), PluginKind::sensing);
  const std::optional<Params> params = conformance_params(sensing, options.params);
  if (!params) return;
  SilentLogger logger;
  if (options.context.logger == nullptr) options.context.logger = &logger;
  std::vector<Measurement> first_cycle;
  for (int cycle = 1; cycle <= 2; ++cycle) {
    SCOPED_TRACE("lifecycle cycle " + std::to_string(cycle) +
                 " (configure, activate, poll, deactivate, cleanup)");
    try {
      sensing.configure(*params, options.context);
      sensing.activate();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "configure() or activate() threw: " << e.what();
      return;
    }
    const std::vector<Measurement> delivered = check::exercise(sensing, options);
    if (options.expect_measurements) {
      EXPECT_FALSE(delivered.empty()) << "no measurement in " << options.polls << " polls over "
                                      << options.polls * options.period << " s";
    }
    if (cycle == 1) first_cycle = delivered;
    if (cycle == 2 && options.deterministic) {
      bool same = delivered.size() == first_cycle.size();
      for (std::size_t i = 0; same && i < delivered.size(); ++i)
        same = check::identical(delivered[i], first_cycle[i]);
      EXPECT_TRUE(same) << "the second cycle delivered other measurements than the first ("
                        << delivered.size() << " against " << first_cycle.size()
                        << "); with the same parameters and seed a source must repeat itself";
    }
    sensing.deactivate();
    sensing.cleanup();
  }
}

}  // namespace foresight::testing
