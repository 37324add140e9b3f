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

Vec3 point_of(const std::vector<double>& values) { return {values[0], values[1], values[2]}; }

}  // namespace

ParamSchema CrazyswarmOutput::parameters() const {
  return {
      ParamSpec::text(
          "mode", "both",
          "upload: uav_trajectory CSVs and an upload plan; stream: full-state setpoints; both")
          .one_of({"upload", "stream", "both"}),
      ParamSpec::text("directory", "crazyswarm",
                      "where the files go, relative to the run's output directory"),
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
  };
}

void CrazyswarmOutput::configure(const Params& params, const PluginContext& context) {
  const std::string& mode = params.text("mode");
  upload_ = mode != "stream";
  stream_ = mode != "upload";
  const std::filesystem::path base =
      context.output_directory.empty() ? "." : context.output_directory;
  directory_ = (base / params.text("directory")).string();
  stream_rate_ = params.real("stream_rate");
  bridge_host_ = params.text("bridge_host");
  bridge_port_ = static_cast<std::uint16_t>(params.integer("bridge_port"));
  limits_ = {params.integer("memory_bytes"), params.integer("max_pieces"),
             params.integer("trajectory_ids")};
  radio_ = {params.integer("first_crazyflie_id"), params.integer("radio_channel")};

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
  // setpoints.csv: a row of 14 numbers (at most 350 bytes) per agent at every 1 / stream_rate.
  const double setpoint_bytes = (std::floor(context.run.duration * stream_rate_) + 1.0) *
                                static_cast<double>(context.run.agents) * 350.0;
  if (stream_ && setpoint_bytes > static_cast<double>(context.run.limits.max_output_bytes))
    throw ConfigurationError(fmt::format(
        "crazyswarm: {} agent(s) streamed at {} Hz for {} s would write about {:.3g} bytes of "
        "setpoints, more than limits.max_output_bytes ({}): lower stream_rate, shorten the run "
        "or raise the limit",
        context.run.agents, stream_rate_, context.run.duration, setpoint_bytes,
        context.run.limits.max_output_bytes));

  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error || !std::filesystem::is_directory(directory_))
    throw ConfigurationError("crazyswarm: cannot create the directory " + directory_ +
                             (error ? ": " + error.message() : ": a file of that name exists"));
}

void CrazyswarmOutput::activate() {
  if (!bridge_host_.empty()) sender_ = std::make_unique<UdpSender>(bridge_host_, bridge_port_);
}

void CrazyswarmOutput::deactivate() { sender_.reset(); }

void CrazyswarmOutput::begin_run(const RunInfo& info) {
  agents_.clear();
  sequence_ = 0;
  for (std::size_t i = 0; i < info.agents.size(); ++i) {
    AgentFlight flight;
    flight.description = info.agents[i];
    flight.crazyflie_id =
        static_cast<std::uint32_t>(radio_.first_id + static_cast<std::int64_t>(i));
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
    const double time = static_cast<double>(flight.next_sample) / stream_rate_;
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
  const UploadPlan plan = plan_upload(pieces.pieces, pieces.start_time, limits_);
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
                                  {{"memory_bytes", limits_.memory_bytes},
                                   {"max_pieces", limits_.max_pieces},
                                   {"trajectory_ids", limits_.trajectory_ids}}},
                                 {"agents", upload_agents}};
    write_file("upload_plan.json", plan.dump(2) + "\n");
  }
  std::vector<AgentDescription> descriptions;
  for (const AgentFlight& flight : agents_) descriptions.push_back(flight.description);
  write_file("crazyflies.yaml", crazyswarm_crazyflies_yaml(descriptions, radio_));
  write_file("crazyflies_crazyswarm2.yaml", crazyswarm2_crazyflies_yaml(descriptions, radio_));
}

}  // namespace foresight::crazyswarm
