// examples/crazyswarm/bridge.py run as a user runs it, against the fake pycrazyswarm of
// tests/crazyswarm/fake_pycrazyswarm (a clock that moves only when the time helper sleeps, as
// pycrazyswarm's simulator's; every call recorded): it refuses a colliding run's plan and flies it
// with --force, flies the obstacle drones of the generated swarm file in step with the agent,
// streams in the simulator with its clock advancing, and refuses a stream whose first setpoint
// is far from --start.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "bridge_test_support.hpp"
#include "crazyswarm_test_support.hpp"
#include "foresight/septic_hermite.hpp"
#include "setpoint_packet.hpp"
#include "udp_sender.hpp"

namespace foresight {
namespace {

namespace cs = crazyswarm::testing;
using bridge_testing::bridge_command;
using bridge_testing::BridgeRun;
using bridge_testing::finish;
using bridge_testing::kPython;
using bridge_testing::run_bridge;
using ::testing::HasSubstr;

/// From rest at `from` to rest 1 m further along x in 2 s, from t = 0.05: a flight the output
/// splits into segments with a small memory.
Trajectory metre(const Vec3& from) {
  TrajectoryPoint a;
  a.position = from;
  TrajectoryPoint b;
  b.position = from + Vec3::UnitX();
  std::vector<TrajectoryPiece> pieces;
  const TrajectoryPiece whole = septic_hermite_piece(a, b, 0.05, 2.0);
  for (int k = 0; k < 10; ++k) {  // 10 pieces of 0.2 s, each re-expanded about its start
    const Trajectory single({whole});
    pieces.push_back(single.after(0.05 + 0.2 * k).pieces().front());
    pieces.back().duration = 0.2;
  }
  return Trajectory(pieces);
}

/// Writes the crazyswarm files of a one-agent run that flew `metre` into `scratch`, ended with
/// `metrics`, in halves of 5 pieces.
std::filesystem::path write_plan(const std::filesystem::path& scratch, const RunMetrics& metrics) {
  auto output = cs::configured_output(
      scratch, {{"mode", std::string("upload")}, {"max_pieces", std::int64_t{10}}});
  cs::fly(*output, Vec3(0, 0, 1), metre(Vec3(0, 0, 1)), 2.5, metrics);
  return scratch / "crazyswarm";
}

class Bridge : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kPython)) GTEST_SKIP() << "no " << kPython;
  }
  cs::ScratchDirectory scratch_;
};

TEST_F(Bridge, RefusesACollidingRunsPlanUnlessForced) {
  RunMetrics collided = cs::succeeded();
  collided.success = false;
  collided.agents[0].success = false;
  collided.agents[0].obstacle_collisions = 1;
  const std::filesystem::path files = write_plan(scratch_.path(), collided);
  const std::string upload =
      "upload --agent-id 1 --plan '" + (files / "upload_plan.json").string() + "' --sim";
  const BridgeRun refused = run_bridge(upload, files / "crazyflies.yaml", scratch_.path());
  EXPECT_EQ(refused.status, 1) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("refused: the plan is not flyable"));
  EXPECT_THAT(refused.output,
              HasSubstr("the run failed: 1 of 1 agents reached the goal, 1 obstacle"));
  EXPECT_THAT(refused.output, HasSubstr("--force"));
  EXPECT_TRUE(refused.of("uploadTrajectory").empty()) << "nothing was uploaded";
  EXPECT_TRUE(refused.of("takeoff").empty()) << "nothing took off";

  const BridgeRun forced =
      run_bridge(upload + " --force", files / "crazyflies.yaml", scratch_.path());
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_THAT(forced.output, HasSubstr("flying a plan that is not flyable (--force)"));
  const nlohmann::json plan = nlohmann::json::parse(cs::read_text(files / "upload_plan.json"));
  const nlohmann::json& segments = plan["agents"][0]["segments"];
  ASSERT_GE(segments.size(), 3u) << "double buffered";
  const auto starts = forced.of("startTrajectory");
  ASSERT_EQ(starts.size(), segments.size());
  const double t0 = starts[0]["t"].get<double>();
  for (std::size_t k = 0; k < segments.size(); ++k) {
    EXPECT_EQ(starts[k]["trajectory_id"], segments[k]["trajectory_id"]);
    EXPECT_EQ(starts[k]["relative"], false);
    // On the bridge's clock, each at its planned instant (the fake's clock ticks 0.1 s).
    const double planned =
        segments[k]["start_time"].get<double>() - segments[0]["start_time"].get<double>();
    EXPECT_NEAR(starts[k]["t"].get<double>() - t0, planned, 0.1 + 1e-9) << k;
    EXPECT_THAT(forced.output, HasSubstr(fmt::format("cf1: segment {} started", k)));
  }
  EXPECT_EQ(forced.of("uploadTrajectory").size(), segments.size());
  EXPECT_EQ(forced.of("land").size(), 1u);
}

