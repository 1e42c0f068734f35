// SPDX-License-Identifier: MIT
/// Unit tests of DisplacementCorrelator: brute force, ballistic closed form, random-walk statistics.
#include "core/observe/time_correlator.hpp"

#include "approx.hpp"

#include <Eigen/Core>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

using core::Index;
using core::InputError;
using core::observe::Channel;
using core::observe::DisplacementCorrelator;

constexpr double kRoundoff = 1e-12; // same sums in another order, values O(1–10)
// Stochastic checks: this many (estimated) standard errors; a correct implementation fails one
// check with probability ~1e-4.
constexpr double kSigmas = 4.0;

using RngPtr = std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)>;

RngPtr makeRng(unsigned long seed)
{
    RngPtr rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
    gsl_rng_set(rng.get(), seed);
    return rng;
}

/// Trajectory of N independent Gaussian random walkers with unit step variance and a constant
/// per-step drift; column t is the sample at time t.
Eigen::MatrixXd randomWalk(unsigned long seed, Index n, Index samples,
                           const Eigen::VectorXd& drift)
{
    const RngPtr rng = makeRng(seed);
    Eigen::MatrixXd x(n, samples);
    x.col(0).setZero();
    for (Index t = 1; t < samples; ++t)
        for (Index i = 0; i < n; ++i)
            x(i, t) = x(i, t - 1) + drift(i) + gsl_ran_gaussian_ziggurat(rng.get(), 1.0);
    return x;
}

/// Brute force over all origins of the first `samples` columns: per-origin values v_k(lag).
std::vector<double> originValues(const Eigen::MatrixXd& x, Index samples, const Channel& ch,
                                 Index stride, Index lag)
{
    std::vector<double> v;
    for (Index t0 = 0; t0 + lag < samples; t0 += stride) {
        double sum = 0.0;
        for (Index i = 0; i < x.rows(); ++i)
            sum += ch.weight(i) * std::pow(x(i, t0 + lag) - x(i, t0), ch.power);
        v.push_back(sum);
    }
    return v;
}

/// The documented block rule, written out directly: c = smallest power of two with
/// K ≤ 2·originBlocks·c; blocks are the chunks of c origins that all completed the lag.
double bruteForceStandardError(const std::vector<double>& v, Index totalOrigins,
                               Index originBlocks)
{
    Index c = 1;
    while (totalOrigins > 2 * originBlocks * c)
        c *= 2;
    std::vector<double> blockMeans;
    for (Index j = 0; (j + 1) * c <= static_cast<Index>(v.size()); ++j) {
        double sum = 0.0;
        for (Index k = j * c; k < (j + 1) * c; ++k)
            sum += v[static_cast<std::size_t>(k)];
        blockMeans.push_back(sum / static_cast<double>(c));
    }
    if (blockMeans.size() < 2)
        return std::nan("");
    return gsl_stats_sd(blockMeans.data(), 1, blockMeans.size()) /
           std::sqrt(static_cast<double>(blockMeans.size()));
}

TEST(DisplacementCorrelator, MeanAndErrorEqualBruteForce)
{
    constexpr Index kN = 5;
    constexpr Index kMaxLag = 10;
    constexpr Index kStride = 3;
    constexpr Index kBlocks = 3;
    constexpr Index kSamples = 200;
    const Eigen::MatrixXd x = randomWalk(21, kN, kSamples, Eigen::VectorXd::Zero(kN));

    const RngPtr rng = makeRng(22);
    Eigen::VectorXd charges(kN);
    for (Index i = 0; i < kN; ++i)
        charges(i) = 2.0 * gsl_rng_uniform(rng.get()) - 1.0;
    Eigen::VectorXd speciesMask = Eigen::VectorXd::Zero(kN);
    speciesMask(0) = speciesMask(2) = 0.5;
    const std::vector<Channel> channels = {{"ad", charges, 1}, {"msd", speciesMask, 2}};

    DisplacementCorrelator corr(kN, kMaxLag, kStride, channels, kBlocks);
    // Checked at several run lengths, before and after chunks have been merged.
    for (Index t = 0; t < kSamples; ++t) {
        corr.add(x.col(t));
        const Index samples = t + 1;
        if (samples != 7 && samples != 40 && samples != 121 && samples != kSamples)
            continue;
        const Index totalOrigins = (samples + kStride - 1) / kStride;
        for (std::size_t c = 0; c < channels.size(); ++c) {
            const Eigen::VectorXd mean = corr.mean(static_cast<Index>(c));
            const Eigen::VectorXd error = corr.standardError(static_cast<Index>(c));
            for (Index lag = 0; lag <= kMaxLag; ++lag) {
                const std::vector<double> v = originValues(x, samples, channels[c], kStride, lag);
                ASSERT_EQ(corr.origins(lag), static_cast<Index>(v.size()))
                    << "samples " << samples << " lag " << lag;
                if (v.empty()) {
                    EXPECT_TRUE(std::isnan(mean(lag)));
                    continue;
                }
                const double expectedMean = gsl_stats_mean(v.data(), 1, v.size());
                EXPECT_TRUE(test::approxRelative(mean(lag), expectedMean, kRoundoff))
                    << channels[c].name << " samples " << samples << " lag " << lag << ": "
                    << mean(lag) << " vs " << expectedMean;
                const double expectedError = bruteForceStandardError(v, totalOrigins, kBlocks);
                if (std::isnan(expectedError))
                    EXPECT_TRUE(std::isnan(error(lag)));
                else
                    EXPECT_TRUE(test::approxRelative(error(lag), expectedError, kRoundoff))
                        << channels[c].name << " samples " << samples << " lag " << lag << ": "
                        << error(lag) << " vs " << expectedError;
            }
        }
    }
    EXPECT_EQ(corr.originsPerBlock(), 16); // 67 origins ≤ 2·3·16
}

