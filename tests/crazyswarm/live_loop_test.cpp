// The live loop on loopback, as a flight runs it: a fake motion-capture sender (the bridge's part)
// sends an obstacle's positions over UDP; `foresight run`'s pipeline with the realtime clock reads
// them through udp_mocap, forecasts the obstacle with the POF (kf_cv), plans, and streams the
// committed trajectory's setpoints through the crazyswarm output to a receiver (the bridge's other
// part). One agent checks the chain end to end; eight agents, each with its own replan period, on
// two planning threads, check that the loop keeps every agent's schedule on the wall clock. Every
// receive has a timeout; nothing asserts how fast the machine is: the schedule is checked within
// the tolerances a flight has, and without the time the machine kept the loop waiting for a core
// (EightAgentsKeepTheirReplanPeriodsAndTheStreamHasNoGap says why).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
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

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

/// A run time for a message, on the step grid's precision.
std::string time_text(double t) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << t;
  return text.str();
}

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

/// Seconds that the threads of this process, but `excluded`, have spent ready to run with no core
/// to run on (run_delay in /proc/self/task/<tid>/schedstat): time the machine's other work took
/// from them. Threads whose schedstat cannot be read count none.
double seconds_waiting_for_a_core(const std::vector<pid_t>& excluded) {
  double waiting = 0.0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    const pid_t id = static_cast<pid_t>(std::stol(task.path().filename().string()));
    if (std::find(excluded.begin(), excluded.end(), id) != excluded.end()) continue;
    std::ifstream schedstat(task.path() / "schedstat");
    double on_cpu_ns = 0.0;
    double waiting_ns = 0.0;
    if (schedstat >> on_cpu_ns >> waiting_ns) waiting += 1e-9 * waiting_ns;
  }
  return waiting;
}

/// The live loop's schedule as its thread lived it (the outputs are called on the loop's thread):
/// for each step, how late the loop was on the wall clock by its own doing, and the replan
/// instants and settled plans of each agent.
///
/// The loop's own time between two steps is the wall time between them less the time its
/// threads (the loop's and the planning threads, `machine_waits`) waited for a core meanwhile.
/// Its own lateness then goes as the realtime clock's: a step that takes longer than the step
/// makes the next one late by the excess, and a late loop catches up as the following steps take
/// less (it does not sleep while it is behind).
class ScheduleRecorder final : public Output {
 public:
  struct Step {
    double run_time = 0.0;
    double interval = 0.0;  ///< the loop's own time since the step before (the first: the origin)
    double lateness = 0.0;  ///< how much later than its run time the step ended, by the loop (s)
  };
  struct Instant {
    double run_time = 0.0;
    AgentIndex agent = -1;
  };
  struct Settled {
    AgentIndex agent = -1;
    double started = 0.0;
    double commit_time = 0.0;  ///< with measured latency: the start plus the plan's wall time
  };

  explicit ScheduleRecorder(std::function<double()> machine_waits)
      : machine_waits_(std::move(machine_waits)) {}
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  /// The run's origin on the wall clock: the realtime clock starts just before begin_run().
  void begin_run(const RunInfo&) override {
    steps.clear();
    last_ = Step{};
    last_wall_ = Clock::now();
    last_waits_ = machine_waits_();
  }
  void on_step(const StepRecord& record) override {
    const Clock::time_point now = Clock::now();
    const double waits = machine_waits_();
    Step step;
    step.run_time = record.time;
    step.interval = seconds_between(last_wall_, now) - (waits - last_waits_);
    step.lateness =
        std::max(0.0, last_.lateness + step.interval - (step.run_time - last_.run_time));
    steps.push_back(step);
    last_ = step;
    last_wall_ = now;
    last_waits_ = waits;
  }
  /// The loop hands the outputs an agent's forecasts as its replan starts.
  void on_forecasts(double time, AgentIndex agent, const std::vector<Forecast>&) override {
    replans.push_back({time, agent});
  }
  void on_plan(const PlanRecord& plan) override {
    settled.push_back({plan.agent, plan.time, plan.commit_time});
  }

