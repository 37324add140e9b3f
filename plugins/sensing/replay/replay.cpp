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

ParamSchema Replay::parameters() const {
  return {
      ParamSpec::text("file", "",
                      "the recording (CSV with header t,id,x,y,z), relative to the "
                      "pipeline file's directory")
          .required(),
      ParamSpec::real_list("variance", {},
                           "per-axis measurement variance reported with every measurement (x, y, "
                           "z); empty: unknown, predictors use their configured R")
          .sizes({0, 3})
          .at_least(0.0)
          .in("m^2"),
      ParamSpec::real_list("size", {0.3, 0.3, 0.3}, "edge lengths of every obstacle's box")
          .sizes({3})
          .at_least(0.0)
          .in("m"),
      ParamSpec::real("time_offset", 0.0, "added to every recorded time").in("s"),
  };
}

void Replay::configure(const Params& params, const PluginContext& context) {
  path_ = resolved(params.text("file"), context.base_directory);
  const std::vector<double>& variance = params.real_list("variance");
  const std::vector<double>& size = params.real_list("size");
  const double time_offset = params.real("time_offset");
  const Mat3 covariance = variance.empty()
                              ? Mat3::Zero()
                              : Mat3(Vec3(variance[0], variance[1], variance[2]).asDiagonal());
  const Vec3 half_extent = 0.5 * Vec3(size[0], size[1], size[2]);

  measurements_.clear();
  next_ = 0;
  for (const RecordedPosition& row : read_replay_file(path_, context.run.limits.max_measurements)) {
    Measurement m;
    m.obstacle = row.obstacle;
    m.time = row.time + time_offset;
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
