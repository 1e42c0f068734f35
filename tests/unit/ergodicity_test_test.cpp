// SPDX-License-Identifier: MIT
/// The bootstrap error of X_E against the delta-method error of the same data; ratio and verdict.
#include "ergodicity_test.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

// 4000 replicas: the bootstrap sd has a relative sampling error 1/√(2·3999) = 1.1%; 4.5 of those
// (5%) bound it. The delta method's neglected curvature is ~σ_lnX ≈ 1%, inside the same margin.
constexpr std::size_t kReplicas = 4000;
constexpr double kBootstrapTolerance = 0.05;

double mean(const std::vector<double>& v)
{
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}
// The variance of the mean of a resample with replacement: Σ(x − x̄)²/n².
double bootstrapVarianceOfMean(const std::vector<double>& v)
{
    const double m = mean(v);
    double q = 0.0;
    for (double x : v) q += (x - m) * (x - m);
    return q / (static_cast<double>(v.size()) * static_cast<double>(v.size()));
}

} // namespace

TEST(CompactivityBootstrap, StandardErrorMatchesTheDeltaMethodOfTheSameData)
{
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), 7);
    // Ladder: E = a + b ln T* at T* = 1e-6·2^i, 8 seeds each with spread 2e-6 J; shear: 200 block
    // means of spread 1e-5 J around the value midway (in ln T*) between nodes 3 and 4. The two
    // sources contribute comparably (checked: without the seed resampling the error drops by
    // more than 25%, far outside the tolerance), so dropping either from the bootstrap fails.
    const double a = 1e-3, b = 1e-4;
    std::vector<compare::LadderPoint> ladder;
    for (int i = 0; i < 7; ++i) {
        compare::LadderPoint p{1e-6 * std::pow(2.0, i), 0.0, 0.0, {}};
        for (int s = 0; s < 8; ++s) p.energies.push_back(a + b * std::log(p.tStar) + gsl_ran_gaussian(rng.get(), 2e-6));
        p.energyMean = mean(p.energies);
        ladder.push_back(p);
    }
    std::vector<double> blocks;
    const double target = a + b * std::log(1e-6 * std::pow(2.0, 3.5));
    for (int k = 0; k < 200; ++k) blocks.push_back(target + gsl_ran_gaussian(rng.get(), 1e-5));

    const compare::Compactivity x = compare::compactivity(ladder, blocks, kReplicas, 11);
    ASSERT_TRUE(std::isfinite(x.value));
    EXPECT_EQ(x.failedReplicas, 0u);
    EXPECT_EQ(x.samples.size(), kReplicas);

    // Delta method on the real inversion: derivatives by central differences of X with respect to
    // every node mean and ⟨E⟩, weighted by the bootstrap variances of those means.
    const auto invert = [&](const std::vector<compare::LadderPoint>& l, double e) {
        return compare::energyCurve(l).inverse(e).value();
    };
    const double h = 1e-9; // J: ~1e-3 of the standard errors, far above roundoff of E ~ 1e-3 J
    const double shearMean = mean(blocks);
    double variance = 0.0;
    for (std::size_t i = 0; i < ladder.size(); ++i) {
        auto up = ladder, down = ladder;
        up[i].energyMean += h;
        down[i].energyMean -= h;
        const double d = (invert(up, shearMean) - invert(down, shearMean)) / (2.0 * h);
        variance += d * d * bootstrapVarianceOfMean(ladder[i].energies);
    }
    const double dShear = (invert(ladder, shearMean + h) - invert(ladder, shearMean - h)) / (2.0 * h);
    variance += dShear * dShear * bootstrapVarianceOfMean(blocks);
    const double expected = std::sqrt(variance);

    EXPECT_NEAR(x.standardError / expected, 1.0, kBootstrapTolerance)
        << "bootstrap " << x.standardError << " J, delta method " << expected << " J";
    // Deterministic for a given seed.
    EXPECT_EQ(compare::compactivity(ladder, blocks, 100, 11).samples,
              compare::compactivity(ladder, blocks, 100, 11).samples);
}

TEST(CompactivityBootstrap, ShearMeanOutsideTheLadderGivesNoValue)
{
    std::vector<compare::LadderPoint> ladder{{1e-6, 1.0, 0.0, {1.0, 1.0}}, {1e-5, 2.0, 0.0, {2.0, 2.0}}};
    const compare::Compactivity x = compare::compactivity(ladder, std::vector<double>{5.0, 5.1, 4.9}, 50, 1);
    EXPECT_TRUE(std::isnan(x.value));
    EXPECT_EQ(x.failedReplicas, 50u);
}

TEST(ErgodicityVerdict, RatioErrorAndTheTwoSidedCriterion)
{
    // X = 3 ± 0.3 (10%), T = 2 ± 0.1 (5%): ratio 1.5 ± 1.5·√(0.01 + 0.0025).
    const compare::Ratio r = compare::compactivityOverEffectiveTemperature(3.0, 0.3, 2.0, 0.1);
    EXPECT_DOUBLE_EQ(r.value, 1.5);
    EXPECT_NEAR(r.standardError, 1.5 * std::sqrt(0.0125), 1e-14);
    // z = 0.5/0.1677 = 2.98 > 1.96 at 95%; < 3.29 at 99.9%.
    EXPECT_EQ(compare::ergodicityVerdict(r, 0.95).outcome, "inconsistent");
    EXPECT_EQ(compare::ergodicityVerdict(r, 0.999).outcome, "consistent");
    EXPECT_NEAR(compare::ergodicityVerdict(r, 0.95).zCritical, 1.959964, 1e-6);
    EXPECT_EQ(compare::ergodicityVerdict({std::nan(""), 0.1}, 0.95).outcome, "undetermined");
}
