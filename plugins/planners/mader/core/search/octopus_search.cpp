#include "search/octopus_search.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "search/sample_order.hpp"
#include "search/sampling_window.hpp"
#include "search/voxel_set.hpp"
#include "separation/hull_cores.hpp"

namespace foresight::mader {
namespace {

/// Four consecutive control points, the window one segment depends on.
using Window4 = Eigen::Matrix<double, 3, 4>;
/// Per segment, acting on its window: [velocity vertices / dt | acceleration ends / dt^2 |
/// jerk / dt^3]. Position vertices are per interval (SplineBasis::piece_vertices).
using SegmentMap = Eigen::Matrix<double, 4, 6>;
using SegmentImage = Eigen::Matrix<double, 3, 6>;

constexpr std::int32_t kNoParent = -1;
constexpr int kRootIndex = 2;  // q_2, the last fixed control point, is the search's root
/// A window narrower than this (m/s) on an axis is one sample, not samples_axis copies of it.
constexpr double kCollapsedWidth = 1e-12;
/// The voxel never gets smaller than this fraction of the sphere radius (keeps cells in int32).
constexpr double kMinimumVoxelFraction = 1e-6;
constexpr double kMaximumCell = 1 << 30;
constexpr long kMaximumSamples = 1000000;

}  // namespace

// The search records are named, not anonymous: OctopusSearch::Workspace, a class with external
// linkage, holds them.
namespace detail {

struct Node {
  Vec3 q = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();      ///< v_{i-1}, the velocity control point that led to q_i
  Vec3 acceleration = Vec3::Zero();  ///< a_{i-2}
  double g = 0.0;
  double h = 0.0;
  double f = 0.0;
  std::int32_t parent = kNoParent;
  std::int32_t index = 0;  ///< control point index i
};

/// A complete child waiting to be tried, nearest to the goal first (then in sample order).
struct Candidate {
  double distance = 0.0;
  std::uint32_t rank = 0;
  Vec3 q = Vec3::Zero();
  bool operator<(const Candidate& other) const {
    return distance < other.distance || (distance == other.distance && rank < other.rank);
  }
};

}  // namespace detail

namespace {

using detail::Candidate;
using detail::Node;

enum class Outcome { searching, goal_reached, timed_out };

// Messages are built only on failure: checking a valid problem allocates nothing.
[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("OctopusSearch: " + what);
}

void require(bool ok, const char* what) {
  if (!ok) fail(what);
}

bool positive_finite(double x) { return std::isfinite(x) && x > 0.0; }

void require_finite(const Vec3& v, const char* name) {
  if (!v.allFinite()) fail(std::string("problem.") + name + " is not finite");
}

void require_positive(const Vec3& v, const char* name) {
  if (!(v.allFinite() && (v.array() > 0.0).all())) {
    fail(std::string("problem.limits.") + name + " must be finite and > 0 on every axis");
  }
}

void validate(const OctopusOptions& o) {
  require(o.samples_x >= 1 && o.samples_y >= 1 && o.samples_z >= 1,
          "samples_x, samples_y and samples_z must be >= 1");
  require(static_cast<long>(o.samples_x) * o.samples_y * o.samples_z <= kMaximumSamples,
          "samples_x * samples_y * samples_z must be <= 1000000");
  require(o.fraction_voxel_size >= 0.0 && o.fraction_voxel_size <= 1.0,
          "fraction_voxel_size must be in [0, 1]");
  require(std::isfinite(o.bias) && o.bias >= 0.0, "bias must be finite and >= 0");
  require(o.alpha_shrink > 0.0 && o.alpha_shrink <= 1.0, "alpha_shrink must be in (0, 1]");
  require(std::isfinite(o.goal_tolerance) && o.goal_tolerance >= 0.0,
          "goal_tolerance must be finite and >= 0");
  require(o.max_expansions >= 1, "max_expansions must be >= 1");
}

void validate(const SplineProblem& p) {
  require(p.basis != nullptr, "problem.basis is null");
  const int num_pol = p.basis->num_pol();
  const int hull_basis = static_cast<int>(p.hull_basis);
  require(hull_basis >= 0 && hull_basis < planners::kBasisCount,
          "problem.hull_basis is not a basis");
  if (p.grid.intervals != num_pol) {
    fail("problem.grid.intervals is " + std::to_string(p.grid.intervals) + ", num_pol is " +
         std::to_string(num_pol));
  }
  require(positive_finite(p.grid.delta_t), "problem.grid.delta_t must be finite and > 0");
  require_finite(p.p0, "p0");
  require_finite(p.v0, "v0");
  require_finite(p.a0, "a0");
  require_finite(p.goal, "goal");
  require_positive(p.limits.v_max, "v_max");
  require_positive(p.limits.a_max, "a_max");
  require_positive(p.limits.j_max, "j_max");
  require(positive_finite(p.sphere_radius), "problem.sphere_radius must be finite and > 0");
  if (p.position_bounds) {
    require(p.position_bounds->min().allFinite() && p.position_bounds->max().allFinite() &&
                !p.position_bounds->isEmpty(),
            "problem.position_bounds must be finite with min <= max on every axis");
  }
  const int pieces = p.basis->num_pieces();
  for (std::size_t o = 0; o < p.obstacles.size(); ++o) {
    if (p.obstacles[o].size() != static_cast<std::size_t>(pieces)) {
      fail("problem.obstacles[" + std::to_string(o) + "] has " +
           std::to_string(p.obstacles[o].size()) + " interval hulls, the basis has " +
           std::to_string(pieces) + " intervals");
    }
    for (std::size_t j = 0; j < p.obstacles[o].size(); ++j) {
      if (!p.obstacles[o][j].allFinite()) {
        fail("problem.obstacles[" + std::to_string(o) + "][" + std::to_string(j) +
             "] has a non-finite vertex");
      }
    }
  }
}

}  // namespace

/// Everything one run needs, kept between runs so that its storage is reused.
struct OctopusSearch::Workspace {
  // Derived from the problem by prepare().
  const SplineProblem* problem = nullptr;
  detail::ClampedKnots knots;
  double shrink = 1.0;
  double bias = 1.0;
  std::vector<SegmentMap> segment_maps;
  std::vector<Eigen::AlignedBox3d> obstacle_boxes;  ///< [o * num_pieces + piece]
  HullCores cores;                                  ///< the same indices
  Eigen::Vector3i samples = Eigen::Vector3i::Ones();
  std::vector<std::uint32_t> order;
  Vec3 v_limit, a_limit, j_limit;  ///< the limits with kLimitTolerance
  double sphere_limit_squared = 0.0;
  double voxel_size = 1.0;

