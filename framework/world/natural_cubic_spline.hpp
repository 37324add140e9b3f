// NaturalCubicSpline: the C2 interpolating cubic spline through 3-D samples at strictly increasing,
// possibly non-uniform times, with zero second derivative at both ends (the "natural" spline).
//
// It turns a file of sampled truth into a motion whose velocity is the spline's exact derivative.
// With two samples it is the straight line between them.
#pragma once

#include <cstddef>
#include <vector>

#include "foresight/types.hpp"

namespace foresight::detail {

class NaturalCubicSpline {
 public:
  /// `times` strictly increasing and finite, same length as `values`, at least two samples
  /// (std::invalid_argument otherwise: the samples file reader reports the file and line first).
  NaturalCubicSpline(std::vector<double> times, std::vector<Vec3> values);

  double first_time() const { return times_.front(); }
  double last_time() const { return times_.back(); }

  /// Defined on [first_time(), last_time()]; the caller decides what happens outside.
  Vec3 value(double t) const;
  Vec3 derivative(double t) const;

 private:
  /// Index i of the interval [times_[i], times_[i+1]] holding t (clamped to the ends).
  std::size_t interval(double t) const;

  std::vector<double> times_;
  std::vector<Vec3> values_;
  std::vector<Vec3> second_derivatives_;
};

}  // namespace foresight::detail
