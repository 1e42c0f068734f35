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
/// Share of unresolved end states (classifyEndState): measured up to 17% (T* = 1e-4 J, 2 of 12).
constexpr double kMaxUnresolved = 0.34;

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
    EXPECT_LT(gap(low), gap(high)); // (1.5e-5 and 2e-5 J: 27% and 23%, not ordered)
}

TEST(SmallBoxValidation, MakseKurchanProtocolAgainstMakseKurchanWeights)
{
    // Last measured (12 paths of 3e5 steps, T_aux 1e-4 → 1e-12 J): ⟨E⟩_end = 1.085(143)e-4,
    // 2.68(25)e-4, 4.19(29)e-4 J at T* = 1e-5, 3e-5, 1e-4 J; MK over all stationary points 4.46e-4 J
    // at all three (one marginal saddle); unresolved ends 0, 8%, 17%.
    for (double tStar : {1e-5, 3e-5, 1e-4}) {
        const auto c = test::compareAnneal(tStar, kPaths, kAnnealSteps, 1e-4, 1e-12);
        EXPECT_LE(c.unresolvedEnds, kMaxUnresolved) << "T* = " << tStar;
        // Frozen from T_aux = 1e-8 J on (four decades before the end).
        EXPECT_NEAR(c.meanEnergy.back(), c.meanEnergy[3], 1e-3 * c.meanEnergy.back()) << "T* = " << tStar;
        if (tStar < 5e-5) {
            // Far below the MK prediction over all stationary points.
            EXPECT_GT(c.predictedEnergy - c.meanEnergy.back(), kSigmas * c.energyError.back()) << "T* = " << tStar;
        } else {
            // At T* = 1e-4 J ⟨E⟩ happens to lie within 3σ of it, but no path ends at that saddle
            // (end states are other saddles): a coincidence of the mean, not of the measure.
            EXPECT_LT(std::abs(c.predictedEnergy - c.meanEnergy.back()), kSigmas * c.energyError.back());
            EXPECT_EQ(c.lowestShare.back(), 0.0);
        }
    }
    // At T* = 1e-5 J the MK weight restricted to minima puts 0.99 on the lowest minimum; 58% of the
    // paths end there.
    const auto low = test::compareAnneal(1e-5, kPaths, kAnnealSteps, 1e-4, 1e-12);
    const double p = low.predictedMinimaLowestShare;
    EXPECT_GT(p - low.lowestShare.back(), kSigmas * std::sqrt(p * (1.0 - p) / kPaths));
}
