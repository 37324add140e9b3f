#include "crazyswarm_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "foresight/errors.hpp"
#include "raw_piece_packer.hpp"
#include "setpoint_packet.hpp"
#include "uav_trajectory_csv.hpp"
#include "upload_pieces.hpp"
#include "upload_plan.hpp"

namespace foresight::crazyswarm {
namespace {

constexpr double kArenaCheckStep = 0.01;   // s between the flown trajectory's arena checks
constexpr double kLargestFitError = 1e-3;  // m an obstacle drone's path may differ from the truth

Vec3 point_of(const std::vector<double>& values) { return {values[0], values[1], values[2]}; }

nlohmann::json json_of(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

/// Whether `relative` names a folder strictly inside the folder it is relative to.
bool is_plain_subfolder(const std::filesystem::path& relative) {
  if (relative.empty() || relative.is_absolute()) return false;
  const std::filesystem::path normal = relative.lexically_normal();
  if (normal.empty() || normal == ".") return false;
  for (const auto& part : normal)
    if (part == "..") return false;
  return true;
}

/// The per-axis limit `key` (3 values, each > 0).
Vec3 positive_limit(const Params& params, const char* key) {
  const Vec3 limit = point_of(params.real_list(key));
  for (int axis = 0; axis < 3; ++axis)
    if (!(limit(axis) > 0.0))
      throw ConfigurationError(fmt::format("crazyswarm: {} on axis {} is {}; it must be > 0", key,
                                           "xyz"[axis], limit(axis)));
  return limit;
}

std::optional<KinematicLimits> limits_of(const Params& params) {
  const auto& v = params.real_list("v_max");
  const auto& a = params.real_list("a_max");
  const auto& j = params.real_list("j_max");
  if (v.empty() && a.empty() && j.empty()) return std::nullopt;
  if (v.empty() || a.empty() || j.empty())
    throw ConfigurationError(
        "crazyswarm: v_max, a_max and j_max must be given together (3 values each) or not at all");
  KinematicLimits limits;
  limits.max_axis_velocity = positive_limit(params, "v_max");
  limits.max_axis_acceleration = positive_limit(params, "a_max");
  limits.max_axis_jerk = positive_limit(params, "j_max");
  return limits;
}

}  // namespace

ParamSchema CrazyswarmOutput::parameters() const {
  return {
      ParamSpec::text(
          "mode", "both",
          "upload: uav_trajectory CSVs and an upload plan; stream: full-state setpoints; both")
          .one_of({"upload", "stream", "both"}),
      ParamSpec::text("directory", "crazyswarm",
                      "the output's own folder, inside the run's output directory (replaced at "
                      "every run)"),
      ParamSpec::real("stream_rate", 100.0, "full-state setpoints per second")
          .at_least(10.0)
          .at_most(1000.0)
          .in("Hz"),
      ParamSpec::text("bridge_host", "",
                      "where the bridge listens for setpoints over UDP (empty: do not send)"),
      ParamSpec::integer("bridge_port", 50100, "the bridge's UDP port").at_least(1).at_most(65535),
      ParamSpec::integer("memory_bytes", 4096, "the firmware's trajectory memory")
          .at_least(1)
          .in("bytes"),
      ParamSpec::integer("max_pieces", 31, "raw pieces the trajectory memory holds").at_least(1),
      ParamSpec::integer(
          "trajectory_ids", 31,
          "trajectory ids the firmware defines (31 from firmware 2024.10, 10 before)")
          .at_least(1)
          .at_most(255),
      ParamSpec::real("max_start_offset", 0.1,
                      "an uploaded flight flies on smoothly when each startTrajectory comes up to "
                      "this late or early (each segment stores twice this past its handover)")
          .at_least(0.0)
          .at_most(1.0)
          .in("s"),
      ParamSpec::integer("first_crazyflie_id", 1,
                         "the radio id of the first agent's Crazyflie; agent i gets this + i")
          .at_least(0)
          .at_most(255),
      ParamSpec::integer("radio_channel", 80, "the Crazyradio channel of every Crazyflie")
          .at_least(0)
          .at_most(125),
      ParamSpec::real_list("arena_min", {}, "the arena's lower corner (empty: no arena)")
          .sizes({0, 3})
          .in("m"),
      ParamSpec::real_list("arena_max", {}, "the arena's upper corner (empty: no arena)")
          .sizes({0, 3})
          .in("m"),
      ParamSpec::real_list("v_max", {},
                           "the agents' velocity limits the verdict checks their flights "
                           "against (empty: not checked; give v_max, a_max, j_max together)")
          .sizes({0, 3})
          .in("m/s"),
      ParamSpec::real_list("a_max", {}, "the agents' acceleration limits, as v_max")
          .sizes({0, 3})
          .in("m/s^2"),
      ParamSpec::real_list("j_max", {}, "the agents' jerk limits, as v_max")
          .sizes({0, 3})
          .in("m/s^3"),
      ParamSpec::boolean("obstacle_drones", true,
                         "in simulation, fly each of the world's obstacles as a Crazyflie"),
      ParamSpec::integer("first_obstacle_id", -1,
                         "the radio id of the first obstacle drone; obstacle j gets this + j "
                         "(-1: the ids right after the agents')")
          .at_least(-1)
          .at_most(255),
      ParamSpec::real("obstacle_radius", 0.05,
                      "the obstacle drones' radius, kept from the arena's walls")
          .at_least(0.0)
          .in("m"),
      ParamSpec::real("obstacle_a_max", 4.0,
                      "the obstacle drones' acceleration limit (per axis) for their ramp and stop, "
                      "raised to the obstacle's own acceleration where its motion exceeds it")
          .greater_than(0.0)
          .in("m/s^2"),
      ParamSpec::real("obstacle_j_max", 20.0,
                      "the obstacle drones' jerk limit for their ramp and stop")
          .greater_than(0.0)
          .in("m/s^3"),
  };
}

void CrazyswarmOutput::configure(const Params& params, const PluginContext& context) {
  const std::string& mode = params.text("mode");
  upload_ = mode != "stream";
  stream_ = mode != "upload";
  const std::filesystem::path relative = params.text("directory");
  if (!is_plain_subfolder(relative))
    throw ConfigurationError(
        "crazyswarm: directory must be a folder inside the run's output directory (a relative "
        "path without '..', not '.'), got \"" +
        relative.string() + "\": the output replaces everything in it at every run");
  const std::filesystem::path base =
      context.output_directory.empty() ? "." : context.output_directory;
  files_ = StagedDirectory((base / relative).lexically_normal());
  stream_rate_ = params.real("stream_rate");
  bridge_host_ = params.text("bridge_host");
  bridge_port_ = static_cast<std::uint16_t>(params.integer("bridge_port"));
  limits_ = {params.integer("memory_bytes"), params.integer("max_pieces"),
             params.integer("trajectory_ids")};
  max_start_offset_ = params.real("max_start_offset");
  radio_ = {params.integer("first_crazyflie_id"), params.integer("radio_channel")};
  agent_limits_ = limits_of(params);

  const auto& low = params.real_list("arena_min");
  const auto& high = params.real_list("arena_max");
  arena_.reset();
  if (low.size() != high.size())
    throw ConfigurationError(
        "crazyswarm: arena_min and arena_max must be given together (3 values each)");
  if (!low.empty()) {
    arena_ = Arena{point_of(low), point_of(high)};
    for (int axis = 0; axis < 3; ++axis)
      if (!(arena_->min(axis) < arena_->max(axis)))
        throw ConfigurationError(
            fmt::format("crazyswarm: arena_min must be below arena_max on every axis (axis {}: "
                        "{} >= {})",
                        "xyz"[axis], arena_ -> min(axis), arena_ -> max(axis)));
  }
  if (!bridge_host_.empty() && !stream_)
    throw ConfigurationError(
        "crazyswarm: bridge_host sends the setpoint stream, which mode upload does not make; "
        "use mode stream or both, or leave bridge_host empty");

  world_ = params.boolean("obstacle_drones") ? context.world : nullptr;
  first_obstacle_id_ = params.integer("first_obstacle_id");
  drone_options_ = ObstacleFlightOptions{};
  if (arena_)
    drone_options_.arena =
        AxisAlignedBox{(arena_->min + arena_->max) / 2.0, (arena_->max - arena_->min) / 2.0};
  drone_options_.radius = params.real("obstacle_radius");
  drone_options_.ramp_limits.max_axis_acceleration = Vec3::Constant(params.real("obstacle_a_max"));
  drone_options_.ramp_limits.max_axis_jerk = Vec3::Constant(params.real("obstacle_j_max"));

  std::error_code error;
  const std::filesystem::path parent = files_.target().parent_path();
  std::filesystem::create_directories(parent, error);
  if (error || !std::filesystem::is_directory(parent))
    throw ConfigurationError("crazyswarm: cannot create the directory " + parent.string() +
                             (error ? ": " + error.message() : ": a file of that name exists"));
}

void CrazyswarmOutput::activate() {
  if (!bridge_host_.empty()) sender_ = std::make_unique<UdpSender>(bridge_host_, bridge_port_);
}

void CrazyswarmOutput::deactivate() {
  sender_.reset();
  files_.discard();
}

void CrazyswarmOutput::begin_run(const RunInfo& info) {
  files_.begin();
  agents_.clear();
  drones_.clear();
  sequence_ = 0;
  last_step_ = 0.0;
  for (std::size_t i = 0; i < info.agents.size(); ++i) {
    AgentFlight flight;
    flight.description = info.agents[i];
    flight.crazyflie_id =
        static_cast<std::uint32_t>(radio_.first_id + static_cast<std::int64_t>(i));
    // The run loop's flown trajectory starts the same way (framework/runtime/run_loop.cpp).
    flight.flown = Trajectory::hold(0.0, info.agents[i].start);
    flight.stream.csv = setpoint_csv_header() + "\n";
    agents_.push_back(std::move(flight));
  }
  if (world_ == nullptr) return;
  const std::int64_t first_id = first_obstacle_id_ >= 0
                                    ? first_obstacle_id_
                                    : radio_.first_id + static_cast<std::int64_t>(agents_.size());
  for (std::size_t j = 0; j < world_->obstacle_count(); ++j) {
    ObstacleDrone drone;
    drone.truth = world_->obstacle(j, 0.0);
    const std::int64_t id = first_id + static_cast<std::int64_t>(j);
    if (id > 255)
      throw std::runtime_error(
          fmt::format("crazyswarm: obstacle {} would be Crazyflie {}, beyond the radio ids 0-255",
                      drone.truth.id, id));
    drone.crazyflie_id = static_cast<std::uint32_t>(id);
    drone.flight = std::make_unique<ObstacleFlight>(*world_, j, drone_options_);
    drone.stream.csv = setpoint_csv_header() + "\n";
    drones_.push_back(std::move(drone));
  }
}

CrazyswarmOutput::AgentFlight& CrazyswarmOutput::agent(AgentIndex index) {
  if (index < 0 || static_cast<std::size_t>(index) >= agents_.size())
    throw std::invalid_argument(fmt::format(
        "crazyswarm: agent index {} is not one of the run's {} agents", index, agents_.size()));
  return agents_[static_cast<std::size_t>(index)];
}

void CrazyswarmOutput::on_plan(const PlanRecord& plan) {
  if (!plan.committed) return;
  AgentFlight& flight = agent(plan.agent);
  flight.flown = flight.flown.spliced(plan.trajectory.start_time(), plan.trajectory);
}

void CrazyswarmOutput::on_step(const StepRecord& step) {
  last_step_ = step.time;
  if (!stream_) return;
  for (AgentFlight& flight : agents_) stream_agent_until(flight, step.time);
  for (ObstacleDrone& drone : drones_) stream_drone_until(drone, step.time);
}

/// Emits the samples k / stream_rate <= now: plans committed later start at or after now (an
/// obstacle drone's flight is known ahead), so these are final.
template <typename Check>
void CrazyswarmOutput::stream_until(Stream& stream, std::uint32_t crazyflie_id,
                                    const std::string& name, const Trajectory& trajectory,
                                    double now, Check check) {
  for (;; ++stream.next_sample) {
    const double time = static_cast<double>(stream.next_sample) / stream_rate_;
    if (time > now + 1e-9) break;
    const FullStateSetpoint setpoint = full_state_at(trajectory, time);
    const std::string problem = int16_range_problem(setpoint);
    if (!problem.empty()) throw std::runtime_error("crazyswarm: " + name + ": " + problem);
    check(setpoint);
    stream.csv += setpoint_csv_row(setpoint) + "\n";
    if (sender_) sender_->send(setpoint_packet(sequence_++, crazyflie_id, setpoint));
  }
}

void CrazyswarmOutput::stream_agent_until(AgentFlight& flight, double now) {
  stream_until(flight.stream, flight.crazyflie_id, flight.description.name, flight.flown, now,
               [&](const FullStateSetpoint& setpoint) {
                 check_inside_arena(flight, setpoint.position, setpoint.time);
               });
}

void CrazyswarmOutput::stream_drone_until(ObstacleDrone& drone, double now) {
  if (!drone.flight->flown()) return;
  drone.flight->extend_to(now);
  stream_until(drone.stream, drone.crazyflie_id, drone.folder(), drone.flight->trajectory(), now,
               [](const FullStateSetpoint&) {});
}

void CrazyswarmOutput::check_inside_arena(const AgentFlight& flight, const Vec3& position,
                                          double time) const {
  if (!arena_) return;
  const double radius = flight.description.radius;
  for (int axis = 0; axis < 3; ++axis) {
    const double low = arena_->min(axis) + radius;
    const double high = arena_->max(axis) - radius;
    if (position(axis) < low || position(axis) > high)
      throw std::runtime_error(fmt::format(
          "crazyswarm: {} leaves the arena at t = {:.3f} s: {} = {:.3f} m is outside [{:.3f}, "
          "{:.3f}] (the arena "
          "shrunk by the agent's radius {} m)",
          flight.description.name, time, "xyz"[axis], position(axis), low, high, radius));
  }
}

void CrazyswarmOutput::check_flight_inside_arena(const AgentFlight& flight) const {
  if (!arena_) return;
  const Trajectory& flown = flight.flown;
  for (double t = flown.start_time(); t < flown.end_time(); t += kArenaCheckStep)
    check_inside_arena(flight, flown.position(t), t);
  for (const TrajectoryPiece& piece : flown.pieces())
    check_inside_arena(flight, flown.position(piece.end_time()), piece.end_time());
}

nlohmann::json CrazyswarmOutput::write_segments(const std::string& folder,
                                                const Trajectory& trajectory,
                                                std::string* error) const {
  const UploadPieces pieces = upload_pieces(trajectory);
  if (!pieces.error.empty()) {
    *error = pieces.error;
    return nullptr;
  }
  const UploadPlan plan =
      plan_upload(pieces.pieces, pieces.start_time, limits_, 2.0 * max_start_offset_);
  if (!plan.error.empty()) {
    *error = "cannot upload: " + plan.error;
    return nullptr;
  }
  nlohmann::json segments = nlohmann::json::array();
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const UploadSegment& segment = plan.segments[k];
    const std::vector<UploadPiece> stored = stored_pieces(pieces.pieces, segment);
    // Packing checks that every coefficient survives the firmware's float32.
    const PackedPieces packed = pack_raw_pieces(stored, 0, stored.size());
    if (!packed.error.empty()) {
      *error = "cannot upload: " + packed.error;
      return nullptr;
    }
    const std::string file = fmt::format("{}/segment_{}.csv", folder, k);
    const std::string raw = fmt::format("{}/segment_{}.raw", folder, k);
    files_.write(file, uav_trajectory_csv(stored, 0, stored.size()));
    files_.write(raw, std::string(packed.bytes.begin(), packed.bytes.end()));
    segments.push_back({{"file", file},
                        {"raw", raw},
                        {"trajectory_id", segment.trajectory_id},
                        {"piece_offset", segment.piece_offset},
                        {"pieces", segment.stored_pieces()},
                        {"bytes", segment.bytes()},
                        {"start_time", segment.start_time},
                        {"duration", segment.duration},
                        {"continuation", segment.continuation},
                        {"relative", false}});
  }
  return {{"start_position", json_of(trajectory.position(pieces.start_time))},
          {"double_buffered", plan.double_buffered},
          {"segments", segments}};
}

nlohmann::json CrazyswarmOutput::agent_upload(const AgentFlight& flight) const {
  const std::string& name = flight.description.name;
  std::string error;
  nlohmann::json entry = write_segments(name, flight.flown, &error);
  if (!error.empty()) throw std::runtime_error("crazyswarm: " + name + ": " + error);
  entry["agent"] = name;
  entry["crazyflie_id"] = flight.crazyflie_id;
  entry["goal"] = json_of(flight.description.goal);
  return entry;
}

nlohmann::json CrazyswarmOutput::drone_upload(const ObstacleDrone& drone,
                                              std::vector<std::string>* reasons) const {
  const ObstacleFlight& flight = *drone.flight;
  const std::string who =
      fmt::format("obstacle {} (Crazyflie {})", drone.truth.id, drone.crazyflie_id);
  nlohmann::json entry = {{"obstacle", drone.truth.id}, {"crazyflie_id", drone.crazyflie_id}};
  std::string problem = flight.problem();
  if (problem.empty()) {
    nlohmann::json segments = write_segments(drone.folder(), flight.trajectory(), &problem);
    if (problem.empty()) {
      entry.update(segments);
      entry["truth_from"] = flight.truth_from();
      entry["truth_until"] = flight.truth_until();
      entry["fit_error"] = flight.fit_error();
      if (flight.fit_error() > kLargestFitError)
        reasons->push_back(fmt::format("{}'s flight is {:.3g} m from the obstacle's path", who,
                                       flight.fit_error()));
    }
  }
  if (!problem.empty()) {
    entry["flown"] = false;
    entry["problem"] = problem;
    reasons->push_back(who + " cannot be flown: " + problem);
  }
  return entry;
}

FlightVerdict CrazyswarmOutput::verdict_of(const RunMetrics& metrics,
                                           std::vector<std::string> reasons) const {
  std::vector<AgentFlightCheck> checks;
  for (const AgentFlight& flight : agents_) {
    AgentFlightCheck check = check_agent_flight(flight.description.name, flight.flown,
                                                flight.description.goal, agent_limits_);
    for (const ObstacleDrone& drone : drones_)
      if (drone.flight->flown())
        check_drone_clearance(check, flight.flown, flight.description.radius,
                              drone.flight->trajectory(), drone.truth.half_extent,
                              drone.crazyflie_id);
    checks.push_back(std::move(check));
  }
  return flight_verdict(metrics, std::move(checks), std::move(reasons));
}

void CrazyswarmOutput::write_swarm_files() const {
  std::vector<SwarmCrazyflie> crazyflies;
  for (const AgentFlight& flight : agents_)
    crazyflies.push_back(
        {flight.crazyflie_id, "agent " + flight.description.name, flight.description.start});
  for (const ObstacleDrone& drone : drones_) {
    const Trajectory& path = drone.flight->trajectory();
    crazyflies.push_back({drone.crazyflie_id, fmt::format("obstacle {}", drone.truth.id),
                          path.empty() ? drone.truth.position : path.position(0.0)});
  }
  files_.write("crazyflies.yaml", crazyswarm_crazyflies_yaml(crazyflies, radio_.channel));
  files_.write("crazyflies_crazyswarm2.yaml",
               crazyswarm2_crazyflies_yaml(crazyflies, radio_.channel));
}

void CrazyswarmOutput::send_end_datagrams(const FlightVerdict& verdict) {
  if (!sender_) return;
  EndVerdict end;
  end.flags = verdict.flags();
  end.obstacle_collisions = static_cast<std::uint32_t>(verdict.obstacle_collisions);
  end.agent_collisions = static_cast<std::uint32_t>(verdict.agent_collisions);
  end.min_obstacle_clearance = verdict.min_obstacle_clearance;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    end.end_distance = verdict.agents[i].end_distance;
    sender_->send(end_packet(sequence_++, agents_[i].crazyflie_id, end));
  }
  end.end_distance = std::numeric_limits<double>::quiet_NaN();
  for (const ObstacleDrone& drone : drones_)
    if (drone.flight->flown()) sender_->send(end_packet(sequence_++, drone.crazyflie_id, end));
}