  // The search.
  std::vector<Node> nodes;
  std::vector<std::uint32_t> open;  ///< binary heap over node indices, best on top
  detail::VoxelSet closed;
  std::vector<Candidate> candidates;
  /// Per interval, the obstacle whose hull last refused a segment there. It is asked first: the
  /// nodes of a failing search keep failing on the same obstacle, and whether a segment is
  /// separable from every obstacle does not depend on the order they are asked in.
  std::vector<std::size_t> culprits;
  std::vector<char> blocking;  ///< per obstacle: its hull refused a node or candidate
  Separator separator;
  std::int32_t best_complete = kNoParent;
  std::int32_t best_partial = kNoParent;

  void prepare(const SplineProblem& p, const OctopusOptions& options, std::uint64_t seed);
  void search(const OctopusOptions& options, const Deadline& deadline, SearchStats& stats);
  std::optional<SplineSolution> solution(const OctopusOptions& options);

 private:
  int num_pol() const { return knots.num_pol; }
  /// Lower priority first in the heap's order: larger f, then larger h, then the later node.
  bool worse(std::uint32_t a, std::uint32_t b) const;
  void push(const Node& node);
  std::uint32_t pop();
  void add_fixed_control_points();
  void choose_voxel_size(double fraction);
  bool inside_bounds(const Vec3& q) const;
  /// The velocity of flat sample `flat` in `window`; false for a repeat on a collapsed axis.
  bool sample(std::uint32_t flat, const detail::VelocityWindow& window, Vec3& v) const;
  std::optional<detail::VoxelKey> voxel_of(int index, const Vec3& q) const;
  /// Columns last, last - 1, ..., 0 of `window` from node `node` back along its parents.
  void fill_back(Window4& window, int last, std::int32_t node) const;
  /// The own position vertices of interval `piece`, from its segment's window.
  Window4 piece_vertices(int piece, const Window4& window) const;
  /// Kinematic limits of `segment`, and the sphere for the vertices of each of its intervals.
  bool within_limits(int segment, const Window4& window) const;
  /// Every piece of `segment` apart from every obstacle's hull of that piece.
  bool separable(int segment, const Window4& window);
  /// Whether every complete child of `node` in the box `children` certainly meets an obstacle.
  bool no_complete_child(std::int32_t node, const Eigen::AlignedBox3d& children);
  bool evaluate_popped(std::int32_t node);
  void expand_intermediate(std::int32_t node, const detail::VelocityWindow& window);
  Outcome expand_last(std::int32_t node, const detail::VelocityWindow& window,
                      const OctopusOptions& options, const Deadline& deadline, SearchStats& stats);
  bool complete_path_feasible(std::int32_t node, const Vec3& q_last);
  planners::ControlPoints control_points_of(std::int32_t node) const;
};

void OctopusSearch::Workspace::prepare(const SplineProblem& p, const OctopusOptions& options,
                                       std::uint64_t seed) {
  problem = &p;
  const planners::SplineBasis& basis = *p.basis;
  const double dt = p.grid.delta_t;
  knots = {basis.num_pol(), dt};
  shrink = p.hull_basis == planners::Basis::minvo ? options.alpha_shrink : 1.0;
  bias = options.bias;

  segment_maps.resize(static_cast<std::size_t>(num_pol()));
  for (int j = 0; j < num_pol(); ++j) {
    SegmentMap& map = segment_maps[static_cast<std::size_t>(j)];
    map.leftCols<3>() = basis.velocity_vertices(j, p.hull_basis) / dt;
    map.middleCols<2>(3) = basis.acceleration_ends(j) / (dt * dt);
    map.col(5) = basis.jerk(j) / (dt * dt * dt);
  }

  culprits.assign(static_cast<std::size_t>(basis.num_pieces()), 0);
  blocking.assign(p.obstacles.size(), 0);
  obstacle_boxes.clear();
  cores.clear();
  for (const IntervalHulls& hulls : p.obstacles) {
    for (const Eigen::Matrix3Xd& hull : hulls) {
      cores.add(hull);
      obstacle_boxes.emplace_back();  // an empty hull stays an empty box: nothing to avoid
      if (hull.cols() > 0) {
        obstacle_boxes.back() = bounding_box(hull);
      }
    }
  }

  samples = {options.samples_x, options.samples_y, options.samples_z};
  detail::shuffled_order(static_cast<std::uint32_t>(samples.prod()), seed, order);
  const double slack = 1.0 + kLimitTolerance;
  v_limit = p.limits.v_max * slack;
  a_limit = p.limits.a_max * slack;
  j_limit = p.limits.j_max * slack;
  sphere_limit_squared = std::pow(p.sphere_radius * slack, 2);

  nodes.clear();
  open.clear();
  closed.clear();
  best_complete = kNoParent;
  best_partial = kNoParent;
  add_fixed_control_points();
  choose_voxel_size(options.fraction_voxel_size);
}

void OctopusSearch::Workspace::add_fixed_control_points() {
  const SplineProblem& p = *problem;
  const std::array<Vec3, 3> q = planners::initial_control_points(p.p0, p.v0, p.a0, p.grid.delta_t);
  const Vec3 v0 = 3.0 * (q[1] - q[0]) / knots.position_span(0);
  const Vec3 v1 = 3.0 * (q[2] - q[1]) / knots.position_span(1);
  for (int i = 0; i <= kRootIndex; ++i) {
    Node node;
    node.q = q[static_cast<std::size_t>(i)];
    node.parent = i - 1;
    node.index = i;
    nodes.push_back(node);
  }
  Node& root = nodes.back();
  root.velocity = v1;
  root.acceleration = 2.0 * (v1 - v0) / knots.velocity_span(0);
  root.h = (root.q - p.goal).norm();
  root.f = root.h;
}

void OctopusSearch::Workspace::choose_voxel_size(double fraction) {
  // MADER sizes the voxel from the lengths of q_2's steps. At cruise those are all about
  // v * span, so every lateral alternative fell into one voxel and the tree collapsed to one
  // path: the voxel is sized from the spacing of the sampled children instead, so siblings stay
  // apart and only nodes that different parents bring within fraction * spacing are merged.
  const Node& root = nodes.back();
  const detail::VelocityWindow window = detail::velocity_window(
      knots, kRootIndex, root.velocity, root.acceleration, problem->limits, shrink);
  double spacing = std::numeric_limits<double>::infinity();
  if (!window.empty()) {
    const double span = knots.position_span(kRootIndex) / 3.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double width = window.hi[axis] - window.lo[axis];
      if (samples[axis] > 1 && width > kCollapsedWidth)
        spacing = std::min(spacing, span * width / static_cast<double>(samples[axis] - 1));
    }
  }
  const double floor = kMinimumVoxelFraction * problem->sphere_radius;
  voxel_size = std::isfinite(spacing) ? std::max(floor, fraction * spacing) : floor;
}

