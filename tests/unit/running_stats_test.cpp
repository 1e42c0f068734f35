// SPDX-License-Identifier: MIT
/// Unit tests of RunningStats against GSL's two-pass statistics.
#include "core/observe/running_stats.hpp"

#include "approx.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

using core::observe::RunningStats;

constexpr double kRoundoff = 1e-12; // single-pass vs two-pass on O(1) data: a few ulp × n
// Samples offset by 1e8 with unit spread: Welford's delta-based update keeps a relative error of
// about eps·offset/spread ~ 1e-8 in the variance; a sum-of-squares formula would lose all digits
// (eps·offset² ~ 1).
constexpr double kLargeOffsetTol = 1e-6;

using RngPtr = std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)>;

RngPtr makeRng(unsigned long seed)
{
    RngPtr rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
    gsl_rng_set(rng.get(), seed);
    return rng;
}

std::vector<double> gaussianSamples(unsigned long seed, std::size_t n, double offset, double sigma)
{
    const RngPtr rng = makeRng(seed);
    std::vector<double> x(n);
    for (double& v : x)
        v = offset + gsl_ran_gaussian_ziggurat(rng.get(), sigma);
    return x;
}

RunningStats accumulate(const std::vector<double>& x, std::size_t begin, std::size_t end)
{
    RunningStats stats;
    for (std::size_t i = begin; i < end; ++i)
        stats.add(x[i]);
    return stats;
}

TEST(RunningStats, MatchesGslMeanVarianceAndRange)
{
    const std::vector<double> x = gaussianSamples(11, 1000, 3.0, 2.0);
    const RunningStats stats = accumulate(x, 0, x.size());

    EXPECT_EQ(stats.count(), 1000);
    EXPECT_TRUE(test::approxRelative(stats.mean(), gsl_stats_mean(x.data(), 1, x.size()),
                                     kRoundoff));
    // gsl_stats_variance is the unbiased (n − 1) estimator.
    EXPECT_TRUE(test::approxRelative(stats.variance(), gsl_stats_variance(x.data(), 1, x.size()),
                                     kRoundoff));
    EXPECT_TRUE(test::approxRelative(stats.standardDeviation(),
                                     gsl_stats_sd(x.data(), 1, x.size()), kRoundoff));
    EXPECT_TRUE(test::approxRelative(stats.naiveStandardError(),
                                     gsl_stats_sd(x.data(), 1, x.size()) / std::sqrt(1000.0),
                                     kRoundoff));
    EXPECT_EQ(stats.min(), gsl_stats_min(x.data(), 1, x.size()));
    EXPECT_EQ(stats.max(), gsl_stats_max(x.data(), 1, x.size()));
}

TEST(RunningStats, VarianceIsUnbiasedOnAHandExample)
{
    RunningStats stats;
    for (const double v : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0})
        stats.add(v);
    // Σ(x − 5)² = 32 over 8 samples: population variance 4, unbiased 32/7.
    EXPECT_TRUE(test::approxRelative(stats.mean(), 5.0, kRoundoff));
    EXPECT_TRUE(test::approxRelative(stats.variance(), 32.0 / 7.0, kRoundoff));
}

TEST(RunningStats, StaysAccurateWithALargeOffset)
{
    const std::vector<double> x = gaussianSamples(12, 10000, 1e8, 1.0);
    const RunningStats stats = accumulate(x, 0, x.size());
    EXPECT_TRUE(test::approxRelative(stats.variance(), gsl_stats_variance(x.data(), 1, x.size()),
                                     kLargeOffsetTol));
}

TEST(RunningStats, MergeOfPartsEqualsSingleStream)
{
    const std::vector<double> x = gaussianSamples(13, 1001, -1.5, 0.7);
    const RunningStats whole = accumulate(x, 0, x.size());

    // Unequal parts exercise the weighted form of Chan's formula.
    RunningStats merged = accumulate(x, 0, 137);
    merged.merge(accumulate(x, 137, 600));
    merged.merge(accumulate(x, 600, x.size()));

    EXPECT_EQ(merged.count(), whole.count());
    EXPECT_TRUE(test::approxRelative(merged.mean(), whole.mean(), kRoundoff));
    EXPECT_TRUE(test::approxRelative(merged.variance(), whole.variance(), kRoundoff));
    EXPECT_EQ(merged.min(), whole.min());
    EXPECT_EQ(merged.max(), whole.max());
}

TEST(RunningStats, MergeWithEmptyIsIdentity)
{
    const std::vector<double> x = gaussianSamples(14, 50, 0.0, 1.0);
    const RunningStats part = accumulate(x, 0, x.size());

    RunningStats intoEmpty;
    intoEmpty.merge(part);
    RunningStats withEmpty = part;
    withEmpty.merge(RunningStats{});

    for (const RunningStats& s : {intoEmpty, withEmpty}) {
        EXPECT_EQ(s.count(), part.count());
        EXPECT_EQ(s.mean(), part.mean());
        EXPECT_EQ(s.variance(), part.variance());
        EXPECT_EQ(s.min(), part.min());
        EXPECT_EQ(s.max(), part.max());
    }
}

TEST(RunningStats, UndefinedMomentsAreNaN)
{
    RunningStats stats;
    EXPECT_EQ(stats.count(), 0);
    EXPECT_TRUE(std::isnan(stats.mean()));
    EXPECT_TRUE(std::isnan(stats.min()));
    EXPECT_TRUE(std::isnan(stats.max()));
    stats.add(4.0);
    EXPECT_EQ(stats.mean(), 4.0);
    EXPECT_TRUE(std::isnan(stats.variance()));
    EXPECT_TRUE(std::isnan(stats.naiveStandardError()));
}

} // namespace
