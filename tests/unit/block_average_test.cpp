// SPDX-License-Identifier: MIT
/// Unit tests of block averages: brute-force block means, and error bars of AR(1) and white noise.
#include "core/observe/block_average.hpp"
#include "core/random/random_stream.hpp"

#include "approx.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace {

using core::Index;
using core::InputError;
using core::observe::BlockAverage;
using core::observe::BlockingLevel;
using core::observe::blockingAnalysis;
using core::observe::Estimate;
using core::observe::estimateFromBlocks;
using core::observe::plateauEstimate;
using core::observe::RunningStats;

constexpr double kRoundoff = 1e-12; // the same sums in a different order: a few ulp × n
// Statistical checks compare the mean over kSeeds runs with its expectation and allow this many
// standard errors of that mean, the standard error being the observed spread over the seeds
// divided by sqrt(kSeeds). 4σ: a correct implementation fails with probability ~1e-4 per check.
constexpr double kSigmas = 4.0;
constexpr int kSeeds = 16;

constexpr double kAr1Coefficient = 0.9;
constexpr std::size_t kAr1Length = std::size_t{1} << 20;
// Blocks of b = 2^20/256 = 4096 samples ≫ tau_int = (1+a)/(2(1−a)) = 9.5: the finite-block bias of
// the block variance, 2a/(b(1−a)²)/((1+a)/(1−a)) = 2e-3, is negligible against the statistical
// spread 1/sqrt(2·255) = 4 % per seed (1.1 % for the mean over the seeds).
constexpr Index kFixedBlocks = 256;
constexpr std::size_t kWhiteNoiseLength = std::size_t{1} << 16;

using RngPtr = std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)>;

RngPtr makeRng(unsigned long seed)
{
    RngPtr rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
    gsl_rng_set(rng.get(), seed);
    return rng;
}

/// x_{t+1} = a x_t + sqrt(1 − a²) ξ_t, started from the stationary N(0, 1).
std::vector<double> ar1Series(unsigned long seed, std::size_t n, double a)
{
    const RngPtr rng = makeRng(seed);
    const double noise = std::sqrt(1.0 - a * a);
    std::vector<double> x(n);
    double value = gsl_ran_gaussian_ziggurat(rng.get(), 1.0);
    for (double& v : x) {
        v = value;
        value = a * value + noise * gsl_ran_gaussian_ziggurat(rng.get(), 1.0);
    }
    return x;
}

double naiveError(std::span<const double> x)
{
    return gsl_stats_sd(x.data(), 1, x.size()) / std::sqrt(static_cast<double>(x.size()));
}

/// Same as naiveError by plain two-pass sums: GSL's running-mean update divides at every sample,
/// which would dominate the run time on the 2^20-sample series.
double naiveErrorTwoPass(std::span<const double> x)
{
    const double n = static_cast<double>(x.size());
    double sum = 0.0;
    for (const double v : x)
        sum += v;
    const double mean = sum / n;
    double squares = 0.0;
    for (const double v : x)
        squares += (v - mean) * (v - mean);
    return std::sqrt(squares / (n - 1.0) / n);
}

/// Mean of a set of per-seed values and the standard error of that mean from their spread.
struct SeedAverage {
    double mean;
    double error;
};

SeedAverage seedAverage(const std::vector<double>& values)
{
    return {gsl_stats_mean(values.data(), 1, values.size()),
            gsl_stats_sd(values.data(), 1, values.size()) /
                std::sqrt(static_cast<double>(values.size()))};
}

struct SeriesErrors {
    Estimate plateau;
    Estimate fixedBlocks;
    double naive;
};

/// The AR(1) runs are shared by several tests and generated once (16 × 2^20 samples, ~0.2 s).
const std::vector<SeriesErrors>& ar1Errors()
{
    static const std::vector<SeriesErrors> results = [] {
        std::vector<SeriesErrors> r;
        for (int s = 0; s < kSeeds; ++s) {
            const std::vector<double> x =
                ar1Series(1000 + static_cast<unsigned long>(s), kAr1Length, kAr1Coefficient);
            r.push_back(
                {plateauEstimate(x), estimateFromBlocks(x, kFixedBlocks), naiveErrorTwoPass(x)});
        }
        return r;
    }();
    return results;
}