bool OctopusSearch::Workspace::worse(std::uint32_t a, std::uint32_t b) const {
  const Node& x = nodes[a];
  const Node& y = nodes[b];
  if (x.f != y.f) return x.f > y.f;
  if (x.h != y.h) return x.h > y.h;
  return a > b;
}

void OctopusSearch::Workspace::push(const Node& node) {
  nodes.push_back(node);
  open.push_back(static_cast<std::uint32_t>(nodes.size() - 1));
  std::push_heap(open.begin(), open.end(),
                 [this](std::uint32_t a, std::uint32_t b) { return worse(a, b); });
}

std::uint32_t OctopusSearch::Workspace::pop() {
  std::pop_heap(open.begin(), open.end(),
                [this](std::uint32_t a, std::uint32_t b) { return worse(a, b); });
  const std::uint32_t top = open.back();
  open.pop_back();
  return top;
}

bool OctopusSearch::Workspace::sample(std::uint32_t flat, const detail::VelocityWindow& window,
                                      Vec3& v) const {
  std::uint32_t rest = flat;
  for (int axis = 0; axis < 3; ++axis) {
    const auto count = static_cast<std::uint32_t>(samples[axis]);
    const std::uint32_t k = rest % count;
    rest /= count;
    const double width = window.hi[axis] - window.lo[axis];
    if (count == 1 || width <= kCollapsedWidth) {
      if (k != 0) return false;
      v[axis] = window.lo[axis] + 0.5 * width;
    } else {
      v[axis] = window.lo[axis] + width * static_cast<double>(k) / static_cast<double>(count - 1);
    }
  }
  return true;
}

