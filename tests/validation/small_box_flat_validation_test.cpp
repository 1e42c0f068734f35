// SPDX-License-Identifier: MIT
/// The tighter twin of tests/physics/small_box_flat_test.cpp: 20 independent repeats of the flat-
/// measure estimate on the 8-sphere box (independent sampler runs and integrations), whose
/// z-scores against the exact flat average must be distributed as the errors claim (spread ≈ 1,
/// mean ≈ 0), with twice the integration samples of the CI test.
#include "small_box_flat.hpp"

#include <gtest/gtest.h>

#include <numeric>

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
    // The spread of 20 z's of a correct estimator: sd ∈ [0.6, 1.5] holds with probability > 99%
    // (the sample SD of 20 normal values has a relative error of 1/√38 = 16%; t tails of 8 blocks
    // widen it a little); the mean within 3 × 1.5/√20 of 0.
    const char* names[] = {"X = 1.5e-5", "X = 1.75e-5", "X = 2e-5", "X route"};
    for (std::size_t c = 0; c < zs.size(); ++c) {
        const auto& v = zs[c];
        const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
        double q = 0.0;
        for (const double x : v) q += (x - mean) * (x - mean);
        const double sd = std::sqrt(q / static_cast<double>(v.size() - 1));
        std::cout << names[c] << ": z mean " << mean << ", sd " << sd << " over " << v.size() << " repeats\n";
        EXPECT_GT(sd, 0.6) << names[c];
        EXPECT_LT(sd, 1.5) << names[c];
        EXPECT_LT(std::abs(mean), 3.0 * 1.5 / std::sqrt(static_cast<double>(v.size()))) << names[c];
    }
}
