// SPDX-License-Identifier: MIT
/// The shear energy histogram: normalisation, block-average bin errors, quantiles.
#include "energy_distribution.hpp"

#include "core/types.hpp"

#include <gsl/gsl_rng.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {
constexpr double kRoundoff = 1e-12;
} // namespace

TEST(EnergyDistribution, BinErrorsAreTheSpreadOfBlockFractions)
{
    // 4 blocks of 4 samples; bin 0 = [0, 0.5), bin 1 = [0.5, 1]. Block fractions in bin 0:
    // 1, 0, 1/2, 1/2 → mean 1/2, sd √(1/6), SE √(1/6)/2. Density = fraction/0.5.
    const std::vector<double> e{0, 0, 0, 0, 1, 1, 1, 1, 0, 0, 1, 1, 0, 1, 0, 1};
    const compare::EnergyDistribution d = compare::energyDistribution(e, 2, 4);
    ASSERT_EQ(d.density.size(), 2u);
    EXPECT_NEAR(d.density[0], 0.5 / 0.5, kRoundoff);
    EXPECT_NEAR(d.densityError[0], std::sqrt(1.0 / 6.0) / 2.0 / 0.5, kRoundoff);
    EXPECT_NEAR(d.densityError[1], d.densityError[0], kRoundoff);
    EXPECT_NEAR(d.mean, 0.5, kRoundoff);
    EXPECT_EQ(d.blockMeans, (std::vector<double>{0.0, 1.0, 0.5, 0.5}));
}

TEST(EnergyDistribution, CorrelatedSeriesGetTheErrorOfItsIndependentRuns)
{
    // Each uniform value is repeated 50 times (a correlation time of 50 samples). The true SE
    // of a bin fraction p is √(p(1−p)/n_independent), √50 larger than the naive one. With 100
    // blocks the estimated SE per bin has a relative sampling error ~1/√198 = 7%; averaged over
    // 10 bins of the squared ratio, ~2·7%/√10 = 4.5%, so 20% is > 4σ and still rejects √50.
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), 3);
    constexpr int kRun = 50, kIndependent = 4000, kBins = 10;
    std::vector<double> e;
    for (int i = 0; i < kIndependent; ++i) {
        const double u = gsl_rng_uniform(rng.get());
        for (int k = 0; k < kRun; ++k) e.push_back(u);
    }
    const compare::EnergyDistribution d = compare::energyDistribution(e, kBins, 100);
    double sumDensity = 0.0, meanRatio2 = 0.0;
    for (int k = 0; k < kBins; ++k) {
        const double w = d.edges[k + 1] - d.edges[k];
        const double p = d.density[k] * w;
        sumDensity += p;
        const double expected = std::sqrt(p * (1.0 - p) / kIndependent) / w;
        meanRatio2 += std::pow(d.densityError[k] / expected, 2) / kBins;
    }
    EXPECT_NEAR(sumDensity, 1.0, kRoundoff);
    EXPECT_NEAR(std::sqrt(meanRatio2), 1.0, 0.2);
    // Quantiles of U(0,1): sampling sd of the 2.5% quantile over 4000 runs ≈ √(0.025·0.975/4000) = 0.0025.
    EXPECT_NEAR(d.lowerQuantile, 0.025, 0.01);
    EXPECT_NEAR(d.upperQuantile, 0.975, 0.01);
    EXPECT_TRUE(compare::isInside(d, 0.5));
    EXPECT_FALSE(compare::isInside(d, 0.999));
}

TEST(EnergyDistribution, RejectsTooFewSamplesForTheBlocks)
{
    const std::vector<double> e{1.0, 2.0, 3.0};
    EXPECT_THROW(compare::energyDistribution(e, 2, 4), core::InputError);
    EXPECT_THROW(compare::energyDistribution(e, 0, 2), core::InputError);
}
