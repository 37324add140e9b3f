#include "view/logged_contacts.hpp"

#include <gtest/gtest.h>

#include "view/view_error.hpp"

namespace foresight {
namespace {

/// `x(i)` at t = 0.1 i for i < n, at rest otherwise on y = y0.
TimedPath straight_path(int n, double y0, double (*x)(int)) {
  TimedPath path;
  for (int i = 0; i < n; ++i) {
    path.times.push_back(0.1 * i);
    path.positions.push_back(Vec3(x(i), y0, 1.0));
    path.velocities.push_back(Vec3::Zero());
  }
  return path;
}

/// Agent uav0 (radius 0.15) flies along x = i through a 0.5 m box at x = 4; uav1 (radius 0.2)
/// stands at x = 8, y = 0.3, so uav0 touches it at x = 8 too (0.3 <= 0.35).
RecordedRun crossing_run() {
  RecordedRun run;
  run.directory = "crossing";
  RecordedAgent a;
  a.name = "uav0";
  a.radius = 0.15;
  a.truth = straight_path(11, 0.0, [](int i) { return 1.0 * i; });
  RecordedAgent b;
  b.name = "uav1";
  b.radius = 0.2;
  b.truth = straight_path(11, 0.3, [](int) { return 8.0; });
  RecordedObstacle box;
  box.id = 5;
  box.half_extent = Vec3(0.5, 0.5, 0.5);
  box.truth = straight_path(11, 0.0, [](int) { return 4.0; });
  run.agents = {a, b};
  run.obstacles = {box};
  return run;
}

TEST(LoggedContacts, FindsObstacleAndAgentContactsAtTheLoggedSteps) {
  const std::vector<LoggedContact> contacts = logged_contacts(crossing_run());
  ASSERT_EQ(contacts.size(), 2u);
  // The box spans x in [3.5, 4.5]; with the 0.15 m sphere the agent touches it for
  // x in [3.35, 4.65]: the one logged step at x = 4.
  EXPECT_EQ(contacts[0].agent, 0u);
  EXPECT_FALSE(contacts[0].with_agent);
  EXPECT_EQ(contacts[0].other, 0u);
  EXPECT_DOUBLE_EQ(contacts[0].start, 0.4);
  EXPECT_DOUBLE_EQ(contacts[0].end, 0.4);
  EXPECT_EQ(contacts[1].agent, 0u);  // listed once, under the lower index
  EXPECT_TRUE(contacts[1].with_agent);
  EXPECT_EQ(contacts[1].other, 1u);
  EXPECT_DOUBLE_EQ(contacts[1].start, 0.8);
}

TEST(LoggedContacts, AContactOverConsecutiveStepsIsOne) {
  RecordedRun run = crossing_run();
  run.obstacles[0].half_extent = Vec3(1.6, 0.5, 0.5);  // x in [2.4, 5.6]: steps x = 3, 4, 5
  run.agents.pop_back();
  const std::vector<LoggedContact> contacts = logged_contacts(run);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(contacts[0].start, 0.3);
  EXPECT_DOUBLE_EQ(contacts[0].end, 0.5);
}

TEST(LoggedContacts, TouchingCountsAndMissingIsNone) {
  RecordedRun run = crossing_run();
  run.agents.pop_back();
  run.agents[0].radius = 0.25;
  run.obstacles[0].truth = straight_path(11, 0.75, [](int) { return 4.0; });  // 0.25 from y = 0
  EXPECT_EQ(logged_contacts(run).size(), 1u);
  run.obstacles[0].truth = straight_path(11, 0.76, [](int) { return 4.0; });
  EXPECT_TRUE(logged_contacts(run).empty());
}

TEST(LoggedContacts, AnObstacleWithoutTruthTouchesNothing) {
  RecordedRun run = crossing_run();
  RecordedObstacle forecast_only;  // a run without a simulated world knows it by its forecasts
  forecast_only.id = 9;
  run.obstacles.insert(run.obstacles.begin(), forecast_only);
  const std::vector<LoggedContact> contacts = logged_contacts(run);
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(contacts[0].other, 1u);  // the box, now second
}

TEST(LoggedContacts, TruthAtOtherStepsIsAnError) {
  RecordedRun run = crossing_run();
  run.obstacles[0].truth.times[3] += 0.05;
  EXPECT_THROW(logged_contacts(run), ViewError);
}

}  // namespace
}  // namespace foresight
