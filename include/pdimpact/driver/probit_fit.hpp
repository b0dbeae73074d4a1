#pragma once
// Maximum-likelihood probit fit of shot outcomes: P(perforation | v) = Phi((v - mu) / sigma),
// mu = V50. Intervals are profile-likelihood ones: the values where twice the drop of the
// (profiled) log-likelihood from its maximum stays below the chi-square(1) 95 % quantile 3.841.
// When no perforation lies below a stopped shot (complete separation) the likelihood has no
// maximum at sigma > 0: sigma's estimate is then 0, mu's the middle of the gap, and both
// intervals stay finite and meaningful (they are the parameters the outcomes cannot rule out).
#include <vector>

namespace pdimpact {

/// Without both kinds of outcome there is no fit (estimates 0). An interval end the outcomes
/// cannot bound is infinite (sigma_low 0); `determined` says all of them are finite.
struct ProbitFit {
  bool fitted = false;                              // both kinds of outcome: an estimate exists
  bool determined = false;                          // and its intervals are finite
  bool separated = false;                           // no overlap zone (sigma's estimate 0)
  double v50 = 0, v50_low = 0, v50_high = 0;        // [m/s]
  double sigma = 0, sigma_low = 0, sigma_high = 0;  // [m/s]
  double v10 = 0, v90 = 0;                          // mu -/+ 1.2816 sigma [m/s]
  double log_likelihood = 0;
};

/// `velocity[k]` the impact speed of shot k, `perforated[k]` its outcome.
ProbitFit fit_probit(const std::vector<double>& velocity, const std::vector<bool>& perforated);

/// The log-likelihood of the outcomes at (mu, sigma).
double probit_log_likelihood(const std::vector<double>& velocity,
                             const std::vector<bool>& perforated, double mu, double sigma);

/// For each speed of `speeds`: the fitted P(perforation) and its 95 % profile-likelihood
/// interval (the range of P over the parameters whose likelihood drop is within 3.841 / 2).
struct ProbitBand {
  std::vector<double> speed, probability, low, high;
};
ProbitBand probit_band(const std::vector<double>& velocity, const std::vector<bool>& perforated,
                       const ProbitFit& fit, const std::vector<double>& speeds);

}  // namespace pdimpact
