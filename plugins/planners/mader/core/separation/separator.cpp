#include "separation/separator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace foresight::mader {
namespace {

using Points = Separator::Points;

/// GJK stops when its lower bound on the distance is within this fraction of the upper bound.
constexpr double kRelativeTolerance = 1e-12;
/// |v|^2 at or below this fraction of the simplex's largest |w|^2 is rounding noise: touching.
constexpr double kZeroFraction = 1e-30;
/// A triangle (tetrahedron) whose squared area (volume) is below this fraction of the product of
/// its squared edge lengths is treated as flat: its barycentric coordinates are not trusted.
constexpr double kFlatFraction = 1e-26;
/// GJK on polytopes terminates in finitely many steps; this only bounds a pathological case.
constexpr int kMaxIterations = 128;

/// A vertex of the Minkowski difference (obstacle - own), with the columns it came from.
struct Vertex {
  Vec3 w = Vec3::Zero();
  Eigen::Index obstacle = 0;
  Eigen::Index own = 0;
};

/// The 1 to 4 vertices whose hull holds GJK's current closest point.
struct Simplex {
  std::array<Vertex, 4> vertex;
  int size = 0;

  void push(const Vertex& v) { vertex[size++] = v; }
  bool contains(const Vertex& v) const {
    for (int i = 0; i < size; ++i)
      if (vertex[i].obstacle == v.obstacle && vertex[i].own == v.own) return true;
    return false;
  }
  double largest_squared_norm() const {
    double largest = 0.0;
    for (int i = 0; i < size; ++i) largest = std::max(largest, vertex[i].w.squaredNorm());
    return largest;
  }
};

bool same_sign(double a, double b) { return (a > 0.0 && b > 0.0) || (a < 0.0 && b < 0.0); }

Simplex simplex_of(const Vertex& a) {
  Simplex s;
  s.push(a);
  return s;
}

/// Closest point to the origin on segment ab; `feature` gets the vertices of the face holding it.
Vec3 closest_on_segment(const Vertex& a, const Vertex& b, Simplex& feature) {
  const Vec3 ab = b.w - a.w;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? -a.w.dot(ab) / length2 : 0.0;
  if (!(t > 0.0)) {
    feature = simplex_of(a);
    return a.w;
  }
  if (t >= 1.0) {
    feature = simplex_of(b);
    return b.w;
  }
  feature = simplex_of(a);
  feature.push(b);
  // One more projection removes the rounding (~eps |a|) left along the segment, which would
  // otherwise tilt the plane by ~eps |a| / distance when the hulls are nearly touching.
  const Vec3 p = a.w + t * ab;
  return p - (p.dot(ab) / length2) * ab;
}

/// Keeps the closer of the running best and a candidate face's closest point.
struct Closest {
  Vec3 point;
  double norm2;
  Simplex feature;

