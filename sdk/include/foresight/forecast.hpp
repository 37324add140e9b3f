// Forecast: a predictor's statement of where one obstacle will be, with its uncertainty.
//
// This is the paper's pi_hat_m(t) with P_m(t): mean positions and 3x3 position covariances on a
// uniform time grid from `start_time` (k = 0 is the estimate at the planning time, q_hat(t|t)) to
// the horizon the predictor chose. Between grid points the mean and covariance are interpolated
// linearly: exact for a constant-velocity mean, and conservative for the CV covariance, which is
// convex in time. Outside the grid the end values are held, so a planner that looks past
// end_time() sees the obstacle standing at its last forecast position: predictors choose their
// horizon (kf_cv's t_plan) to cover the planners' plans.
//
// Planners inflate the obstacle by `inflation_radius_at(t)` = margin + sqrt(lambda_max(P_pos(t)))
// (the POF+MADER rule, section IV-C) on top of its box half-extent and their own radius, or per
// axis by `inflation_half_widths_at(t)` = margin + sqrt(P_ii(t)), the box around the 1-sigma
// ellipsoid (mader's default: narrower where the covariance is anisotropic).
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "foresight/types.hpp"

namespace foresight {

struct Forecast {
  ObstacleId obstacle = 0;
  double start_time = 0.0;
  double step = 0.1;                ///< seconds between grid points, > 0
  std::vector<Vec3> means;          ///< means[k] at start_time + k * step
  std::vector<Mat3> covariances;    ///< position covariance at the same times
  Vec3 half_extent = Vec3::Zero();  ///< the obstacle's box half-size (metres per axis)
  double margin = 0.0;              ///< eps of the inflation rule (metres)

  std::size_t size() const { return means.size(); }
  double time_at(std::size_t k) const { return start_time + static_cast<double>(k) * step; }
  double end_time() const { return means.empty() ? start_time : time_at(means.size() - 1); }

  Vec3 mean_at(double t) const {
    const auto [k, w] = bracket(t);
    return w == 0.0 ? means[k] : ((1.0 - w) * means[k] + w * means[k + 1]).eval();
  }

  Mat3 covariance_at(double t) const {
    const auto [k, w] = bracket(t);
    return w == 0.0 ? covariances[k] : ((1.0 - w) * covariances[k] + w * covariances[k + 1]).eval();
  }

  /// margin + sqrt of the largest eigenvalue of the position covariance at grid point k.
  double inflation_radius(std::size_t k) const {
    return margin + std::sqrt(largest_eigenvalue(covariances[k]));
  }

  /// margin + the standard deviation of each axis at t, sqrt(P_ii(t)): the half-widths of the
  /// smallest axis-aligned box around the 1-sigma ellipsoid {x : x' P^-1 x <= 1}. No wider than
  /// inflation_radius_at(t) on any axis, and much narrower on the axes an obstacle does not
  /// manoeuvre along when P is anisotropic.
  Vec3 inflation_half_widths_at(double t) const {
    return Vec3::Constant(margin) + covariance_at(t).diagonal().cwiseMax(0.0).cwiseSqrt();
  }

  double inflation_radius_at(double t) const {
    return margin + std::sqrt(largest_eigenvalue(covariance_at(t)));
  }

  static double largest_eigenvalue(const Mat3& covariance) {
    Eigen::SelfAdjointEigenSolver<Mat3> solver;
    solver.computeDirect(covariance, Eigen::EigenvaluesOnly);
    return std::max(0.0, solver.eigenvalues()(2));
  }

 private:
  /// Grid index k and weight w in [0, 1) with t = (1 - w) t_k + w t_{k+1}; clamped at the ends.
  std::pair<std::size_t, double> bracket(double t) const {
    const std::size_t last = means.size() - 1;
    const double s = (t - start_time) / step;
    if (!(s > 0.0)) return {0, 0.0};
    if (s >= static_cast<double>(last)) return {last, 0.0};
    const auto k = static_cast<std::size_t>(s);
    return {k, s - static_cast<double>(k)};
  }
};

}  // namespace foresight
