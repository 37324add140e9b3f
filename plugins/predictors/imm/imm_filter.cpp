#include "imm_filter.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "cholesky3.hpp"
#include "covariance_guard.hpp"
#include "filter_settings.hpp"
#include "foresight/forecast_grid.hpp"
#include "foresight/measurement_screen.hpp"
#include "mode_forecast.hpp"

namespace foresight::imm {
namespace {

using predictors::Cholesky3;

/// The components each model owns: cv and ca a prefix of [p, v, a, omega] (6 and 9), ct p, v and
/// omega (7), so the owned count names the model. The rest of a mode's mean and covariance is
/// zero, so the mixing, the prediction, the update and the guard gather the owned components into
/// a compact N x N block (position first in every one), work there, and write them back: ct's
/// products are 7 x 7 rather than 10 x 10. The gathers are fixed-size block copies (ct's: the
/// 6-component prefix and omega), not index lists, which Eigen copies element by element.
constexpr int kCvOwned = 6;
constexpr int kCaOwned = 9;
constexpr int kCtOwned = 7;
template <int N>
using Owned = std::integral_constant<int, N>;

/// work(Owned<N>{}) with `model`'s owned count N.
template <typename Work>
decltype(auto) with_owned(MotionModel model, Work&& work) {
  switch (model) {
    case MotionModel::cv:
      return work(Owned<kCvOwned>{});
    case MotionModel::ca:
      return work(Owned<kCaOwned>{});
    case MotionModel::ct:
      break;
  }
  return work(Owned<kCtOwned>{});
}

template <int N>
using Compact = Eigen::Matrix<double, N, N>;
template <int N>
using CompactVector = Eigen::Matrix<double, N, 1>;

template <int N>
CompactVector<N> gather(const StateVector& x, Owned<N>) {
  if constexpr (N == kCtOwned) {
    CompactVector<N> owned;
    owned << x.head<6>(), x(kTurnRate);
    return owned;
  } else {
    return x.head<N>();
  }
}

template <int N>
Compact<N> gather(const StateMatrix& p, Owned<N>) {
  if constexpr (N == kCtOwned) {
    Compact<N> owned;
    owned.template topLeftCorner<6, 6>() = p.topLeftCorner<6, 6>();
    owned.template topRightCorner<6, 1>() = p.block<6, 1>(0, kTurnRate);
    owned.template bottomLeftCorner<1, 6>() = p.block<1, 6>(kTurnRate, 0);
    owned(6, 6) = p(kTurnRate, kTurnRate);
    return owned;
  } else {
    return p.topLeftCorner<N, N>();
  }
}

template <int N>
void scatter(const CompactVector<N>& owned, StateVector& x) {
  if constexpr (N == kCtOwned) {
    x.head<6>() = owned.template head<6>();
    x(kTurnRate) = owned(6);
  } else {
    x.head<N>() = owned;
  }
}

template <int N>
void scatter(const Compact<N>& owned, StateMatrix& p) {
  if constexpr (N == kCtOwned) {
    p.topLeftCorner<6, 6>() = owned.template topLeftCorner<6, 6>();
    p.block<6, 1>(0, kTurnRate) = owned.template topRightCorner<6, 1>();
    p.block<1, 6>(kTurnRate, 0) = owned.template bottomLeftCorner<1, 6>();
    p(kTurnRate, kTurnRate) = owned(6, 6);
  } else {
    p.topLeftCorner<N, N>() = owned;
  }
}

/// `belief` with the components `model` does not own set to zero: what the model says about them.
ModeBelief projected(const ModeBelief& belief, MotionModel model) {
  return with_owned(model, [&](auto owned) {
    ModeBelief result;
    scatter(gather(belief.mean, owned), result.mean);
    scatter(gather(belief.covariance, owned), result.covariance);
    return result;
  });
}

/// Mode j's starting point: the mixture of all modes under column j of the mixing weights, on the
/// components mode j owns, written into `start`, which holds zeros on the others (mode j says
/// they are zero).
template <int N>
void mix_into(ModeBelief& start, const std::array<ModeBelief, kMaxModes>& modes,
              const Mixing& mixing, Eigen::Index j, Owned<N> owned) {
  std::array<CompactVector<N>, kMaxModes> means;
  CompactVector<N> mean = CompactVector<N>::Zero();
  for (Eigen::Index i = 0; i < mixing.weights.rows(); ++i) {
    const std::size_t mode = static_cast<std::size_t>(i);
    means[mode] = gather(modes[mode].mean, owned);
    mean += mixing.weights(i, j) * means[mode];
  }
  Compact<N> covariance = Compact<N>::Zero();
  for (Eigen::Index i = 0; i < mixing.weights.rows(); ++i) {
    const double w = mixing.weights(i, j);
    if (w == 0.0) continue;
    const std::size_t mode = static_cast<std::size_t>(i);
    const CompactVector<N> spread = means[mode] - mean;
    covariance += w * (gather(modes[mode].covariance, owned) + spread * spread.transpose());
  }
  scatter(mean, start.mean);
  scatter(covariance, start.covariance);
}

void mix_into(ModeBelief& start, const std::array<ModeBelief, kMaxModes>& modes,
              const Mixing& mixing, Eigen::Index j, MotionModel model) {
  with_owned(model, [&](auto owned) { mix_into(start, modes, mixing, j, owned); });
}

/// The EKF prediction F P F' + Q on the owned block (F and Q are zero outside it): ct's.
template <int N>
void predict_dense(ModeBelief& belief, const Transition& t, Owned<N> owned) {
  const Compact<N> f = gather(t.jacobian, owned);
  // Coefficient-wise products: for blocks this small Eigen's blocked (GEMM) path costs more than
  // the arithmetic.
  const Compact<N> fp = f.lazyProduct(gather(belief.covariance, owned));
  const Compact<N> p = fp.lazyProduct(f.transpose()) + gather(t.noise, owned);
  belief.mean = t.mean;
  scatter(Compact<N>(0.5 * (p + p.transpose())), belief.covariance);
}

/// The same for cv and ca, whose F is [I, tau I, tau^2/2 I; 0, I, tau I; 0, 0, I] (cv: the top
/// left 6 x 6) in 3 x 3 blocks that are multiples of I: F P adds multiples of P's lower block
/// rows to the upper ones, and (F P) F' does the same with the columns, O(N^2) work instead of
/// two dense N x N products.
template <int N>
void predict_linear(ModeBelief& belief, const Transition& t, double tau, Owned<N> owned) {
  static_assert(N == kCvOwned || N == kCaOwned, "cv owns 6 components, ca 9");
  const Compact<N> p = gather(belief.covariance, owned);
  Compact<N> fp = p;
  fp.template topRows<3>() += tau * p.template middleRows<3>(3);
  if constexpr (N == 9) {
    fp.template topRows<3>() += (0.5 * tau * tau) * p.template bottomRows<3>();
    fp.template middleRows<3>(3) += tau * p.template bottomRows<3>();
  }
  Compact<N> predicted = fp;
  predicted.template leftCols<3>() += tau * fp.template middleCols<3>(3);
  if constexpr (N == 9) {
    predicted.template leftCols<3>() += (0.5 * tau * tau) * fp.template rightCols<3>();
    predicted.template middleCols<3>(3) += tau * fp.template rightCols<3>();
  }
  predicted += gather(t.noise, owned);
  belief.mean = t.mean;
  scatter(Compact<N>(0.5 * (predicted + predicted.transpose())), belief.covariance);
}

void predict(ModeBelief& belief, MotionModel model, double dt, const ProcessNoiseDensities& q) {
  const Transition t = propagate(model, belief.mean, dt, q);
  switch (model) {
    case MotionModel::cv:
      predict_linear(belief, t, dt, Owned<kCvOwned>{});
      break;
    case MotionModel::ca:
      predict_linear(belief, t, dt, Owned<kCaOwned>{});
      break;
    case MotionModel::ct:
      predict_dense(belief, t, Owned<kCtOwned>{});
      break;
  }
}

struct ModeInnovation {
  Vec3 predicted = Vec3::Zero();   ///< H x
  Mat3 covariance = Mat3::Zero();  ///< S = H P H' + R
  Cholesky3 factor;
  double log_likelihood = 0.0;
};

ModeInnovation innovation_of(const ModeBelief& prior, const Vec3& z, const Mat3& noise) {
  ModeInnovation result;
  result.predicted = prior.mean.segment<3>(kPosition);
  result.covariance = prior.covariance.block<3, 3>(kPosition, kPosition) + noise;
  result.factor = Cholesky3(result.covariance);
  if (!result.factor.ok()) return result;
  const double nis = result.factor.solve_lower(Vec3(z - result.predicted)).squaredNorm();
  const double log_det = 2.0 * result.factor.matrix_l().diagonal().array().log().sum();
  result.log_likelihood = gaussian_log_likelihood(nis, log_det);
  return result;
}

/// Whether `a` has a Cholesky factor (every pivot positive and finite): the covariance guard's
/// test (covariance_guard.hpp), written out for a fixed size because Eigen's LLT takes its generic
/// path on these blocks, which made the test a tenth of the update. It factorises a = L D L' (L
/// unit lower), whose pivots D are the squares of the Cholesky factor's diagonal, so it needs no
/// square roots and one division per column: only the pivots' signs matter here. Only a block
/// that fails it goes on to predictors::ensure_positive_definite, which repeats Eigen's test
/// before it repairs anything.
template <int N>
bool factorises(const Eigen::Matrix<double, N, N>& a) {
  Eigen::Matrix<double, N, N> l = Eigen::Matrix<double, N, N>::Zero();   // L below the diagonal
  Eigen::Matrix<double, N, N> ld = Eigen::Matrix<double, N, N>::Zero();  // L D
  for (int j = 0; j < N; ++j) {
    double pivot = a(j, j);
    for (int k = 0; k < j; ++k) pivot -= ld(j, k) * l(j, k);
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double inverse = 1.0 / pivot;
    for (int i = j + 1; i < N; ++i) {
      double below = a(i, j);
      for (int k = 0; k < j; ++k) below -= ld(i, k) * l(j, k);
      ld(i, j) = below;
      l(i, j) = below * inverse;
    }
  }
  return true;
}

/// The Kalman update of one mode with H = [I 0] on its owned block, covariance in the Joseph form
/// (I - K H) P (I - K H)' + K R K' (as kf_cv's cv_update.hpp), then the covariance guard on
/// that block. Returns whether the guard had to repair it.
template <int N>
bool correct(ModeBelief& belief, const ModeInnovation& innovation, const Vec3& z, const Mat3& noise,
             Owned<N> owned) {
  const Compact<N> p = gather(belief.covariance, owned);
  const Eigen::Matrix<double, 3, N> hp = p.template topRows<3>();
  const Eigen::Matrix<double, N, 3> gain = innovation.factor.solve(hp).transpose();
  scatter(CompactVector<N>(gather(belief.mean, owned) + gain * (z - innovation.predicted)),
          belief.mean);
  const Compact<N> kept = p - gain.lazyProduct(hp);  // (I - K H) P
  // (I - K H) P (I - K H)' + K R K' = kept - (kept H' - K R) K', one product with K'.
  const Eigen::Matrix<double, N, 3> kept_h_minus_kr = kept.template leftCols<3>() - gain * noise;
  const Compact<N> joseph = kept - kept_h_minus_kr.lazyProduct(gain.transpose());
  Compact<N> updated = 0.5 * (joseph + joseph.transpose());
  const bool repaired = !factorises(updated) && predictors::ensure_positive_definite<N>(updated);
  scatter(updated, belief.covariance);
  return repaired;
}

bool correct(ModeBelief& belief, MotionModel model, const ModeInnovation& innovation, const Vec3& z,
             const Mat3& noise) {
  return with_owned(model,
                    [&](auto owned) { return correct(belief, innovation, z, noise, owned); });
}

/// The moment-matched mixture of the modes' predicted measurements and its NIS.
double mixture_nis(const std::array<ModeInnovation, kMaxModes>& innovations,
                   const ModeVector& weights, const Vec3& z, bool& valid) {
  Vec3 mean = Vec3::Zero();
  for (Eigen::Index j = 0; j < weights.size(); ++j)
    mean += weights(j) * innovations[static_cast<std::size_t>(j)].predicted;
  Mat3 covariance = Mat3::Zero();
  for (Eigen::Index j = 0; j < weights.size(); ++j) {
    const ModeInnovation& mode = innovations[static_cast<std::size_t>(j)];
    const Vec3 spread = mode.predicted - mean;
    covariance += weights(j) * (mode.covariance + spread * spread.transpose());
  }
  const Cholesky3 factor(covariance);
  valid = factor.ok();
  return valid ? factor.solve_lower(Vec3(z - mean)).squaredNorm() : 0.0;
}

}  // namespace

ImmFilter::ImmFilter(const ImmOptions& options, const Measurement& first)
    : options_(options),
      obstacle_(first.obstacle),
      gate_(options.shared.gate_threshold, options.shared.max_consecutive_outliers) {
  const std::optional<Mat3> noise = predictors::measurement_noise(options_.shared, first);
  if (!noise)
    throw std::invalid_argument(
        "imm: the first measurement of obstacle " + std::to_string(first.obstacle) +
        " has no usable noise covariance R (it carries none and measurement_variance is empty, or "
        "it is not positive definite); the filter cannot start from it");
  start_from(first, *noise);
}

void ImmFilter::start_from(const Measurement& m, const Mat3& noise) {
  ModeBelief start;
  start.mean.segment<3>(kPosition) = m.position;
  start.covariance.block<3, 3>(kPosition, kPosition) = noise;
  const double sv = options_.shared.initial_velocity_sigma;
  const double sa = options_.initial_acceleration_sigma;
  const double sw = options_.initial_turn_rate_sigma;
  start.covariance.diagonal().segment<3>(kVelocity).setConstant(sv * sv);
  start.covariance.diagonal().segment<3>(kAcceleration).setConstant(sa * sa);
  start.covariance(kTurnRate, kTurnRate) = sw * sw;
  for (std::size_t j = 0; j < mode_count(); ++j)
    beliefs_[current_][j] = projected(start, options_.models[j]);
  probabilities_ = options_.initial_probabilities;
  time_ = m.time;
  half_extent_ = m.half_extent;
  gate_.reset();
}

UpdateOutcome ImmFilter::update(const Measurement& measurement) {
  if (const auto rejection = screen_measurement(measurement, obstacle_, time_))
    return counts_.record({*rejection});
  const std::optional<Mat3> noise = predictors::measurement_noise(options_.shared, measurement);
  if (!noise) return counts_.record({UpdateResult::rejected_invalid});

  const double dt = measurement.time - time_;
  const Vec3& z = measurement.position;
  const Mixing mixing = mix(options_.transition, probabilities_);
  std::array<ModeBelief, kMaxModes>& priors = beliefs_[1 - current_];
  std::array<ModeInnovation, kMaxModes> innovations;
  for (std::size_t j = 0; j < mode_count(); ++j) {
    const MotionModel model = options_.models[j];
    mix_into(priors[j], modes(), mixing, static_cast<Eigen::Index>(j), model);
    predict(priors[j], model, dt, options_.process_noise);
    innovations[j] = innovation_of(priors[j], z, *noise);
    if (!innovations[j].factor.ok()) return counts_.record({UpdateResult::rejected_invalid});
  }
  bool valid = false;
  const double nis = mixture_nis(innovations, mixing.predicted, z, valid);
  if (!valid) return counts_.record({UpdateResult::rejected_invalid});

  const UpdateResult verdict = gate_.judge(nis);
  if (verdict == UpdateResult::rejected_outlier) return counts_.record({verdict, nis});
  if (verdict == UpdateResult::reinitialised) {
    start_from(measurement, *noise);
    return counts_.record({verdict, nis});
  }

  ModeVector log_likelihoods(static_cast<Eigen::Index>(mode_count()));
  for (std::size_t j = 0; j < mode_count(); ++j) {
    if (correct(priors[j], options_.models[j], innovations[j], z, *noise)) ++covariance_repairs_;
    log_likelihoods(static_cast<Eigen::Index>(j)) = innovations[j].log_likelihood;
  }
  current_ = 1 - current_;
  probabilities_ = posterior_probabilities(mixing.predicted, log_likelihoods);
  time_ = measurement.time;
  half_extent_ = measurement.half_extent;
  return counts_.record({UpdateResult::accepted, nis});
}

void ImmFilter::forecast(double now, Forecast& out) const {
  // Like kf_cv, no retrodiction: a `now` before the last update forecasts from that update.
  const double start = std::max(now, time_);
  const double lead = start - time_;
  Vec3 velocity = Vec3::Zero();
  for (std::size_t j = 0; j < mode_count(); ++j)
    velocity +=
        probabilities_(static_cast<Eigen::Index>(j)) * modes()[j].mean.segment<3>(kVelocity);
  const std::size_t steps = predictors::adaptive_horizon_steps(velocity.norm(), options_.shared);
  prepare_forecast(out, obstacle_, start, options_.shared.forecast_step, steps + 1, half_extent_,
                   options_.shared.margin);
  std::array<std::optional<ModeForecast>, kMaxModes> ahead;
  for (std::size_t j = 0; j < mode_count(); ++j) {
    ahead[j].emplace(options_.models[j], modes()[j].mean, modes()[j].covariance,
                     options_.process_noise);
    ahead[j]->start_grid(lead, options_.shared.forecast_step);
  }
  std::array<Vec3, kMaxModes> means;
  std::array<Mat3, kMaxModes> covariances;
  for (std::size_t k = 0; k <= steps; ++k) {
    Vec3 mean = Vec3::Zero();
    for (std::size_t j = 0; j < mode_count(); ++j) {
      ahead[j]->next(means[j], covariances[j]);
      mean += probabilities_(static_cast<Eigen::Index>(j)) * means[j];
    }
    Mat3 covariance = Mat3::Zero();
    for (std::size_t j = 0; j < mode_count(); ++j) {
      const Vec3 spread = means[j] - mean;
      covariance += probabilities_(static_cast<Eigen::Index>(j)) *
                    (covariances[j] + spread * spread.transpose());
    }
    out.means[k] = mean;
    out.covariances[k] = 0.5 * (covariance + covariance.transpose());
  }
}

TrackEstimate ImmFilter::estimate() const {
  Vec6 state = Vec6::Zero();
  for (std::size_t j = 0; j < mode_count(); ++j)
    state += probabilities_(static_cast<Eigen::Index>(j)) * modes()[j].mean.head<6>();
  Mat6 covariance = Mat6::Zero();
  for (std::size_t j = 0; j < mode_count(); ++j) {
    const Vec6 spread = modes()[j].mean.head<6>() - state;
    covariance += probabilities_(static_cast<Eigen::Index>(j)) *
                  (modes()[j].covariance.topLeftCorner<6, 6>() + spread * spread.transpose());
  }
  return {time_, state, 0.5 * (covariance + covariance.transpose())};
}

}  // namespace foresight::imm
