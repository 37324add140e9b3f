#include "world/forest.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "world/number_text.hpp"
#include "world/seeded_stream.hpp"

namespace foresight {
namespace {

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("forest: " + what);
}

/// A size drawn from `draw` is always > 0: a normal draw can be anything, the others are checked.
void require_positive_draw(const char* field, const Draw& draw) {
  if (const std::string problem = draw.problem(); !problem.empty())
    reject(std::string(field) + ": " + problem);
  if (draw.kind == Draw::Kind::normal)
    reject(std::string(field) +
           " must be > 0, which a normal draw cannot promise; use uniform or "
           "choice");
  if (!std::all_of(draw.values.begin(), draw.values.end(), [](double v) { return v > 0.0; }))
    reject(std::string(field) + " must be > 0 (got " + draw.describe() + ")");
}

void check_forest(const ForestSpec& forest) {
  if (forest.count < 0) reject("count must be >= 0 (got " + std::to_string(forest.count) + ")");
  for (const auto& [name, range] :
       {std::pair<const char*, std::array<double, 2>>{"x", forest.x}, {"y", forest.y}})
    if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] <= range[1]))
      reject(std::string(name) + " must be a finite range [low, high] with low <= high (got [" +
             detail::number_text(range[0]) + ", " + detail::number_text(range[1]) + "])");
  if (!std::isfinite(forest.ground)) reject("ground must be finite");
  if (!(std::isfinite(forest.keep_clear) && forest.keep_clear >= 0.0))
    reject("keep_clear must be finite and >= 0 m (got " + detail::number_text(forest.keep_clear) +
           ")");
  require_positive_draw("width", forest.width);
  require_positive_draw("height", forest.height);
}

AxisAlignedBox draw_tree(const ForestSpec& forest, SeededStream& stream) {
  const double x = forest.x[0] + (forest.x[1] - forest.x[0]) * stream.uniform();
  const double y = forest.y[0] + (forest.y[1] - forest.y[0]) * stream.uniform();
  const double width = forest.width.sample(stream);
  const double height = forest.height.sample(stream);
  return AxisAlignedBox{Vec3(x, y, forest.ground + 0.5 * height),
                        Vec3(0.5 * width, 0.5 * width, 0.5 * height)};
}

}  // namespace

std::vector<AxisAlignedBox> forest_trees(const ForestSpec& forest,
                                         const std::vector<Vec3>& keep_free, std::uint64_t seed) {
  check_forest(forest);
  SeededStream stream(seed);
  std::vector<AxisAlignedBox> trees;
  trees.reserve(static_cast<std::size_t>(forest.count));
  const long attempts_allowed = static_cast<long>(kForestAttemptsPerTree) * forest.count;
  long attempts = 0;
  while (static_cast<int>(trees.size()) < forest.count) {
    if (++attempts > attempts_allowed)
      reject("only " + std::to_string(trees.size()) + " of " + std::to_string(forest.count) +
             " trees could be kept " + detail::number_text(forest.keep_clear) +
             " m clear of the agents' starts and goals in " + std::to_string(attempts_allowed) +
             " draws; give the trees a larger area");
    const AxisAlignedBox tree = draw_tree(forest, stream);
    const bool in_the_way = std::any_of(keep_free.begin(), keep_free.end(), [&](const Vec3& p) {
      return tree.distance_to(p) <= forest.keep_clear;
    });
    if (!in_the_way) trees.push_back(tree);
  }
  return trees;
}

}  // namespace foresight
