// The checks every conformance suite starts with (predictor, planner, sensing and output
// conformance): the plugin's parameter schema is well formed, and the parameters a test gives
// resolve against it as the host would resolve them; plus a logger for plugins under test.
// Failures are reported through GoogleTest.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>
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

}  // namespace foresight::testing
