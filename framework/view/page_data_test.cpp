#include "view/page_data.hpp"

#include <gtest/gtest.h>

#include "view/view_error.hpp"

namespace foresight {
namespace {

using Json = nlohmann::json;

/// One agent flying x = t at 1 m/s, logged every 0.01 s for 1 s, one obstacle, two forecasts of
/// 30 points and two plans.
RecordedRun small_run() {
  RecordedRun run;
  run.directory = "out/run";
  run.seed = 3;
  run.config = "configs/x.yaml";
  run.step = 0.01;
  RecordedAgent agent;
  agent.name = "uav0";
  agent.radius = 0.15;
  agent.goal = Vec3(1, 0, 1);
  agent.predictor = "pof";
  agent.planner = "mader";
  RecordedObstacle obstacle;
  obstacle.id = 12;
  obstacle.half_extent = Vec3(0.15, 0.15, 0.15);
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.01 * i;
    agent.truth.times.push_back(t);
    agent.truth.positions.push_back(Vec3(t, 1.0 / 3.0, 1.0));
    agent.truth.velocities.push_back(Vec3(1.0, 0.0, 0.00049));
    obstacle.truth.times.push_back(t);
    obstacle.truth.positions.push_back(Vec3(5, 5, 1));
    obstacle.truth.velocities.push_back(Vec3::Zero());
  }
  run.agents = {agent};
  run.obstacles = {obstacle};
  for (const double start : {0.0, 0.1}) {
    RecordedForecast forecast;
    forecast.agent = 0;
    forecast.obstacle = 12;
    forecast.start_time = start;
    ForecastHypothesis h;
    for (int k = 0; k < 30; ++k) {
      h.times.push_back(start + 0.1 * k);
      h.means.push_back(Vec3(5, 5 - 0.1 * k, 1));
      h.covariances.push_back(Vec3(0.04, 0.01, 0.09).asDiagonal());
    }
    forecast.hypotheses = {h};
    run.forecasts.push_back(forecast);
  }
  RecordedPlan committed;
  committed.time = 0.0;
  committed.status = "exact";
  committed.committed = true;
  committed.decided = 0.05;
  committed.sample_times = {0.05, 0.15};
  committed.samples = {Vec3(0.05, 0, 1), Vec3(0.15, 0.00049, 1)};
  RecordedPlan refused;
  refused.time = 0.1;
  refused.status = "infeasible";
  refused.reason = "no solution (infeasible)";
  run.plans = {committed, refused};
  run.summary = {{"success", true}};
  return run;
}

std::vector<ViewedRun> viewed(const RecordedRun& run) {
  PipelineLayers layers;
  layers.perception_ranges["uav0"] = 10.0;
  layers.static_boxes.push_back({Vec3(1, 2, 3), Vec3(0.5, 0.5, 1.5)});
  layers.note = "a note";
  return {{"POF+MADER", run, layers}};
}

TEST(PageData, HoldsTheRunForThePage) {
  const Json page = page_data(viewed(small_run()), "the title", {});
  EXPECT_EQ(page["format"], 1);
  EXPECT_EQ(page["title"], "the title");
  ASSERT_EQ(page["runs"].size(), 1u);
  const Json& run = page["runs"][0];
  EXPECT_EQ(run["label"], "POF+MADER");
  EXPECT_EQ(run["seed"], 3);
  EXPECT_EQ(run["time"], Json({0.0, 1.0}));
  EXPECT_EQ(run["logged_truth_step"], 0.01);
  const Json& agent = run["agents"][0];
  EXPECT_EQ(agent["name"], "uav0");
  EXPECT_EQ(agent["perception_range"], 10.0);
  EXPECT_EQ(agent["goal"], Json({1.0, 0.0, 1.0}));
  EXPECT_EQ(run["obstacles"][0]["id"], 12);
  EXPECT_EQ(run["layers"]["static_boxes"][0]["half_extent"], Json({0.5, 0.5, 1.5}));
  EXPECT_EQ(run["layers"]["note"], "a note");
  EXPECT_EQ(run["summary"]["success"], true);
  EXPECT_TRUE(run["contacts"].empty());
  const Json& plan = run["plans"][0];
  EXPECT_EQ(plan["status"], "exact");
  EXPECT_EQ(plan["decided"], 0.05);
  EXPECT_EQ(plan["sp"], Json({0.05, 0.0, 1.0, 0.15, 0.0, 1.0}));  // to the millimetre
  EXPECT_TRUE(run["plans"][1]["decided"].is_null());
  EXPECT_EQ(run["plans"][1]["reason"], "no solution (infeasible)");
}

TEST(PageData, TruthIsThinnedToTheStepAndRounded) {
  PageOptions options;
  options.truth_step = 0.05;
  const Json page = page_data(viewed(small_run()), "", options);
  const Json& truth = page["runs"][0]["agents"][0]["truth"];
  ASSERT_EQ(truth["t"].size(), 21u);  // 0, 0.05, ..., 1
  EXPECT_EQ(truth["t"][1], 0.05);
  EXPECT_EQ(truth["t"][20], 1.0);
  EXPECT_EQ(truth["p"].size(), 63u);
  EXPECT_EQ(truth["p"][4], 0.3333);  // 0.1 mm
  EXPECT_EQ(truth["v"][2], 0.0);     // 1 mm/s: 0.00049 rounds down
  options.truth_step = 0.001;        // finer than the log: every logged row
  EXPECT_EQ(
      page_data(viewed(small_run()), "", options)["runs"][0]["agents"][0]["truth"]["t"].size(),
      101u);
}

TEST(PageData, ForecastsKeepTheirEndsAndOneSigmaEllipsoids) {
  PageOptions options;
  options.forecast_points = 4;
  const Json page = page_data(viewed(small_run()), "", options);
  const Json& forecasts = page["runs"][0]["forecasts"];
  ASSERT_EQ(forecasts.size(), 2u);
  EXPECT_EQ(forecasts[1]["t0"], 0.1);
  EXPECT_EQ(forecasts[1]["obstacle"], 0);  // an index into the page's obstacles
  const Json& h = forecasts[1]["hypotheses"][0];
  EXPECT_EQ(h["weight"], 1.0);
  EXPECT_EQ(h["dt"], Json({0.0, 1.0, 1.9, 2.9}));  // grid points 0, 10, 19, 29
  EXPECT_EQ(h["mean"][3 * 3 + 1], 2.1);
  ASSERT_EQ(h["ellipsoids"].size(), 4u * 7u);
  // radii ascending: sqrt(0.01), sqrt(0.04), sqrt(0.09)
  EXPECT_EQ(h["ellipsoids"][4], 0.1);
  EXPECT_EQ(h["ellipsoids"][5], 0.2);
  EXPECT_EQ(h["ellipsoids"][6], 0.3);
}

TEST(PageData, ContactsAreListed) {
  RecordedRun run = small_run();
  // A box over x in [0.35, 0.65]: the 0.155 m sphere touches it for x in [0.195, 0.805].
  run.obstacles[0].truth.positions.assign(101, Vec3(0.5, 0.3, 1.0));
  run.agents[0].radius = 0.155;
  const Json contacts = page_data(viewed(run), "", {})["runs"][0]["contacts"];
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0]["kind"], "obstacle");
  EXPECT_EQ(contacts[0]["agent"], 0);
  EXPECT_EQ(contacts[0]["start"], 0.2);
  EXPECT_EQ(contacts[0]["end"], 0.8);
}

