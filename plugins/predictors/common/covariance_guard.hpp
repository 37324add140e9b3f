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

#include "cv_gaussian.hpp"

namespace foresight::predictors {

/// Relative floor on the eigenvalues of a repaired covariance.
inline constexpr double kEigenvalueFloor = 1e-10;

/// Repairs `covariance` if its Cholesky factorisation fails; returns whether it did. One rule for
/// every filter's covariance (kf_cv's 6 x 6, the IMM's owned blocks: 6, 7 and 9 components).
/// Defined and instantiated for exactly those sizes in covariance_guard.cpp: the eigensolver it
/// uses is among the costliest templates Eigen has to compile (seconds per size), and instantiated
/// in every filter that includes this header it made the IMM's update most of that file's compile
/// time. Another size is one more explicit instantiation there.
template <int N>
bool ensure_positive_definite(Eigen::Matrix<double, N, N>& covariance);
extern template bool ensure_positive_definite<6>(Eigen::Matrix<double, 6, 6>&);
extern template bool ensure_positive_definite<7>(Eigen::Matrix<double, 7, 7>&);
extern template bool ensure_positive_definite<9>(Eigen::Matrix<double, 9, 9>&);

/// The 6 x 6 case, the POF's covariance.
bool ensure_positive_definite(Mat6& covariance);

/// Whether a belief's covariance is numerically positive definite: the blocked Cholesky test, Ppp
/// and its Schur complement Pvv - Ppv' Ppp^-1 Ppv both factorise (3x3 work only).
bool is_positive_definite(const CvGaussian& belief);

/// The same repair for a belief's covariance blocks.
bool ensure_positive_definite(CvGaussian& belief);

}  // namespace foresight::predictors
