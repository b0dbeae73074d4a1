#include "pdimpact/driver/probit_fit.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace pdimpact {

namespace {

constexpr double kChi2_95 = 3.841458820694124;  // chi-square, 1 degree of freedom
constexpr double kZ90 = 1.2815515655446004;     // Phi(kZ90) = 0.9

/// log Phi(z), accurate far into the lower tail (erfc keeps the relative precision).
double log_phi(double z) {
  const double p = 0.5 * std::erfc(-z / std::sqrt(2.0));
  if (p > 0) return std::log(p);
  return -0.5 * z * z - std::log(-z * std::sqrt(2 * M_PI));  // Mills ratio, z < -38
}

/// Maximum of a unimodal f on [a, b] by golden-section search: the argument.
double golden_max(const std::function<double(double)>& f, double a, double b, int iterations) {
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int k = 0; k < iterations; ++k) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return fc > fd ? c : d;
}

struct Likelihood {
  const std::vector<double>& v;
  const std::vector<bool>& y;
  double log_sigma_min, log_sigma_max;

  double operator()(double mu, double sigma) const {
    return probit_log_likelihood(v, y, mu, sigma);
  }
  /// Over sigma at fixed mu: concave in 1/sigma (log Phi is concave), so unimodal in log sigma.
  double sigma_at(double mu) const {
    return std::exp(golden_max([&](double s) { return (*this)(mu, std::exp(s)); }, log_sigma_min,
                               log_sigma_max, 80));
  }
  double profile_mu(double mu) const { return (*this)(mu, sigma_at(mu)); }
  /// Over mu at fixed sigma: concave in mu.
  double mu_at(double sigma, double lo, double hi) const {
    return golden_max([&](double m) { return (*this)(m, sigma); }, lo, hi, 80);
  }
};

/// The point beyond `inside` (towards `outside`) where `drop` reaches kChi2_95 / 2, by bisection.
double boundary(const std::function<double(double)>& drop, double inside, double outside) {
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (inside + outside);
    (drop(mid) <= 0.5 * kChi2_95 ? inside : outside) = mid;
  }
  return 0.5 * (inside + outside);
}

}  // namespace

double probit_log_likelihood(const std::vector<double>& velocity,
                             const std::vector<bool>& perforated, double mu, double sigma) {
  double sum = 0;
  for (std::size_t k = 0; k < velocity.size(); ++k) {
    const double z = (velocity[k] - mu) / sigma;
    sum += log_phi(perforated[k] ? z : -z);
  }
  return sum;
}

