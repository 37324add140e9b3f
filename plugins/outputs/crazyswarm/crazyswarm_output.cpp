#include "crazyswarm_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "foresight/errors.hpp"
#include "raw_piece_packer.hpp"
#include "setpoint_packet.hpp"
#include "uav_trajectory_csv.hpp"
#include "upload_plan.hpp"

namespace foresight::crazyswarm {
namespace {

constexpr double kArenaCheckStep = 0.01;  // s between the flown trajectory's arena checks

}  // namespace

ParamBinding<CrazyswarmOptions> crazyswarm_parameters() {
  ParamBinding<CrazyswarmOptions> p;
  p.add(
      "mode", &CrazyswarmOptions::mode,
      {{"upload", ExportMode::upload}, {"stream", ExportMode::stream}, {"both", ExportMode::both}},
      "upload: uav_trajectory CSVs and an upload plan; stream: full-state setpoints; both");
  p.add("directory", &CrazyswarmOptions::directory,
        "where the files go, relative to the run's output directory");
  p.add("stream_rate", &CrazyswarmOptions::stream_rate, "full-state setpoints per second")
      .at_least(10.0)
      .at_most(1000.0)
      .in("Hz");
  p.add("bridge_host", &CrazyswarmOptions::bridge_host,
        "where the bridge listens for setpoints over UDP (empty: do not send)");
  p.add("bridge_port", &CrazyswarmOptions::bridge_port, "the bridge's UDP port")
      .at_least(1)
      .at_most(65535);
  // Any flight fits in 6 pieces of 132 bytes and 2 ids (two halves of 3 pieces, used in turn:
  // upload_plan.hpp), so a smaller memory could only fail the run at its end; 1 MB is 250 times a
  // Crazyflie's.
  p.add("memory_bytes", member(&CrazyswarmOptions::limits, &FirmwareLimits::memory_bytes),
        "the firmware's trajectory memory")
      .at_least(6 * kRawPieceBytes)
      .at_most(1e6)
      .in("bytes");
  p.add("max_pieces", member(&CrazyswarmOptions::limits, &FirmwareLimits::max_pieces),
        "raw pieces the trajectory memory holds")
      .at_least(6)
      .at_most(10000);
  p.add("trajectory_ids", member(&CrazyswarmOptions::limits, &FirmwareLimits::trajectory_ids),
        "trajectory ids the firmware defines (31 from firmware 2024.10, 10 before)")
      .at_least(2)
      .at_most(255);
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
  return p;
}

ParamSchema CrazyswarmOutput::parameters() const { return crazyswarm_parameters().schema(); }

void CrazyswarmOutput::configure(const Params& params, const PluginContext& context) {
  options_ = crazyswarm_parameters().read(params);
  upload_ = options_.mode != ExportMode::stream;
  stream_ = options_.mode != ExportMode::upload;
  const std::filesystem::path base =
      context.output_directory.empty() ? "." : context.output_directory;
  directory_ = (base / options_.directory).string();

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

  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error || !std::filesystem::is_directory(directory_))
    throw ConfigurationError("crazyswarm: cannot create the directory " + directory_ +
                             (error ? ": " + error.message() : ": a file of that name exists"));
}

void CrazyswarmOutput::activate() {
  if (!options_.bridge_host.empty())
    sender_ = std::make_unique<UdpSender>(options_.bridge_host, options_.bridge_port);
}

void CrazyswarmOutput::deactivate() { sender_.reset(); }

