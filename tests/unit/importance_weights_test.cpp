// SPDX-License-Identifier: MIT
/// Unit tests of the importance-weight diagnostics: the Kish size and largest share of known weight
/// sets, and the Pareto tail index recovered from samples of known tails.
#include "core/observe/importance_weights.hpp"
#include "core/random/random_stream.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using core::observe::diagnoseLogWeights;
using core::observe::failedThresholds;
using core::observe::generalisedParetoShape;

/// Samples of a generalised Pareto distribution with shape k and scale 1 by inversion:
/// x = ((1 − u)^(−k) − 1)/k (exponential at k = 0).
std::vector<double> paretoSamples(double k, int n, std::uint64_t seed)
{
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    std::vector<double> x;
    for (int i = 0; i < n; ++i) {
        const double u = rng.uniform();
        x.push_back(k == 0.0 ? -std::log1p(-u) : (std::pow(1.0 - u, -k) - 1.0) / k);
    }
    return x;
}

/// The asymptotic standard deviation of a shape estimate from n exceedances, (1 + k)/√n (Smith,
/// Biometrika 72, 67 (1985), for k > −½); 4 of them, plus the pull of the prior (10 pseudo-samples
/// at ½: |½ − k|·10/(n + 10)), bound a correct estimator's error.
double shapeTolerance(double k, int n) { return 4.0 * (1.0 + k) / std::sqrt(n) + std::abs(0.5 - k) * 10.0 / (n + 10.0); }

} // namespace

TEST(ImportanceWeights, EqualWeightsHaveFullSampleSizeAndNoTail)
{
    const std::vector<double> lw(1000, -3.7);
    const auto d = diagnoseLogWeights(lw);
    EXPECT_NEAR(d.effectiveSamples, 1000.0, 1e-9);
    EXPECT_NEAR(d.largestShare, 1e-3, 1e-15);
    EXPECT_EQ(d.paretoShape, 0.0); // every weight ties with the threshold: no tail at all
    EXPECT_EQ(failedThresholds(d, {}), "");
}

TEST(ImportanceWeights, OneDominantWeightIsFlaggedWithoutOverflow)
{
    // ln w spread over 1000 e-folds: any linear-space sum overflows; the log-space one does not.
    std::vector<double> lw(500, -200.0);
    lw[17] = 800.0;
    const auto d = diagnoseLogWeights(lw);
    EXPECT_NEAR(d.effectiveSamples, 1.0, 1e-12);
    EXPECT_NEAR(d.largestShare, 1.0, 1e-12);
    EXPECT_THAT(failedThresholds(d, {}), ::testing::HasSubstr("effective sample size 1 of 500 < 50"));
    EXPECT_THAT(failedThresholds(d, {}), ::testing::HasSubstr("the largest weight carries 100%"));
}

TEST(ImportanceWeights, KishSizeOfTwoLevelWeights)
{
    // n1 weights 1 and n2 weights a: ESS = (n1 + a n2)²/(n1 + a² n2).
    std::vector<double> lw(300, 0.0);
    lw.resize(400, std::log(5.0));
    const double expected = std::pow(300.0 + 5.0 * 100.0, 2) / (300.0 + 25.0 * 100.0);
    EXPECT_NEAR(diagnoseLogWeights(lw).effectiveSamples, expected, 1e-9 * expected);
    EXPECT_NEAR(diagnoseLogWeights(lw).largestShare, 5.0 / 800.0, 1e-15);
}

TEST(ImportanceWeights, ParetoShapeOfKnownTails)
{
    constexpr int kN = 3000;
    for (const double k : {0.0, 0.25, 0.5, 0.9}) {
        const double estimate = generalisedParetoShape(paretoSamples(k, kN, 11 + static_cast<std::uint64_t>(10 * k)));
        EXPECT_NEAR(estimate, k, shapeTolerance(k, kN)) << "k = " << k;
    }
}

TEST(ImportanceWeights, TailIndexOfWeightsSeparatesLightFromHeavyTails)
{
    // Log-normal weights with σ = 1 have a light tail (k̂ → 0 slowly); Pareto weights with k = 1
    // (infinite mean) must read as heavy, above the 0.7 threshold, from the largest 3√n of them.
    constexpr int kN = 20000;
    core::random::RandomStream rng(5, core::random::StreamId::Test);
    std::vector<double> light, heavy;
    for (const double x : paretoSamples(1.0, kN, 6)) heavy.push_back(std::log1p(x));
    for (int i = 0; i < kN; ++i) light.push_back(rng.gaussian(1.0));
    const auto dl = diagnoseLogWeights(light), dh = diagnoseLogWeights(heavy);
    EXPECT_EQ(dl.tailSamples, static_cast<core::Index>(3.0 * std::sqrt(kN)));
    EXPECT_LT(dl.paretoShape, 0.5);
    EXPECT_NEAR(dh.paretoShape, 1.0, shapeTolerance(1.0, static_cast<int>(dh.tailSamples)));
    EXPECT_THAT(failedThresholds(dh, {}), ::testing::HasSubstr("Pareto tail index"));
}