/// Asymptotic standard error of the mean of n samples of the unit-variance AR(1) process,
/// sqrt((1+a)/(1−a)/n); the finite-n correction is O(1/n) relative, 1e-5 here.
double ar1ExactError(double a, std::size_t n)
{
    return std::sqrt((1.0 + a) / (1.0 - a) / static_cast<double>(n));
}

/// The plateau rule leaves an underestimate of at most ~2 standardErrorError of the chosen level
/// (see plateauEstimate); this is that allowance, relative, averaged over the seeds.
double plateauBiasAllowance(const std::vector<SeriesErrors>& runs)
{
    double sum = 0.0;
    for (const SeriesErrors& r : runs)
        sum += 2.0 / std::sqrt(2.0 * static_cast<double>(r.plateau.blocks - 1));
    return sum / static_cast<double>(runs.size());
}

TEST(BlockAverage, ClosedBlockMeansEqualBruteForce)
{
    const RngPtr rng = makeRng(7);
    constexpr Index kPerBlock = 10;
    std::vector<double> x(103);
    for (double& v : x)
        v = gsl_ran_gaussian_ziggurat(rng.get(), 2.0) + 5.0;

    BlockAverage blocks(kPerBlock);
    std::vector<double> returned;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const std::optional<double> closed = blocks.add(x[i]);
        EXPECT_EQ(closed.has_value(), (i + 1) % kPerBlock == 0) << "sample " << i;
        if (closed)
            returned.push_back(*closed);
    }

    // Brute force: the same in-order sum divided by the block size, so equality is exact.
    std::vector<double> expected;
    for (std::size_t b = 0; b + kPerBlock <= x.size(); b += kPerBlock) {
        double sum = 0.0;
        for (std::size_t i = b; i < b + kPerBlock; ++i)
            sum += x[i];
        expected.push_back(sum / static_cast<double>(kPerBlock));
    }
    ASSERT_EQ(blocks.blockMeans().size(), expected.size());
    for (std::size_t b = 0; b < expected.size(); ++b) {
        EXPECT_EQ(blocks.blockMeans()[b], expected[b]) << "block " << b;
        EXPECT_EQ(returned[b], expected[b]) << "block " << b;
    }
    EXPECT_EQ(blocks.sampleStats().count(), 103);
}

TEST(BlockAverage, EstimateIsMeanAndErrorOfBlockMeans)
{
    const RngPtr rng = makeRng(8);
    BlockAverage blocks(7);
    for (int i = 0; i < 7 * 12 + 3; ++i)
        blocks.add(gsl_rng_uniform(rng.get()));

    const std::vector<double>& means = blocks.blockMeans();
    const Estimate e = blocks.estimate();
    EXPECT_EQ(e.blocks, 12);
    EXPECT_TRUE(test::approxRelative(e.mean, gsl_stats_mean(means.data(), 1, means.size()),
                                     kRoundoff));
    EXPECT_TRUE(test::approxRelative(e.standardError, naiveError(means), kRoundoff));
}

TEST(BlockAverage, ErrorIsNaNWithFewerThanTwoBlocks)
{
    BlockAverage blocks(4);
    EXPECT_TRUE(std::isnan(blocks.estimate().mean));
    for (int i = 0; i < 7; ++i)
        blocks.add(1.0 + i);
    const Estimate e = blocks.estimate();
    EXPECT_EQ(e.blocks, 1);
    EXPECT_TRUE(test::approxRelative(e.mean, 2.5, kRoundoff));
    EXPECT_TRUE(std::isnan(e.standardError));
}

TEST(BlockAverage, RejectsNonPositiveBlockSize)
{
    EXPECT_THROW(BlockAverage(0), InputError);
    EXPECT_THROW(BlockAverage(-3), InputError);
}

TEST(BlockEstimate, DropsTheRemainderAtTheStart)
{
    // 10 samples in 3 blocks of 3: the first sample (an outlier) is the one dropped.
    const std::vector<double> x = {1e6, 1.0, 2.0, 3.0, 5.0, 5.0, 8.0, 7.0, 9.0, 11.0};
    const Estimate e = estimateFromBlocks(x, 3);
    const std::vector<double> expectedMeans = {2.0, 6.0, 9.0};
    EXPECT_EQ(e.blocks, 3);
    EXPECT_TRUE(test::approxRelative(e.mean, 17.0 / 3.0, kRoundoff));
    EXPECT_TRUE(test::approxRelative(e.standardError, naiveError(expectedMeans), kRoundoff));
}

