// SPDX-License-Identifier: MIT
/// Unit tests of RandomStream: reproducibility, stream independence, checkpoints and moments.
#include "core/random/random_stream.hpp"

#include "core/types.hpp"

#include <gsl/gsl_statistics_double.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using core::random::RandomStream;
using core::random::StreamId;

// Moments of n deviates are checked to this many of their standard errors; the seeds are fixed,
// so the test is deterministic, and a correct generator fails a check with probability ~6e-7.
constexpr double kSigmas = 5.0;
constexpr std::size_t kMomentSamples = std::size_t{1} << 20;

/// A mixed sequence of all three kinds of draw, so every entry point is covered.
std::vector<double> drawMixed(RandomStream& stream, int n)
{
    std::vector<double> values;
    for (int i = 0; i < n; ++i) {
        values.push_back(stream.uniform());
        values.push_back(stream.gaussian(1.7));
        values.push_back(static_cast<double>(stream.uniformInt(1000)));
    }
    return values;
}

std::vector<double> drawUniform(RandomStream& stream, std::size_t n)
{
    std::vector<double> values(n);
    for (double& v : values)
        v = stream.uniform();
    return values;
}

TEST(RandomStream, SameSeedAndIdGiveTheSameSequence)
{
    RandomStream a(42, StreamId::Langevin);
    RandomStream b(42, StreamId::Langevin);
    const std::vector<double> x = drawMixed(a, 1000);
    const std::vector<double> y = drawMixed(b, 1000);
    for (std::size_t i = 0; i < x.size(); ++i)
        ASSERT_EQ(x[i], y[i]) << "draw " << i; // bit-for-bit
}

TEST(RandomStream, DifferentIdsOrSeedsGiveDifferentSequences)
{
    const std::vector<StreamId> ids = {StreamId::Insertion, StreamId::InitialVelocity,
                                       StreamId::Langevin, StreamId::Charges, StreamId::Test};
    // Independent uniform sequences have Pearson correlation ~ N(0, 1/n).
    constexpr std::size_t kN = 4096;
    const double correlationBound = kSigmas / std::sqrt(static_cast<double>(kN));

    std::vector<std::vector<double>> sequences;
    for (const StreamId id : ids) {
        RandomStream s(42, id);
        sequences.push_back(drawUniform(s, kN));
    }
    RandomStream otherSeed(43, StreamId::Langevin);
    sequences.push_back(drawUniform(otherSeed, kN));

    for (std::size_t a = 0; a < sequences.size(); ++a) {
        for (std::size_t b = 0; b < a; ++b) {
            int equal = 0;
            for (std::size_t i = 0; i < kN; ++i)
                equal += sequences[a][i] == sequences[b][i] ? 1 : 0;
            // 32-bit resolution: a chance coincidence has probability 2^-32 per draw.
            EXPECT_EQ(equal, 0) << "streams " << a << " and " << b;
            const double r =
                gsl_stats_correlation(sequences[a].data(), 1, sequences[b].data(), 1, kN);
            EXPECT_LT(std::abs(r), correlationBound) << "streams " << a << " and " << b;
        }
    }
    for (std::size_t a = 0; a < ids.size(); ++a)
        for (std::size_t b = 0; b < a; ++b)
            EXPECT_NE(RandomStream::mixedSeed(42, ids[a]), RandomStream::mixedSeed(42, ids[b]));
}

TEST(RandomStream, StateRoundTripReproducesTheContinuation)
{
    RandomStream stream(7, StreamId::Test);
    drawMixed(stream, 123);
    const std::vector<unsigned char> saved = stream.state();
    const std::vector<double> first = drawMixed(stream, 500);

    stream.setState(saved);
    const std::vector<double> again = drawMixed(stream, 500);

    // A different stream restored from the same bytes continues identically too (a restart).
    RandomStream restarted(999, StreamId::Insertion);
    restarted.setState(saved);
    const std::vector<double> restartedDraws = drawMixed(restarted, 500);

    for (std::size_t i = 0; i < first.size(); ++i) {
        ASSERT_EQ(again[i], first[i]) << "draw " << i;
        ASSERT_EQ(restartedDraws[i], first[i]) << "draw " << i;
    }
}

TEST(RandomStream, SetStateRejectsAWrongSize)
{
    RandomStream stream(7, StreamId::Test);
    std::vector<unsigned char> bytes = stream.state();
    bytes.pop_back();
    EXPECT_THROW(stream.setState(bytes), core::InputError);
}

TEST(RandomStream, GaussianMomentsMatchSigma)
{
    constexpr double kSigma = 2.5;
    RandomStream stream(2024, StreamId::Test);
    std::vector<double> x(kMomentSamples);
    for (double& v : x)
        v = stream.gaussian(kSigma);

    const double n = static_cast<double>(x.size());
    const double mean = gsl_stats_mean(x.data(), 1, x.size());
    const double variance = gsl_stats_variance_m(x.data(), 1, x.size(), mean);
    const double skew = gsl_stats_skew_m_sd(x.data(), 1, x.size(), mean, std::sqrt(variance));
    const double excessKurtosis =
        gsl_stats_kurtosis_m_sd(x.data(), 1, x.size(), mean, std::sqrt(variance));

    // Standard errors of the sample moments of a Gaussian: σ/√n, σ²√(2/n), √(6/n), √(24/n).
    EXPECT_NEAR(mean, 0.0, kSigmas * kSigma / std::sqrt(n)) << "statistical check";
    EXPECT_NEAR(variance, kSigma * kSigma, kSigmas * kSigma * kSigma * std::sqrt(2.0 / n))
        << "statistical check";
    EXPECT_NEAR(skew, 0.0, kSigmas * std::sqrt(6.0 / n)) << "statistical check";
    EXPECT_NEAR(excessKurtosis, 0.0, kSigmas * std::sqrt(24.0 / n)) << "statistical check";
}

TEST(RandomStream, UniformDeviatesAreInRangeAndUnbiased)
{
    RandomStream stream(5, StreamId::Test);
    const std::vector<double> u = drawUniform(stream, kMomentSamples);
    for (const double v : u)
        ASSERT_TRUE(v >= 0.0 && v < 1.0) << v;
    const double n = static_cast<double>(u.size());
    EXPECT_NEAR(gsl_stats_mean(u.data(), 1, u.size()), 0.5, kSigmas * std::sqrt(1.0 / 12.0 / n))
        << "statistical check";

    constexpr std::uint64_t kBins = 10;
    constexpr int kDraws = 100000;
    std::vector<int> counts(kBins, 0);
    for (int i = 0; i < kDraws; ++i) {
        const std::uint64_t k = stream.uniformInt(kBins);
        ASSERT_LT(k, kBins);
        ++counts[k];
    }
    const double expected = static_cast<double>(kDraws) / kBins;
    const double binomialSd = std::sqrt(expected * (1.0 - 1.0 / kBins));
    for (std::uint64_t k = 0; k < kBins; ++k)
        EXPECT_NEAR(counts[k], expected, kSigmas * binomialSd) << "statistical check, bin " << k;
}

} // namespace
