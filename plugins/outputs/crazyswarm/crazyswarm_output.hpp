// CrazyswarmOutput (plugin `crazyswarm`): what each agent flew, and what the obstacle drones must
// fly, in the forms Crazyswarm flies.
//
// The adapter splices each committed plan into the agent's flown trajectory exactly as the host's
// run loop does (Trajectory::spliced at the plan's start, from a hold at the agent's start at
// t = 0), so what it exports is what the agent flew. In simulation each of the world's obstacles
// is also an obstacle drone (Crazyflie first_obstacle_id + j) whose flight keeps it on the
// obstacle's true path inside the arena (obstacle_flight.hpp). In `directory` (relative to the
// run's output directory) it writes:
//   upload (mode upload or both), in end_run:
//     <agent>/segment_<k>.csv, obstacle_<id>/segment_<k>.csv   uav_trajectory CSVs
//                               (uav_trajectory_csv.hpp), one per upload segment, and beside each
//                               segment_<k>.raw, the same pieces as the firmware stores them
//                               (132 bytes each, raw_piece_packer.hpp)
//     upload_plan.json          the run's verdict (flight_verdict.hpp), the handover tolerance,
//                               and per Crazyflie its id, start position and per segment the
//                               file, trajectory id, piece offset (in pieces), pieces, bytes,
//                               start time, duration and continuation, relative: false
//                               (upload_plan.hpp)
//   stream (mode stream or both):
//     <agent>/setpoints.csv, obstacle_<id>/setpoints.csv   full-state setpoints at stream_rate on
//                               the grid k / stream_rate, each sent as it becomes final (the step
//                               that reaches its time) to the bridge over UDP when bridge_host is
//                               set (setpoint_packet.hpp), then an end datagram per Crazyflie,
//                               with the verdict, in end_run
//   crazyflies.yaml, crazyflies_crazyswarm2.yaml   the swarm files (swarm_files.hpp)
// The files are written into a fresh staging folder and moved in place at the end of a run whose
// files were all written (staged_directory.hpp): a refused or failed run leaves no folder at all.
// With arena_min/arena_max set, a flight whose sphere leaves that box is refused. Every refusal
// (outside the arena, a setpoint outside the int16 packing range, an upload that does not fit the
// firmware limits) throws std::runtime_error naming the agent and the cause: a flight that cannot
// be flown safely must not produce files that look flyable. What the verdict finds (a failed run,
// a flight short of its goal, limits broken, an obstacle drone that cannot be flown or that the
// agent's flight touches) is written, not refused: bridge.py refuses such a plan unless forced.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "firmware_limits.hpp"
#include "flight_verdict.hpp"
#include "foresight/output.hpp"
#include "foresight/param_binding.hpp"
#include "full_state_setpoint.hpp"
#include "obstacle_flight.hpp"
#include "staged_directory.hpp"
#include "swarm_files.hpp"
#include "udp_sender.hpp"

namespace foresight::crazyswarm {

/// The box the agents' spheres must stay inside.
struct Arena {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

enum class ExportMode { upload, stream, both };

/// The parameters, as crazyswarm_parameters() declares them; the initialisers are their defaults.
struct CrazyswarmOptions {
  ExportMode mode = ExportMode::both;
  std::string directory = "crazyswarm";  ///< relative to the run's output directory
  double stream_rate = 100.0;            ///< Hz
  std::string bridge_host;               ///< empty: no UDP
  std::uint16_t bridge_port = 50100;
  FirmwareLimits limits;          ///< memory_bytes, max_pieces, trajectory_ids
  double max_start_offset = 0.1;  ///< s a startTrajectory may come late or early
  SwarmRadio radio;               ///< first_crazyflie_id, radio_channel
  std::optional<Vec3> arena_min;  ///< m; none: no arena (with arena_max)
  std::optional<Vec3> arena_max;
  std::optional<Vec3> v_max;  ///< m/s; none: the verdict checks no limits (with a_max, j_max)
  std::optional<Vec3> a_max;
  std::optional<Vec3> j_max;
  bool obstacle_drones = true;
  std::int64_t first_obstacle_id = -1;  ///< -1: the ids right after the agents'
  double obstacle_radius = 0.05;        ///< m
  double obstacle_a_max = 4.0;          ///< m/s^2
  double obstacle_j_max = 20.0;         ///< m/s^3
};

ParamBinding<CrazyswarmOptions> crazyswarm_parameters();

class CrazyswarmOutput final : public Output {
 public:
  ParamSchema parameters() const override;
  /// Throws ConfigurationError for an arena given by one corner only or with min >= max on an
  /// axis, limits given in part, a directory that is not a plain relative path inside the run's
  /// output directory, or one whose parent cannot be created.
  void configure(const Params& params, const PluginContext& context) override;
  void activate() override;
  /// Also removes the staging folder of a run that did not end (its files are not a flight).
  void deactivate() override;

