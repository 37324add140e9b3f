// Cholesky3: the Cholesky factorisation A = L L' of a 3x3 symmetric positive definite matrix, and
// solves with it, written out for the 3x3 case.
//
// The filters (kf_cv, imm) factorise S (and check R and P) on every measurement of every obstacle.
// Eigen's LLT
// takes its generic path even for a fixed 3x3 matrix (an unblocked loop and a general triangular
// solver), which made the factorisation and the gain solve most of the update's cost. Unrolled,
// they are a few dozen flops.
#pragma once

#include <cmath>

#include "foresight/types.hpp"

namespace foresight::predictors {

class Cholesky3 {
 public:
  Cholesky3() = default;

  /// Factorises `a`, reading its lower triangle. ok() is false, and nothing else meaningful, when
  /// a pivot is not positive (or not finite): `a` is not numerically positive definite.
  explicit Cholesky3(const Mat3& a) {
    const double d0 = a(0, 0);
    if (!(d0 > 0.0) || !std::isfinite(d0)) return;
    l00_ = std::sqrt(d0);
    l10_ = a(1, 0) / l00_;
    l20_ = a(2, 0) / l00_;
    const double d1 = a(1, 1) - l10_ * l10_;
    if (!(d1 > 0.0) || !std::isfinite(d1)) return;
    l11_ = std::sqrt(d1);
    l21_ = (a(2, 1) - l20_ * l10_) / l11_;
    const double d2 = a(2, 2) - l20_ * l20_ - l21_ * l21_;
    if (!(d2 > 0.0) || !std::isfinite(d2)) return;
    l22_ = std::sqrt(d2);
    ok_ = true;
  }

  bool ok() const { return ok_; }

  /// L^-1 b, column by column.
  template <int Cols>
  Eigen::Matrix<double, 3, Cols> solve_lower(const Eigen::Matrix<double, 3, Cols>& b) const {
    Eigen::Matrix<double, 3, Cols> y;
    y.row(0) = b.row(0) / l00_;
    y.row(1) = (b.row(1) - l10_ * y.row(0)) / l11_;
    y.row(2) = (b.row(2) - l20_ * y.row(0) - l21_ * y.row(1)) / l22_;
    return y;
  }

  /// A^-1 b = L'^-1 L^-1 b.
  template <int Cols>
  Eigen::Matrix<double, 3, Cols> solve(const Eigen::Matrix<double, 3, Cols>& b) const {
    const Eigen::Matrix<double, 3, Cols> y = solve_lower(b);
    Eigen::Matrix<double, 3, Cols> x;
    x.row(2) = y.row(2) / l22_;
    x.row(1) = (y.row(1) - l21_ * x.row(2)) / l11_;
    x.row(0) = (y.row(0) - l10_ * x.row(1) - l20_ * x.row(2)) / l00_;
    return x;
  }

  Mat3 matrix_l() const {
    Mat3 l;
    l << l00_, 0.0, 0.0, l10_, l11_, 0.0, l20_, l21_, l22_;
    return l;
  }

 private:
  double l00_ = 0.0, l10_ = 0.0, l11_ = 0.0, l20_ = 0.0, l21_ = 0.0, l22_ = 0.0;
  bool ok_ = false;
};

}  // namespace foresight::predictors
