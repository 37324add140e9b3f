// The guard that keeps a track filter's covariance positive definite (kf_cv's POF, the IMM's
// modes).
//
// The Joseph-form update and the prediction keep P symmetric positive definite in exact arithmetic
// and, with the symmetrisation they apply, in practice. If rounding ever defeats them (a Cholesky
// factorisation of P fails), the guard replaces P by the nearest symmetric matrix, in the
// Frobenius norm, whose eigenvalues are at least kEigenvalueFloor times the largest (Higham 1988:
// clip the eigenvalues). That is the smallest change that makes the filter usable again; the
// filter counts every repair so that a test or a log shows it happened.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

#include "cv_gaussian.hpp"

namespace foresight::predictors {

/// Relative floor on the eigenvalues of a repaired covariance.
inline constexpr double kEigenvalueFloor = 1e-10;

/// Repairs `covariance` if its Cholesky factorisation fails; returns whether it did. For any fixed
/// size, so that every filter (the IMM's modes too) repairs its covariance by the same rule.
template <int N>
bool ensure_positive_definite(Eigen::Matrix<double, N, N>& covariance) {
  using Matrix = Eigen::Matrix<double, N, N>;
  if (Eigen::LLT<Matrix>(covariance).info() == Eigen::Success) return false;
  const Eigen::SelfAdjointEigenSolver<Matrix> solver(0.5 * (covariance + covariance.transpose()));
  const double largest =
      std::max(solver.eigenvalues().maxCoeff(), std::numeric_limits<double>::min());
  const Eigen::Matrix<double, N, 1> clipped =
      solver.eigenvalues().cwiseMax(kEigenvalueFloor * largest);
  const Matrix repaired =
      solver.eigenvectors() * clipped.asDiagonal() * solver.eigenvectors().transpose();
  covariance = 0.5 * (repaired + repaired.transpose());
  return true;
}

/// The 6 x 6 case, the POF's covariance.
bool ensure_positive_definite(Mat6& covariance);

/// Whether a belief's covariance is numerically positive definite: the blocked Cholesky test, Ppp
/// and its Schur complement Pvv - Ppv' Ppp^-1 Ppv both factorise (3x3 work only).
bool is_positive_definite(const CvGaussian& belief);

/// The same repair for a belief's covariance blocks.
bool ensure_positive_definite(CvGaussian& belief);

}  // namespace foresight::predictors