  void begin_run(const RunInfo& info) override;
  void on_step(const StepRecord& step) override;
  void on_plan(const PlanRecord& plan) override;
  void end_run(const RunMetrics& metrics) override;

  std::string directory() const { return files_.target().string(); }
  /// The agent's trajectory as committed so far (its flown trajectory).
  const Trajectory& flown(AgentIndex agent) const {
    return agents_.at(static_cast<std::size_t>(agent)).flown;
  }

 private:
  /// A Crazyflie's stream: the next sample to emit and the CSV so far.
  struct Stream {
    std::int64_t next_sample = 0;
    std::string csv;
  };
  struct AgentFlight {
    AgentDescription description;
    std::uint32_t crazyflie_id = 0;
    Trajectory flown;
    Stream stream;
  };
  struct ObstacleDrone {
    ObstacleTruth truth;  ///< at t = 0: the world's id and the box half-size
    std::uint32_t crazyflie_id = 0;
    std::unique_ptr<ObstacleFlight> flight;
    Stream stream;
    std::string folder() const { return "obstacle_" + std::to_string(truth.id); }
  };

  AgentFlight& agent(AgentIndex index);
  void stream_agent_until(AgentFlight& flight, double now);
  void stream_drone_until(ObstacleDrone& drone, double now);
  /// Emits the samples k / stream_rate <= now of `trajectory`, checked by `check` (which throws
  /// to refuse one).
  template <typename Check>
  void stream_until(Stream& stream, std::uint32_t crazyflie_id, const std::string& name,
                    const Trajectory& trajectory, double now, Check check);
  void check_inside_arena(const AgentFlight& flight, const Vec3& position, double time) const;
  void check_flight_inside_arena(const AgentFlight& flight) const;
  /// The run's verdict with the agents' flight checks and `reasons` found while writing.
  FlightVerdict verdict_of(const RunMetrics& metrics, std::vector<std::string> reasons) const;
  /// The upload segments of `trajectory` (written as <folder>/segment_<k>.csv and .raw), or the
  /// reason it cannot be uploaded.
  nlohmann::json write_segments(const std::string& folder, const Trajectory& trajectory,
                                std::string* error) const;
  nlohmann::json agent_upload(const AgentFlight& flight) const;
  nlohmann::json drone_upload(const ObstacleDrone& drone, std::vector<std::string>* reasons) const;
  void write_swarm_files() const;
  void send_end_datagrams(const FlightVerdict& verdict);

  CrazyswarmOptions options_;
  bool upload_ = true;  ///< mode upload or both
  bool stream_ = true;  ///< mode stream or both
  std::optional<Arena> arena_;
  std::optional<KinematicLimits> agent_limits_;
  const GroundTruth* world_ = nullptr;  ///< set when obstacle drones fly
  ObstacleFlightOptions drone_options_;

  StagedDirectory files_;
  std::unique_ptr<UdpSender> sender_;
  std::uint32_t sequence_ = 0;
  double last_step_ = 0.0;
  std::vector<AgentFlight> agents_;
  std::vector<ObstacleDrone> drones_;
};

}  // namespace foresight::crazyswarm
