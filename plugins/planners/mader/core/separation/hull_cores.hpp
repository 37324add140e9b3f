// HullCores: boxes known to lie inside obstacle hulls, so that the search can see that a segment
// meets a hull without asking the Separator.
//
// Every hull the replanner builds (interval_hulls.hpp) is a run of axis-aligned boxes of one size,
// 8 columns each: the hull of a swept obstacle or agent is conv(centres) + box(half), and the
// box around each centre and the path swept between any two of them lie inside it. Most of the
// initial-guess search's candidates are refused by one such hull (a forecast whose uncertainty
// covers the route), and GJK has to run to its end to prove an intersection. HullCores finds the
// boxes in the vertex data itself (a group of 8 columns counts only if they are exactly the 8
// corners of an axis-aligned box; the cores are boxes of the smallest group's size around each
// group's centre), so it assumes nothing about who built the hull: for any other hull it finds
// nothing and the search asks the Separator as before.
//
// The tests are certificates, never guesses: certainly_meets() is true only when a point of the
// own hull (a vertex, the centroid, a point of an edge) lies in a core box, or a vertex lies on the
// path swept between two core boxes, each at least kMargin inside; box_inside() only when a box
// lies kMargin inside one core box. A false says nothing. kMargin keeps every certified case far
// from the Separator's kMinimumGap, so the search's answers are those of the Separator alone.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "foresight/types.hpp"

namespace foresight::mader {

class HullCores {
 public:
  /// Metres: how far inside a core box a certified point or box must be.
  static constexpr double kMargin = 1e-6;

  /// Forgets every hull; the storage is kept for the next problem.
  void clear();
  /// Adds the next hull (hulls are numbered in the order added); one with no columns, a column
  /// count that is not a multiple of 8 or a group that is not a box's corners gets no cores.
  void add(const Eigen::Matrix3Xd& hull);
  std::size_t size() const { return hulls_.size(); }
  /// The number of core boxes found in hull `index`.
  std::size_t boxes(std::size_t index) const { return hulls_[index].count; }

  /// True only when the hull of `own` (columns are its vertices) certainly meets hull `index`.
  bool certainly_meets(std::size_t index, const Eigen::Matrix<double, 3, 4>& own) const;
  /// True only when the box [lo, hi] lies inside one core box of hull `index`.
  bool box_inside(std::size_t index, const Vec3& lo, const Vec3& hi) const;

 private:
  struct Cores {
    std::uint32_t first = 0;  ///< into centres_
    std::uint32_t count = 0;
    Vec3 inner_half = Vec3::Zero();  ///< the boxes' half size less kMargin
  };
  bool find_boxes(const Eigen::Matrix3Xd& hull, Vec3& half);

  std::vector<Cores> hulls_;
  std::vector<Vec3> centres_;
};

}  // namespace foresight::mader