TEST(PageData, BudgetsThinForecastsAndCommittedCandidatesOnly) {
  RecordedRun run = small_run();
  run.forecasts.resize(7, run.forecasts[1]);                      // 7 forecasts of 30 points
  for (int i = 0; i < 5; ++i) run.plans.push_back(run.plans[0]);  // 6 committed, 1 refused
  run.plans[1].samples = {Vec3(0, 0, 1), Vec3(1, 0, 1)};
  run.plans[1].sample_times = {0.1, 0.2};
  PageOptions options;
  options.forecast_points = 10;
  options.max_forecast_points = 30;  // 70 points: keep every 3rd forecast
  options.max_candidate_points = 6;  // 12 committed samples: keep every 2nd committed candidate
  const PageThinning thinning = page_thinning(run, options);
  EXPECT_EQ(thinning.forecasts, 3u);
  EXPECT_EQ(thinning.committed_candidates, 2u);
  const Json page = page_data(viewed(run), "", options)["runs"][0];
  EXPECT_EQ(page["forecasts"].size(), 3u);  // forecasts 0, 3 and 6
  EXPECT_EQ(page["thinning"]["forecasts"], 3);
  ASSERT_EQ(page["plans"].size(), 7u);  // every plan stays, with its outcome
  EXPECT_EQ(page["plans"][0]["sp"].size(), 6u);
  EXPECT_EQ(page["plans"][1]["sp"].size(), 6u);  // refused: always with its candidate
  EXPECT_TRUE(page["plans"][2]["sp"].empty());
  EXPECT_EQ(page["plans"][3]["sp"].size(), 6u);
  options.max_forecast_points = 0;  // no limit
  EXPECT_EQ(page_thinning(run, options).forecasts, 1u);
}

TEST(PageData, OptionsOutOfRangeAreRefused) {
  PageOptions options;
  options.truth_step = 0.0;
  EXPECT_THROW(page_data(viewed(small_run()), "", options), ViewError);
  options = {};
  options.forecast_points = 1;
  EXPECT_THROW(page_data(viewed(small_run()), "", options), ViewError);
  EXPECT_THROW(page_data({}, "", {}), ViewError);
}

TEST(InstancesLabel, NamesTheDistinctInstances) {
  RecordedRun run = small_run();
  EXPECT_EQ(instances_label(run), "pof/mader");
  run.agents.push_back(run.agents[0]);
  run.agents.push_back(run.agents[0]);
  run.agents.back().planner = "ego";
  EXPECT_EQ(instances_label(run), "pof/mader, pof/ego");
}

}  // namespace
}  // namespace foresight