bool OctopusSearch::Workspace::inside_bounds(const Vec3& q) const {
  return !problem->position_bounds || problem->position_bounds->contains(q);
}

std::optional<detail::VoxelKey> OctopusSearch::Workspace::voxel_of(int index, const Vec3& q) const {
  const Vec3 cell = ((q - problem->p0) / voxel_size).array().floor();
  if (!(cell.cwiseAbs().maxCoeff() < kMaximumCell)) return std::nullopt;
  return detail::VoxelKey{index, cell.cast<int>()};
}

void OctopusSearch::Workspace::fill_back(Window4& window, int last, std::int32_t node) const {
  for (int column = last; column >= 0; --column) {
    window.col(column) = nodes[static_cast<std::size_t>(node)].q;
    node = nodes[static_cast<std::size_t>(node)].parent;
  }
}

Window4 OctopusSearch::Workspace::piece_vertices(int piece, const Window4& window) const {
  return window * problem->basis->piece_vertices(piece, problem->hull_basis);
}

bool OctopusSearch::Workspace::within_limits(int segment, const Window4& window) const {
  const SegmentImage image = window * segment_maps[static_cast<std::size_t>(segment)];
  const auto exceeds = [](const auto& values, const Vec3& limit) {
    return (values.cwiseAbs().array().colwise() - limit.array()).maxCoeff() > 0.0;
  };
  if (exceeds(image.leftCols<3>(), v_limit) || exceeds(image.middleCols<2>(3), a_limit) ||
      exceeds(image.col(5), j_limit)) {
    return false;
  }
  const int per_segment = problem->basis->pieces_per_segment();
  for (int piece = segment * per_segment; piece < (segment + 1) * per_segment; ++piece) {
    const Window4 vertices = piece_vertices(piece, window);
    if ((vertices.colwise() - problem->p0).colwise().squaredNorm().maxCoeff() >
        sphere_limit_squared)
      return false;
  }
  return true;
}

