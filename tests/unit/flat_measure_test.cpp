// SPDX-License-Identifier: MIT
/// The flat-measure estimator on a synthetic landscape whose Ω(E) and basin free energies are known
/// (issue: "a synthetic test at N = 200 scale"): minima with a Gaussian density of states, a basin
/// term c_ν correlated with E, drawn exactly as the thermal inherent-structure ensemble would draw
/// them at each rung. The estimator must recover X by both routes within its errors when the basin
/// term is narrow, and must refuse when the basin term is as wide as at N = 200 or when its
/// temperature dependence is wrong.
#include "core/edwards/flat_measure.hpp"
#include "core/random/random_stream.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace {

using core::Index;
using core::edwards::estimateFlatMeasure;
using core::edwards::FlatMeasureSettings;
using core::edwards::FlatSample;

/// Ω(E) ∝ exp[−(E − μ)²/(2s²)], and per minimum ln z(T) = (d/2) ln T + c + γ E T with c | E ~
/// N(α + βE, σ_c²). At rung T the quenched minima are then distributed as
///   E ~ N(μ + s²(β + γT − 1/T), s²),  c | E ~ N(α + βE + σ_c², σ_c²)
/// (complete the square in P_T ∝ Ω e^{−E/T} z(T)). The flat measure at X has ⟨E⟩_X = μ − s²/X and
/// d ln Ω/dE = (μ − E)/s²: both routes give X = s²/(μ − E*) at the target E*.
struct Landscape {
    double mu = 3.6e-5, s = 9e-6;   ///< [J]: the scale of the N = 200 study's E_IS
    double alpha = 0.0, beta = 5e4; ///< β [1/J]: higher minima have larger basins here
    double sigmaC = 0.5;            ///< spread of ln z at fixed E
    double gamma = 0.0;             ///< [1/J²]: an E-dependent anharmonicity the model leaves out
    double modes = 597.0;           ///< d: common to every minimum
};

struct Drawn {
    std::vector<FlatSample> samples;
    Eigen::MatrixXd logBasin;       ///< the model the estimator is given: (d/2) ln T + c (no γ)
};

Drawn draw(const Landscape& l, const std::vector<double>& temperatures, Index perRung, Index blocks, std::uint64_t seed)
{
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    Drawn d;
    std::vector<double> c;
    for (std::size_t k = 0; k < temperatures.size(); ++k) {
        const double t = temperatures[k];
        for (Index n = 0; n < perRung; ++n) {
            const double e = l.mu + l.s * l.s * (l.beta + l.gamma * t - 1.0 / t) + rng.gaussian(l.s);
            c.push_back(l.alpha + l.beta * e + l.sigmaC * l.sigmaC + rng.gaussian(l.sigmaC));
            d.samples.push_back({static_cast<Index>(k), n % blocks, e});
        }
    }
    d.logBasin.resize(static_cast<Index>(d.samples.size()), static_cast<Index>(temperatures.size()));
    for (std::size_t n = 0; n < d.samples.size(); ++n)
        for (std::size_t k = 0; k < temperatures.size(); ++k)
            d.logBasin(static_cast<Index>(n), static_cast<Index>(k)) = 0.5 * l.modes * std::log(temperatures[k]) + c[n];
    return d;
}

/// The rungs of the paper-length study (1.1e-5 … 4.4e-5 J, 8 of them here).
std::vector<double> ladder()
{
    std::vector<double> t;
    for (int k = 0; k < 8; ++k) t.push_back(1.1e-5 * std::pow(4.0, k / 7.0));
    return t;
}

FlatMeasureSettings settingsFor(double target)
{
    FlatMeasureSettings s;
    s.temperatures = ladder();
    s.targetEnergy = target;
    s.bootstrap = 100;
    return s;
}

/// Three bootstrap errors: the estimator's stated error is what the test holds it to.
constexpr double kSigmas = 3.0;

} // namespace

