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
constexpr std::int64_t kLargestRadioId = 255;  // a Crazyflie's radio address ends in one byte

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

/// The agents' limits the verdict checks, or none when none is given.
std::optional<KinematicLimits> limits_of(const CrazyswarmOptions& options) {
  const bool any = options.v_max || options.a_max || options.j_max;
  if (!any) return std::nullopt;
  if (!(options.v_max && options.a_max && options.j_max))
    throw ConfigurationError(
        "crazyswarm: v_max, a_max and j_max must be given together (3 values each) or not at all");
  KinematicLimits limits;
  limits.max_axis_velocity = *options.v_max;
  limits.max_axis_acceleration = *options.a_max;
  limits.max_axis_jerk = *options.j_max;
  return limits;
}

}  // namespace

ParamBinding<CrazyswarmOptions> crazyswarm_parameters() {
  ParamBinding<CrazyswarmOptions> p;
  p.add(
      "mode", &CrazyswarmOptions::mode,
      {{"upload", ExportMode::upload}, {"stream", ExportMode::stream}, {"both", ExportMode::both}},
      "upload: uav_trajectory CSVs and an upload plan; stream: full-state setpoints; both");
  p.add("directory", &CrazyswarmOptions::directory,
        "the output's own folder, inside the run's output directory (replaced at every run)");
  p.add("stream_rate", &CrazyswarmOptions::stream_rate, "full-state setpoints per second")
      .at_least(10.0)
      .at_most(1000.0)
      .in("Hz");
  p.add("bridge_host", &CrazyswarmOptions::bridge_host,
        "where the bridge listens for setpoints over UDP (empty: do not send)");
  p.add("bridge_port", &CrazyswarmOptions::bridge_port, "the bridge's UDP port")
      .at_least(1)
      .at_most(65535);
  // A flight longer than the memory is flown in two halves used in turn, each holding a segment of
  // at least 2 pieces and the continuation of its handover (upload_plan.hpp): with the default
  // max_start_offset that takes a few pieces more, so fewer than 10 pieces of 132 bytes could
  // only fail the run at its end (a flight that still does not fit is refused there, with the
  // reason). 1 MB is 250 times a Crazyflie's.
  p.add("memory_bytes", member(&CrazyswarmOptions::limits, &FirmwareLimits::memory_bytes),
        "the firmware's trajectory memory")
      .at_least(10 * kRawPieceBytes)
      .at_most(1e6)
      .in("bytes");
  p.add("max_pieces", member(&CrazyswarmOptions::limits, &FirmwareLimits::max_pieces),
        "raw pieces the trajectory memory holds")
      .at_least(10)
      .at_most(10000);
  p.add("trajectory_ids", member(&CrazyswarmOptions::limits, &FirmwareLimits::trajectory_ids),
        "trajectory ids the firmware defines (31 from firmware 2024.10, 10 before)")
      .at_least(2)
      .at_most(255);
  p.add("max_start_offset", &CrazyswarmOptions::max_start_offset,
        "an uploaded flight flies on smoothly when each startTrajectory comes up to this late or "
        "early (each segment stores twice this past its handover)")
      .at_least(0.0)
      .at_most(1.0)
      .in("s");
  p.add("first_crazyflie_id", member(&CrazyswarmOptions::radio, &SwarmRadio::first_id),
        "the radio id of the first agent's Crazyflie; agent i gets this + i")
      .at_least(0)
      .at_most(255);
  p.add("radio_channel", member(&CrazyswarmOptions::radio, &SwarmRadio::channel),
        "the Crazyradio channel of every Crazyflie")
      .at_least(0)
      .at_most(125);
  // Setpoints are packed in +-32.767 m (setpoint_packet.hpp): a larger arena is never reached.
  p.add("arena_min", &CrazyswarmOptions::arena_min, "the arena's lower corner (empty: no arena)")
      .at_least(-1e4)
      .at_most(1e4)
      .in("m");
  p.add("arena_max", &CrazyswarmOptions::arena_max, "the arena's upper corner (empty: no arena)")
      .at_least(-1e4)
      .at_most(1e4)
      .in("m");
  p.add("v_max", &CrazyswarmOptions::v_max,
        "the agents' velocity limits the verdict checks their flights against (empty: not "
        "checked; give v_max, a_max, j_max together)")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m/s");
  p.add("a_max", &CrazyswarmOptions::a_max, "the agents' acceleration limits, as v_max")
      .greater_than(0.0)
      .at_most(1000.0)
      .in("m/s^2");
  p.add("j_max", &CrazyswarmOptions::j_max, "the agents' jerk limits, as v_max")
      .greater_than(0.0)
      .at_most(1e5)
      .in("m/s^3");
  p.add("obstacle_drones", &CrazyswarmOptions::obstacle_drones,
        "in simulation, fly each of the world's obstacles as a Crazyflie");
  p.add("first_obstacle_id", &CrazyswarmOptions::first_obstacle_id,
        "the radio id of the first obstacle drone; obstacle j gets this + j (-1: the ids right "
        "after the agents')")
      .at_least(-1)
      .at_most(255);
  p.add("obstacle_radius", &CrazyswarmOptions::obstacle_radius,
        "the obstacle drones' radius, kept from the arena's walls")
      .at_least(0.0)
      .at_most(10.0)
      .in("m");
  p.add("obstacle_a_max", &CrazyswarmOptions::obstacle_a_max,
        "the obstacle drones' acceleration limit (per axis) for their ramp and stop, raised to "
        "the obstacle's own acceleration where its motion exceeds it")
      .greater_than(0.0)
      .at_most(1000.0)
      .in("m/s^2");
  p.add("obstacle_j_max", &CrazyswarmOptions::obstacle_j_max,
        "the obstacle drones' jerk limit for their ramp and stop")
      .greater_than(0.0)
      .at_most(1e5)
      .in("m/s^3");
  return p;
}

