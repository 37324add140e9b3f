#include "separation/hull_cores.hpp"

#include <algorithm>
#include <utility>

namespace foresight::mader {
namespace {

constexpr Eigen::Index kCorners = 8;

bool inside_box(const Vec3& point, const Vec3& centre, const Vec3& half) {
  return ((point - centre).cwiseAbs().array() <= half.array()).all();
}

/// Whether the segment from a to b meets the box around `centre` of half size `half` (slab test).
bool segment_meets_box(const Vec3& a, const Vec3& b, const Vec3& centre, const Vec3& half) {
  const Vec3 direction = b - a;
  double enter = 0.0;
  double leave = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double low = centre[axis] - half[axis] - a[axis];
    const double high = centre[axis] + half[axis] - a[axis];
    if (direction[axis] == 0.0) {
      if (low > 0.0 || high < 0.0) return false;
      continue;
    }
    double first = low / direction[axis];
    double second = high / direction[axis];
    if (first > second) std::swap(first, second);
    enter = std::max(enter, first);
    leave = std::min(leave, second);
    if (enter > leave) return false;
  }
  return true;
}

}  // namespace

void HullCores::clear() {
  hulls_.clear();
  centres_.clear();
}

bool HullCores::find_boxes(const Eigen::Matrix3Xd& hull, Vec3& half) {
  if (hull.cols() == 0 || hull.cols() % kCorners != 0) return false;
  for (Eigen::Index group = 0; group < hull.cols() / kCorners; ++group) {
    const auto corners = hull.middleCols<kCorners>(kCorners * group);
    const Vec3 low = corners.rowwise().minCoeff();
    const Vec3 high = corners.rowwise().maxCoeff();
    unsigned seen = 0;  // bit k: the corner with high coordinates on the axes set in k
    for (Eigen::Index column = 0; column < kCorners; ++column) {
      unsigned corner = 0;
      for (int axis = 0; axis < 3; ++axis) {
        const double x = corners(axis, column);
        if (x == high[axis])
          corner |= 1u << axis;
        else if (x != low[axis])
          return false;
      }
      seen |= 1u << corner;
    }
    if (seen != 0xffu) return false;
    // The box of the smallest size around each centre is inside that centre's box, and the path
    // swept between two of them inside the hull of the two boxes.
    const Vec3 group_half = 0.5 * (high - low);
    half = group == 0 ? group_half : half.cwiseMin(group_half);
    centres_.push_back(0.5 * (low + high));
  }
  return true;
}

void HullCores::add(const Eigen::Matrix3Xd& hull) {
  Cores cores;
  cores.first = static_cast<std::uint32_t>(centres_.size());
  Vec3 half = Vec3::Zero();
  const bool boxes = find_boxes(hull, half);
  cores.inner_half = half.array() - kMargin;
  // Boxes thinner than the margin certify nothing.
  if (boxes && (cores.inner_half.array() > 0.0).all())
    cores.count = static_cast<std::uint32_t>(centres_.size()) - cores.first;
  else
    centres_.resize(cores.first);
  hulls_.push_back(cores);
}

bool HullCores::certainly_meets(std::size_t index, const Eigen::Matrix<double, 3, 4>& own) const {
  const Cores& cores = hulls_[index];
  const Vec3& half = cores.inner_half;
  const Vec3 centroid = own.rowwise().mean();
  for (std::uint32_t k = 0; k < cores.count; ++k) {
    const Vec3& centre = centres_[cores.first + k];
    if (inside_box(centroid, centre, half)) return true;
    for (int v = 0; v < 4; ++v) {
      if (inside_box(own.col(v), centre, half)) return true;
      for (int w = v + 1; w < 4; ++w)
        if (segment_meets_box(own.col(v), own.col(w), centre, half)) return true;
      // The box swept from this core to a later one is inside the hull too: a vertex in it is
      // the segment between the two centres meeting the box around the vertex.
      for (std::uint32_t m = k + 1; m < cores.count; ++m)
        if (segment_meets_box(centre, centres_[cores.first + m], own.col(v), half)) return true;
    }
  }
  return false;
}

bool HullCores::box_inside(std::size_t index, const Vec3& lo, const Vec3& hi) const {
  const Cores& cores = hulls_[index];
  for (std::uint32_t k = 0; k < cores.count; ++k) {
    const Vec3& centre = centres_[cores.first + k];
    if (((lo - (centre - cores.inner_half)).array() >= 0.0).all() &&
        ((centre + cores.inner_half - hi).array() >= 0.0).all())
      return true;
  }
  return false;
}

}  // namespace foresight::mader
