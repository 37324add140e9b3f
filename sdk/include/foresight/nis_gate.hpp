// NIS gate: the statistical gate of a filter's update, with the restart that keeps a real
// manoeuvre from being locked out.
//
// A consistent filter's normalised innovation squared y' S^-1 y is chi-square distributed with as
// many degrees of freedom as the measurement has components (3 for a position fix). A measurement
// whose NIS is above the threshold (a chi-square quantile, e.g.
// boost::math::quantile(boost::math::chi_squared(3), 0.9999) = 21.1) is rejected as an outlier,
// and its NIS reported in the UpdateOutcome. An obstacle that really changed its motion makes
// every measurement an outlier, so after max_consecutive_outliers rejections in a row the next
// outlier restarts the filter from that measurement (reinitialised). An infinite threshold turns
// the gate off. A NaN NIS counts as an outlier rather than slipping through.
#pragma once

#include <limits>
#include <stdexcept>

#include "foresight/predictor.hpp"

namespace foresight {

class NisGate {
 public:
  NisGate() = default;
  /// Throws std::invalid_argument for a threshold that is not > 0 or a negative count.
  NisGate(double threshold, int max_consecutive_outliers)
      : threshold_(threshold), max_consecutive_outliers_(max_consecutive_outliers) {
    if (!(threshold > 0.0))
      throw std::invalid_argument("NisGate: the threshold must be > 0 (infinity: no gate)");
    if (max_consecutive_outliers < 0)
      throw std::invalid_argument("NisGate: max_consecutive_outliers must be >= 0");
  }

  /// accepted (update the state with the measurement), rejected_outlier (leave the state as it
  /// is) or reinitialised (restart the filter from the measurement).
  UpdateResult judge(double nis) {
    if (nis <= threshold_) {
      consecutive_outliers_ = 0;
      return UpdateResult::accepted;
    }
    if (++consecutive_outliers_ <= max_consecutive_outliers_) return UpdateResult::rejected_outlier;
    consecutive_outliers_ = 0;
    return UpdateResult::reinitialised;
  }

  /// Forgets the outliers counted so far (a filter restarted for another reason).
  void reset() { consecutive_outliers_ = 0; }

  double threshold() const { return threshold_; }
  int consecutive_outliers() const { return consecutive_outliers_; }

 private:
  double threshold_ = std::numeric_limits<double>::infinity();
  int max_consecutive_outliers_ = 0;
  int consecutive_outliers_ = 0;
};

}  // namespace foresight
