// Configured<T>: the value exists between its lifecycle calls; outside them in() and require()
// name the plugin, the call and the lifecycle call it needs.
#include "foresight/configured.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace foresight {
namespace {

std::string refusal(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(Configured, HoldsTheValueFromConfigureToCleanup) {
  Configured<int> gain{"my_plugin"};
  EXPECT_FALSE(gain.has_value());
  gain = 3;
  EXPECT_EQ(gain.in("plan()"), 3);
  gain.in("plan()") = 4;
  EXPECT_EQ(gain.in("plan()"), 4);
  gain.reset();
  EXPECT_EQ(refusal([&] { gain.in("plan()"); }),
            "my_plugin: plan() called before configure() or after cleanup()");
}

TEST(Configured, BuildsValuesThatCannotBeMovedInPlace) {
  Configured<std::unique_ptr<int>> owned{"my_plugin"};
  owned.emplace(std::make_unique<int>(7));
  EXPECT_EQ(*owned.in("poll()"), 7);
}

TEST(Configured, AnActiveWindowNamesActivate) {
  Configured<int> socket{"my_source", LifecycleWindow::active};
  EXPECT_EQ(refusal([&] { socket.require("poll()"); }),
            "my_source: poll() called before activate() or after deactivate()");
  socket = 1;
  EXPECT_EQ(refusal([&] { socket.require("poll()"); }), "");
}

}  // namespace
}  // namespace foresight
