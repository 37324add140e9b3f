// Forest: a random stand of static trees (square trunks, the boxes round upright cylinders)
// drawn per seed in an area, for the cluttered-static scenarios EGO-Planner is made for.
//
// Each tree stands on the ground with its centre uniform in the area [x0, x1] x [y0, y1]; its
// width and height are draws (world/draw.hpp). A tree that would come within `keep_clear` of a
// point that must stay free (the agents' starts and goals) is drawn again, at most
// kForestAttemptsPerTree times per tree on average, and the forest is refused when that is not
// enough (the area is too small for the trees). Draws, per tree and in order: x, y, width,
// height, from one stream (world/seeded_stream.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "foresight/geometry.hpp"
#include "world/draw.hpp"

namespace foresight {

inline constexpr int kForestAttemptsPerTree = 100;

struct ForestSpec {
  int count = 0;
  std::array<double, 2> x{0.0, 0.0};  ///< m, where trunk centres fall
  std::array<double, 2> y{0.0, 0.0};
  double ground = 0.0;             ///< m, the z the trees stand on
  Draw width = Draw::fixed(0.4);   ///< m, the trunk's edge (> 0)
  Draw height = Draw::fixed(4.0);  ///< m (> 0)
  double keep_clear = 1.0;         ///< m between a tree and each point kept free
};

/// The trees; throws std::invalid_argument naming the field for a spec that cannot be drawn
/// (count < 0, an empty or inverted area, a draw that can give a size <= 0), and when the trees
/// cannot be kept clear of `keep_free`.
std::vector<AxisAlignedBox> forest_trees(const ForestSpec& forest,
                                         const std::vector<Vec3>& keep_free, std::uint64_t seed);

}  // namespace foresight
