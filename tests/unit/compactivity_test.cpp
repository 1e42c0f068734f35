// SPDX-License-Identifier: MIT
/// E_final(T*) grouping, interpolation and its inversion X_E on synthetic curves with a known answer.
#include "compactivity.hpp"

#include "core/types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

// Brent on ln T* to 1e-13 and double arithmetic: the root is exact to ~1e-12 relative.
constexpr double kRootTolerance = 1e-10;

// E_final = a + b ln(T*/1 J): linear in ln T*, which both interpolants reproduce exactly.
constexpr double kA = 1e-3, kB = 2e-5;
double lawEnergy(double t) { return kA + kB * std::log(t); }

std::vector<compare::Leaf> geometricLadder(std::vector<double> temperatures, int seeds)
{
    std::vector<compare::Leaf> leaves;
    for (double t : temperatures)
        for (int s = 0; s < seeds; ++s)
            leaves.push_back({"leaf" + std::to_string(leaves.size()), t, lawEnergy(t) + (s - 0.5 * (seeds - 1)) * 1e-7,
                              true, "minimum"});
    return leaves;
}

} // namespace

TEST(GroupByTemperature, MeanAndStandardErrorOverSeeds)
{
    // Seeds offset by −1e-7, 0, +1e-7 around the law: mean = the law, sd = 1e-7, SE = sd/√3.
    const auto leaves = geometricLadder({3e-5, 1e-5, 1e-4}, 3);
    const auto ladder = compare::groupByTemperature(leaves);
    ASSERT_EQ(ladder.size(), 3u);
    EXPECT_DOUBLE_EQ(ladder[0].tStar, 1e-5); // sorted by T*
    EXPECT_EQ(ladder[1].energies.size(), 3u);
    EXPECT_NEAR(ladder[1].energyMean, lawEnergy(3e-5), 1e-15);
    EXPECT_NEAR(ladder[1].energyError, 1e-7 / std::sqrt(3.0), 1e-16); // roundoff of E ~ 1e-3 J
}

TEST(EnergyCurve, InversionRecoversTheKnownCompactivity)
{
    const auto ladder = compare::groupByTemperature(geometricLadder({1e-6, 3e-6, 1e-5, 3e-5, 1e-4}, 3));
    const compare::EnergyCurve curve = compare::energyCurve(ladder);
    EXPECT_STREQ(curve.method(), "steffen"); // monotonic data
    for (double expected : {1.3e-6, 2.9e-5, 7.7e-5}) {
        const auto x = curve.inverse(lawEnergy(expected));
        ASSERT_TRUE(x.has_value()) << expected;
        EXPECT_NEAR(*x / expected, 1.0, kRootTolerance) << expected;
    }
}

TEST(EnergyCurve, NonMonotonicDataUseLinearAndTheFirstCrossing)
{
    // E rises then falls: linear interpolation in ln T*; the target 1.5 is crossed twice, first
    // at the midpoint (in ln T*) of the first segment.
    const compare::EnergyCurve curve({1e-6, 1e-5, 1e-4}, {1.0, 2.0, 1.0});
    EXPECT_STREQ(curve.method(), "linear");
    const auto x = curve.inverse(1.5);
    ASSERT_TRUE(x.has_value());
    EXPECT_NEAR(*x / std::sqrt(1e-6 * 1e-5), 1.0, kRootTolerance);
}

TEST(EnergyCurve, TargetOutsideTheLadderHasNoCompactivity)
{
    const auto ladder = compare::groupByTemperature(geometricLadder({1e-6, 1e-5, 1e-4}, 2));
    const compare::EnergyCurve curve = compare::energyCurve(ladder);
    EXPECT_FALSE(curve.inverse(lawEnergy(1e-7)).has_value());
    EXPECT_FALSE(curve.inverse(lawEnergy(1e-3)).has_value());
}

TEST(EnergyCurve, RejectsASinglePointAndUnsortedTemperatures)
{
    EXPECT_THROW(compare::EnergyCurve({1e-5}, {1.0}), core::InputError);
    EXPECT_THROW(compare::EnergyCurve({1e-5, 1e-6}, {1.0, 2.0}), core::InputError);
}
