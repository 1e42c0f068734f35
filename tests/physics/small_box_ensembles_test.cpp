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
constexpr int kRuns = 3;
constexpr core::Index kQuenches = 100;      ///< per run, one every kBetween steps (≈ 3 barrier-free decorrelation times at T = 1e-5 J)
constexpr core::Index kBetween = 1000;
constexpr core::Index kEquilibration = 10000;
/// Three σ: a two-sided Gaussian bound that fails by chance 0.3% of the time.
constexpr double kSigmas = 3.0;
/// At T = 1e-5 J the harmonic weight gives the lowest minimum 0.998 of the ensemble; measured
/// (validation, 8 runs × 400 quenches) 0.96: the anharmonic share of the others is a few %.
constexpr double kLowestShareAtLowT = 0.9;

} // namespace

TEST(SmallBoxInherentStructures, HarmonicSuperpositionHoldsOnlyAsTGoesToZero)
{
    const auto low = test::compareInherent(1e-5, kRuns, kEquilibration, kQuenches, kBetween);
    const auto mid = test::compareInherent(1.5e-5, kRuns, kEquilibration, kQuenches, kBetween);
    const auto high = test::compareInherent(2e-5, kRuns, kEquilibration, kQuenches, kBetween);
    // At the lowest T the harmonic superposition is the answer: the lowest minimum carries the ensemble.
    EXPECT_GT(low.predictedLowestShare, 0.99);
    EXPECT_GT(low.lowestShare, kLowestShareAtLowT);
    // Where several minima carry weight (T ≥ 1.5e-5 J) the Hertz anharmonicity (V ∝ δ^{5/2},
    // (n/2)T ≈ 1.6e-4 J > E_min = 6.8e-5 J) shifts the occupations far beyond 3σ.
    EXPECT_GT(high.meanEnergy - high.predictedEnergy, kSigmas * high.energyError);
    EXPECT_GT(high.predictedLowestShare - high.lowestShare, kSigmas * high.lowestError);
    // The discrepancy shrinks as T → 0.
    const auto gap = [](const test::InherentComparison& c) { return std::abs(c.meanEnergy - c.predictedEnergy) / c.predictedEnergy; };
    EXPECT_LT(gap(low), gap(mid));
    EXPECT_LT(gap(mid), gap(high));
}

TEST(SmallBoxMakseKurchan, AnnealingAtLowTStarEndsNearStationaryPoints)
{
    // T* = 1e-5 J, T_aux 1e-4 → 1e-10 J over 1e5 steps, 4 paths (the validation twin: 12 paths of
    // 3e5 steps at three T*).
    const auto c = test::compareAnneal(1e-5, 4, 100000, 1e-4, 1e-10);
    // Every end state resolves to a stationary point of E within the Newton search (none unresolved).
    EXPECT_EQ(c.unresolvedEnds, 0.0);
    // As T_aux falls, ⟨E⟩ decreases (E is weighted by e^{-E/T*} once E_J pins the forces).
    EXPECT_LT(c.meanEnergy.back(), c.meanEnergy.front());
}
