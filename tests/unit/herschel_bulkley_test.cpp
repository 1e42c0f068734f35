// SPDX-License-Identifier: MIT
/// Herschel–Bulkley fit: known parameters recovered from noisy synthetic flow curves.
#include "core/observe/herschel_bulkley.hpp"
#include "core/types.hpp"

#include <gtest/gtest.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <vector>

namespace {
// Nine rates over five decades, as in the paper; σ₀ = 2 MPa, A = 4e6 Pa s^n, n = 0.45.
constexpr double kSigma0 = 2e6;
constexpr double kA = 4e6;
constexpr double kN = 0.45;
constexpr double kRelativeNoise = 0.02; // 2% error bars, like block errors of a long run

struct Curve {
    std::vector<double> rate, stress, error;
};

Curve synthetic(gsl_rng* rng, double sigma0, double noise)
{
    Curve c;
    for (const double rate : {1e-6, 5e-6, 1e-5, 5e-5, 1e-4, 5e-4, 1e-3, 5e-3, 1e-2}) {
        const double scaled = rate * 1e6; // 1 … 1e4 1/s
        const double exact = sigma0 + kA * std::pow(scaled, kN);
        const double err = noise * exact;
        c.rate.push_back(scaled);
        c.stress.push_back(exact + gsl_ran_gaussian(rng, err));
        c.error.push_back(err);
    }
    return c;
}
} // namespace

TEST(HerschelBulkleyFit, RecoversKnownParametersWithinTheirErrors)
{
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 2024);
    int within = 0;
    constexpr int kTrials = 40;
    double chi2 = 0.0;
    for (int t = 0; t < kTrials; ++t) {
        const Curve c = synthetic(rng, kSigma0, kRelativeNoise);
        const auto fit = core::observe::fitHerschelBulkley(c.rate, c.stress, c.error);
        chi2 += fit.reducedChiSquare / kTrials;
        // 3σ for each parameter: all three inside in ≥ 90% of the trials (the 3σ coverage of
        // one parameter is 99.7%; correlations make the joint rate lower but not below 95%).
        if (std::abs(fit.yieldStress - kSigma0) < 3 * fit.yieldStressError &&
            std::abs(fit.consistency - kA) < 3 * fit.consistencyError && std::abs(fit.exponent - kN) < 3 * fit.exponentError)
            ++within;
    }
    EXPECT_GE(within, static_cast<int>(0.9 * kTrials));
    // The reduced χ² of correct error bars averages 1 (6 degrees of freedom, 40 trials: ±0.25).
    EXPECT_NEAR(chi2, 1.0, 0.25);
    gsl_rng_free(rng);
}

TEST(HerschelBulkleyFit, NoYieldStressIsFoundWhenThereIsNone)
{
    // A power-law fluid (σ₀ = 0, the frictionless φ = 0.6428 state of the paper) must give σ₀
    // compatible with zero, not a spurious yield stress.
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    const Curve c = synthetic(rng, 0.0, kRelativeNoise);
    const auto fit = core::observe::fitHerschelBulkley(c.rate, c.stress, c.error);
    EXPECT_LT(std::abs(fit.yieldStress), 3 * fit.yieldStressError);
    EXPECT_NEAR(fit.exponent, kN, 3 * fit.exponentError);
    gsl_rng_free(rng);
}

TEST(HerschelBulkleyFit, RejectsTooFewOrInvalidPoints)
{
    EXPECT_THROW(core::observe::fitHerschelBulkley({1, 2, 3}, {1, 2, 3}, {1, 1, 1}), core::InputError);
    EXPECT_THROW(core::observe::fitHerschelBulkley({1, 2, 3, -4}, {1, 2, 3, 4}, {1, 1, 1, 1}), core::InputError);
}

TEST(HerschelBulkleyFit, AFlowCurveFlatterThanAnyPowerIsReportedAsNotMeasuredNotThrown)
{
    // The claims study's frictional φ = 0.6623 (N = 500): σ_xy rises by 23% over 2.5 decades of γ̇,
    // so σ₀ and A γ̇ⁿ trade off as n → 0 and the fit cannot converge. That is a result to report
    // (NaN with the reason), not an input error that stops the workflow.
    const std::vector<double> rate{340.22, 1134.1, 11341, 113408};
    const std::vector<double> stress{5.516e7, 6.049e7, 6.388e7, 6.788e7};
    const std::vector<double> error{5.90e6, 4.48e6, 2.36e6, 2.35e6};
    const auto fit = core::observe::fitHerschelBulkley(rate, stress, error);
    EXPECT_FALSE(fit.failure.empty());
    EXPECT_TRUE(std::isnan(fit.yieldStress) && std::isnan(fit.exponent) && std::isnan(fit.yieldStressError));
    EXPECT_EQ(fit.points, 4);
}