  explicit Closest(const Vertex& start)
      : point(start.w), norm2(start.w.squaredNorm()), feature(simplex_of(start)) {}
  void consider(const Vec3& candidate, const Simplex& candidate_feature) {
    const double candidate_norm2 = candidate.squaredNorm();
    if (candidate_norm2 < norm2) {
      point = candidate;
      norm2 = candidate_norm2;
      feature = candidate_feature;
    }
  }
};

/// Closest point to the origin on triangle abc. The origin's barycentric coordinates come from
/// its projection onto the plane; only edges the projection lies beyond can hold the answer
/// (all three when the triangle is too flat for the coordinates to mean anything).
Vec3 closest_on_triangle(const Vertex& a, const Vertex& b, const Vertex& c, Simplex& feature) {
  const Vec3 ab = b.w - a.w;
  const Vec3 ac = c.w - a.w;
  const Vec3 n = ab.cross(ac);
  const double area2 = n.squaredNorm();
  const bool flat = !(area2 > kFlatFraction * ab.squaredNorm() * ac.squaredNorm());
  double weight_b = 0.0;
  double weight_c = 0.0;
  double weight_a = 0.0;
  if (!flat) {
    weight_b = -n.dot(a.w.cross(ac));  // times area2
    weight_c = n.dot(a.w.cross(ab));
    weight_a = area2 - weight_b - weight_c;
    if (weight_a > 0.0 && weight_b > 0.0 && weight_c > 0.0) {
      feature = simplex_of(a);
      feature.push(b);
      feature.push(c);
      // The projection along the normal: its direction is as accurate as the edges, whatever
      // the distance (a sum of weighted vertices would carry their rounding into it).
      return (n.dot(a.w) / area2) * n;
    }
  }
  Closest best(a);
  Simplex edge;
  if (flat || !(weight_a > 0.0)) best.consider(closest_on_segment(b, c, edge), edge);
  if (flat || !(weight_b > 0.0)) best.consider(closest_on_segment(a, c, edge), edge);
  if (flat || !(weight_c > 0.0)) best.consider(closest_on_segment(a, b, edge), edge);
  feature = best.feature;
  return best.point;
}

/// Closest point to the origin on tetrahedron s (size 4); a `feature` of size 4 means the origin
/// is inside. Signed volumes give the origin's barycentric coordinates; only faces it lies beyond
/// can hold the answer (all four when the tetrahedron is flat).
Vec3 closest_on_tetrahedron(const Simplex& s, Simplex& feature) {
  const Vertex& a = s.vertex[0];
  const Vertex& b = s.vertex[1];
  const Vertex& c = s.vertex[2];
  const Vertex& d = s.vertex[3];
  const Vec3 ab = b.w - a.w;
  const Vec3 ac = c.w - a.w;
  const Vec3 ad = d.w - a.w;
  const double volume = ab.dot(ac.cross(ad));
  const bool flat =
      !(volume * volume > kFlatFraction * ab.squaredNorm() * ac.squaredNorm() * ad.squaredNorm());
  // Cramer's rule on [ab ac ad] x = -a; each weight is scaled by `volume`.
  const double weight_b = -a.w.dot(ac.cross(ad));
  const double weight_c = -ab.dot(a.w.cross(ad));
  const double weight_d = -ab.dot(ac.cross(a.w));
  const double weight_a = volume - weight_b - weight_c - weight_d;
  const bool beyond_a = flat || !same_sign(weight_a, volume);
  const bool beyond_b = flat || !same_sign(weight_b, volume);
  const bool beyond_c = flat || !same_sign(weight_c, volume);
  const bool beyond_d = flat || !same_sign(weight_d, volume);
  if (!beyond_a && !beyond_b && !beyond_c && !beyond_d) {
    feature = s;
    return Vec3::Zero();
  }
  Closest best(a);
  Simplex face;
  if (beyond_a) best.consider(closest_on_triangle(b, c, d, face), face);
  if (beyond_b) best.consider(closest_on_triangle(a, c, d, face), face);
  if (beyond_c) best.consider(closest_on_triangle(a, b, d, face), face);
  if (beyond_d) best.consider(closest_on_triangle(a, b, c, face), face);
  feature = best.feature;
  return best.point;
}

Vec3 closest_point(const Simplex& s, Simplex& feature) {
  switch (s.size) {
    case 1:
      feature = s;
      return s.vertex[0].w;
    case 2:
      return closest_on_segment(s.vertex[0], s.vertex[1], feature);
    case 3:
      return closest_on_triangle(s.vertex[0], s.vertex[1], s.vertex[2], feature);
    default:
      return closest_on_tetrahedron(s, feature);
  }
}

/// The column of `points` with the smallest dot product with `d` (the first one on ties).
double lowest(const Points& points, const Vec3& d, Eigen::Index& column) {
  double value = points.col(0).dot(d);
  column = 0;
  for (Eigen::Index i = 1; i < points.cols(); ++i) {
    const double candidate = points.col(i).dot(d);
    if (candidate < value) {
      value = candidate;
      column = i;
    }
  }
  return value;
}

/// The column of `points` with the largest dot product with `d` (the first one on ties).
double highest(const Points& points, const Vec3& d, Eigen::Index& column) {
  double value = points.col(0).dot(d);
  column = 0;
  for (Eigen::Index i = 1; i < points.cols(); ++i) {
    const double candidate = points.col(i).dot(d);
    if (candidate > value) {
      value = candidate;
      column = i;
    }
  }
  return value;
}

struct GjkResult {
  bool intersecting = false;
  /// The point of the Minkowski difference's hull closest to the origin (|v| >= the distance).
  Vec3 v = Vec3::Zero();
  /// The direction whose support values gave the best lower bound on the distance.
  Vec3 direction = Vec3::Zero();
};

/// GJK distance from the origin to the hull of {a - b}, following van den Bergen's termination
/// rules: stop when the lower bound v.w/|v| meets |v|, when the support point is already in the
/// simplex, or when |v| stops decreasing (rounding).
GjkResult gjk(const Points& obstacle, const Points& own) {
  if (obstacle.cols() == 0)
    throw std::invalid_argument("Separator: the obstacle set has no points");
  if (own.cols() == 0) throw std::invalid_argument("Separator: the own set has no points");
  GjkResult result;
  Vertex start;
  start.w = obstacle.col(0) - own.col(0);
  Simplex simplex = simplex_of(start);
  Vec3 v = start.w;
  double v2 = v.squaredNorm();
  double best_lower_bound = -std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    if (!(v2 > kZeroFraction * simplex.largest_squared_norm())) {
      result.intersecting = true;
      return result;
    }
    Vertex w;
    const double lo = lowest(obstacle, v, w.obstacle);
    const double hi = highest(own, v, w.own);
    w.w = obstacle.col(w.obstacle) - own.col(w.own);
    const double vw = lo - hi;
    const double lower_bound = vw / std::sqrt(v2);
    if (lower_bound > best_lower_bound) {
      best_lower_bound = lower_bound;
      result.direction = v;
    }
    if (v2 - vw <= kRelativeTolerance * v2 || simplex.contains(w)) break;
    simplex.push(w);
    Simplex feature;
    const Vec3 closer = closest_point(simplex, feature);
    if (feature.size == 4) {
      result.intersecting = true;
      return result;
    }
    const double closer2 = closer.squaredNorm();
    if (!(closer2 < v2)) break;
    v = closer;
    v2 = closer2;
    simplex = feature;
  }
  result.v = v;
  return result;
}

