#include "imm_options.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>

#include "foresight/errors.hpp"

namespace foresight::imm {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

ModeMatrix transition_of(const std::vector<double>& values, double persistence, Eigen::Index n) {
  ModeMatrix transition(n, n);
  if (values.empty()) {
    const double switching = n > 1 ? (1.0 - persistence) / static_cast<double>(n - 1) : 0.0;
    transition.setConstant(switching);
    transition.diagonal().setConstant(n > 1 ? persistence : 1.0);
    return transition;
  }
  if (values.size() != static_cast<std::size_t>(n * n))
    throw ConfigurationError("imm: transition_matrix has " + std::to_string(values.size()) +
                             " entries; with " + std::to_string(n) + " models it needs " +
                             std::to_string(n * n) + " (row-major, row i = from model i), or [] " +
                             "for mode_persistence on the diagonal");
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      transition(i, j) = values[static_cast<std::size_t>(i * n + j)];
  if (const std::string problem = transition_matrix_problem(transition); !problem.empty())
    throw ConfigurationError("imm: transition_matrix is not a Markov transition matrix: " +
                             problem);
  return transition;
}

ModeVector initial_probabilities_of(const std::vector<double>& values, Eigen::Index n) {
  if (values.empty()) return ModeVector::Constant(n, 1.0 / static_cast<double>(n));
  if (values.size() != static_cast<std::size_t>(n))
    throw ConfigurationError("imm: initial_mode_probabilities has " +
                             std::to_string(values.size()) + " entries for " + std::to_string(n) +
                             " models; give one per model or []");
  const double sum = std::accumulate(values.begin(), values.end(), 0.0);
  if (std::abs(sum - 1.0) > kRowSumTolerance)
    throw ConfigurationError("imm: initial_mode_probabilities sum to " + std::to_string(sum) +
                             "; they must sum to 1");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), n);
}

}  // namespace

std::vector<MotionModel> parse_models(const std::string& text) {
  if (trimmed(text).empty())
    throw ConfigurationError("imm: models is empty; name at least one of cv, ca, ct");
  std::vector<MotionModel> models;
  std::istringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    name = trimmed(name);
    MotionModel model;
    if (name == "cv")
      model = MotionModel::cv;
    else if (name == "ca")
      model = MotionModel::ca;
    else if (name == "ct")
      model = MotionModel::ct;
    else
      throw ConfigurationError(
          "imm: models names '" + name +
          "'; allowed: a comma-separated list of cv, ca, ct, e.g. \"cv, ca, ct\"");
    if (std::find(models.begin(), models.end(), model) != models.end())
      throw ConfigurationError("imm: models names '" + name + "' twice; name each model once");
    models.push_back(model);
  }
  return models;
}

std::string format_models(const std::vector<MotionModel>& models) {
  std::string text;
  for (std::size_t i = 0; i < models.size(); ++i)
    text += std::string(i ? ", " : "") + to_string(models[i]);
  return text;
}

ParamBinding<ImmOptions> imm_parameters() {
  ParamBinding<ImmOptions> p;
  p.add_parsed("models", &ImmOptions::models, parse_models, format_models,
               "the IMM's motion models, a comma-separated subset of cv (constant velocity), ca "
               "(constant acceleration), ct (horizontal coordinated turn)");
  p.add("transition_matrix", &ImmOptions::transition_matrix,
        "Markov matrix per measurement, row-major, entry (i, j) = P(model j next | model i now), "
        "rows sum to 1; [] = mode_persistence on the diagonal, the rest shared equally")
      .sizes({0, 1, 4, 9})
      .at_least(0.0)
      .at_most(1.0);
  p.add("mode_persistence", &ImmOptions::mode_persistence,
        "with transition_matrix []: probability of staying in a model from one measurement to the "
        "next")
      .greater_than(0.0)
      .at_most(1.0);
  p.add("initial_mode_probabilities", &ImmOptions::initial_mode_probabilities,
        "probability of each model at the first measurement, in the order of models; [] = equal")
      .sizes({0, 1, 2, 3})
      .at_least(0.0)
      .at_most(1.0);
  p.add("accel_noise_density",
        member(&ImmOptions::process_noise, &ProcessNoiseDensities::cv_acceleration),
        "q_cv: white-noise acceleration PSD of the constant-velocity mode (as kf_cv's q; smaller "
        "by default, since the ca and ct modes take the manoeuvres)")
      .greater_than(0.0)
      .at_most(1e6)
      .in("m^2/s^3");
  predictors::add_filter_settings(p, &ImmOptions::shared);
  p.add("ca_jerk_density", member(&ImmOptions::process_noise, &ProcessNoiseDensities::ca_jerk),
        "q_ca: white-noise jerk PSD of the constant-acceleration mode")
      .greater_than(0.0)
      .at_most(1e6)
      .in("m^2/s^5");
  p.add("ct_accel_noise_density",
        member(&ImmOptions::process_noise, &ProcessNoiseDensities::ct_acceleration),
        "q_ct: white-noise acceleration PSD of the coordinated-turn mode")
      .greater_than(0.0)
      .at_most(1e6)
      .in("m^2/s^3");
  p.add("ct_turn_rate_density",
        member(&ImmOptions::process_noise, &ProcessNoiseDensities::ct_turn_rate),
        "q_omega: white-noise PSD of the coordinated-turn mode's turn rate")
      .greater_than(0.0)
      .at_most(1e6)
      .in("rad^2/s^3");
  p.add("initial_acceleration_sigma", &ImmOptions::initial_acceleration_sigma,
        "sigma_a0: standard deviation of the unknown initial acceleration per axis (ca)")
      .greater_than(0.0)
      .at_most(1e4)
      .in("m/s^2");
  p.add("initial_turn_rate_sigma", &ImmOptions::initial_turn_rate_sigma,
        "sigma_omega0: standard deviation of the unknown initial turn rate (ct)")
      .greater_than(0.0)
      .at_most(100.0)
      .in("rad/s");
  return p;
}

ImmOptions imm_options(const Params& params) {
  ImmOptions options = imm_parameters().read(params);
  predictors::complete_filter_settings(options.shared, "imm");
  const auto n = static_cast<Eigen::Index>(options.models.size());
  options.transition = transition_of(options.transition_matrix, options.mode_persistence, n);
  options.initial_probabilities = initial_probabilities_of(options.initial_mode_probabilities, n);
  return options;
}

}  // namespace foresight::imm