TEST_F(Bridge, APlanWithoutAVerdictIsRefused) {
  const std::filesystem::path files = write_plan(scratch_.path(), cs::succeeded());
  nlohmann::json plan = nlohmann::json::parse(cs::read_text(files / "upload_plan.json"));
  plan.erase("verdict");
  std::ofstream(files / "old_plan.json") << plan.dump();
  const BridgeRun run =
      run_bridge("upload --agent-id 1 --plan '" + (files / "old_plan.json").string() + "' --sim",
                 files / "crazyflies.yaml", scratch_.path());
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.output, HasSubstr("the plan has no verdict"));
}

/// A free UDP port on loopback (the bridge binds it next).
std::uint16_t free_port() {
  boost::asio::io_context io;
  boost::asio::ip::udp::socket probe(
      io, boost::asio::ip::udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
  return probe.local_endpoint().port();
}

/// Runs the bridge in stream mode; once it says "ready", sends `setpoints` of Crazyflie 1 at
/// 100 Hz (wall clock), then its end datagram.
BridgeRun stream_to_bridge(const std::filesystem::path& scratch, const std::string& arguments,
                           const std::vector<crazyswarm::FullStateSetpoint>& setpoints) {
  const std::filesystem::path swarm = scratch / "crazyflies.yaml";
  std::ofstream(swarm) << "crazyflies:\n- id: 1  # agent cf1\n  channel: 80\n"
                          "  initialPosition: [0, 0, 0.0]\n  type: default\n";
  const std::uint16_t port = free_port();
  const std::filesystem::path log = scratch / "calls.json";
  BridgeRun run;
  std::FILE* pipe = popen(bridge_command("stream --agent-id 1 --setpoint-port " +
                                             std::to_string(port) + " " + arguments,
                                         swarm, log)
                              .c_str(),
                          "r");
  if (pipe == nullptr) return run;
  char buffer[1024];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) {
    run.output += buffer;
    if (std::string(buffer).rfind("ready", 0) == 0) break;
  }
  crazyswarm::UdpSender sender("127.0.0.1", port);
  std::uint32_t sequence = 0;
  for (const crazyswarm::FullStateSetpoint& setpoint : setpoints) {
    sender.send(crazyswarm::setpoint_packet(sequence++, 1, setpoint));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  crazyswarm::EndVerdict verdict;
  verdict.flags = 1 | 2 | 4;
  sender.send(crazyswarm::end_packet(sequence++, 1, verdict));
  finish(pipe, run, log);
  return run;
}

std::vector<crazyswarm::FullStateSetpoint> moving_along_x(const Vec3& from, int count) {
  std::vector<crazyswarm::FullStateSetpoint> setpoints;
  for (int k = 0; k < count; ++k) {
    crazyswarm::FullStateSetpoint setpoint;
    setpoint.time = k * 0.01;
    setpoint.position = from + Vec3(0.5 * setpoint.time, 0, 0);
    setpoint.velocity = k + 1 < count ? Vec3(0.5, 0, 0) : Vec3::Zero();
    setpoints.push_back(setpoint);
  }
  return setpoints;
}

TEST_F(Bridge, TheStreamFliesInTheSimulatorWithItsClockAdvancing) {
  const BridgeRun run = stream_to_bridge(scratch_.path(), "--start 0 0 1 --sim --dt 0.01",
                                         moving_along_x(Vec3(0, 0, 1), 60));
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("end of the stream: flyable"));
  const auto commands = run.of("cmdFullState");
  ASSERT_GE(commands.size(), 30u) << run.output;
  // The simulated clock runs with the stream: 60 setpoints at 100 Hz take about 0.6 s of it.
  const double span = commands.back()["t"].get<double>() - commands.front()["t"].get<double>();
  EXPECT_GT(span, 0.3) << "the simulator's clock stood still while setpoints went by";
  EXPECT_GT(commands.back()["pos"][0].get<double>(), 0.2) << "the Crazyflie moved along x";
  const auto stop = run.of("notifySetpointsStop");
  const auto land = run.of("land");
  ASSERT_EQ(stop.size(), 1u);
  ASSERT_EQ(land.size(), 1u);
  EXPECT_LE(stop[0]["t"].get<double>(), land[0]["t"].get<double>())
      << "notifySetpointsStop before the high-level land";
}

TEST_F(Bridge, AFirstSetpointFarFromStartIsRefused) {
  const BridgeRun run = stream_to_bridge(scratch_.path(), "--start 0 0 1 --sim --dt 0.01",
                                         moving_along_x(Vec3(-2.6, 0, 1.1), 20));
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_THAT(run.output, HasSubstr("first setpoint (-2.60, 0.00, 1.10) is 2.60 m from where it "
                                    "hovers (0.00, 0.00, 1.00)"));
  EXPECT_TRUE(run.of("cmdFullState").empty()) << "no setpoint was flown";
  EXPECT_EQ(run.of("land").size(), 1u);
}

}  // namespace
}  // namespace foresight