TEST(FlatMeasure, RecoversTheCompactivityOfAKnownDensityOfStatesByBothRoutes)
{
    const Landscape l;
    const double target = 3.18e-5; // the paper-length shear's <E_IS>
    const double exact = l.s * l.s / (l.mu - target);
    const Drawn d = draw(l, ladder(), 400, 16, 1);
    const auto e = estimateFlatMeasure(d.samples, d.logBasin, settingsFor(target));
    std::cout << "synthetic flat measure: X = " << e.compactivity.value << " +- " << e.compactivity.error << " J, from the slope "
              << e.compactivityFromSlope.value << " +- " << e.compactivityFromSlope.error << " J, exact " << exact << " J; ESS "
              << e.diagnostics.effectiveSamples << " of " << e.samples << ", k = " << e.diagnostics.paretoShape << ", overlap "
              << e.rungOverlap << ", single rungs p = " << e.consistencyPValue << "\n";
    ASSERT_TRUE(e.determined) << e.reason;
    EXPECT_EQ(e.targetPosition, "inside");
    EXPECT_NEAR(e.compactivity.value, exact, kSigmas * e.compactivity.error) << "error " << e.compactivity.error;
    EXPECT_NEAR(e.compactivityFromSlope.value, exact, kSigmas * e.compactivityFromSlope.error);
    // The errors are informative: a few percent, not a formality.
    EXPECT_LT(e.compactivity.error, 0.1 * exact);
    EXPECT_GT(e.compactivity.error, 0.0);
    // Every rung alone agrees with the pooled answer for a correct basin model.
    EXPECT_GT(e.consistencyPValue, 0.01);
    EXPECT_GE(e.consistencyRungs, 2);
    EXPECT_GT(e.rungOverlap, 0.03);
    // ⟨E⟩_flat(X) = μ − s²/X along the curve (41 log-spaced X by default), where the samples cover
    // it (X within the ladder).
    EXPECT_EQ(e.curveCompactivity.size(), 41u);
    for (std::size_t c = 0; c < e.curveCompactivity.size(); ++c) {
        const double x = e.curveCompactivity[c];
        if (x < ladder().front() || x > ladder().back()) continue;
        EXPECT_NEAR(e.curveEnergy[c].value, l.mu - l.s * l.s / x, 4.0 * e.curveEnergy[c].error + 1e-3 * l.mu) << "X = " << x;
    }
}

TEST(FlatMeasure, TheUnweightedThermalAnswerIsNotTheFlatOne)
{
    // Negative control: dropping the basin term (ln z = 0 for every sample) treats the thermal
    // ensemble as flat; with β ≠ 0 its X is off by many errors.
    const Landscape l;
    const double target = 3.18e-5, exact = l.s * l.s / (l.mu - target);
    Drawn d = draw(l, ladder(), 400, 16, 1);
    d.logBasin.setZero();
    const auto e = estimateFlatMeasure(d.samples, d.logBasin, settingsFor(target));
    ASSERT_TRUE(std::isfinite(e.compactivity.value));
    EXPECT_GT(std::abs(e.compactivity.value - exact), 5.0 * e.compactivity.error);
}

TEST(FlatMeasure, BasinTermsAsWideAsAtTwoHundredSpheresAreNotDetermined)
{
    // At N = 200, ½ ln det′H spreads by ~30 between quenched minima: the flat weights e^{−c} are
    // then carried by a handful of samples, and the estimator must say so instead of giving X.
    Landscape l;
    l.sigmaC = 30.0;
    const Drawn d = draw(l, ladder(), 400, 16, 2);
    const auto e = estimateFlatMeasure(d.samples, d.logBasin, settingsFor(3.18e-5));
    std::cout << "sigma_c = 30: " << e.reason << "\n";
    EXPECT_FALSE(e.determined);
    EXPECT_THAT(e.reason, ::testing::HasSubstr("flat weights"));
    EXPECT_LT(e.diagnostics.effectiveSamples, 50.0);
}

TEST(FlatMeasure, ABasinModelWithTheWrongTemperatureDependenceIsRejectedByTheRungs)
{
    // The true ln z has an E·T term the model lacks (like a missing anharmonic correction whose
    // E-dependence grows with T): each rung alone then reweights to a different flat ⟨E⟩.
    Landscape l;
    l.gamma = 3e9; // shifts the rungs' E by s²γT ≈ 0.3–1.1 s across the ladder
    const Drawn d = draw(l, ladder(), 400, 16, 3);
    const auto e = estimateFlatMeasure(d.samples, d.logBasin, settingsFor(3.3e-5));
    EXPECT_FALSE(e.determined);
    EXPECT_THAT(e.reason, ::testing::HasSubstr("single rungs disagree"));
    EXPECT_LT(e.consistencyPValue, 0.01);
}

TEST(FlatMeasure, ATargetAboveThePeakOfOmegaHasNoPositiveCompactivity)
{
    const Landscape l;
    const Drawn d = draw(l, ladder(), 200, 8, 4);
    const auto e = estimateFlatMeasure(d.samples, d.logBasin, settingsFor(l.mu + 2.0 * l.s));
    EXPECT_FALSE(e.determined);
    EXPECT_EQ(e.targetPosition, "above the peak of Omega(E)");
    EXPECT_TRUE(std::isnan(e.compactivity.value));
}

TEST(FlatMeasure, RejectsInconsistentInput)
{
    const Landscape l;
    Drawn d = draw(l, ladder(), 10, 2, 5);
    auto s = settingsFor(3.2e-5);
    EXPECT_THROW(estimateFlatMeasure(d.samples, d.logBasin.leftCols(3), s), core::InputError);
    Drawn one = d;
    for (auto& x : one.samples) x.block = 0;
    EXPECT_THROW(estimateFlatMeasure(one.samples, one.logBasin, s), core::InputError);
    d.logBasin(0, 0) = std::nan("");
    EXPECT_THROW(estimateFlatMeasure(d.samples, d.logBasin, s), core::InputError);
}