  /// The step at run time `t`.
  const Step& step_at(double t) const {
    const auto found =
        std::lower_bound(steps.begin(), steps.end(), t - 1e-9,
                         [](const Step& step, double time) { return step.run_time < time; });
    if (found == steps.end()) throw std::out_of_range("no step at t = " + time_text(t));
    return *found;
  }

  std::vector<Step> steps;
  std::vector<Instant> replans;
  std::vector<Settled> settled;

 private:
  std::function<double()> machine_waits_;
  Step last_;  ///< the step before, or the origin
  Clock::time_point last_wall_;
  double last_waits_ = 0.0;
};

/// A port that was free a moment ago (udp_mocap binds it next; loopback only).
std::uint16_t free_udp_port() {
  boost::asio::io_context io;
  udp::socket probe(io, udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
  return probe.local_endpoint().port();
}

/// Obstacle `id` flying along y at 0.5 m/s at x = 2, z = 1, sent at about 100 Hz on the sender's
/// own clock (1000 s ahead of the run's), with a malformed datagram every 50 packets.
void send_mocap(std::uint16_t port, std::uint32_t id, const std::atomic<bool>& stop) {
  boost::asio::io_context io;
  udp::socket socket(io);
  socket.open(udp::v4());
  const udp::endpoint target(boost::asio::ip::make_address("127.0.0.1"), port);
  const auto start = Clock::now();
  for (std::uint32_t sequence = 0; !stop; ++sequence) {
    const double t = seconds_between(start, Clock::now());
    const double bridge_time = 1000.0 + t;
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

struct ReceivedSetpoint {
  std::uint32_t crazyflie = 0;
  double time = 0.0;  ///< the setpoint's run time
};

struct ReceivedStream {
  std::vector<std::uint32_t> sequences;  ///< of every datagram, in arrival order
  std::vector<ReceivedSetpoint> setpoints;
  std::vector<std::uint32_t> ended;  ///< the Crazyflies whose end datagram came

  /// The run times of one Crazyflie's setpoints, in arrival order.
  std::vector<double> times_of(std::uint32_t crazyflie) const {
    std::vector<double> times;
    for (const ReceivedSetpoint& setpoint : setpoints)
      if (setpoint.crazyflie == crazyflie) times.push_back(setpoint.time);
    return times;
  }
};

/// Setpoint datagrams until the end datagrams of `crazyflies` Crazyflies, or until none has come
/// for 5 s.
ReceivedStream receive_setpoints(udp::socket& socket, std::size_t crazyflies) {
  ReceivedStream stream;
  boost::asio::io_context& io =
      static_cast<boost::asio::io_context&>(socket.get_executor().context());
  std::vector<std::uint8_t> buffer(2048);
  while (stream.ended.size() < crazyflies) {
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
    std::uint32_t crazyflie = 0;
    std::memcpy(&sequence, buffer.data() + 4, 4);
    std::memcpy(&crazyflie, buffer.data() + 8, 4);
    if (size == 40 && std::memcmp(buffer.data(), "FSPE", 4) == 0) {
      stream.sequences.push_back(sequence);
      stream.ended.push_back(crazyflie);
    } else if (size == 124 && std::memcmp(buffer.data(), "FSP1", 4) == 0) {
      double t = 0.0;
      std::memcpy(&t, buffer.data() + 12, 8);
      stream.sequences.push_back(sequence);
      stream.setpoints.push_back({crazyflie, t});
    }
  }
  return stream;
}

/// The bridge's socket: loopback, any free port, room for a few seconds of eight streams.
udp::socket bridge_socket(boost::asio::io_context& io) {
  udp::socket bridge(io, udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
  bridge.set_option(boost::asio::socket_base::receive_buffer_size(1 << 22));
  return bridge;
}

/// Rows of a CSV file, its header included.
std::size_t csv_rows(const std::filesystem::path& path) {
  std::ifstream csv(path);
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  return rows;
}

std::filesystem::path fresh_scratch(const std::string& name) {
  std::random_device device;
  const auto scratch =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(device()));
  std::filesystem::create_directories(scratch);
  return scratch;
}

/// The pipeline of `text` (named `name` in messages), seed 1, its plugins from the build's plugin
/// folder loaded into `registry` (which must outlive it), its outputs written to `scratch`.
Pipeline live_pipeline(const std::string& text, const std::string& name, const std::string& scratch,
                       PluginRegistry& registry) {
  const PipelineSpec spec = parse_pipeline(text, name, scratch);
  registry.scan(plugin_search_path({}));
  RunOptions options;
  options.seed = 1;
  options.output_directory = scratch;
  return build_pipeline(spec, registry, options);
}

TEST(LiveLoop, MocapOverUdpReachesThePlannerAndTheStreamReachesTheBridge) {
  const auto scratch = fresh_scratch("foresight-live-loop");
  boost::asio::io_context io;
  udp::socket bridge = bridge_socket(io);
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
  PluginRegistry registry;
  Pipeline pipeline = live_pipeline(text, "live_loop.yaml", scratch.string(), registry);
  auto recorder = std::make_shared<ForecastRecorder>();
  pipeline.outputs.push_back({"test observer", nullptr, recorder});

  std::atomic<bool> stop{false};
  std::thread mocap(send_mocap, mocap_port, 7, std::cref(stop));
  ReceivedStream stream;
  std::thread receiver([&] { stream = receive_setpoints(bridge, 1); });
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
  const std::size_t rows = csv_rows(scratch / "crazyswarm/cf1/setpoints.csv");
  ASSERT_GT(rows, 1u);
  EXPECT_EQ(stream.setpoints.size(), rows - 1) << "every setpoint of setpoints.csv arrived";
  EXPECT_EQ(stream.ended.size(), 1u);
  for (std::size_t i = 0; i < stream.setpoints.size(); ++i) {
    EXPECT_EQ(stream.sequences[i], i);
    EXPECT_NEAR(stream.setpoints[i].time, 0.01 * static_cast<double>(i), 1e-9);
  }
  std::filesystem::remove_all(scratch);
}

#if defined(__SANITIZE_ADDRESS__)
// Under ASan at -O1 a mader replan of this scene takes 5-11 ms of CPU (median; 0.5 ms in the
// normal build): its 42 replans a second cost a quarter of a core, more than a loaded 2-core
// machine leaves a test beside another (with a second copy of the test at a load of 6-7 the loop
// fell 0.17-0.72 s behind the wall clock), so the schedule would measure the machine. The
// sanitizer pass flies `direct` (a quintic to the goal, the one-agent test's planner, 0.1-0.2 ms
// a replan there): the same loop, sensing, tracking, threads and stream.
constexpr const char* kEightAgentsPlanner = "{plugin: direct, v_max: 1.0, a_max: 2.0}";
#else
// MADER as the live flight flies it, but with `time_budget: work` (its effort bounded by its
// iteration limits, not by wall-clock budgets that let a replan take up to 0.35 s by design):
// every agent plans around the obstacle's forecast and the seven others' trajectories.
constexpr const char* kEightAgentsPlanner =
    "{plugin: mader, v_max: [1, 1, 1], a_max: [2, 2, 2], j_max: [5, 5, 5], planning_radius: 3.0, "
    "factor_alloc: 1.5, time_budget: work}";
#endif

// Eight Crazyflies in one pipeline on the realtime clock with measured latency (as a flight), on
// two planning threads (the CI machine's cores), each agent with its own replan period, all eight
// streamed at 100 Hz. Checked per agent, and why each bound:
//   - its replans kept the loop's rule in run time: the first at t = 0, each next one period
//     later, or, when the plan in flight was settled later than that (its commit time, the start
//     plus the plan's measured wall time), then; up to the run's end;
//   - the step of each of its replans ended less than one replan period late on the wall clock: a
//     replan a whole period late has missed the next, which was due by then. The loop waits for a
//     plan at the end of the step that started it (measured latency), so a plan that takes a
//     period fails this, and so does a loop that cannot keep up with eight agents: it falls
//     further behind at every step;
//   - every setpoint of its setpoints.csv reached the receiver, on the grid k / 100 Hz, in order,
//     then its end datagram (the one-agent test's rule), and no datagram of the whole stream was
//     lost (the sequence counts them across Crazyflies, as the bridge counts lost ones);
//   - its setpoints were sent less than 0.2 s apart: bridge.py's --hold-after, after which the
//     bridge brakes the Crazyflie, so a shorter gap is one a flight does not notice. The stream
//     rate is the step rate, so each step sends one setpoint of every Crazyflie (on loopback the
//     datagram is in the receiver's socket when the send returns): the gap is the step's.
// Lateness and gaps are the loop's own: the time its threads (the loop's, and the planning threads,
// which run only while the loop waits for their plans) were ready with no free core is the
// machine's load, and is taken off (ScheduleRecorder). On the shared 2-core machine at a load of
// 7, two copies of the ASan test at once lost up to 0.21 s to it in one step (3 of 10 runs
// failed without this) and 0.5-1 s over the 3 s run. With four busy loops beside two copies (a
// load of 8-11) the loop's own lateness stayed under 45 ms in all but one of about 60 runs of
// either build (94 ms once, normal build), against 0.1 s; unloaded it is 1-4 ms.
// The goals are out of reach within the run, so every agent replans until its end.
TEST(LiveLoop, EightAgentsKeepTheirReplanPeriodsAndTheStreamHasNoGap) {
  constexpr double kStep = 0.01;
  constexpr double kDuration = 3.0;
  constexpr double kStreamRate = 100.0;     // = 1 / kStep: a setpoint per Crazyflie per step
  constexpr double kBridgeHoldAfter = 0.2;  // bridge.py --hold-after's default
  constexpr std::uint32_t kFirstCrazyflie = 1;
  constexpr std::uint32_t kObstacle = 20;  // a mocap id that is none of the agents'
  // Each a whole number of steps, so that the replan instants fall on the step grid exactly.
  const std::vector<double> periods = {0.10, 0.12, 0.15, 0.20, 0.25, 0.30, 0.40, 0.50};
  const std::size_t agents = periods.size();

  const auto scratch = fresh_scratch("foresight-live-loop-8");
  boost::asio::io_context io;
  udp::socket bridge = bridge_socket(io);
  const std::uint16_t mocap_port = free_udp_port();
  std::ostringstream text;
  text << "clock: {mode: realtime, step: " << kStep << ", max_duration: " << kDuration << "}\n"
       << "planning: {latency: measured, budget: 0.05}\n"
       << "sensing: {plugin: udp_mocap, port: " << mocap_port
       << ", agent_ids: [1, 2, 3, 4, 5, 6, 7, 8]}\n"
       << "predictors:\n  pof: {plugin: kf_cv, initialisation: single_point, "
       << "initial_velocity_sigma: 2.0}\n"
       << "planners:\n  planner: " << kEightAgentsPlanner << "\n"
       << "outputs:\n  crazyswarm: {plugin: crazyswarm, mode: stream, stream_rate: " << kStreamRate
       << ", first_crazyflie_id: " << kFirstCrazyflie
       << ", bridge_host: 127.0.0.1, bridge_port: " << bridge.local_endpoint().port() << "}\n"
       << "agents:\n";
  // Side by side, 0.5 m apart, 2 m up (the obstacle flies at 1 m), towards goals 20 m away.
  for (std::size_t i = 0; i < agents; ++i) {
    const double y = 0.5 * static_cast<double>(i) - 1.75;
    text << "  - {name: cf" << i + 1 << ", start: [0, " << y << ", 2], goal: [20, " << y
         << ", 2], radius: 0.05, perception_range: 5.0, grace_period: 0.5, replan_period: "
         << periods[i] << ", predictor: pof, planner: planner}\n";
  }
  PluginRegistry registry;
  Pipeline pipeline = live_pipeline(text.str(), "live_loop_8.yaml", scratch.string(), registry);

  // The test's own threads (the mocap sender and the receiver) are no part of the loop.
  std::vector<pid_t> helpers(2, 0);
  std::atomic<int> helpers_started{0};
  const auto helper = [&](std::size_t slot, auto&& work) {
    helpers[slot] = ::gettid();
    ++helpers_started;
    work();
  };
  std::atomic<bool> stop{false};
  std::thread mocap(helper, 0, [&] { send_mocap(mocap_port, kObstacle, stop); });
  ReceivedStream stream;
  std::thread receiver(helper, 1, [&] { stream = receive_setpoints(bridge, agents); });
  while (helpers_started < 2) std::this_thread::yield();
  auto recorder = std::make_shared<ScheduleRecorder>(
      [&helpers] { return seconds_waiting_for_a_core(helpers); });
  pipeline.outputs.push_back({"test observer", nullptr, recorder});
  RunControls controls;
  controls.threads = 2;
  const RunMetrics metrics = run_pipeline(pipeline, controls);
  stop = true;
  mocap.join();
  receiver.join();
  ASSERT_GT(recorder->steps.size(), 1u);
  const double end = recorder->steps.back().run_time;
  EXPECT_NEAR(end, kDuration, 1e-9) << "the run goes on to max_duration";
  EXPECT_GT(metrics.tracking.accepted, 20u) << "the agents tracked the obstacle";
  for (std::size_t i = 0; i < agents; ++i) {
    const std::string name = "cf" + std::to_string(i + 1);
    const auto agent = static_cast<AgentIndex>(i);
    const double period = periods[i];
    std::vector<double> replans;
    for (const auto& instant : recorder->replans)
      if (instant.agent == agent) replans.push_back(instant.run_time);
    ASSERT_FALSE(replans.empty()) << name;
    EXPECT_NEAR(replans.front(), 0.0, 1e-9) << name;
    EXPECT_GT(replans.back(), end - period - 1e-9) << name << " replanned to the end";
    // The loop's rule: the next replan a period later, or once the plan in flight is settled (its
    // commit time), on the step grid. Every replan's plan was settled, but one still in flight at
    // the end.
    for (std::size_t k = 0; k + 1 < replans.size(); ++k) {
      const auto plan = std::find_if(
          recorder->settled.begin(), recorder->settled.end(), [&](const auto& settled) {
            return settled.agent == agent && std::abs(settled.started - replans[k]) < 1e-9;
          });
      if (plan == recorder->settled.end()) {
        ADD_FAILURE() << name << "'s plan of t = " << time_text(replans[k]) << " s never settled";
        break;
      }
      const double due =
          std::max(std::ceil((replans[k] + period) / kStep - 1e-6) * kStep, plan->commit_time);
      if (std::abs(replans[k + 1] - due) > 1e-6) {
        ADD_FAILURE() << name << "'s replan after t = " << time_text(replans[k]) << " s came at "
                      << time_text(replans[k + 1]) << " s, not at " << time_text(due) << " s";
        break;
      }
    }
    const auto latest = std::max_element(replans.begin(), replans.end(), [&](double a, double b) {
      return recorder->step_at(a).lateness < recorder->step_at(b).lateness;
    });
    EXPECT_LT(recorder->step_at(*latest).lateness, period)
        << name << "'s replan at t = " << time_text(*latest)
        << " s was a whole period late on the wall clock";
    // Plans were committed: the stream carries planned flights, not the start's hold.
    EXPECT_GT(metrics.agents[i].commits, 0) << name;

    const std::uint32_t crazyflie = kFirstCrazyflie + static_cast<std::uint32_t>(i);
    const std::vector<double> times = stream.times_of(crazyflie);
    const std::size_t rows = csv_rows(scratch / "crazyswarm" / name / "setpoints.csv");
    ASSERT_GT(rows, 1u) << name;
    EXPECT_EQ(times.size(), rows - 1) << "every setpoint of " << name << " arrived";
    for (std::size_t k = 0; k < times.size(); ++k)
      EXPECT_NEAR(times[k], static_cast<double>(k) / kStreamRate, 1e-9) << name;
    EXPECT_EQ(std::count(stream.ended.begin(), stream.ended.end(), crazyflie), 1) << name;
  }
  // Each step sent one setpoint of every Crazyflie: the widest gap between two steps is every
  // Crazyflie's (the first step's interval, from the origin, is before any setpoint).
  const auto widest =
      std::max_element(recorder->steps.begin() + 1, recorder->steps.end(),
                       [](const auto& a, const auto& b) { return a.interval < b.interval; });
  EXPECT_LT(widest->interval, kBridgeHoldAfter)
      << "the setpoints of t = " << time_text(widest->run_time - kStep) << " and "
      << time_text(widest->run_time) << " s were sent far enough apart for the bridge to brake";
  for (std::size_t k = 0; k < stream.sequences.size(); ++k)
    ASSERT_EQ(stream.sequences[k], k) << "datagram " << k << " of the stream was lost";
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace foresight
