// The acceptance band of a filter consistency test, for predictor authors' own tests. The mean of
// `samples` independent chi-square(dof) variables (NEES over runs, NIS over runs and steps) lies,
// for a consistent filter, inside this two-sided 95% band; the sum is chi-square(dof * samples).
// Unlike the rest of the SDK it needs Boost.Math (header-only; Debian's libboost-dev).
#pragma once

#include <boost/math/distributions/chi_squared.hpp>

namespace foresight::testing {

struct Band {
  double low;
  double high;
  bool contains(double value) const { return low <= value && value <= high; }
};

inline Band mean_chi_squared_band(int dof, int samples) {
  const boost::math::chi_squared_distribution<double> chi2(static_cast<double>(dof * samples));
  return {boost::math::quantile(chi2, 0.025) / samples,
          boost::math::quantile(chi2, 0.975) / samples};
}

}  // namespace foresight::testing
