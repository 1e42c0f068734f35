// SPDX-License-Identifier: MIT
/// The slower, tighter twin of tests/physics/small_box_ensembles_test.cpp (CTest label
/// validation; CI does not run it): more runs and quenches per temperature, the MK protocol at
/// three T* with 12 paths each over eight decades of T_aux. The tables it prints are the ones the
/// report quotes.
#include "small_box_study.hpp"

#include <gtest/gtest.h>

namespace {

constexpr int kRuns = 8;
constexpr core::Index kQuenches = 400;
constexpr core::Index kBetween = 1000;
constexpr core::Index kEquilibration = 20000;
constexpr double kSigmas = 3.0; ///< two-sided Gaussian bound
constexpr int kPaths = 12;
constexpr core::Index kAnnealSteps = 300000;

} // namespace

TEST(SmallBoxValidation, InherentStructureEnsembleAgainstHarmonicSuperposition)
{
    const auto low = test::compareInherent(1e-5, kRuns, kEquilibration, kQuenches, kBetween);
    const auto mid = test::compareInherent(1.5e-5, kRuns, kEquilibration, kQuenches, kBetween);
    const auto high = test::compareInherent(2e-5, kRuns, kEquilibration, kQuenches, kBetween);
    // At T = 1e-5 J the anharmonic shift of ⟨E_IS⟩ is resolved (last measured 4.3 ± 0.7%, 6.5σ)
    // and small; where several minima carry weight it is ≈ 25%.
    EXPECT_GT(low.meanEnergy - low.predictedEnergy, kSigmas * low.energyError);
    EXPECT_LT(low.meanEnergy - low.predictedEnergy, 0.1 * low.predictedEnergy);
    EXPECT_GT(low.lowestShare, 0.9);
    EXPECT_GT(mid.meanEnergy - mid.predictedEnergy, kSigmas * mid.energyError);
    EXPECT_GT(high.meanEnergy - high.predictedEnergy, kSigmas * high.energyError);
    const auto gap = [](const test::InherentComparison& c) { return std::abs(c.meanEnergy - c.predictedEnergy) / c.predictedEnergy; };
    EXPECT_LT(gap(low), gap(mid));
    EXPECT_LT(gap(low), gap(high));
}

TEST(SmallBoxValidation, MakseKurchanProtocolAgainstMakseKurchanWeights)
{
    for (double tStar : {1e-5, 3e-5, 1e-4}) {
        const auto c = test::compareAnneal(tStar, kPaths, kAnnealSteps, 1e-4, 1e-12);
        EXPECT_EQ(c.unresolvedEnds, 0.0) << "T* = " << tStar;
        // The paths end far below the MK prediction over all stationary points (one marginal saddle).
        EXPECT_GT(c.predictedEnergy - c.meanEnergy.back(), kSigmas * c.energyError.back()) << "T* = " << tStar;
    }
}
