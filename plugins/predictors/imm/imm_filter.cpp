#include "imm/imm_filter.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/forecast_grid.hpp"
#include "common/measurement_screen.hpp"
#include "kf_cv/cholesky3.hpp"
#include "kf_cv/covariance_guard.hpp"
#include "kf_cv/kf_cv_filter.hpp"

namespace foresight::imm {
namespace {

using kf_cv::Cholesky3;

/// Zeroes the components `model` does not own: what the model says about them.
void project(ModeBelief& belief, MotionModel model) {
  const StateVector owned = owned_components(model);
  belief.mean = belief.mean.cwiseProduct(owned);
  belief.covariance.array() *= (owned * owned.transpose()).array();
}

/// How many leading components of [p, v, a, omega] hold everything `model` owns: cv and ca own a
/// prefix (6 and 9), ct owns p, v and omega (all 10). The rest of a mode's covariance is zero, so
/// the mixing and the products below work on that leading block only.
constexpr int leading_size(MotionModel model) {
  return model == MotionModel::cv ? 6 : model == MotionModel::ca ? 9 : kStateSize;
}

template <int N>
void mix_covariance_leading(const std::array<ModeBelief, kMaxModes>& modes, const Mixing& mixing,
                            Eigen::Index j, ModeBelief& start) {
  for (Eigen::Index i = 0; i < mixing.weights.rows(); ++i) {
    const double w = mixing.weights(i, j);
    if (w == 0.0) continue;
    const ModeBelief& mode = modes[static_cast<std::size_t>(i)];
    const Eigen::Matrix<double, N, 1> spread = (mode.mean - start.mean).template head<N>();
    start.covariance.template topLeftCorner<N, N>() +=
        w * (mode.covariance.template topLeftCorner<N, N>() + spread * spread.transpose());
  }
}

/// Mode j's starting point: the mixture of all modes under column j of the mixing weights.
ModeBelief mixed_start(const std::array<ModeBelief, kMaxModes>& modes, const Mixing& mixing,
                       Eigen::Index j, MotionModel model) {
  ModeBelief start;
  for (Eigen::Index i = 0; i < mixing.weights.rows(); ++i)
    start.mean += mixing.weights(i, j) * modes[static_cast<std::size_t>(i)].mean;
  switch (leading_size(model)) {
    case 6: mix_covariance_leading<6>(modes, mixing, j, start); break;
    case 9: mix_covariance_leading<9>(modes, mixing, j, start); break;
    default: mix_covariance_leading<kStateSize>(modes, mixing, j, start); break;
  }
  project(start, model);
  return start;
}

template <int N>
void predict_leading(ModeBelief& belief, const Transition& t) {
  using Block = Eigen::Matrix<double, N, N>;
  const Block f = t.jacobian.template topLeftCorner<N, N>();
  // Coefficient-wise products: for blocks this small Eigen's blocked (GEMM) path costs more than
  // the arithmetic.
  const Block fp = f.lazyProduct(belief.covariance.template topLeftCorner<N, N>());
  const Block p = fp.lazyProduct(f.transpose()) + t.noise.template topLeftCorner<N, N>();
  belief.mean = t.mean;
  belief.covariance.template topLeftCorner<N, N>() = 0.5 * (p + p.transpose());
}

void predict(ModeBelief& belief, MotionModel model, double dt, const ProcessNoiseDensities& q) {
  const Transition t = propagate(model, belief.mean, dt, q);
  switch (leading_size(model)) {
    case 6: predict_leading<6>(belief, t); break;
    case 9: predict_leading<9>(belief, t); break;
    default: predict_leading<kStateSize>(belief, t); break;
  }
}

struct ModeInnovation {
  Vec3 predicted = Vec3::Zero();  ///< H x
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

/// The Kalman update of one mode with H = [I 0], covariance in the Joseph form
/// (I - K H) P (I - K H)' + K R K' (as kf_cv's cv_update.hpp, on the mode's leading block).
template <int N>
void joseph_update_leading(ModeBelief& belief, const ModeInnovation& innovation, const Vec3& z,
                           const Mat3& noise) {
  using Block = Eigen::Matrix<double, N, N>;
  const Block p = belief.covariance.template topLeftCorner<N, N>();
  const Eigen::Matrix<double, 3, N> hp = p.template topRows<3>();
  const Eigen::Matrix<double, N, 3> gain = innovation.factor.solve(hp).transpose();
  belief.mean.template head<N>() += gain * (z - innovation.predicted);
  const Block kept = p - gain.lazyProduct(hp);  // (I - K H) P
  const Eigen::Matrix<double, N, 3> gain_r = gain * noise;
  const Block joseph = kept - kept.template leftCols<3>().lazyProduct(gain.transpose()) +
                       gain_r.lazyProduct(gain.transpose());
  belief.covariance.template topLeftCorner<N, N>() = 0.5 * (joseph + joseph.transpose());
}

void joseph_update(ModeBelief& belief, MotionModel model, const ModeInnovation& innovation,
                   const Vec3& z, const Mat3& noise) {
  switch (leading_size(model)) {
    case 6: joseph_update_leading<6>(belief, innovation, z, noise); break;
    case 9: joseph_update_leading<9>(belief, innovation, z, noise); break;
    default: joseph_update_leading<kStateSize>(belief, innovation, z, noise); break;
  }
}

/// kf_cv's repair, applied to the leading block (ct's, all 10 components, does not own a: those
/// zero rows and columns are padded with 1 on the diagonal while the block is checked).
template <int N>
bool guard_leading(ModeBelief& belief, MotionModel model) {
  const StateVector unowned = StateVector::Ones() - owned_components(model);
  Eigen::Matrix<double, N, N> padded = belief.covariance.template topLeftCorner<N, N>();
  padded.diagonal() += unowned.head<N>();
  if (!kf_cv::ensure_positive_definite<N>(padded)) return false;
  padded.diagonal() -= unowned.head<N>();
  belief.covariance.template topLeftCorner<N, N>() = padded;
  project(belief, model);
  return true;
}

bool guard(ModeBelief& belief, MotionModel model) {
  switch (leading_size(model)) {
    case 6: return guard_leading<6>(belief, model);
    case 9: return guard_leading<9>(belief, model);
    default: return guard_leading<kStateSize>(belief, model);
  }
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
    : options_(options), obstacle_(first.obstacle) {
  const std::optional<Mat3> noise = kf_cv::measurement_noise(options_.shared, first);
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
  for (std::size_t j = 0; j < mode_count(); ++j) {
    modes_[j] = start;
    project(modes_[j], options_.models[j]);
  }
  probabilities_ = options_.initial_probabilities;
  time_ = m.time;
  half_extent_ = m.half_extent;
  consecutive_outliers_ = 0;
}

UpdateOutcome ImmFilter::update(const Measurement& measurement) {
  if (const auto rejection = predictors::screen_measurement(measurement, obstacle_, time_))
    return counts_.record({*rejection});
  const std::optional<Mat3> noise = kf_cv::measurement_noise(options_.shared, measurement);
  if (!noise) return counts_.record({UpdateResult::rejected_invalid});

  const double dt = measurement.time - time_;
  const Vec3& z = measurement.position;
  const Mixing mixing = mix(options_.transition, probabilities_);
  std::array<ModeBelief, kMaxModes> priors;
  std::array<ModeInnovation, kMaxModes> innovations;
  for (std::size_t j = 0; j < mode_count(); ++j) {
    const MotionModel model = options_.models[j];
    priors[j] = mixed_start(modes_, mixing, static_cast<Eigen::Index>(j), model);
    predict(priors[j], model, dt, options_.process_noise);
    innovations[j] = innovation_of(priors[j], z, *noise);
    if (!innovations[j].factor.ok()) return counts_.record({UpdateResult::rejected_invalid});
  }
  bool valid = false;
  const double nis = mixture_nis(innovations, mixing.predicted, z, valid);
  if (!valid) return counts_.record({UpdateResult::rejected_invalid});

  // Written so that a NaN NIS counts as an outlier rather than slipping through the gate.
  if (!(nis <= options_.shared.gate_threshold)) {
    if (++consecutive_outliers_ <= options_.shared.max_consecutive_outliers)
      return counts_.record({UpdateResult::rejected_outlier, nis});
    start_from(measurement, *noise);
    return counts_.record({UpdateResult::reinitialised, nis});
  }

  consecutive_outliers_ = 0;
  ModeVector log_likelihoods(static_cast<Eigen::Index>(mode_count()));
  for (std::size_t j = 0; j < mode_count(); ++j) {
    joseph_update(priors[j], options_.models[j], innovations[j], z, *noise);
    if (guard(priors[j], options_.models[j])) ++covariance_repairs_;
    modes_[j] = priors[j];
    log_likelihoods(static_cast<Eigen::Index>(j)) = innovations[j].log_likelihood;
  }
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
    velocity += probabilities_(static_cast<Eigen::Index>(j)) * modes_[j].mean.segment<3>(kVelocity);
  const std::size_t steps = kf_cv::adaptive_horizon_steps(velocity.norm(), options_.shared);
  predictors::prepare_forecast(out, obstacle_, start, options_.shared.forecast_step, steps + 1,
                               half_extent_, options_.shared.margin);
  std::array<Vec3, kMaxModes> means;
  std::array<Mat3, kMaxModes> covariances;
  std::array<std::optional<CovarianceBlocks>, kMaxModes> blocks;
  for (std::size_t j = 0; j < mode_count(); ++j) blocks[j].emplace(modes_[j].covariance);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double tau = lead + static_cast<double>(k) * options_.shared.forecast_step;
    Vec3 mean = Vec3::Zero();
    for (std::size_t j = 0; j < mode_count(); ++j) {
      const PositionAhead ahead =
          position_ahead(options_.models[j], modes_[j].mean, tau, options_.process_noise);
      means[j] = ahead.mean;
      covariances[j] = ahead.covariance(*blocks[j]);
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
    state += probabilities_(static_cast<Eigen::Index>(j)) * modes_[j].mean.head<6>();
  Mat6 covariance = Mat6::Zero();
  for (std::size_t j = 0; j < mode_count(); ++j) {
    const Vec6 spread = modes_[j].mean.head<6>() - state;
    covariance += probabilities_(static_cast<Eigen::Index>(j)) *
                  (modes_[j].covariance.topLeftCorner<6, 6>() + spread * spread.transpose());
  }
  return {time_, state, 0.5 * (covariance + covariance.transpose())};
}

}  // namespace foresight::imm