void CrazyswarmOutput::begin_run(const RunInfo& info) {
  agents_.clear();
  sequence_ = 0;
  for (std::size_t i = 0; i < info.agents.size(); ++i) {
    AgentFlight flight;
    flight.description = info.agents[i];
    flight.crazyflie_id =
        static_cast<std::uint32_t>(options_.radio.first_id + static_cast<std::int64_t>(i));
    // The run loop's flown trajectory starts the same way (framework/runtime/run_loop.cpp).
    flight.flown = Trajectory::hold(0.0, info.agents[i].start);
    flight.setpoints_csv = setpoint_csv_header() + "\n";
    agents_.push_back(std::move(flight));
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
  if (!stream_) return;
  for (AgentFlight& flight : agents_) stream_until(flight, step.time);
}

/// Emits the samples k / stream_rate <= now: plans committed later start at or after now, so these
/// are final.
void CrazyswarmOutput::stream_until(AgentFlight& flight, double now) {
  for (;; ++flight.next_sample) {
    const double time = static_cast<double>(flight.next_sample) / options_.stream_rate;
    if (time > now + 1e-9) break;
    const FullStateSetpoint setpoint = full_state_at(flight.flown, time);
    const std::string problem = int16_range_problem(setpoint);
    if (!problem.empty())
      throw std::runtime_error("crazyswarm: " + flight.description.name + ": " + problem);
    check_inside_arena(flight, setpoint.position, time);
    flight.setpoints_csv += setpoint_csv_row(setpoint) + "\n";
    if (sender_) sender_->send(setpoint_packet(sequence_++, flight.crazyflie_id, setpoint));
  }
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

void CrazyswarmOutput::write_file(const std::string& relative, const std::string& text) const {
  const std::filesystem::path path = std::filesystem::path(directory_) / relative;
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (error || !out) throw std::runtime_error("crazyswarm: cannot write " + path.string());
}

nlohmann::json CrazyswarmOutput::write_upload(const AgentFlight& flight) const {
  const std::string& name = flight.description.name;
  const UploadPieces pieces = upload_pieces(flight.flown);
  if (!pieces.error.empty()) throw std::runtime_error("crazyswarm: " + name + ": " + pieces.error);
  const UploadPlan plan = plan_upload(pieces.pieces, pieces.start_time, options_.limits);
  if (!plan.error.empty())
    throw std::runtime_error("crazyswarm: " + name + ": cannot upload: " + plan.error);
  nlohmann::json segments = nlohmann::json::array();
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const UploadSegment& segment = plan.segments[k];
    // Packing checks that every coefficient survives the firmware's float32.
    const PackedPieces packed =
        pack_raw_pieces(pieces.pieces, segment.first_piece, segment.piece_count);
    if (!packed.error.empty())
      throw std::runtime_error("crazyswarm: " + name + ": cannot upload: " + packed.error);
    const std::string file = fmt::format("{}/segment_{}.csv", name, k);
    write_file(file, uav_trajectory_csv(pieces.pieces, segment.first_piece, segment.piece_count));
    segments.push_back({{"file", file},
                        {"trajectory_id", segment.trajectory_id},
                        {"piece_offset", segment.piece_offset},
                        {"pieces", segment.piece_count},
                        {"bytes", segment.bytes()},
                        {"start_time", segment.start_time},
                        {"duration", segment.duration},
                        {"relative", false}});
  }
  const Vec3 start = flight.flown.position(pieces.start_time);
  return {{"agent", name},
          {"crazyflie_id", flight.crazyflie_id},
          {"start_position", {start.x(), start.y(), start.z()}},
          {"double_buffered", plan.double_buffered},
          {"segments", segments}};
}

void CrazyswarmOutput::end_run(const RunMetrics& metrics) {
  (void)metrics;
  nlohmann::json upload_agents = nlohmann::json::array();
  for (AgentFlight& flight : agents_) {
    check_flight_inside_arena(flight);
    if (stream_) {
      write_file(flight.description.name + "/setpoints.csv", flight.setpoints_csv);
      if (sender_) sender_->send(end_packet(sequence_++, flight.crazyflie_id));
    }
    if (upload_) upload_agents.push_back(write_upload(flight));
  }
  if (upload_) {
    const nlohmann::json plan = {{"firmware",
                                  {{"memory_bytes", options_.limits.memory_bytes},
                                   {"max_pieces", options_.limits.max_pieces},
                                   {"trajectory_ids", options_.limits.trajectory_ids}}},
                                 {"agents", upload_agents}};
    write_file("upload_plan.json", plan.dump(2) + "\n");
  }
  std::vector<AgentDescription> descriptions;
  for (const AgentFlight& flight : agents_) descriptions.push_back(flight.description);
  write_file("crazyflies.yaml", crazyswarm_crazyflies_yaml(descriptions, options_.radio));
  write_file("crazyflies_crazyswarm2.yaml",
             crazyswarm2_crazyflies_yaml(descriptions, options_.radio));
}

}  // namespace foresight::crazyswarm