TEST(DisplacementCorrelator, BallisticMotionGivesMeanSquaredVelocityTimesLagSquared)
{
    // Dyadic velocities and integer times: every displacement, square and sum is exact, and so
    // is the division of K identical values by K.
    constexpr Index kN = 4;
    constexpr Index kMaxLag = 20;
    const Eigen::Vector4d velocity(-0.75, -0.5, 0.25, 1.0);
    const double meanSquaredVelocity = velocity.squaredNorm() / kN; // 30/64
    DisplacementCorrelator corr(kN, kMaxLag, 2,
                                {{"msd", Eigen::VectorXd::Constant(kN, 1.0 / kN), 2}});
    for (Index t = 0; t < 300; ++t)
        corr.add(velocity * static_cast<double>(t));

    const Eigen::VectorXd msd = corr.mean(0);
    const Eigen::VectorXd error = corr.standardError(0);
    for (Index lag = 0; lag <= kMaxLag; ++lag) {
        EXPECT_EQ(msd(lag), meanSquaredVelocity * static_cast<double>(lag * lag)) << "lag " << lag;
        EXPECT_EQ(error(lag), 0.0) << "every origin sees the same displacement; lag " << lag;
    }
}

TEST(DisplacementCorrelator, RandomWalkMsdEqualsLagAndErrorMatchesSpread)
{
    constexpr Index kN = 32;
    constexpr Index kSamples = 16384;
    constexpr Index kMaxLag = 64;
    constexpr Index kStride = 4;
    constexpr int kRepetitions = 24;
    // Reported error vs the spread over kRepetitions independent runs. The spread itself has a
    // relative sampling error 1/sqrt(2(R−1)) = 0.15, the mean reported error ~0.03 (≥ 16 blocks
    // per run, averaged over R), and adjacent origin blocks (512 samples) share ≤ 64 samples,
    // which lowers the reported error by ≲ 10 %. 3 × 0.15 plus that bias is a factor 1.7 on
    // either side. Treating the overlapping origins as independent would be too small by ~4.
    constexpr double kSpreadFactor = 1.7;
    const std::vector<Index> lags = {1, 4, 16, 64};

    std::vector<std::vector<double>> msd(lags.size());
    std::vector<std::vector<double>> error(lags.size());
    for (int r = 0; r < kRepetitions; ++r) {
        const RngPtr rng = makeRng(100 + static_cast<unsigned long>(r));
        DisplacementCorrelator corr(kN, kMaxLag, kStride,
                                    {{"msd", Eigen::VectorXd::Constant(kN, 1.0 / kN), 2}});
        Eigen::VectorXd x = Eigen::VectorXd::Zero(kN);
        for (Index t = 0; t < kSamples; ++t) {
            corr.add(x);
            for (Index i = 0; i < kN; ++i)
                x(i) += gsl_ran_gaussian_ziggurat(rng.get(), 1.0);
        }
        const Eigen::VectorXd m = corr.mean(0);
        const Eigen::VectorXd e = corr.standardError(0);
        for (std::size_t l = 0; l < lags.size(); ++l) {
            msd[l].push_back(m(lags[l]));
            error[l].push_back(e(lags[l]));
        }
    }

    for (std::size_t l = 0; l < lags.size(); ++l) {
        const double lag = static_cast<double>(lags[l]);
        const double pooledMean = gsl_stats_mean(msd[l].data(), 1, msd[l].size());
        double sumSquaredErrors = 0.0;
        for (const double e : error[l])
            sumSquaredErrors += e * e;
        const double pooledError = std::sqrt(sumSquaredErrors) / kRepetitions;
        EXPECT_NEAR(pooledMean, lag, kSigmas * pooledError)
            << "statistical check (" << kSigmas << " reported standard errors), lag " << lag;

        const double spread = gsl_stats_sd(msd[l].data(), 1, msd[l].size());
        const double meanReported = gsl_stats_mean(error[l].data(), 1, error[l].size());
        EXPECT_GT(meanReported, spread / kSpreadFactor) << "lag " << lag;
        EXPECT_LT(meanReported, spread * kSpreadFactor) << "lag " << lag;
    }
}

