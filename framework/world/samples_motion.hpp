// Samples motion: an obstacle's true trajectory given as a CSV file of timed positions, for truth
// recorded elsewhere (a motion-capture log, another simulator) or shapes no formula describes.
//
// File format: a header line `t,x,y,z` (spaces around cells allowed), then at least two rows of
// finite numbers with strictly increasing t (s) and positions (m); blank lines and lines starting
// with '#' are ignored. Each axis is interpolated by a natural cubic spline (C2) over the
// non-uniform times, and the velocity is its derivative. Before the first and after the last
// sample the obstacle holds the end position with zero velocity.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "foresight/types.hpp"
#include "world/motion.hpp"

namespace foresight::detail {

struct SampleTable {
  std::vector<double> times;
  std::vector<Vec3> positions;
};

/// Reads a samples file; every error is std::invalid_argument "<path>:<line>: <what is wrong>".
SampleTable read_samples_csv(const std::string& path);

/// `file` absolute, or relative to `base_directory`.
std::unique_ptr<Motion> make_samples_motion(const std::string& file,
                                            const std::string& base_directory);

}  // namespace foresight::detail