ProbitFit fit_probit(const std::vector<double>& velocity, const std::vector<bool>& perforated) {
  ProbitFit fit;
  const bool any_perforated = std::count(perforated.begin(), perforated.end(), true) > 0;
  const bool any_stopped = std::count(perforated.begin(), perforated.end(), false) > 0;
  if (!any_perforated || !any_stopped) return fit;
  fit.fitted = true;
  const auto [lo_it, hi_it] = std::minmax_element(velocity.begin(), velocity.end());
  const double lo = *lo_it, hi = *hi_it;
  const double scale = std::max(hi - lo, 1e-6 * std::max(std::fabs(hi), 1.0));
  double highest_stopped = -1e300, lowest_perforated = 1e300;
  for (std::size_t k = 0; k < velocity.size(); ++k) {
    if (perforated[k]) lowest_perforated = std::min(lowest_perforated, velocity[k]);
    if (!perforated[k]) highest_stopped = std::max(highest_stopped, velocity[k]);
  }
  fit.separated = highest_stopped < lowest_perforated;
  // sigma from far below any resolution of the data (the separated limit) to far above it.
  const Likelihood like{velocity, perforated, std::log(1e-6 * scale), std::log(1e3 * scale)};
  // mu: the profile likelihood on a grid over the speeds and five spreads either side, refined
  // around its best point.
  const double mu_lo = lo - 5 * scale, mu_hi = hi + 5 * scale;
  const int grid = 400;
  double best_mu = lo, best = -1e300;
  for (int k = 0; k <= grid; ++k) {
    const double mu = mu_lo + (mu_hi - mu_lo) * k / grid;
    const double l = like.profile_mu(mu);
    if (l > best) best = l, best_mu = mu;
  }
  const double cell = (mu_hi - mu_lo) / grid;
  if (fit.separated) {
    // The profile is flat (at its supremum 0) across the gap: its middle.
    fit.v50 = 0.5 * (highest_stopped + lowest_perforated);
    fit.sigma = 0;
  } else {
    fit.v50 = golden_max([&](double m) { return like.profile_mu(m); }, best_mu - cell,
                         best_mu + cell, 80);
    fit.sigma = like.sigma_at(fit.v50);
  }
  fit.log_likelihood = fit.separated ? 0.0 : like(fit.v50, fit.sigma);
  const double top = std::max(fit.log_likelihood, best);
  auto mu_drop = [&](double mu) { return top - like.profile_mu(mu); };
  fit.v10 = fit.v50 - kZ90 * fit.sigma;
  fit.v90 = fit.v50 + kZ90 * fit.sigma;
  // An end the drop does not reach within the searched range is unbounded: the outcomes do
  // not rule out such values (e.g. a nearly flat P(v) when outcomes are mixed at all speeds).
  const double inf = std::numeric_limits<double>::infinity();
  const double crit = 0.5 * kChi2_95;
  fit.v50_low = mu_drop(mu_lo) <= crit ? -inf : boundary(mu_drop, fit.v50, mu_lo);
  fit.v50_high = mu_drop(mu_hi) <= crit ? inf : boundary(mu_drop, fit.v50, mu_hi);
  // sigma's interval: the profile over mu at fixed sigma, searched in log sigma.
  auto sigma_drop = [&](double log_sigma) {
    const double s = std::exp(log_sigma);
    return top - like(like.mu_at(s, mu_lo, mu_hi), s);
  };
  const double log_sigma_hat = fit.sigma > 0 ? std::log(fit.sigma) : like.log_sigma_min;
  fit.sigma_low = sigma_drop(like.log_sigma_min) <= crit
                      ? 0.0
                      : std::exp(boundary(sigma_drop, log_sigma_hat, like.log_sigma_min));
  fit.sigma_high = sigma_drop(like.log_sigma_max) <= crit
                       ? inf
                       : std::exp(boundary(sigma_drop, log_sigma_hat, like.log_sigma_max));
  fit.determined =
      std::isfinite(fit.v50_low) && std::isfinite(fit.v50_high) && std::isfinite(fit.sigma_high);
  return fit;
}

ProbitBand probit_band(const std::vector<double>& velocity, const std::vector<bool>& perforated,
                       const ProbitFit& fit, const std::vector<double>& speeds) {
  ProbitBand band;
  band.speed = speeds;
  const double top = fit.log_likelihood;
  // The likelihood region, sampled on a grid of (mu, log sigma) over the intervals' box.
  std::vector<std::pair<double, double>> region;
  const double s_lo = std::log(std::max(fit.sigma_low, 1e-3 * fit.sigma_high));
  const double s_hi = std::log(fit.sigma_high);
  const int n = 120;
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) {
      const double mu = fit.v50_low + (fit.v50_high - fit.v50_low) * a / n;
      const double sigma = std::exp(s_lo + (s_hi - s_lo) * b / n);
      if (top - probit_log_likelihood(velocity, perforated, mu, sigma) <= 0.5 * kChi2_95) {
        region.emplace_back(mu, sigma);
      }
    }
  }
  if (fit.sigma > 0) region.emplace_back(fit.v50, fit.sigma);
  for (double v : speeds) {
    auto p = [&](double mu, double sigma) {
      return sigma > 0 ? 0.5 * std::erfc(-(v - mu) / (sigma * std::sqrt(2.0)))
                       : (v > mu   ? 1.0
                          : v < mu ? 0.0
                                   : 0.5);
    };
    double low = 1, high = 0;
    for (const auto& [mu, sigma] : region) {
      low = std::min(low, p(mu, sigma));
      high = std::max(high, p(mu, sigma));
    }
    band.probability.push_back(p(fit.v50, fit.sigma));
    band.low.push_back(std::min(low, band.probability.back()));
    band.high.push_back(std::max(high, band.probability.back()));
  }
  return band;
}

}  // namespace pdimpact
