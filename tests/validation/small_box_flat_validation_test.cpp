// SPDX-License-Identifier: MIT
/// The tighter twin of tests/physics/small_box_flat_test.cpp: 20 independent repeats of the flat-
/// measure estimate on the 8-sphere box (independent sampler runs and integrations), whose
/// z-scores against the exact flat average must be distributed as the errors claim (spread ≈ 1,
/// a bias under 1.5 error bars), with twice the integration samples of the CI test.
#include "small_box_flat.hpp"
#include "z_calibration.hpp"

#include <gtest/gtest.h>

TEST(SmallBoxFlatMeasureValidation, TwentyRepeatsHaveZScoresOfUnitSpread)
{
    constexpr int kRepeats = 20;
    std::vector<std::vector<double>> zs(4); // per X, and the X route
    for (int r = 0; r < kRepeats; ++r) {
        test::FlatPlan plan;
        plan.seed = 5000 + 100 * static_cast<std::uint64_t>(r);
        plan.integrationSamples = 300;
        const auto s = test::studyFlatMeasure(plan);
        for (std::size_t c = 0; c < 3; ++c)
            zs[c].push_back((s.full.curveEnergy[c].value - s.exact[c]) / s.full.curveEnergy[c].error);
        zs[3].push_back((s.full.compactivity.value - s.targetCompactivity) / s.full.compactivity.error);
    }
    // The spread of 20 z's of a correct estimator lies in [0.6, 1.5] with probability 99.35% (the
    // sample SD of 20 normal values has a relative error of 1/√38 = 16%). The mean is the
    // estimator's bias in error bars; it has a known bias of 0.5–0.8 (docs/ergodicity-test.md §2),
    // so the bound is on that bias: under 1.5 error bars. The old bound, 3 × 1.5/√20 = 1.0 for an
    // unbiased estimator, would fail a rerun with other seeds by chance with probability ~20% at the
    // X route's measured −0.81 (issue 27). This criterion's false-failure rate at the measured
    // biases and spreads, 0.7–1.3% per column, and its power are tested in z_calibration_test.cpp.
    const test::ZSpreadCriterion criterion;
    const char* names[] = {"X = 1.5e-5", "X = 1.75e-5", "X = 2e-5", "X route"};
    for (std::size_t c = 0; c < zs.size(); ++c) {
        const test::ZSpread s = test::zSpread(zs[c]);
        std::cout << names[c] << ": z mean " << s.mean << ", sd " << s.spread << " over " << zs[c].size() << " repeats\n";
        EXPECT_TRUE(test::passes(s, criterion)) << names[c] << ": z mean " << s.mean << " (bound " << criterion.maxBias
                                                << "), sd " << s.spread << " (allowed " << criterion.minSpread << " to "
                                                << criterion.maxSpread << ")";
    }
}
