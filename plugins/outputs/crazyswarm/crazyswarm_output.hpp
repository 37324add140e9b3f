// CrazyswarmOutput (plugin `crazyswarm`): what each agent flew, in the forms Crazyswarm flies.
//
// The adapter splices each committed plan into the agent's flown trajectory exactly as the host's
// run loop does (Trajectory::spliced at the plan's start, from a hold at the agent's start at
// t = 0), so what it exports is what the agent flew. In `directory` (relative to the run's output
// directory) it writes:
//   upload (mode upload or both), in end_run:
//     <agent>/segment_<k>.csv   uav_trajectory CSVs (uav_trajectory_csv.hpp), one per segment
//     upload_plan.json          per agent: each segment's file, trajectory id, piece offset (in
//                               pieces), pieces, bytes, start time and duration, relative: false
//                               (upload_plan.hpp)
//   stream (mode stream or both):
//     <agent>/setpoints.csv     full-state setpoints at stream_rate on the grid k / stream_rate,
//                               each sent as it becomes final (the step that reaches its time) to
//                               the bridge over UDP when bridge_host is set (setpoint_packet.hpp),
//                               then an end datagram per agent in end_run
//   crazyflies.yaml, crazyflies_crazyswarm2.yaml   the swarm files (swarm_files.hpp)
// With arena_min/arena_max set, a flight whose sphere leaves that box is refused. Every refusal
// (outside the arena, a setpoint outside the int16 packing range, an upload that does not fit the
// firmware limits) throws std::runtime_error naming the agent and the cause: a flight that cannot
// be flown safely must not produce files that look flyable.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "firmware_limits.hpp"
#include "foresight/output.hpp"
#include "foresight/param_binding.hpp"
#include "full_state_setpoint.hpp"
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
  SwarmRadio radio;               ///< first_crazyflie_id, radio_channel
  std::optional<Vec3> arena_min;  ///< m; none: no arena (with arena_max)
  std::optional<Vec3> arena_max;
};

ParamBinding<CrazyswarmOptions> crazyswarm_parameters();

class CrazyswarmOutput final : public Output {
 public:
  ParamSchema parameters() const override;
  /// Throws ConfigurationError for an arena given by one corner only or with min >= max on an
  /// axis, or a directory that cannot be created.
  void configure(const Params& params, const PluginContext& context) override;
  void activate() override;
  void deactivate() override;

  void begin_run(const RunInfo& info) override;
  void on_step(const StepRecord& step) override;
  void on_plan(const PlanRecord& plan) override;
  void end_run(const RunMetrics& metrics) override;

  std::string directory() const { return directory_; }
  /// The agent's trajectory as committed so far (its flown trajectory).
  const Trajectory& flown(AgentIndex agent) const {
    return agents_.at(static_cast<std::size_t>(agent)).flown;
  }

 private:
  struct AgentFlight {
    AgentDescription description;
    std::uint32_t crazyflie_id = 0;
    Trajectory flown;
    std::int64_t next_sample = 0;  ///< the first stream sample not yet emitted
    std::string setpoints_csv;
  };

  AgentFlight& agent(AgentIndex index);
  void stream_until(AgentFlight& flight, double now);
  void check_inside_arena(const AgentFlight& flight, const Vec3& position, double time) const;
  void check_flight_inside_arena(const AgentFlight& flight) const;
  nlohmann::json write_upload(
      const AgentFlight& flight) const;  ///< the agent's upload_plan.json entry
  void write_file(const std::string& relative, const std::string& text) const;

  CrazyswarmOptions options_;
  bool upload_ = true;     ///< mode upload or both
  bool stream_ = true;     ///< mode stream or both
  std::string directory_;  ///< options_.directory in the run's output directory
  std::optional<Arena> arena_;

  std::unique_ptr<UdpSender> sender_;
  std::uint32_t sequence_ = 0;
  std::vector<AgentFlight> agents_;
};

}  // namespace foresight::crazyswarm