ParamSchema CrazyswarmOutput::parameters() const { return crazyswarm_parameters().schema(); }

void CrazyswarmOutput::configure(const Params& params, const PluginContext& context) {
  options_ = crazyswarm_parameters().read(params);
  upload_ = options_.mode != ExportMode::stream;
  stream_ = options_.mode != ExportMode::upload;
  const std::filesystem::path relative = options_.directory;
  if (!is_plain_subfolder(relative))
    throw ConfigurationError(
        "crazyswarm: directory must be a folder inside the run's output directory (a relative "
        "path without '..', not '.'), got \"" +
        relative.string() + "\": the output replaces everything in it at every run");
  const std::filesystem::path base =
      context.output_directory.empty() ? "." : context.output_directory;
  files_ = StagedDirectory((base / relative).lexically_normal());
  agent_limits_ = limits_of(options_);

  arena_.reset();
  if (options_.arena_min.has_value() != options_.arena_max.has_value())
    throw ConfigurationError(
        "crazyswarm: arena_min and arena_max must be given together (3 values each)");
  if (options_.arena_min) {
    arena_ = Arena{*options_.arena_min, *options_.arena_max};
    for (int axis = 0; axis < 3; ++axis)
      if (!(arena_->min(axis) < arena_->max(axis)))
        throw ConfigurationError(
            fmt::format("crazyswarm: arena_min must be below arena_max on every axis (axis {}: "
                        "{} >= {})",
                        "xyz"[axis], arena_ -> min(axis), arena_ -> max(axis)));
  }
  if (!options_.bridge_host.empty() && !stream_)
    throw ConfigurationError(
        "crazyswarm: bridge_host sends the setpoint stream, which mode upload does not make; "
        "use mode stream or both, or leave bridge_host empty");
  world_ = options_.obstacle_drones ? context.world : nullptr;
  // setpoints.csv: a row of 14 numbers (at most 350 bytes) per Crazyflie (the agents and the
  // obstacle drones) at every 1 / stream_rate.
  const std::size_t crazyflies = static_cast<std::size_t>(context.run.agents) +
                                 (world_ != nullptr ? world_->obstacle_count() : 0);
  const double setpoint_bytes = (std::floor(context.run.duration * options_.stream_rate) + 1.0) *
                                static_cast<double>(crazyflies) * 350.0;
  if (stream_ && setpoint_bytes > static_cast<double>(context.run.limits.max_output_bytes))
    throw ConfigurationError(fmt::format(
        "crazyswarm: {} Crazyflie(s) streamed at {} Hz for {} s would write about {:.3g} bytes of "
        "setpoints, more than limits.max_output_bytes ({}): lower stream_rate, shorten the run "
        "or raise the limit",
        crazyflies, options_.stream_rate, context.run.duration, setpoint_bytes,
        context.run.limits.max_output_bytes));

  drone_options_ = ObstacleFlightOptions{};
  if (arena_)
    drone_options_.arena =
        AxisAlignedBox{(arena_->min + arena_->max) / 2.0, (arena_->max - arena_->min) / 2.0};
  drone_options_.radius = options_.obstacle_radius;
  drone_options_.ramp_limits.max_axis_acceleration = Vec3::Constant(options_.obstacle_a_max);
  drone_options_.ramp_limits.max_axis_jerk = Vec3::Constant(options_.obstacle_j_max);

  std::error_code error;
  const std::filesystem::path parent = files_.target().parent_path();
  std::filesystem::create_directories(parent, error);
  if (error || !std::filesystem::is_directory(parent))
    throw ConfigurationError("crazyswarm: cannot create the directory " + parent.string() +
                             (error ? ": " + error.message() : ": a file of that name exists"));
}