TEST(BlockEstimate, RejectsBlockCountsOutsideTheSeries)
{
    const std::vector<double> x(10, 1.0);
    EXPECT_THROW(estimateFromBlocks(x, 0), InputError);
    EXPECT_THROW(estimateFromBlocks(x, 11), InputError);
    EXPECT_TRUE(std::isnan(estimateFromBlocks(x, 1).standardError));
}

TEST(BlockEstimate, FixedBlocksRecoverAr1StandardError)
{
    std::vector<double> ratio;
    for (const SeriesErrors& r : ar1Errors())
        ratio.push_back(r.fixedBlocks.standardError / ar1ExactError(kAr1Coefficient, kAr1Length));
    const SeedAverage avg = seedAverage(ratio);
    EXPECT_NEAR(avg.mean, 1.0, kSigmas * avg.error)
        << "statistical check (" << kSigmas << " standard errors over " << kSeeds << " seeds)";
}

TEST(BlockEstimate, WhiteNoiseBlockErrorEqualsNaiveError)
{
    std::vector<double> ratio;
    for (int s = 0; s < kSeeds; ++s) {
        const std::vector<double> x =
            ar1Series(2000 + static_cast<unsigned long>(s), kWhiteNoiseLength, 0.0);
        ratio.push_back(estimateFromBlocks(x, kFixedBlocks).standardError / naiveError(x));
    }
    const SeedAverage avg = seedAverage(ratio);
    EXPECT_NEAR(avg.mean, 1.0, kSigmas * avg.error)
        << "statistical check (" << kSigmas << " standard errors over " << kSeeds << " seeds)";
}

TEST(BlockingAnalysis, LevelsEqualBruteForceBlocksOfTheMostRecentData)
{
    const RngPtr rng = makeRng(9);
    std::vector<double> x(1000);
    for (double& v : x)
        v = gsl_ran_gaussian_ziggurat(rng.get(), 1.0);

    const std::vector<BlockingLevel> levels = blockingAnalysis(x);
    // 1000/2^k ≥ 4 blocks for k = 0..7.
    ASSERT_EQ(levels.size(), 8U);
    for (std::size_t k = 0; k < levels.size(); ++k) {
        const Index blockSize = Index{1} << k;
        const Index blocks = 1000 / blockSize;
        EXPECT_EQ(levels[k].blockSize, blockSize);
        EXPECT_EQ(levels[k].blocks, blocks);
        const std::span<const double> tail =
            std::span<const double>(x).last(static_cast<std::size_t>(blocks * blockSize));
        const double expected = estimateFromBlocks(tail, blocks).standardError;
        EXPECT_TRUE(test::approxRelative(levels[k].standardError, expected, kRoundoff))
            << "level " << k;
        EXPECT_TRUE(test::approxRelative(levels[k].standardErrorError,
                                         expected / std::sqrt(2.0 * static_cast<double>(blocks - 1)),
                                         kRoundoff))
            << "level " << k;
    }
    EXPECT_TRUE(test::approxRelative(levels[0].standardError, naiveError(x), kRoundoff));
}

TEST(BlockingAnalysis, RejectsSeriesShorterThanFourSamples)
{
    const std::vector<double> x = {1.0, 2.0, 3.0};
    EXPECT_THROW(blockingAnalysis(x), InputError);
    EXPECT_THROW(plateauEstimate(x), InputError);
}

TEST(BlockingPlateau, RecoversAr1StandardError)
{
    const std::vector<SeriesErrors>& runs = ar1Errors();
    std::vector<double> ratio;
    for (const SeriesErrors& r : runs)
        ratio.push_back(r.plateau.standardError / ar1ExactError(kAr1Coefficient, kAr1Length));
    const SeedAverage avg = seedAverage(ratio);
    const double tolerance = kSigmas * avg.error + plateauBiasAllowance(runs);
    EXPECT_NEAR(avg.mean, 1.0, tolerance)
        << "statistical check (" << kSigmas << " standard errors over " << kSeeds
        << " seeds, plus the plateau rule's bias allowance)";
}

