// SPDX-License-Identifier: MIT
/// Known answers on the tiny box (8 glass spheres, φ = 0.75, every image; the enumerated
/// catalogue data/reference/small_box_stationary.txt): the inherent-structure ensemble sampled
/// by the real code path (EdwardsSampler with c_J = 0, T* = T_aux = T, FIRE quench) against the
/// harmonic superposition of the minima, and the Makse–Kurchan annealing protocol against the MK
/// weights. Each assertion states what was measured to be true (see data/reference/README.md and
/// the slower, tighter twin tests/validation/small_box_validation_test.cpp).
#include "small_box_study.hpp"

#include <gtest/gtest.h>

namespace {

/// Independent runs per temperature: σ of the mean occupation and ⟨E_IS⟩ from their spread.
constexpr int kRuns = 4;
constexpr core::Index kQuenches = 150;      ///< per run, one every kBetween steps (≈ 3 barrier-free decorrelation times at T = 1e-5 J)
constexpr core::Index kBetween = 1000;
constexpr core::Index kEquilibration = 10000;
/// Three σ: a two-sided Gaussian bound that fails by chance 0.3% of the time.
constexpr double kSigmas = 3.0;
/// At T = 1e-5 J the harmonic weight gives the lowest minimum 0.998 of the ensemble; measured
/// (validation, 8 runs × 400 quenches) 0.96: the anharmonic share of the others is a few %.
constexpr double kLowestShareAtLowT = 0.9;
/// Paths of the MK protocol in the physics test (8 × 1e5 steps ≈ 5 s).
constexpr int kPaths = 8;
/// Relative change of ⟨E⟩ between T_aux = 1e-8 and 1e-10 J: measured 2.4e-4 (8 paths), against
/// 0.27 over the first decade; 1e-3 leaves a factor 4.
constexpr double kFrozen = 1e-3;
/// |⟨E_IS⟩ − harmonic|/harmonic at T = 1e-5 J: measured 0.043 ± 0.007 (validation); 0.1 is that
/// plus 3σ of this test's 4-run estimate (σ ≈ 3.5%: 2.5e-6 J on 7e-5 J, measured).
constexpr double kHarmonicAtLowT = 0.1 + 0.043;

} // namespace

TEST(SmallBoxInherentStructures, HarmonicSuperpositionHoldsOnlyAsTGoesToZero)
{
    const auto low = test::compareInherent(1e-5, kRuns, kEquilibration, kQuenches, kBetween);
    const auto mid = test::compareInherent(1.5e-5, kRuns, kEquilibration, kQuenches, kBetween);
    const auto high = test::compareInherent(2e-5, kRuns, kEquilibration, kQuenches, kBetween);
    // At the lowest T the harmonic superposition is close: the lowest minimum carries the
    // ensemble, and ⟨E_IS⟩ is above the harmonic value by 4.3 ± 0.7% (validation: 8 runs × 400
    // quenches; this test's 4 runs do not resolve it).
    EXPECT_GT(low.predictedLowestShare, 0.99);
    EXPECT_GT(low.lowestShare, kLowestShareAtLowT);
    EXPECT_LT(std::abs(low.meanEnergy - low.predictedEnergy), kHarmonicAtLowT * low.predictedEnergy);
    // Where several minima carry weight (T ≥ 1.5e-5 J) the Hertz anharmonicity (V ∝ δ^{5/2},
    // (n/2)T ≈ 1.6e-4 J > E_min = 6.8e-5 J) shifts ⟨E_IS⟩ and the occupations beyond 3σ.
    EXPECT_GT(mid.meanEnergy - mid.predictedEnergy, kSigmas * mid.energyError);
    EXPECT_GT(high.meanEnergy - high.predictedEnergy, kSigmas * high.energyError);
    EXPECT_GT(high.predictedLowestShare - high.lowestShare, kSigmas * high.lowestError);
    // The discrepancy shrinks as T → 0 (between 1.5e-5 and 2e-5 J both are ≈ 30%, not ordered
    // within their errors).
    const auto gap = [](const test::InherentComparison& c) { return std::abs(c.meanEnergy - c.predictedEnergy) / c.predictedEnergy; };
    EXPECT_LT(gap(low), gap(mid));
    EXPECT_LT(gap(low), gap(high));
}

TEST(SmallBoxMakseKurchan, AnnealingMatchesNeitherTheMakseKurchanWeightsNorTheirRestrictionToMinima)
{
    // The present protocol: T* = 1e-5 J, T_aux 1e-4 → 1e-10 J geometrically over 1e5 steps,
    // c_J = 1/⟨k_n⟩, kPaths independent paths from random quenched starts (the validation twin:
    // 12 paths of 3e5 steps at three T* over eight decades).
    const auto c = test::compareAnneal(1e-5, kPaths, 100000, 1e-4, 1e-10);
    const double n = kPaths;
    // Every end state resolves to a stationary point of E within the Newton search.
    EXPECT_EQ(c.unresolvedEnds, 0.0);
    // The MK weight over all stationary points is carried by one marginal index-3 saddle
    // (E = 4.46e-4 J, min|λ|/max|λ| = 3.5e-6): the paths end far below it.
    EXPECT_GT(c.predictedEnergy - c.meanEnergy.back(), kSigmas * c.energyError.back());
    // Restricted to minima the MK weight puts 0.99 on the lowest minimum; fewer paths end there
    // than a binomial 3σ allows.
    const double p = c.predictedMinimaLowestShare;
    EXPECT_GT(p, 0.95);
    EXPECT_GT(p - c.lowestShare.back(), kSigmas * std::sqrt(p * (1.0 - p) / n));
    // ⟨E⟩ is frozen two decades before the end: the paths stop moving once E_J pins the forces.
    EXPECT_NEAR(c.meanEnergy.back(), c.meanEnergy[c.meanEnergy.size() - 3], kFrozen * c.meanEnergy.back());
}