TEST(DisplacementCorrelator, AverageDisplacementOfChargedWalkersIsForceTimesLag)
{
    constexpr Index kN = 64;
    constexpr Index kSamples = 8192;
    constexpr Index kMaxLag = 64;
    constexpr double kForce = 0.05; // drift per sample of a +1 walker [length]

    // Balanced charges ε_i = ±1 in random order: no centre-of-mass drift.
    std::vector<double> charges(kN);
    for (Index i = 0; i < kN; ++i)
        charges[static_cast<std::size_t>(i)] = i < kN / 2 ? 1.0 : -1.0;
    const RngPtr rng = makeRng(31);
    gsl_ran_shuffle(rng.get(), charges.data(), charges.size(), sizeof(double));
    const Eigen::VectorXd epsilon = Eigen::Map<const Eigen::VectorXd>(charges.data(), kN);

    const Eigen::MatrixXd x = randomWalk(32, kN, kSamples, kForce * epsilon);
    DisplacementCorrelator corr(kN, kMaxLag, 2,
                                {{"ad", epsilon / static_cast<double>(kN), 1},
                                 {"msd", Eigen::VectorXd::Constant(kN, 1.0 / kN), 2}});
    for (Index t = 0; t < kSamples; ++t)
        corr.add(x.col(t));

    const Index ad = corr.channelIndex("ad");
    const Index msd = corr.channelIndex("msd");
    const Eigen::VectorXd adMean = corr.mean(ad);
    const Eigen::VectorXd adError = corr.standardError(ad);
    const Eigen::VectorXd msdMean = corr.mean(msd);
    const Eigen::VectorXd msdError = corr.standardError(msd);
    for (const Index lag : {1, 8, 32, 64}) {
        const double l = static_cast<double>(lag);
        EXPECT_NEAR(adMean(lag), kForce * l, kSigmas * adError(lag))
            << "statistical check (" << kSigmas << " standard errors), lag " << lag;
        // Diffusion plus the drift of either sign: ℓ + f²ℓ².
        EXPECT_NEAR(msdMean(lag), l + kForce * kForce * l * l, kSigmas * msdError(lag))
            << "statistical check (" << kSigmas << " standard errors), lag " << lag;
    }
    // The check above is sharp: a correlator that lost the sign of the weights (AD = 0) misses by
    // more than 5 times the tolerance.
    EXPECT_GT(kForce * static_cast<double>(kMaxLag), 5.0 * kSigmas * adError(kMaxLag));
}

TEST(DisplacementCorrelator, RejectsInvalidInput)
{
    const Eigen::VectorXd w = Eigen::VectorXd::Constant(3, 1.0 / 3.0);
    const std::vector<Channel> ok = {{"msd", w, 2}};
    EXPECT_THROW(DisplacementCorrelator(0, 5, 1, ok), InputError);
    EXPECT_THROW(DisplacementCorrelator(3, 0, 1, ok), InputError);
    EXPECT_THROW(DisplacementCorrelator(3, 5, 0, ok), InputError);
    EXPECT_THROW(DisplacementCorrelator(3, 5, 1, ok, 1), InputError);
    EXPECT_THROW(DisplacementCorrelator(3, 5, 1, {}), InputError);
    EXPECT_THROW(DisplacementCorrelator(3, 5, 1, {{"msd", Eigen::VectorXd::Ones(4), 2}}),
                 InputError);
    EXPECT_THROW(DisplacementCorrelator(3, 5, 1, {{"cube", w, 3}}), InputError);
    EXPECT_THROW(DisplacementCorrelator(3, 5, 1, {{"a", w, 1}, {"a", w, 2}}), InputError);

    DisplacementCorrelator corr(3, 5, 1, ok);
    EXPECT_THROW(corr.add(Eigen::VectorXd::Zero(2)), InputError);
    EXPECT_THROW(corr.origins(6), InputError);
    EXPECT_THROW(corr.mean(1), InputError);
    EXPECT_THROW(corr.channelIndex("ad"), InputError);
}

} // namespace