void CrazyswarmOutput::end_run(const RunMetrics& metrics) {
  for (const AgentFlight& flight : agents_) check_flight_inside_arena(flight);
  for (ObstacleDrone& drone : drones_) drone.flight->finish(last_step_);
  if (stream_) {
    for (const AgentFlight& flight : agents_)
      files_.write(flight.description.name + "/setpoints.csv", flight.stream.csv);
    for (const ObstacleDrone& drone : drones_)
      if (drone.flight->flown()) files_.write(drone.folder() + "/setpoints.csv", drone.stream.csv);
  }
  std::vector<std::string> reasons;
  nlohmann::json upload_agents = nlohmann::json::array();
  nlohmann::json upload_drones = nlohmann::json::array();
  if (upload_) {
    for (const AgentFlight& flight : agents_) upload_agents.push_back(agent_upload(flight));
    for (const ObstacleDrone& drone : drones_)
      upload_drones.push_back(drone_upload(drone, &reasons));
  } else {
    for (const ObstacleDrone& drone : drones_)
      if (!drone.flight->flown())
        reasons.push_back(fmt::format("obstacle {} (Crazyflie {}) cannot be flown: {}",
                                      drone.truth.id, drone.crazyflie_id, drone.flight->problem()));
  }
  const FlightVerdict verdict = verdict_of(metrics, std::move(reasons));
  if (upload_) {
    const nlohmann::json plan = {
        {"verdict", verdict.to_json()},
        {"firmware",
         {{"memory_bytes", limits_.memory_bytes},
          {"max_pieces", limits_.max_pieces},
          {"trajectory_ids", limits_.trajectory_ids}}},
        {"handover",
         {{"max_start_offset", max_start_offset_}, {"continuation", 2.0 * max_start_offset_}}},
        {"agents", upload_agents},
        {"obstacles", upload_drones}};
    files_.write("upload_plan.json", plan.dump(2) + "\n");
  }
  write_swarm_files();
  files_.commit();
  send_end_datagrams(verdict);
}

}  // namespace foresight::crazyswarm
