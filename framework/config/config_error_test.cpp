#include "config/config_error.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

TEST(FormatDiagnostic, NamesFileLineColumnKeyAndMessage) {
  const Diagnostic diagnostic{{"configs/x.yaml", 14, 7, "predictors.pof.acel_noise"},
                              "unknown parameter 'acel_noise'"};
  EXPECT_EQ(format_diagnostic(diagnostic),
            "configs/x.yaml:14:7: predictors.pof.acel_noise: unknown parameter 'acel_noise'");
}

TEST(FormatDiagnostic, LeavesOutWhatIsUnknown) {
  EXPECT_EQ(format_diagnostic({{"x.yaml", 3, 0, "seed"}, "m"}), "x.yaml:3: seed: m");
  EXPECT_EQ(format_diagnostic({{"x.yaml", 0, 0, ""}, "cannot open"}), "x.yaml: cannot open");
  EXPECT_EQ(format_diagnostic({{"", 0, 0, "clock.step"}, "m"}), "clock.step: m");
  EXPECT_EQ(format_diagnostic({{"", 2, 5, ""}, "m"}), "2:5: m");
  EXPECT_EQ(format_diagnostic({{}, "m"}), "m");
}

TEST(ConfigError, WhatListsEveryDiagnosticOnItsOwnLine) {
  const ConfigError error(
      {{{"a.yaml", 1, 1, "seed"}, "first"}, {{"a.yaml", 2, 3, "clock"}, "second"}});
  EXPECT_STREQ(error.what(), "a.yaml:1:1: seed: first\na.yaml:2:3: clock: second");
  ASSERT_EQ(error.diagnostics().size(), 2u);
  EXPECT_EQ(error.diagnostics()[1].message, "second");
}

}  // namespace
}  // namespace foresight