/// The bisector plane of the support values along `direction`, scaled so that every vertex meets
/// its +-1 inequality as evaluated in floating point; nullopt when the gap is below kMinimumGap
/// or a point is not finite.
std::optional<Plane> max_margin_plane(const Points& obstacle, const Points& own,
                                      const Vec3& direction) {
  const Vec3 n = direction.normalized();
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  double largest = 0.0;
  bool finite = true;
  for (Eigen::Index i = 0; i < obstacle.cols(); ++i) {
    const double value = n.dot(obstacle.col(i));
    finite = finite && std::isfinite(value);
    lo = std::min(lo, value);
    largest = std::max(largest, obstacle.col(i).cwiseAbs().maxCoeff());
  }
  for (Eigen::Index i = 0; i < own.cols(); ++i) {
    const double value = n.dot(own.col(i));
    finite = finite && std::isfinite(value);
    hi = std::max(hi, value);
    largest = std::max(largest, own.col(i).cwiseAbs().maxCoeff());
  }
  if (!finite) return std::nullopt;
  const double centre = 0.5 * (lo + hi);
  // A bound on the rounding of one n.x + c (and of lo, hi themselves), in units of the unit normal.
  const double rounding =
      4.0 * std::numeric_limits<double>::epsilon() * (n.lpNorm<1>() * largest + std::abs(centre));
  const double usable_gap = (lo - hi) - 8.0 * rounding;
  if (!(usable_gap > Separator::kMinimumGap)) return std::nullopt;
  const double scale = 2.0 / usable_gap;
  return Plane{scale * n, -scale * centre};
}

}  // namespace

std::optional<Plane> Separator::separate(const Points& obstacle, const Points& own) {
  ++calls_;
  const GjkResult result = gjk(obstacle, own);
  if (result.intersecting) return std::nullopt;
  return max_margin_plane(obstacle, own, result.direction);
}

bool Separator::apart(const Points& obstacle, const Points& own) {
  if (obstacle.cols() > 0 && own.cols() > 0 && obstacle.allFinite() && own.allFinite()) {
    const Eigen::AlignedBox3d a = bounding_box(obstacle);
    const Eigen::AlignedBox3d b = bounding_box(own);
    const double farthest =
        std::max({a.min().cwiseAbs().maxCoeff(), a.max().cwiseAbs().maxCoeff(),
                  b.min().cwiseAbs().maxCoeff(), b.max().cwiseAbs().maxCoeff()});
    if (farthest <= kBoxGapCoordinates && boxes_apart(a, b)) return true;
  }
  return separate(obstacle, own).has_value();
}

double Separator::distance(const Points& obstacle, const Points& own) {
  ++calls_;
  const GjkResult result = gjk(obstacle, own);
  return result.intersecting ? 0.0 : result.v.norm();
}

}  // namespace foresight::mader
