// Cox-de Boor on polynomials. N_{i,0} is the indicator of the knot span, and
//   N_{i,q} = w_{i,q} N_{i,q-1} + (1 - w_{i+1,q}) N_{i+1,q-1}
// with w_{i,q} = (t - t_i) / (t_{i+q} - t_i)
// (a term with a zero-length denominator is zero). Restricted to one span every N is a polynomial
// in u, so the recursion runs on coefficient vectors: each step multiplies by a linear factor.
#include "spline/clamped_bspline.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace foresight::planners::detail {
namespace {

using Polynomial = Eigen::VectorXd;  // ascending powers of u

/// (offset + slope u) * p / scale, keeping the degree bound of p's storage (the top coefficient
/// of p is zero whenever this is called: N_{i,q-1} has degree q - 1 < degree).
Polynomial times_linear(const Polynomial& p, double offset, double slope, double scale) {
  Polynomial result = offset * p;
  result.tail(p.size() - 1) += slope * p.head(p.size() - 1);
  return result / scale;
}

}  // namespace

std::vector<double> clamped_uniform_knots(int degree, int num_segments) {
  if (degree < 0 || num_segments < 1)
    throw std::invalid_argument(
        "clamped_uniform_knots: need degree >= 0 and num_segments >= 1, got " +
        std::to_string(degree) + " and " + std::to_string(num_segments));
  std::vector<double> knots(static_cast<std::size_t>(degree), 0.0);
  for (int k = 0; k <= num_segments; ++k) knots.push_back(k);
  knots.insert(knots.end(), static_cast<std::size_t>(degree), static_cast<double>(num_segments));
  return knots;
}

Eigen::MatrixXd clamped_segment_basis(int degree, int num_segments, int segment) {
  const std::vector<double> t = clamped_uniform_knots(degree, num_segments);
  if (segment < 0 || segment >= num_segments)
    throw std::invalid_argument("clamped_segment_basis: segment " + std::to_string(segment) +
                                " is outside [0, " + std::to_string(num_segments - 1) + "]");
  const int span = segment + degree;  // t[span] = segment, t[span + 1] = segment + 1
  const int functions = static_cast<int>(t.size()) - 1;
  const auto knot = [&t](int i) { return t[static_cast<std::size_t>(i)]; };
  // On the span, t = segment + u, so (t - t_i) = (segment - t_i) + u and (t_k - t) = (t_k -
  // segment) - u.
  const double origin = segment;

  std::vector<Polynomial> n(static_cast<std::size_t>(functions), Polynomial::Zero(degree + 1));
  n[static_cast<std::size_t>(span)](0) = 1.0;
  for (int q = 1; q <= degree; ++q) {
    std::vector<Polynomial> next(static_cast<std::size_t>(functions - q),
                                 Polynomial::Zero(degree + 1));
    for (int i = 0; i < functions - q; ++i) {
      Polynomial& out = next[static_cast<std::size_t>(i)];
      const double rise = knot(i + q) - knot(i);
      if (rise > 0.0)
        out += times_linear(n[static_cast<std::size_t>(i)], origin - knot(i), 1.0, rise);
      const double fall = knot(i + q + 1) - knot(i + 1);
      if (fall > 0.0)
        out +=
            times_linear(n[static_cast<std::size_t>(i + 1)], knot(i + q + 1) - origin, -1.0, fall);
    }
    n = std::move(next);
  }

  Eigen::MatrixXd basis(degree + 1, degree + 1);
  for (int r = 0; r <= degree; ++r)
    basis.row(r) = n[static_cast<std::size_t>(segment + r)].transpose();
  return basis;
}

}  // namespace foresight::planners::detail