bool OctopusSearch::Workspace::separable(int segment, const Window4& window) {
  const planners::SplineBasis& basis = *problem->basis;
  const auto pieces = static_cast<std::size_t>(basis.num_pieces());
  const int per_segment = basis.pieces_per_segment();
  for (int piece = segment * per_segment; piece < (segment + 1) * per_segment; ++piece) {
    const Window4 vertices = piece_vertices(piece, window);
    const Eigen::AlignedBox3d own = bounding_box(vertices);
    const auto c = static_cast<std::size_t>(piece);
    std::size_t& culprit = culprits[c];
    const std::size_t count = problem->obstacles.size();
    for (std::size_t k = 0; k < count; ++k) {
      // The culprit first, then the others in their order.
      const std::size_t o = k == 0 ? culprit : (k <= culprit ? k - 1 : k);
      const Eigen::Matrix3Xd& hull = problem->obstacles[o][c];
      const std::size_t h = o * pieces + c;
      if (hull.cols() == 0 || boxes_apart(obstacle_boxes[h], own)) continue;
      if (cores.certainly_meets(h, vertices) || !separator.separate(hull, vertices)) {
        culprit = o;
        blocking[o] = 1;
        return false;
      }
    }
  }
  return true;
}

bool OctopusSearch::Workspace::no_complete_child(std::int32_t node,
                                                 const Eigen::AlignedBox3d& children) {
  // A complete child q fills the last 1 + k columns of the windows of segments i - 2 + k, so each
  // own vertex of those segments is fixed + weight * q: over the children's box it stays in a box.
  // If that box lies inside a core of an obstacle's hull, every child meets that obstacle.
  const int i = nodes[static_cast<std::size_t>(node)].index;
  const planners::SplineBasis& basis = *problem->basis;
  const auto pieces = static_cast<std::size_t>(basis.num_pieces());
  const int per_segment = basis.pieces_per_segment();
  for (int k = 0; k < 3; ++k) {
    Window4 window;
    fill_back(window, 2 - k, node);
    window.rightCols(1 + k).setZero();
    const int segment = i - 2 + k;
    for (int piece = segment * per_segment; piece < (segment + 1) * per_segment; ++piece) {
      const Eigen::Matrix4d& to_vertices = basis.piece_vertices(piece, problem->hull_basis);
      const Window4 fixed = window * to_vertices;
      const Eigen::RowVector4d weight = to_vertices.bottomRows(1 + k).colwise().sum();
      for (int v = 0; v < 4; ++v) {
        const Vec3 at_min = fixed.col(v) + weight[v] * children.min();
        const Vec3 at_max = fixed.col(v) + weight[v] * children.max();
        const Vec3 lo = at_min.cwiseMin(at_max);
        const Vec3 hi = at_min.cwiseMax(at_max);
        for (std::size_t o = 0; o < problem->obstacles.size(); ++o) {
          if (cores.box_inside(o * pieces + static_cast<std::size_t>(piece), lo, hi)) {
            blocking[o] = 1;
            return true;
          }
        }
      }
    }
  }
  return false;
}

bool OctopusSearch::Workspace::evaluate_popped(std::int32_t node) {
  const int index = nodes[static_cast<std::size_t>(node)].index;
  Window4 window;
  fill_back(window, 3, node);
  // Its limits were checked when the node was made; the separation was left for now.
  if (!separable(index - 3, window)) return false;
  const Node& n = nodes[static_cast<std::size_t>(node)];
  if (best_partial == kNoParent || n.h < nodes[static_cast<std::size_t>(best_partial)].h) {
    best_partial = node;
  }
  return true;
}

void OctopusSearch::Workspace::expand_intermediate(std::int32_t node,
                                                   const detail::VelocityWindow& window) {
  const Node parent = nodes[static_cast<std::size_t>(node)];
  const int i = parent.index;
  const double span = knots.position_span(i) / 3.0;
  const double acceleration_span = knots.velocity_span(i - 1);
  Window4 segment_window;
  fill_back(segment_window, 2, node);
  Vec3 v;
  for (const std::uint32_t flat : order) {
    if (!sample(flat, window, v)) continue;
    Node child;
    child.q = parent.q + span * v;
    if (!inside_bounds(child.q)) continue;
    const std::optional<detail::VoxelKey> key = voxel_of(i + 1, child.q);
    if (!key || closed.contains(*key)) continue;
    segment_window.col(3) = child.q;
    if (!within_limits(i - 2, segment_window)) continue;
    child.velocity = v;
    child.acceleration = 2.0 * (v - parent.velocity) / acceleration_span;
    child.g = parent.g + (child.q - parent.q).norm();
    child.h = (child.q - problem->goal).norm();
    child.f = child.g + bias * child.h;
    child.parent = node;
    child.index = i + 1;
    push(child);
  }
}

