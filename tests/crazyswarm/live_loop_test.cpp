// The live loop on loopback, as a flight runs it: a fake motion-capture sender (the bridge's part)
// sends an obstacle's positions over UDP; `foresight run`'s pipeline with the realtime clock reads
// them through udp_mocap, forecasts the obstacle with the POF (kf_cv), plans, and streams the
// committed trajectory's setpoints through the crazyswarm output to a receiver (the bridge's other
// part). Every receive has a timeout; nothing asserts wall-clock durations.
#include <gtest/gtest.h>

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "config/pipeline_spec.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

using boost::asio::ip::udp;
using Clock = std::chrono::steady_clock;

/// Records the forecasts the planner is given.
class ForecastRecorder final : public Output {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void on_forecasts(double, AgentIndex, const std::vector<Forecast>& forecasts) override {
    for (const Forecast& forecast : forecasts) seen.push_back(forecast);
  }
  std::vector<Forecast> seen;
};

/// A port that was free a moment ago (udp_mocap binds it next; loopback only).
std::uint16_t free_udp_port() {
  boost::asio::io_context io;
  udp::socket probe(io, udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
  return probe.local_endpoint().port();
}

/// Obstacle 7 flying along y at 0.5 m/s at x = 2, sent at about 100 Hz on the sender's own clock
/// (1000 s ahead of the run's), with a malformed datagram every 50 packets.
void send_mocap(std::uint16_t port, const std::atomic<bool>& stop) {
  boost::asio::io_context io;
  udp::socket socket(io);
  socket.open(udp::v4());
  const udp::endpoint target(boost::asio::ip::make_address("127.0.0.1"), port);
  const auto start = Clock::now();
  for (std::uint32_t sequence = 0; !stop; ++sequence) {
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    const double bridge_time = 1000.0 + t;
    const std::uint32_t id = 7;
    const double position[3] = {2.0, -0.5 + 0.5 * t, 1.0};
    std::vector<std::uint8_t> bytes{'F', 'M', 'C', '1'};
    auto append = [&bytes](const void* value, std::size_t size) {
      const auto* raw = static_cast<const std::uint8_t*>(value);
      bytes.insert(bytes.end(), raw, raw + size);  // little-endian hosts, like the bridge's '<'
    };
    append(&sequence, 4);
    append(&bridge_time, 8);
    append(&id, 4);
    for (double value : position) append(&value, 8);
    if (sequence % 50 == 49) bytes.resize(10);
    socket.send_to(boost::asio::buffer(bytes), target);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

struct ReceivedStream {
  std::vector<std::uint32_t> sequences;
  std::vector<double> times;
  bool ended = false;
};

/// Setpoint datagrams until the end datagram, or until none has come for 5 s.
ReceivedStream receive_setpoints(udp::socket& socket) {
  ReceivedStream stream;
  boost::asio::io_context& io =
      static_cast<boost::asio::io_context&>(socket.get_executor().context());
  std::vector<std::uint8_t> buffer(2048);
  while (!stream.ended) {
    bool got = false;
    std::size_t size = 0;
    udp::endpoint sender;
    socket.async_receive_from(boost::asio::buffer(buffer), sender,
                              [&](const boost::system::error_code& error, std::size_t n) {
                                got = !error;
                                size = n;
                              });
    io.restart();
    io.run_for(std::chrono::seconds(5));
    if (!got) {
      socket.cancel();
      io.restart();
      io.run_for(std::chrono::milliseconds(100));
      break;
    }
    std::uint32_t sequence = 0;
    std::memcpy(&sequence, buffer.data() + 4, 4);
    if (size == 40 && std::memcmp(buffer.data(), "FSPE", 4) == 0) {
      stream.ended = true;
    } else if (size == 124 && std::memcmp(buffer.data(), "FSP1", 4) == 0) {
      double t = 0.0;
      std::memcpy(&t, buffer.data() + 12, 8);
      stream.sequences.push_back(sequence);
      stream.times.push_back(t);
    }
  }
  return stream;
}

TEST(LiveLoop, MocapOverUdpReachesThePlannerAndTheStreamReachesTheBridge) {
  std::random_device device;
  const auto scratch =
      std::filesystem::temp_directory_path() / ("foresight-live-loop-" + std::to_string(device()));
  std::filesystem::create_directories(scratch);

  boost::asio::io_context io;
  udp::socket bridge(io, udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
  bridge.set_option(boost::asio::socket_base::receive_buffer_size(1 << 20));
  const std::uint16_t mocap_port = free_udp_port();
  const std::string text =
      "clock: {mode: realtime, step: 0.01, max_duration: 1.0}\n"
      "planning: {latency: measured, budget: 0.05}\n"
      "sensing: {plugin: udp_mocap, port: " +
      std::to_string(mocap_port) +
      ", agent_ids: [1]}\n"
      "predictors:\n  pof: {plugin: kf_cv, initialisation: single_point, initial_velocity_sigma: "
      "2.0}\n"
      "planners:\n  straight: {plugin: direct, v_max: 1.0, a_max: 2.0}\n"
      "outputs:\n  crazyswarm: {plugin: crazyswarm, mode: stream, bridge_host: 127.0.0.1, "
      "bridge_port: " +
      std::to_string(bridge.local_endpoint().port()) +
      "}\n"
      "agents:\n  - {name: cf1, start: [0, 0, 1], goal: [4, 0, 1], radius: 0.05, perception_range: "
      "5.0, "
      "grace_period: 0.5, predictor: pof, planner: straight}\n";
  const PipelineSpec spec = parse_pipeline(text, "live_loop.yaml", scratch.string());
  PluginRegistry registry;
  registry.scan(plugin_search_path({}));
  RunOptions options;
  options.seed = 1;
  options.output_directory = scratch.string();
  Pipeline pipeline = build_pipeline(spec, registry, options);
  auto recorder = std::make_shared<ForecastRecorder>();
  pipeline.outputs.push_back({"test observer", nullptr, recorder});

  std::atomic<bool> stop{false};
  std::thread mocap(send_mocap, mocap_port, std::cref(stop));
  ReceivedStream stream;
  std::thread receiver([&] { stream = receive_setpoints(bridge); });
  const RunMetrics metrics = run_pipeline(pipeline);
  stop = true;
  mocap.join();
  receiver.join();

  // mocap -> POF: the obstacle was tracked from the UDP positions.
  EXPECT_GE(metrics.tracking.tracks_created, 1u);
  EXPECT_GT(metrics.tracking.accepted, 20u);
  // POF -> planner: the planner was given forecasts of obstacle 7 where the sender put it.
  ASSERT_FALSE(recorder->seen.empty());
  const Forecast& last = recorder->seen.back();
  EXPECT_EQ(last.obstacle, 7);
  EXPECT_NEAR(last.means.front().x(), 2.0, 0.5);
  // planner -> streamed setpoints: every one, in order, at 100 Hz, then the end.
  std::ifstream csv(scratch / "crazyswarm/cf1/setpoints.csv");
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  ASSERT_GT(rows, 1u);
  EXPECT_EQ(stream.times.size(), rows - 1) << "every setpoint of setpoints.csv arrived";
  EXPECT_TRUE(stream.ended);
  for (std::size_t i = 0; i < stream.times.size(); ++i) {
    EXPECT_EQ(stream.sequences[i], i);
    EXPECT_NEAR(stream.times[i], 0.01 * static_cast<double>(i), 1e-9);
  }
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace foresight
