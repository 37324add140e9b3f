// The guard that keeps the POF's covariance positive definite.
//
// The Joseph-form update and the prediction keep P symmetric positive definite in exact arithmetic
// and, with the symmetrisation they apply, in practice. If rounding ever defeats them (a Cholesky
// factorisation of P fails), the guard replaces P by the nearest symmetric matrix, in the
// Frobenius norm, whose eigenvalues are at least kEigenvalueFloor times the largest (Higham 1988:
// clip the eigenvalues). That is the smallest change that makes the filter usable again; the
// filter counts every repair so that a test or a log shows it happened.
#pragma once

#include "kf_cv/cv_gaussian.hpp"

namespace foresight::kf_cv {

/// Relative floor on the eigenvalues of a repaired covariance.
inline constexpr double kEigenvalueFloor = 1e-10;

/// Repairs `covariance` if its Cholesky factorisation fails; returns whether it did.
bool ensure_positive_definite(Mat6& covariance);

/// Whether a belief's covariance is numerically positive definite: the blocked Cholesky test, Ppp
/// and its Schur complement Pvv - Ppv' Ppp^-1 Ppv both factorise (3x3 work only).
bool is_positive_definite(const CvGaussian& belief);

/// The same repair for a belief's covariance blocks.
bool ensure_positive_definite(CvGaussian& belief);

}  // namespace foresight::kf_cv