bool OctopusSearch::Workspace::complete_path_feasible(std::int32_t node, const Vec3& q_last) {
  const int i = nodes[static_cast<std::size_t>(node)].index;
  // Segments i - 2, i - 1, i: the newest one and the two the stop makes (q_last repeated).
  std::array<Window4, 3> windows;
  for (int k = 0; k < 3; ++k) {
    Window4& w = windows[static_cast<std::size_t>(k)];
    fill_back(w, 2 - k, node);
    w.rightCols(1 + k).colwise() = q_last;
    if (!within_limits(i - 2 + k, w)) return false;
  }
  for (int k = 0; k < 3; ++k) {
    if (!separable(i - 2 + k, windows[static_cast<std::size_t>(k)])) return false;
  }
  return true;
}

Outcome OctopusSearch::Workspace::expand_last(std::int32_t node,
                                              const detail::VelocityWindow& window,
                                              const OctopusOptions& options,
                                              const Deadline& deadline, SearchStats& stats) {
  const Node parent = nodes[static_cast<std::size_t>(node)];
  const Vec3& goal = problem->goal;
  const double span = knots.position_span(parent.index) / 3.0;
  const double best_distance =
      best_complete == kNoParent ? std::numeric_limits<double>::infinity()
                                 : (nodes[static_cast<std::size_t>(best_complete)].q - goal).norm();
  // No child can beat the best complete path if the point of their box nearest the goal cannot.
  const Vec3 toward_goal = ((goal - parent.q) / span).cwiseMax(window.lo).cwiseMin(window.hi);
  Vec3 q_nearest = parent.q + span * toward_goal;
  if (problem->position_bounds) {
    // The children's box meets the bounds in a box; per axis, clamping into one box and then
    // the other gives the point of that intersection nearest the goal.
    const Eigen::AlignedBox3d children(parent.q + span * window.lo, parent.q + span * window.hi);
    if (children.intersection(*problem->position_bounds).isEmpty()) return Outcome::searching;
    q_nearest = q_nearest.cwiseMax(problem->position_bounds->min())
                    .cwiseMin(problem->position_bounds->max());
  }
  const double nearest_distance = (q_nearest - goal).norm();
  if (nearest_distance >= best_distance) return Outcome::searching;
  if (no_complete_child(
          node, Eigen::AlignedBox3d(parent.q + span * window.lo, parent.q + span * window.hi))) {
    ++stats.pruned;
    return Outcome::searching;
  }

  candidates.clear();
  Vec3 v;
  for (std::uint32_t rank = 0; rank < order.size(); ++rank) {
    if (!sample(order[rank], window, v)) continue;
    const Vec3 q = parent.q + span * v;
    const double distance = (q - goal).norm();
    if (distance < best_distance && inside_bounds(q)) candidates.push_back({distance, rank, q});
  }
  // That nearest point is a candidate too, after the samples in the tie order.
  candidates.push_back({nearest_distance, static_cast<std::uint32_t>(order.size()), q_nearest});
  std::sort(candidates.begin(), candidates.end());
  for (const Candidate& candidate : candidates) {
    if (deadline.expired()) {
      stats.timed_out = true;
      return Outcome::timed_out;
    }
    if (!complete_path_feasible(node, candidate.q)) continue;
    Node child;
    child.q = candidate.q;
    child.h = candidate.distance;
    child.parent = node;
    child.index = parent.index + 1;
    nodes.push_back(child);
    best_complete = static_cast<std::int32_t>(nodes.size() - 1);
    return candidate.distance <= options.goal_tolerance ? Outcome::goal_reached
                                                        : Outcome::searching;
  }
  return Outcome::searching;
}

