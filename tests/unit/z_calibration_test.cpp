// SPDX-License-Identifier: MIT
/// The flat-measure validation twin's criterion (z_calibration.hpp) against its own statistics:
/// how often it fails a correct estimator by chance, and how often it catches a wrong one. For
/// normal z's the sample mean and SD are independent, (n − 1)s²/σ² is χ² with n − 1 degrees of
/// freedom and the mean is normal, so the pass probability has a closed form to compare with.
#include "z_calibration.hpp"

#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <random>

namespace {

constexpr int kRepeats = 20; // as in the validation twin

/// Closed-form probability that 20 z's drawn from N(bias, spread²) pass the criterion.
double passProbability(double bias, double spread, const test::ZSpreadCriterion& c)
{
    const double dof = kRepeats - 1;
    const double spreadPasses = gsl_cdf_chisq_P(dof * c.maxSpread * c.maxSpread / (spread * spread), dof) -
                                gsl_cdf_chisq_P(dof * c.minSpread * c.minSpread / (spread * spread), dof);
    const double meanError = spread / std::sqrt(static_cast<double>(kRepeats));
    const double meanPasses = gsl_cdf_gaussian_P(c.maxBias - bias, meanError) - gsl_cdf_gaussian_P(-c.maxBias - bias, meanError);
    return spreadPasses * meanPasses;
}

double simulatedPassShare(double bias, double spread, int trials, std::mt19937_64& rng)
{
    const test::ZSpreadCriterion criterion;
    std::normal_distribution<double> z(bias, spread);
    int passed = 0;
    std::vector<double> sample(kRepeats);
    for (int t = 0; t < trials; ++t) {
        for (double& x : sample) x = z(rng);
        passed += test::passes(test::zSpread(sample), criterion) ? 1 : 0;
    }
    return static_cast<double>(passed) / trials;
}

} // namespace

TEST(ZCalibration, SimulatedPassRateMatchesTheClosedForm)
{
    std::mt19937_64 rng(27);
    constexpr int kTrials = 40000;
    const test::ZSpreadCriterion criterion;
    for (const auto& [bias, spread] : {std::pair{0.0, 1.0}, std::pair{0.81, 1.08}, std::pair{0.0, 2.0}}) {
        const double p = passProbability(bias, spread, criterion);
        const double share = simulatedPassShare(bias, spread, kTrials, rng);
        // 4 binomial standard errors: the simulation checks the closed form and the code alike.
        EXPECT_NEAR(share, p, 4.0 * std::sqrt(p * (1.0 - p) / kTrials) + 1e-4) << "bias " << bias << ", spread " << spread;
    }
}

TEST(ZCalibration, FailsACorrectEstimatorRarely)
{
    const test::ZSpreadCriterion criterion;
    // Unbiased with right errors: 0.65% false failures.
    EXPECT_LT(1.0 - passProbability(0.0, 1.0, criterion), 0.007);
    // The flat-measure estimator's measured biases and spreads over 20 repeats (docs/validation.md):
    // each column fails by chance with at most 1.3%.
    for (const auto& [bias, spread] : {std::pair{0.53, 0.95}, std::pair{0.65, 0.98}, std::pair{0.73, 1.03}, std::pair{-0.81, 1.08}})
        EXPECT_LT(1.0 - passProbability(bias, spread, criterion), 0.013) << "bias " << bias << ", spread " << spread;
}

TEST(ZCalibration, CatchesErrorsWrongByTwoAndABiasOfTwoAndAHalfErrorBars)
{
    const test::ZSpreadCriterion criterion;
    EXPECT_LT(passProbability(0.0, 2.0, criterion), 0.08);  // errors half what they should be
    EXPECT_LT(passProbability(0.0, 0.5, criterion), 0.10);  // errors twice what they should be
    EXPECT_LT(passProbability(2.5, 1.0, criterion), 1e-5);  // a bias the estimator's errors do not cover
}