void CrazyswarmOutput::activate() {
  if (!options_.bridge_host.empty())
    sender_ = std::make_unique<UdpSender>(options_.bridge_host, options_.bridge_port);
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
  const std::int64_t last_agent_id =
      options_.radio.first_id + static_cast<std::int64_t>(info.agents.size()) - 1;
  if (last_agent_id > kLargestRadioId)
    throw std::runtime_error(fmt::format(
        "crazyswarm: {} agents from first_crazyflie_id {} reach Crazyflie {}, beyond the radio ids "
        "0-255: lower first_crazyflie_id",
        info.agents.size(), options_.radio.first_id, last_agent_id));
  for (std::size_t i = 0; i < info.agents.size(); ++i) {
    AgentFlight flight;
    flight.description = info.agents[i];
    flight.crazyflie_id =
        static_cast<std::uint32_t>(options_.radio.first_id + static_cast<std::int64_t>(i));
    // The run loop's flown trajectory starts the same way (framework/runtime/run_loop.cpp).
    flight.flown = Trajectory::hold(0.0, info.agents[i].start);
    flight.stream.csv = setpoint_csv_header() + "\n";
    agents_.push_back(std::move(flight));
  }
  if (world_ == nullptr) return;
  const std::int64_t first_id =
      options_.first_obstacle_id >= 0
          ? options_.first_obstacle_id
          : options_.radio.first_id + static_cast<std::int64_t>(agents_.size());
  for (std::size_t j = 0; j < world_->obstacle_count(); ++j) {
    ObstacleDrone drone;
    drone.truth = world_->obstacle(j, 0.0);
    const std::int64_t id = first_id + static_cast<std::int64_t>(j);
    if (id > kLargestRadioId)
      throw std::runtime_error(fmt::format(
          "crazyswarm: obstacle {} would be Crazyflie {}, beyond the radio ids 0-255: lower {}",
          drone.truth.id, id,
          options_.first_obstacle_id >= 0
              ? "first_obstacle_id"
              : "first_crazyflie_id, or set first_obstacle_id, or obstacle_drones: false"));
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
    const double time = static_cast<double>(stream.next_sample) / options_.stream_rate;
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
          // The position in full: an excursion of micrometres must not print as the bound.
          "crazyswarm: {} leaves the arena at t = {:.3f} s: {} = {} m is outside [{}, {}] (the "
          "arena shrunk by the agent's radius {} m)",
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
  const UploadPlan plan = plan_upload(pieces.pieces, pieces.start_time, options_.limits,
                                      2.0 * options_.max_start_offset);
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
  files_.write("crazyflies.yaml", crazyswarm_crazyflies_yaml(crazyflies, options_.radio.channel));
  files_.write("crazyflies_crazyswarm2.yaml",
               crazyswarm2_crazyflies_yaml(crazyflies, options_.radio.channel));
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
    const nlohmann::json plan = {{"verdict", verdict.to_json()},
                                 {"firmware",
                                  {{"memory_bytes", options_.limits.memory_bytes},
                                   {"max_pieces", options_.limits.max_pieces},
                                   {"trajectory_ids", options_.limits.trajectory_ids}}},
                                 {"handover",
                                  {{"max_start_offset", options_.max_start_offset},
                                   {"continuation", 2.0 * options_.max_start_offset}}},
                                 {"agents", upload_agents},
                                 {"obstacles", upload_drones}};
    files_.write("upload_plan.json", plan.dump(2) + "\n");
  }
  write_swarm_files();
  files_.commit();
  send_end_datagrams(verdict);
}

}  // namespace foresight::crazyswarm
