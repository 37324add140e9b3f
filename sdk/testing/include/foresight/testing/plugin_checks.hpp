// The checks every conformance suite starts with (predictor, planner, sensing and output
// conformance): the plugin's parameter schema is well formed, and the parameters a test gives
// resolve against it as the host would resolve them; plus a logger for plugins under test, and
// the frame of the threads checks (plugin.hpp, "Threads"): instances working at once. Failures
// are reported through GoogleTest.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "foresight/params.hpp"
#include "foresight/plugin.hpp"

namespace foresight::testing {

/// A logger that drops every message: the suites check behaviour, not log lines.
class SilentLogger final : public Logger {
 public:
  void log(LogLevel /*level*/, const std::string& /*message*/) override {}
};

/// Every parameter has a name and a doc line, and its default is allowed by its own spec.
inline void expect_well_formed_schema(const ParamSchema& schema) {
  for (const ParamSpec& spec : schema.specs()) {
    EXPECT_FALSE(spec.name.empty()) << "a parameter has no name";
    EXPECT_FALSE(spec.doc.empty()) << "parameter '" << spec.name << "' has no doc line";
    if (!spec.is_required()) {
      EXPECT_EQ(spec.problem_with(*spec.default_value), "")
          << "parameter '" << spec.name << "': its default is not allowed by its own spec";
    }
  }
}

/// `plugin`'s schema checked, and `given` resolved against it; nullopt (with a failure for each
/// issue) when the parameters do not resolve.
inline std::optional<Params> conformance_params(const Plugin& plugin,
                                                const std::map<std::string, ParamValue>& given) {
  const ParamSchema schema = plugin.parameters();
  expect_well_formed_schema(schema);
  std::vector<ParamIssue> issues;
  std::optional<Params> params = resolve(schema, given, &issues);
  if (!params)
    for (const ParamIssue& issue : issues)
      ADD_FAILURE() << "parameters do not resolve: " << issue.message;
  return params;
}

/// How many instances the suites' threads checks run at the same time.
inline constexpr int kInstancesAtOnce = 4;

/// What a threads check saw: the work of one instance alone, and of kInstancesAtOnce other
/// instances doing it at the same time, each on its own thread.
template <typename Result>
struct AtOnce {
  Result alone;
  std::vector<Result> together;
};

/// The frame of the suites' threads checks: kInstancesAtOnce + 1 instances from `make`;
/// `work(instance, 0)` on the first alone, then `work(instance, i)` on the others at once, i = 0
/// .. kInstancesAtOnce - 1 (i chooses the order an instance takes its problems in). Nothing,
/// after a failure, when `make` gives no instance.
template <typename Plugin, typename Work>
auto alone_then_at_once(const std::function<std::unique_ptr<Plugin>()>& make, Work work)
    -> std::optional<AtOnce<decltype(work(std::declval<Plugin&>(), 0))>> {
  using Result = decltype(work(std::declval<Plugin&>(), 0));
  std::vector<std::unique_ptr<Plugin>> instances;
  for (int i = 0; i <= kInstancesAtOnce; ++i) {
    instances.push_back(make());
    if (instances.back() == nullptr) {
      ADD_FAILURE() << "another_instance() gave no instance";
      return std::nullopt;
    }
  }
  AtOnce<Result> seen{work(*instances.front(), 0), std::vector<Result>(kInstancesAtOnce)};
  std::vector<std::thread> threads;
  for (int i = 0; i < kInstancesAtOnce; ++i)
    threads.emplace_back([&seen, &instances, &work, i] {
      const auto index = static_cast<std::size_t>(i);
      seen.together[index] = work(*instances[index + 1], i);
    });
  for (std::thread& thread : threads) thread.join();
  return seen;
}

}  // namespace foresight::testing
