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

ParamSchema imm_parameters() {
  ParamSchema schema;
  schema.add(
      ParamSpec::text("models", "cv, ca, ct",
                      "the IMM's motion models, a comma-separated subset of cv (constant "
                      "velocity), ca (constant acceleration), ct (horizontal coordinated turn)"));
  schema.add(
      ParamSpec::real_list("transition_matrix", {},
                           "Markov matrix per measurement, row-major, entry (i, j) = P(model j "
                           "next | model i now), rows sum to 1; [] = mode_persistence on the "
                           "diagonal, the rest shared equally")
          .at_least(0.0)
          .at_most(1.0));
  schema.add(
      ParamSpec::real("mode_persistence", 0.98,
                      "with transition_matrix []: probability of staying in a model from one "
                      "measurement to the next")
          .greater_than(0.0)
          .at_most(1.0));
  schema.add(
      ParamSpec::real_list("initial_mode_probabilities", {},
                           "probability of each model at the first measurement, in the order "
                           "of models; [] = equal")
          .at_least(0.0)
          .at_most(1.0));
  schema.add(ParamSpec::real("accel_noise_density", 0.5,
                             "q_cv: white-noise acceleration PSD of the constant-velocity mode (as "
                             "kf_cv's q; smaller by default, since the ca and ct modes take the "
                             "manoeuvres)")
                 .greater_than(0.0)
                 .at_most(1e6)
                 .in("m^2/s^3"));
  for (ParamSpec spec : predictors::filter_settings_parameters()) schema.add(std::move(spec));
  schema.add(ParamSpec::real("ca_jerk_density", 20.0,
                             "q_ca: white-noise jerk PSD of the constant-acceleration mode")
                 .greater_than(0.0)
                 .at_most(1e6)
                 .in("m^2/s^5"));
  schema.add(ParamSpec::real("ct_accel_noise_density", 0.5,
                             "q_ct: white-noise acceleration PSD of the coordinated-turn mode")
                 .greater_than(0.0)
                 .at_most(1e6)
                 .in("m^2/s^3"));
  schema.add(ParamSpec::real("ct_turn_rate_density", 0.5,
                             "q_omega: white-noise PSD of the coordinated-turn mode's turn rate")
                 .greater_than(0.0)
                 .at_most(1e6)
                 .in("rad^2/s^3"));
  schema.add(ParamSpec::real(
                 "initial_acceleration_sigma", 5.0,
                 "sigma_a0: standard deviation of the unknown initial acceleration per axis (ca)")
                 .greater_than(0.0)
                 .at_most(1e4)
                 .in("m/s^2"));
  schema.add(
      ParamSpec::real("initial_turn_rate_sigma", 1.0,
                      "sigma_omega0: standard deviation of the unknown initial turn rate (ct)")
          .greater_than(0.0)
          .at_most(100.0)
          .in("rad/s"));
  return schema;
}

ImmOptions imm_options(const Params& params) {
  ImmOptions options;
  options.shared = predictors::filter_settings(params, "imm");
  options.models = parse_models(params.text("models"));
  const auto n = static_cast<Eigen::Index>(options.models.size());
  options.transition =
      transition_of(params.real_list("transition_matrix"), params.real("mode_persistence"), n);
  options.initial_probabilities =
      initial_probabilities_of(params.real_list("initial_mode_probabilities"), n);
  options.process_noise.cv_acceleration = params.real("accel_noise_density");
  options.process_noise.ca_jerk = params.real("ca_jerk_density");
  options.process_noise.ct_acceleration = params.real("ct_accel_noise_density");
  options.process_noise.ct_turn_rate = params.real("ct_turn_rate_density");
  options.initial_acceleration_sigma = params.real("initial_acceleration_sigma");
  options.initial_turn_rate_sigma = params.real("initial_turn_rate_sigma");
  return options;
}

}  // namespace foresight::imm
