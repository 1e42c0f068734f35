// SPDX-License-Identifier: MIT
/// The flat (Edwards) measure's known answer on the tiny box: the estimator fed by the ergodicity
/// test's own sampler must reproduce the exact flat ⟨E⟩(X) over the enumerated minima (1/σ per
/// class) at three X where several minima matter, and the compactivity at a target energy; the
/// three negative controls (the thermal ensemble taken as flat, the symmetry numbers dropped, the
/// Hessian without its anharmonic part) must fail. The tighter twin with 20 independent repeats
/// (the errors' calibration) is tests/validation/small_box_flat_validation_test.cpp.
#include "small_box_flat.hpp"

#include <gtest/gtest.h>

namespace {

/// Three standard errors, two-sided; the errors are bootstrap errors over 8 independent runs with
/// the thermodynamic integration's own error drawn in each replica. With 3 X and the X route, a
/// correct estimator fails one of these with probability ≈ 4 × 0.3–1% (t tails of 8 blocks).
constexpr double kSigmas = 3.0;

const test::FlatStudy& study()
{
    static const test::FlatStudy s = test::studyFlatMeasure(test::FlatPlan{});
    return s;
}

double z(const core::edwards::FlatMeasureEstimate& e, std::size_t c, double reference)
{
    return (e.curveEnergy[c].value - reference) / e.curveEnergy[c].error;
}

} // namespace

TEST(SmallBoxFlatMeasure, ReweightedInherentStructuresMatchTheExactFlatAverage)
{
    const auto& s = study();
    ASSERT_EQ(s.unidentified, 0) << "every quench must land on a catalogued minimum";
    for (std::size_t c = 0; c < s.compactivities.size(); ++c) {
        const double x = s.compactivities[c];
        EXPECT_LT(std::abs(z(s.full, c, s.exact[c])), kSigmas) << "X = " << x;
        // The reweighting is trustworthy there by its own diagnostics.
        EXPECT_EQ(core::observe::failedThresholds(s.full.curveDiagnostics[c], {}), "") << "X = " << x;
        // Several minima matter at these X: the exact flat measure gives the lowest minimum 0.83,
        // 0.53 and 0.20 (and an effective number of classes 1.4, 3.1, 7.8).
    }
    // X read from ⟨E⟩_flat = the exact value at 2e-5 J, by the pooled estimate.
    ASSERT_TRUE(s.full.determined) << s.full.reason;
    EXPECT_LT(std::abs(s.full.compactivity.value - s.targetCompactivity), kSigmas * s.full.compactivity.error);
}

TEST(SmallBoxFlatMeasure, TheThreeNegativeControlsFail)
{
    const auto& s = study();
    int unweightedOff = 0, harmonicOff = 0, symmetryOff = 0, resolved = 0;
    for (std::size_t c = 0; c < s.compactivities.size(); ++c) {
        // (1) The thermal inherent-structure ensemble taken as the flat one (no 1/z): off by more
        //     than its own 3σ.
        unweightedOff += std::abs(z(s.unweighted, c, s.exact[c])) > kSigmas;
        // (2) The Hessian without the anharmonic part: off by more than its own 3σ.
        harmonicOff += std::abs(z(s.harmonicOnly, c, s.exact[c])) > kSigmas;
        // (3) The flat average without the symmetry numbers is not what the estimator finds: the
        //     test resolves the labelled-count convention.
        symmetryOff += std::abs(z(s.full, c, s.exactWithoutSymmetry[c])) > kSigmas;
        // And the full estimate is precise enough to tell the harmonic answer from the exact one.
        resolved += std::abs(s.harmonicOnly.curveEnergy[c].value - s.exact[c]) > kSigmas * s.full.curveEnergy[c].error;
    }
    EXPECT_EQ(unweightedOff, 3);
    EXPECT_EQ(harmonicOff, 3);
    EXPECT_EQ(symmetryOff, 3);
    EXPECT_GE(resolved, 1);
    // Both controls also fail the estimator's own test across rungs: a basin model with the wrong
    // temperature dependence reweights each rung to a different flat answer.
    EXPECT_FALSE(s.unweighted.determined);
    EXPECT_FALSE(s.harmonicOnly.determined);
}
