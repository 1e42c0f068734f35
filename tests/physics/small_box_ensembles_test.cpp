// SPDX-License-Identifier: MIT
/// Known answers on the tiny box (8 glass spheres, φ = 0.75, every image; the enumerated
/// catalogue data/reference/small_box_stationary.txt): the inherent-structure ensemble sampled
/// by the ergodicity test's sampler (canonical replica exchange, makeEdwardsReplicas, FIRE quench)
/// against the exact reference (Metropolis Monte Carlo of e^{−E/T}, the same quench) and against
/// the harmonic superposition of the minima; and the Makse–Kurchan annealing protocol against the
/// MK weights. Each assertion states what was measured to be true (see data/reference/README.md
/// and the slower, tighter twin tests/validation/small_box_validation_test.cpp).
#include "small_box_study.hpp"

#include <gtest/gtest.h>

namespace {

/// Independent runs of each sampler: σ of the mean occupation and ⟨E_IS⟩ from their spread.
constexpr int kRuns = 8;
constexpr core::Index kQuenches = 75;       ///< per run and rung, one every kBetween steps (≈ 3 barrier-free decorrelation times at T = 1e-5 J)
constexpr core::Index kBetween = 1000;
constexpr core::Index kEquilibration = 10000;
/// Three σ, two-sided. With σ from 8 + 8 runs (Welch, ≈ 14 degrees of freedom) a correct sampler
/// fails one such bound by chance ≈ 1% of the time (t distribution), 0.3% for a Gaussian.
constexpr double kSigmas = 3.0;
/// At T = 1e-5 J the harmonic weight gives the lowest minimum 0.996 of the ensemble; measured
/// 0.94–0.96 (both samplers): the anharmonic share of the others is a few %.
constexpr double kLowestShareAtLowT = 0.9;
/// Paths of the MK protocol in the physics test (8 × 1e5 steps ≈ 5 s).
constexpr int kPaths = 8;
/// Relative change of ⟨E⟩ between T_aux = 1e-8 and 1e-10 J: measured 2.4e-4 (8 paths), against
/// 0.27 over the first decade; 1e-3 leaves a factor 4.
constexpr double kFrozen = 1e-3;
/// |⟨E_IS⟩ − harmonic|/harmonic at T = 1e-5 J: measured 0.043 ± 0.007 (validation); 0.1 is that
/// plus 3σ of this test's 8-run estimate (σ ≈ 3%: 2.0e-6 J on 7.2e-5 J, measured).
constexpr double kHarmonicAtLowT = 0.1 + 0.043;

/// |T_conf/T − 1| of the Metropolis reference. The 8-run jackknife error (≈ 0.2%) understates the
/// scatter: four independent 8-run estimates at T = 1.5e-5 J gave 0.9934, 1.0005, 1.0024, 0.9980
/// (SD 0.4%); 1.2% is 3 SD of that, and still fails a sampler whose T is off by 2%.
constexpr double kConfigurationalTolerance = 0.012;

const std::vector<double> kTemperatures = {1e-5, 1.5e-5, 2e-5}; ///< [J]; (n/2)T spans 1–3× E_min = 6.8e-5 J

/// The study at kTemperatures, run once and shared by the tests below.
const std::vector<test::InherentComparison>& inherentStudy()
{
    static const auto study = [] {
        test::MetropolisPlan exact;
        exact.runs = kRuns;
        exact.quenches = kQuenches;
        return test::compareInherent(kTemperatures, kRuns, kEquilibration, kQuenches, kBetween, exact);
    }();
    return study;
}

} // namespace

TEST(SmallBoxInherentStructures, ReplicaExchangeMatchesTheExactMetropolisEnsembleAtThreeTemperatures)
{
    // Last measured: z(⟨E_IS⟩) = −0.57, 0.04, −0.88 and z(lowest share) = 0.48, 0.07, 1.0 at
    // T = 1, 1.5, 2 × 1e-5 J. The shift this resolves is the harmonic superposition's (below):
    // 1.6, 6.9 and 8.1σ of the exact estimate, so a sampler that gave the harmonic answer would
    // fail at 1.5 and 2e-5 J.
    for (const auto& c : inherentStudy()) {
        const double t = c.temperature;
        EXPECT_LT(std::abs(test::shiftZ(c.meanEnergy, c.energyError, c.exactEnergy, c.exactEnergyError)), kSigmas) << "T = " << t;
        EXPECT_LT(std::abs(test::shiftZ(c.lowestShare, c.lowestError, c.exactLowestShare, c.exactLowestError)), kSigmas) << "T = " << t;
        EXPECT_EQ(c.unidentifiedShare, 0.0) << "T = " << t;
        // The reference samples e^{−E/T}: T_conf = T (last measured T_conf/T = 0.9948, 0.9934,
        // 0.9955; validation, 16 runs of 200 quenches: 0.9994(13), 0.9996(12), 1.002(1)).
        EXPECT_NEAR(c.exactConfigurationalTemperature / t, 1.0, kConfigurationalTolerance) << "T = " << t;
    }
}

TEST(SmallBoxInherentStructures, HarmonicSuperpositionHoldsOnlyAsTGoesToZero)
{
    const auto& study = inherentStudy();
    const auto& low = study[0];
    const auto& mid = study[1];
    const auto& high = study[2];
    // At the lowest T the harmonic superposition is close: the lowest minimum carries the
    // ensemble, and ⟨E_IS⟩ is above the harmonic value by 4.3 ± 0.7% (validation; this test's
    // runs do not resolve it).
    EXPECT_GT(low.predictedLowestShare, 0.99);
    EXPECT_GT(low.lowestShare, kLowestShareAtLowT);
    EXPECT_GT(low.exactLowestShare, kLowestShareAtLowT);
    EXPECT_LT(std::abs(low.meanEnergy - low.predictedEnergy), kHarmonicAtLowT * low.predictedEnergy);
    // Where several minima carry weight (T ≥ 1.5e-5 J) the Hertz anharmonicity (V ∝ δ^{5/2},
    // (n/2)T ≈ 1.6e-4 J > E_min = 6.8e-5 J) shifts ⟨E_IS⟩ and the occupations beyond 3σ, in the
    // exact ensemble as in the sampled one.
    for (const auto* c : {&mid, &high}) {
        EXPECT_GT(c->meanEnergy - c->predictedEnergy, kSigmas * c->energyError) << "T = " << c->temperature;
        EXPECT_GT(c->exactEnergy - c->predictedEnergy, kSigmas * c->exactEnergyError) << "T = " << c->temperature;
    }
    EXPECT_GT(high.predictedLowestShare - high.lowestShare, kSigmas * high.lowestError);
    // The discrepancy shrinks as T → 0 (between 1.5e-5 and 2e-5 J both are ≈ 25%, not ordered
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
