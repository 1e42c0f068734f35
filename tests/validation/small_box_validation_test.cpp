// SPDX-License-Identifier: MIT
/// The slower, tighter twin of tests/physics/small_box_ensembles_test.cpp (CTest label
/// validation; CI does not run it): more runs and quenches per temperature for both samplers, the MK protocol at
/// three T* with 12 paths each over eight decades of T_aux. The tables it prints are the ones the
/// report quotes.
#include "small_box_study.hpp"

#include <gtest/gtest.h>

namespace {

constexpr int kRuns = 16;
constexpr core::Index kQuenches = 200;
constexpr core::Index kBetween = 1000;
constexpr core::Index kEquilibration = 20000;
constexpr double kSigmas = 3.0; ///< two-sided Gaussian bound
constexpr int kPaths = 12;
constexpr core::Index kAnnealSteps = 300000;
/// Share of unresolved end states (classifyEndState): measured up to 17% (T* = 1e-4 J, 2 of 12).
/// The bound fails a classifier or an annealing that leaves most ends unresolved. At 0.34 (5 of
/// 12) a true share of 17% failed by chance with probability 3.9% (binomial); at 0.5 (7 of 12)
/// 0.15%, and 1.4% at a true 25%.
constexpr double kMaxUnresolved = 0.5;

} // namespace

TEST(SmallBoxValidation, InherentStructureEnsembleAgainstExactMetropolisAndHarmonicSuperposition)
{
    test::MetropolisPlan exact;
    exact.runs = kRuns;
    exact.quenches = kQuenches;
    const auto study = test::compareInherent({1e-5, 1.5e-5, 2e-5}, kRuns, kEquilibration, kQuenches, kBetween, exact);
    // The ergodicity test's sampler (canonical replica exchange) against the exact ensemble. Last
    // measured (16 + 16 runs of 200 quenches, 66 s): ⟨E_IS⟩ = 7.230(40), 9.843(91), 11.74(9) e-5 J
    // against Metropolis 7.170(123), 9.584(99), 11.97(11) e-5 J (z = 0.46, 1.93, −1.61); the lowest
    // minimum's share 0.951(5), 0.648(11), 0.440(11) against 0.958(15), 0.677(13), 0.412(12)
    // (z = −0.43, −1.78, 1.69); Metropolis T_conf/T = 0.9996, 1.0000, 0.9995. An earlier
    // Metropolis run (another step adaptation, same seeds) gave 9.798(184) and 11.72(12) e-5 J:
    // the two references differ by 1.0σ and 1.5σ, so the run-spread errors are about right or
    // slightly small, and the bounds below are tight.
    for (const auto& c : study) {
        const double t = c.temperature;
        EXPECT_LT(std::abs(test::shiftZ(c.meanEnergy, c.energyError, c.exactEnergy, c.exactEnergyError)), kSigmas) << "T = " << t;
        EXPECT_LT(std::abs(test::shiftZ(c.lowestShare, c.lowestError, c.exactLowestShare, c.exactLowestError)), kSigmas) << "T = " << t;
        // T_conf: 16-run estimates scatter by ≈ 0.3% (the run-spread error understates it, see the
        // physics twin); 0.9% is 3 SD of that.
        EXPECT_NEAR(c.exactConfigurationalTemperature / t, 1.0, 0.009) << "T = " << t;
    }
    const auto& low = study[0];
    const auto& mid = study[1];
    const auto& high = study[2];
    // At T = 1e-5 J the anharmonic shift of ⟨E_IS⟩ is resolved (last measured +5.3 ± 0.6%, 9σ) and
    // small; where several minima carry weight it is 30% and 23% (12σ and 18σ of the exact one).
    EXPECT_GT(low.meanEnergy - low.predictedEnergy, kSigmas * low.energyError);
    EXPECT_LT(low.meanEnergy - low.predictedEnergy, 0.1 * low.predictedEnergy);
    EXPECT_GT(low.lowestShare, 0.9);
    EXPECT_GT(mid.exactEnergy - mid.predictedEnergy, kSigmas * mid.exactEnergyError);
    EXPECT_GT(high.exactEnergy - high.predictedEnergy, kSigmas * high.exactEnergyError);
    EXPECT_GT(mid.meanEnergy - mid.predictedEnergy, kSigmas * mid.energyError);
    EXPECT_GT(high.meanEnergy - high.predictedEnergy, kSigmas * high.energyError);
    const auto gap = [](const test::InherentComparison& c) { return std::abs(c.meanEnergy - c.predictedEnergy) / c.predictedEnergy; };
    EXPECT_LT(gap(low), gap(mid));
    EXPECT_LT(gap(low), gap(high)); // (1.5e-5 and 2e-5 J: 30% and 23%, not ordered)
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
