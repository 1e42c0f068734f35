// SPDX-License-Identifier: MIT
/// Error against run time (core/observe/error_scaling): on AR(1) series, whose block error falls
/// as (run length)^(−1/2) once the blocks are much longer than τ_int, the log–log slope over the
/// prefixes shear_md uses is −½ within its error; a random walk, whose error does not shrink, is
/// not.
#include "core/observe/error_scaling.hpp"
#include "core/random/random_stream.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

/// shear_md's prefixes (RunShear::kPrefixFractions) and its 10 blocks.
const std::vector<double> kFractions = {0.0625, 0.125, 0.25, 0.375, 0.5, 0.75, 1.0};
constexpr core::Index kBlocks = 10;
constexpr std::size_t kLength = 1 << 17;   ///< the shortest prefix has 8192 samples: blocks of 819 ≫ τ_int
constexpr double kCorrelation = 0.9;       ///< AR(1) coefficient: τ_int = (1 + a)/(2(1 − a)) = 9.5 samples
constexpr int kSeries = 200;

/// x_{t+1} = a x_t + √(1 − a²) ξ_t (stationary, unit variance); a = 1 gives a random walk.
std::vector<double> autoregressive(double a, core::random::RandomStream& rng)
{
    std::vector<double> x(kLength);
    double v = rng.gaussian();
    const double kick = a < 1.0 ? std::sqrt(1.0 - a * a) : 1.0;
    for (double& s : x) {
        v = a * v + kick * rng.gaussian();
        s = v;
    }
    return x;
}

struct SlopeStatistics {
    double mean = 0.0, standardError = 0.0, spread = 0.0, meanReportedError = 0.0;
};

SlopeStatistics slopesOf(double a, std::uint64_t seed)
{
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    std::vector<double> slopes, reported;
    for (int k = 0; k < kSeries; ++k) {
        const auto x = autoregressive(a, rng);
        const auto errors = core::observe::prefixBlockErrors(x, kFractions, kBlocks);
        std::vector<double> time(kFractions.begin(), kFractions.end());
        for (double& t : time) t *= static_cast<double>(kLength);
        const auto s = core::observe::errorScaling(time, errors);
        slopes.push_back(s.slope);
        reported.push_back(s.slopeError);
    }
    SlopeStatistics out;
    for (double s : slopes) out.mean += s / kSeries;
    for (double s : slopes) out.spread += (s - out.mean) * (s - out.mean) / (kSeries - 1);
    out.spread = std::sqrt(out.spread);
    out.standardError = out.spread / std::sqrt(static_cast<double>(kSeries));
    for (double e : reported) out.meanReportedError += e / kSeries;
    return out;
}

} // namespace

TEST(ErrorScaling, ExactPowerLawGivesItsExponent)
{
    const std::vector<double> time = {1.0, 2.0, 4.0, 6.0, 8.0, 12.0, 16.0};
    std::vector<double> error;
    for (double t : time) error.push_back(3.0 / std::sqrt(t));
    const auto s = core::observe::errorScaling(time, error);
    EXPECT_NEAR(s.slope, -0.5, 1e-12);
    EXPECT_LT(s.slopeError, 1e-12);
    EXPECT_EQ(s.points, 7);
    // Non-finite and non-positive errors are left out; fewer than 3 points give NaN.
    const auto few = core::observe::errorScaling(std::vector<double>{1.0, 2.0, 4.0}, std::vector<double>{NAN, 1.0, 0.0});
    EXPECT_TRUE(std::isnan(few.slope));
}

TEST(ErrorScaling, AutoregressiveSeriesGivesMinusOneHalfWithinItsError)
{
    const auto s = slopesOf(kCorrelation, 11);
    std::cout << "AR(1), a = 0.9: slope " << s.mean << " +- " << s.standardError << " (spread " << s.spread
              << ", mean reported error " << s.meanReportedError << ")\n";
    // The mean over 200 independent series is −½ within 3 standard errors (two-sided, 0.3%).
    EXPECT_NEAR(s.mean, -0.5, 3.0 * s.standardError);
    // Last measured: −0.501 ± 0.009. One series' slope scatters by s.spread (0.124 measured: each
    // prefix error carries the ≈ 24% noise of a 10-block estimate); the reported error from the
    // residuals understates it, as the nested prefixes make the residuals correlated: measured
    // 0.072, a ratio of 0.58. It is not a 3σ bound for one run, and shear_md prints it as indicative.
    EXPECT_LT(s.spread, 0.2);
    EXPECT_GT(s.meanReportedError, 0.25 * s.spread);
    EXPECT_LT(s.meanReportedError, 2.0 * s.spread);
}

TEST(ErrorScaling, RandomWalkIsNotMistakenForAStatisticalError)
{
    // The mean of a random walk does not converge: its block "error" grows with the prefix, and the
    // slope lies far above −½ (last measured +0.508 ± 0.018).
    const auto s = slopesOf(1.0, 12);
    std::cout << "random walk: slope " << s.mean << " +- " << s.standardError << "\n";
    EXPECT_GT(s.mean - (-0.5), 10.0 * s.standardError);
    EXPECT_GT(s.mean, 0.0);
}