void OctopusSearch::Workspace::search(const OctopusOptions& options, const Deadline& deadline,
                                      SearchStats& stats) {
  open.push_back(static_cast<std::uint32_t>(nodes.size() - 1));  // the root, q_2
  while (true) {
    if (open.empty()) {
      stats.exhausted = true;
      return;
    }
    if (stats.expansions >= options.max_expansions) return;
    if (deadline.expired()) {
      stats.timed_out = true;
      return;
    }
    const auto node = static_cast<std::int32_t>(pop());
    const Node& n = nodes[static_cast<std::size_t>(node)];
    std::optional<detail::VoxelKey> key;
    if (n.index > kRootIndex) {
      key = voxel_of(n.index, n.q);
      if (!key || closed.contains(*key)) continue;
    }
    ++stats.expansions;
    if (key) {
      if (!evaluate_popped(node)) continue;
      closed.insert(*key);
    }
    const Node& expanded = nodes[static_cast<std::size_t>(node)];
    const detail::VelocityWindow window = detail::velocity_window(
        knots, expanded.index, expanded.velocity, expanded.acceleration, problem->limits, shrink);
    if (window.empty()) continue;
    if (expanded.index + 1 == knots.last_free_index()) {
      if (expand_last(node, window, options, deadline, stats) != Outcome::searching) return;
    } else {
      expand_intermediate(node, window);
    }
  }
}

planners::ControlPoints OctopusSearch::Workspace::control_points_of(std::int32_t node) const {
  planners::ControlPoints q(3, num_pol() + 3);
  const int last = nodes[static_cast<std::size_t>(node)].index;
  for (int column = last; column >= 0; --column) {
    q.col(column) = nodes[static_cast<std::size_t>(node)].q;
    node = nodes[static_cast<std::size_t>(node)].parent;
  }
  q.rightCols(q.cols() - 1 - last).colwise() = q.col(last);
  return q;
}

std::optional<SplineSolution> OctopusSearch::Workspace::solution(const OctopusOptions& options) {
  const bool complete = best_complete != kNoParent;
  const std::int32_t chosen = complete ? best_complete : best_partial;
  if (chosen == kNoParent) return std::nullopt;
  SplineSolution result;
  result.control_points = control_points_of(chosen);
  result.reached_goal =
      (result.control_points.rightCols<1>() - problem->goal).norm() <= options.goal_tolerance;
  if (!complete) return result;

  // Every pair passed the search's test; the Separator now gives each its plane.
  const planners::SplineBasis& basis = *problem->basis;
  result.planes.assign(problem->obstacles.size(),
                       std::vector<Plane>(static_cast<std::size_t>(basis.num_pieces())));
  for (int piece = 0; piece < basis.num_pieces(); ++piece) {
    const Window4 vertices =
        piece_vertices(piece, result.control_points.middleCols<4>(basis.segment_of_piece(piece)));
    for (std::size_t o = 0; o < problem->obstacles.size(); ++o) {
      const Eigen::Matrix3Xd& hull = problem->obstacles[o][static_cast<std::size_t>(piece)];
      Plane& plane = result.planes[o][static_cast<std::size_t>(piece)];
      if (hull.cols() == 0) {
        plane = {Vec3::Zero(), -1.0};  // nothing to avoid: every own vertex is at -1
        continue;
      }
      const std::optional<Plane> separating = separator.separate(hull, vertices);
      if (!separating) {  // only round-off at a gap near kMinimumGap can get here
        result.planes.clear();
        return result;
      }
      plane = *separating;
    }
  }
  result.collision_free = true;
  return result;
}

bool OctopusSearch::blocked_by(std::size_t obstacle) const {
  return obstacle < workspace_->blocking.size() && workspace_->blocking[obstacle] != 0;
}

OctopusSearch::OctopusSearch(OctopusOptions options)
    : options_(options), workspace_(std::make_unique<Workspace>()) {
  validate(options_);
}

OctopusSearch::~OctopusSearch() = default;
OctopusSearch::OctopusSearch(OctopusSearch&&) noexcept = default;
OctopusSearch& OctopusSearch::operator=(OctopusSearch&&) noexcept = default;

std::optional<SplineSolution> OctopusSearch::run(const SplineProblem& problem,
                                                 const Deadline& deadline, std::uint64_t seed) {
  validate(problem);
  stats_ = {};
  Workspace& w = *workspace_;
  const std::size_t calls_before = w.separator.calls();
  w.prepare(problem, options_, seed);
  w.search(options_, deadline, stats_);
  std::optional<SplineSolution> result = w.solution(options_);
  stats_.separations = w.separator.calls() - calls_before;
  return result;
}

}  // namespace foresight::mader
