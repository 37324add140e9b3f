#include "replay.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "replay_file.hpp"

namespace foresight {
namespace {

std::string resolved(const std::string& file, const std::string& base_directory) {
  const std::filesystem::path path(file);
  if (path.is_absolute() || base_directory.empty()) return path.string();
  return (std::filesystem::path(base_directory) / path).string();
}

}  // namespace

// time_offset reaches a recording stamped in Unix time (about 1.7e9 s) from the run's t = 0.
ParamBinding<ReplayOptions> replay_parameters() {
  ParamBinding<ReplayOptions> p;
  p.add("file", &ReplayOptions::file,
        "the recording (CSV with header t,id,x,y,z), relative to the pipeline file's directory")
      .required();
  p.add("variance", &ReplayOptions::variance,
        "per-axis measurement variance reported with every measurement (x, y, z); empty: unknown, "
        "predictors use their configured R")
      .at_least(0.0)
      .at_most(1e4)
      .in("m^2");
  p.add("size", &ReplayOptions::size, "edge lengths of every obstacle's box")
      .at_least(0.0)
      .at_most(1000.0)
      .in("m");
  p.add("time_offset", &ReplayOptions::time_offset, "added to every recorded time")
      .at_least(-1e10)
      .at_most(1e10)
      .in("s");
  return p;
}

ParamSchema Replay::parameters() const { return replay_parameters().schema(); }

void Replay::configure(const Params& params, const PluginContext& context) {
  const ReplayOptions options = replay_parameters().read(params);
  path_ = resolved(options.file, context.base_directory);
  const Mat3 covariance =
      options.variance ? Mat3(options.variance->asDiagonal()) : Mat3(Mat3::Zero());
  const Vec3 half_extent = 0.5 * options.size;

  measurements_.clear();
  next_ = 0;
  for (const RecordedPosition& row : read_replay_file(path_, context.run.limits.max_measurements)) {
    Measurement m;
    m.obstacle = row.obstacle;
    m.time = row.time + options.time_offset;
    m.position = row.position;
    m.covariance = covariance;
    m.half_extent = half_extent;
    measurements_.push_back(m);
  }
}

void Replay::poll(double now, std::vector<Measurement>& out) {
  if (!std::isfinite(now))
    throw std::invalid_argument("replay: poll time " + std::to_string(now) + " is not finite");
  while (next_ < measurements_.size() && measurements_[next_].time <= now)
    out.push_back(measurements_[next_++]);
}

}  // namespace foresight