TEST(BlockingPlateau, NaiveErrorUnderestimatesAr1BySqrtNineteen)
{
    // (1+a)/(1−a) = 19 for a = 0.9: the statistical inefficiency 2 tau_int.
    const std::vector<SeriesErrors>& runs = ar1Errors();
    std::vector<double> ratio;
    for (const SeriesErrors& r : runs)
        ratio.push_back(r.plateau.standardError / r.naive);
    const SeedAverage avg = seedAverage(ratio);
    const double expected = std::sqrt(19.0);
    const double tolerance = expected * plateauBiasAllowance(runs) + kSigmas * avg.error;
    EXPECT_NEAR(avg.mean, expected, tolerance)
        << "statistical check (" << kSigmas << " standard errors over " << kSeeds << " seeds)";
}

TEST(BlockingPlateau, WhiteNoiseErrorEqualsNaiveError)
{
    std::vector<double> ratio;
    for (int s = 0; s < kSeeds; ++s) {
        const std::vector<double> x =
            ar1Series(3000 + static_cast<unsigned long>(s), kWhiteNoiseLength, 0.0);
        const Estimate e = plateauEstimate(x);
        ratio.push_back(e.standardError / naiveError(x));
        EXPECT_TRUE(test::approxRelative(e.mean, gsl_stats_mean(x.data(), 1, x.size()),
                                         kRoundoff));
    }
    // Uncorrelated data stop at a low level, whose relative error is ≤ 1/sqrt(2·2^13) ≈ 0.8 %.
    constexpr double kLowLevelError = 0.01;
    const SeedAverage avg = seedAverage(ratio);
    EXPECT_NEAR(avg.mean, 1.0, kSigmas * avg.error + kLowLevelError)
        << "statistical check (" << kSigmas << " standard errors over " << kSeeds << " seeds)";
}

TEST(BlockingPlateau, NoPlateauForARampGivesNaN)
{
    // Block means of a ramp keep their spread, so the error grows by sqrt(2) at every level.
    std::vector<double> x(1024);
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = static_cast<double>(i);
    const Estimate e = plateauEstimate(x);
    EXPECT_TRUE(std::isnan(e.standardError));
    EXPECT_EQ(e.blocks, 0);
    EXPECT_TRUE(test::approxRelative(e.mean, 511.5, kRoundoff));
}

} // namespace

TEST(CorrelatedEstimate, IntegratedTimeOfAnAr1SeriesMatchesTheClosedForm)
{
    // x_{k+1} = ρ x_k + √(1−ρ²) ξ: var(mean) = (σ²/n)(1+ρ)/(1−ρ), so τ_int = (1+ρ)/(2(1−ρ)) = 9.5 at ρ = 0.9.
    constexpr double kRho = 0.9;
    core::random::RandomStream rng(4, core::random::StreamId::Test);
    std::vector<double> x(1 << 18);
    double v = 0.0;
    for (double& s : x) s = v = kRho * v + std::sqrt(1.0 - kRho * kRho) * rng.gaussian();
    const core::observe::CorrelatedEstimate e = core::observe::correlatedEstimate(x);
    const double exact = (1.0 + kRho) / (2.0 * (1.0 - kRho));
    EXPECT_TRUE(e.plateau);
    // 2^18 samples ≈ 1.4·10⁴ correlation times: the plateau's own error is ~5%, and the blocking
    // rule leaves at most ~2 of those as underestimate (block_average.hpp), hence 15%.
    EXPECT_NEAR(e.integratedTime / exact, 1.0, 0.15) << "tau_int = " << e.integratedTime;
    // Independent samples: τ_int = 1/2.
    std::vector<double> white(1 << 14);
    for (double& s : white) s = rng.gaussian();
    EXPECT_NEAR(core::observe::correlatedEstimate(white).integratedTime, 0.5, 0.1);
}

