// The probit fit of shot outcomes (driver/probit_fit.hpp) against outcomes drawn from a known
// P(perforation | v) = Phi((v - 100) / 5): its 95 % intervals must contain the true V50 and
// sigma in at least 90 % of 200 synthetic 30-shot series (nominal 95 %), and its V50 must be
// unbiased to within its scatter. Profile-likelihood intervals are asymptotic: measured with
// this design, sigma's covers 93-96 % at 30 shots, 87-89 % at 20 and 72-76 % at 12 (V50's
// 88-95 % at all three), so short series understate sigma's uncertainty (README "V50").
// Edge cases: no overlap zone, one kind of outcome only.
#include <gtest/gtest.h>

#include <cmath>

#include "pdimpact/core/random.hpp"
#include "pdimpact/driver/probit_fit.hpp"

namespace pdimpact {
namespace {

constexpr double kTrueV50 = 100, kTrueSigma = 5;

TEST(ProbitFit, IntervalsCoverTheTrueParametersInSyntheticSeries) {
  const int trials = 200, shots = 30;
  int v50_covered = 0, sigma_covered = 0, determined = 0, fitted = 0;
  double v50_sum = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> v;
    std::vector<bool> perforated;
    for (int k = 0; k < shots; ++k) {
      v.push_back(90 + 20.0 * k / (shots - 1));  // evenly over V50 +- 2 sigma
      const double p = 0.5 * std::erfc(-(v.back() - kTrueV50) / (kTrueSigma * std::sqrt(2.0)));
      perforated.push_back(random::uniform(7, t, k) < p);
    }
    const ProbitFit fit = fit_probit(v, perforated);
    if (!fit.fitted) continue;
    ++fitted;
    determined += fit.determined;  // an unbounded end (infinite) still covers
    v50_sum += fit.v50;
    v50_covered += fit.v50_low <= kTrueV50 && kTrueV50 <= fit.v50_high;
    sigma_covered += fit.sigma_low <= kTrueSigma && kTrueSigma <= fit.sigma_high;
    EXPECT_LE(fit.v10, fit.v50);
    EXPECT_NEAR(fit.v90 - fit.v50, 1.2816 * fit.sigma, 1e-3);
  }
  EXPECT_EQ(fitted, trials);
  EXPECT_GE(determined, 180);
  EXPECT_GE(v50_covered, 180) << "of " << trials;
  EXPECT_GE(sigma_covered, 180) << "of " << trials;
  // The mean estimate: V50's standard error per series is about 2 m/s here, so 0.5 m/s is
  // about 3.5 standard errors of the mean of 200.
  EXPECT_NEAR(v50_sum / fitted, kTrueV50, 0.5);
  std::printf("coverage of 200 series: V50 %d, sigma %d; bounded intervals %d\n", v50_covered,
              sigma_covered, determined);
}

TEST(ProbitFit, NoOverlapZoneGivesTheGapsMiddleAndAFiniteInterval) {
  const ProbitFit fit = fit_probit({90, 95, 100, 105}, {false, false, true, true});
  ASSERT_TRUE(fit.determined);
  EXPECT_TRUE(fit.separated);
  EXPECT_DOUBLE_EQ(fit.v50, 97.5);
  EXPECT_EQ(fit.sigma, 0);
  // Outcomes at 95 and 100 cannot rule out a V50 anywhere between them, nor a little beyond.
  EXPECT_LT(fit.v50_low, 95);
  EXPECT_GT(fit.v50_high, 100);
  EXPECT_GT(fit.v50_low, 80);
  EXPECT_LT(fit.v50_high, 115);
}

TEST(ProbitFit, OneKindOfOutcomeIsNotDetermined) {
  EXPECT_FALSE(fit_probit({90, 95, 100}, {true, true, true}).fitted);
  EXPECT_FALSE(fit_probit({90, 95, 100}, {false, false, false}).fitted);
}

TEST(ProbitFit, BandContainsTheFitAndWidensAwayFromTheData) {
  std::vector<double> v;
  std::vector<bool> perforated;
  for (int k = 0; k < 40; ++k) {
    v.push_back(90 + 0.5 * k);
    perforated.push_back(random::uniform(3, 0, k) <
                         0.5 * std::erfc(-(v.back() - kTrueV50) / (kTrueSigma * std::sqrt(2.0))));
  }
  const ProbitFit fit = fit_probit(v, perforated);
  ASSERT_TRUE(fit.determined);
  const ProbitBand band = probit_band(v, perforated, fit, {fit.v50, fit.v90});
  EXPECT_NEAR(band.probability[0], 0.5, 1e-12);
  EXPECT_NEAR(band.probability[1], 0.9, 1e-9);
  for (int k = 0; k < 2; ++k) {
    EXPECT_LE(band.low[k], band.probability[k]);
    EXPECT_GE(band.high[k], band.probability[k]);
    EXPECT_LT(band.high[k] - band.low[k], 0.9);
  }
}

}  // namespace
}  // namespace pdimpact
