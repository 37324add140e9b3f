// Replay (plugin `replay`): obstacle measurements from a recorded CSV file (replay_file.hpp), for
// re-running a flight's perception offline or feeding a recording into a simulation.
//
// configure() reads and checks the whole file, so a bad recording fails before the run starts.
// poll(now) delivers the rows with time in (t_prev, now], in file order. Each measurement
// carries the covariance diag(variance) (empty `variance`: zero, i.e. unknown, so predictors use
// their configured R) and the half-extent size / 2, both from the parameters, since the file
// records positions only. A world is not needed and not used.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "foresight/param_binding.hpp"
#include "foresight/sensing.hpp"

namespace foresight {

/// The parameters, as replay_parameters() declares them; the initialisers are their defaults.
struct ReplayOptions {
  std::string file;                 ///< required
  std::optional<Vec3> variance;     ///< m^2; none: zero covariance (unknown)
  Vec3 size = Vec3::Constant(0.3);  ///< m, edge lengths of every obstacle's box
  double time_offset = 0.0;         ///< s
};

ParamBinding<ReplayOptions> replay_parameters();

class Replay final : public Sensing {
 public:
  ParamSchema parameters() const override;
  /// Throws ConfigurationError naming file:line for any defect of the file.
  void configure(const Params& params, const PluginContext& context) override;
  /// Throws std::invalid_argument when `now` is not finite.
  void poll(double now, std::vector<Measurement>& out) override;

  /// The file configure() read, after resolving it against the base directory.
  const std::string& path() const { return path_; }
  std::size_t size() const { return measurements_.size(); }

 private:
  std::string path_;
  std::vector<Measurement> measurements_;
  std::size_t next_ = 0;  ///< the first measurement not yet delivered
};

}  // namespace foresight