TEST(LagOneAutocorrelation, KnownAnswersByHand)
{
    using core::observe::lagOneAutocorrelation;
    // +1, −1, … (n = 10): b̄ = 0, Σ d² = 10, Σ d_i d_{i+1} = −9, so r₁ = −9/10.
    std::vector<double> alternating(10);
    for (std::size_t i = 0; i < alternating.size(); ++i)
        alternating[i] = i % 2 == 0 ? 1.0 : -1.0;
    EXPECT_TRUE(test::approxRelative(lagOneAutocorrelation(alternating), -0.9, kRoundoff));
    // +1, −1, +1, −1, +1: b̄ = 0.2, d = (0.8, −1.2, …), Σ d² = 3·0.64 + 2·1.44 = 4.8,
    // Σ d_i d_{i+1} = 4·(−0.96) = −3.84, so r₁ = −0.8.
    const std::vector<double> odd{1.0, -1.0, 1.0, -1.0, 1.0};
    EXPECT_TRUE(test::approxRelative(lagOneAutocorrelation(odd), -0.8, kRoundoff));
    // 1, 2, 3, 4: d = (−1.5, −0.5, 0.5, 1.5), Σ d² = 5, Σ d_i d_{i+1} = 0.75 − 0.25 + 0.75 = 1.25: r₁ = 1/4.
    const std::vector<double> ramp{1.0, 2.0, 3.0, 4.0};
    EXPECT_TRUE(test::approxRelative(lagOneAutocorrelation(ramp), 0.25, kRoundoff));
}

TEST(LagOneAutocorrelation, NaNForFewerThanThreeValuesOrNoSpread)
{
    using core::observe::lagOneAutocorrelation;
    EXPECT_TRUE(std::isnan(lagOneAutocorrelation(std::vector<double>{})));
    EXPECT_TRUE(std::isnan(lagOneAutocorrelation(std::vector<double>{1.0, 2.0})));
    EXPECT_TRUE(std::isnan(lagOneAutocorrelation(std::vector<double>{3.0, 3.0, 3.0, 3.0})));
}

TEST(LagOneAutocorrelation, Ar1CoefficientAndIndependentNormals)
{
    using core::observe::lagOneAutocorrelation;
    // r₁'s standard error is ≈ √((1 − a²)/n) ≤ 1/√n (Bartlett) and its bias O(1/n): 4/√n is a 4σ bound.
    constexpr std::size_t kLength = 100000;
    const double bound = 4.0 / std::sqrt(static_cast<double>(kLength));
    EXPECT_NEAR(lagOneAutocorrelation(ar1Series(4000, kLength, 0.8)), 0.8, bound);
    EXPECT_NEAR(lagOneAutocorrelation(ar1Series(4001, kLength, 0.0)), 0.0, bound);
}

TEST(FirstBlockDeviation, KnownAnswerByHand)
{
    // {9 | 1, 2, 3, 6}: the rest has mean 3 and sd sqrt(14/3); difference 6, error sd sqrt(1 + 1/4)
    const auto d = core::observe::firstBlockDeviation(std::vector<double>{9.0, 1.0, 2.0, 3.0, 6.0});
    EXPECT_TRUE(test::approxRelative(d.mean, 6.0, kRoundoff));
    EXPECT_TRUE(test::approxRelative(d.standardError, std::sqrt(14.0 / 3.0 * 1.25), kRoundoff));
    EXPECT_EQ(d.blocks, 5);
    EXPECT_TRUE(std::isnan(core::observe::firstBlockDeviation(std::vector<double>{1.0, 2.0, 3.0}).mean));
}

TEST(FirstBlockDeviation, StationaryBlocksPassAndAResidualTransientIsFound)
{
    // 400 repeats of 8 independent unit-normal "block means": the ratio is t with 6 dof, beyond 4
    // with probability 0.0071 (2.8 expected; at most 9 is beyond 3.7 sigma of that binomial). With
    // the first block 8 sigma off (a start-up not over), the ratio has mean 8/sqrt(8/7) = 7.5 and
    // falls below 4 only where the others' sd comes out ~1.8x its value: rare (at most 5%).
    const RngPtr rng = makeRng(4100);
    int flagged = 0, found = 0;
    for (int repeat = 0; repeat < 400; ++repeat) {
        std::vector<double> stationary(8), transient(8);
        for (int k = 0; k < 8; ++k) {
            stationary[k] = gsl_ran_gaussian_ziggurat(rng.get(), 1.0);
            transient[k] = gsl_ran_gaussian_ziggurat(rng.get(), 1.0) + (k == 0 ? 8.0 : 0.0);
        }
        const auto a = core::observe::firstBlockDeviation(stationary), b = core::observe::firstBlockDeviation(transient);
        flagged += std::abs(a.mean) > 4.0 * a.standardError;
        found += b.mean > 4.0 * b.standardError;
    }
    EXPECT_LE(flagged, 9);
    EXPECT_GE(found, 380);
}
