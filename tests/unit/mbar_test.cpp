// SPDX-License-Identifier: MIT
/// Unit tests of MBAR: the free energies of harmonic states known in closed form, the reweighted
/// average in an unsampled state, the overlap of disjoint states, and bad input.
#include "core/observe/mbar.hpp"
#include "core/random/random_stream.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using core::Index;
using core::observe::mbarOverlap;
using core::observe::solveMbar;

/// K one-dimensional harmonic states q_k(x) = exp(−κ_k x²/2), N samples drawn exactly from each:
/// Z_k = √(2π/κ_k), so f_k − f_0 = ½ ln(κ_k/κ_0), and ⟨x²⟩ in a state κ is 1/κ.
struct HarmonicStates {
    std::vector<double> stiffness;
    std::vector<double> x;
    std::vector<Index> counts;
    Eigen::MatrixXd logQ;
};

HarmonicStates sampleHarmonic(const std::vector<double>& stiffness, Index perState, std::uint64_t seed)
{
    HarmonicStates s{stiffness, {}, {}, {}};
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    for (const double k : stiffness) {
        for (Index n = 0; n < perState; ++n) s.x.push_back(rng.gaussian(1.0 / std::sqrt(k)));
        s.counts.push_back(perState);
    }
    s.logQ.resize(static_cast<Index>(s.x.size()), static_cast<Index>(stiffness.size()));
    for (std::size_t n = 0; n < s.x.size(); ++n)
        for (std::size_t k = 0; k < stiffness.size(); ++k) s.logQ(static_cast<Index>(n), static_cast<Index>(k)) = -0.5 * stiffness[k] * s.x[n] * s.x[n];
    return s;
}

} // namespace

TEST(Mbar, FreeEnergiesOfHarmonicStates)
{
    constexpr Index kPerState = 4000;
    const auto s = sampleHarmonic({1.0, 1.5, 2.25, 3.375}, kPerState, 3);
    const auto solution = solveMbar(s.logQ, s.counts);
    ASSERT_TRUE(solution.converged);
    EXPECT_LT(solution.gradientNorm, 1e-9);
    // σ(f_k − f_0) ≤ √(1/N_k + 1/N_0)/overlap-ish ≈ 0.03 here; 4σ with a factor 2 for the partial
    // overlap of the outermost pair.
    const double tolerance = 8.0 * std::sqrt(2.0 / kPerState);
    for (std::size_t k = 1; k < s.stiffness.size(); ++k)
        EXPECT_NEAR(solution.freeEnergy(static_cast<Index>(k)), 0.5 * std::log(s.stiffness[k] / s.stiffness[0]), tolerance) << "state " << k;
    EXPECT_EQ(solution.freeEnergy(0), 0.0);
    const auto overlap = mbarOverlap(s.logQ, solution, s.counts);
    EXPECT_GT(overlap.scalar, 0.1);
    EXPECT_LE(overlap.scalar, 1.0 + 1e-12);
    for (Index k = 0; k < overlap.matrix.rows(); ++k) EXPECT_NEAR(overlap.matrix.row(k).sum(), 1.0, 1e-9);
}

TEST(Mbar, AverageInAnUnsampledStateBetweenTheSampledOnes)
{
    // ⟨x²⟩ at κ = 1.8, which no state sampled: ln w_n = −κx²/2 − D_n.
    constexpr Index kPerState = 4000;
    const auto s = sampleHarmonic({1.0, 3.0}, kPerState, 4);
    const auto solution = solveMbar(s.logQ, s.counts);
    double sw = 0.0, swx = 0.0;
    for (std::size_t n = 0; n < s.x.size(); ++n) {
        const double w = std::exp(-0.9 * s.x[n] * s.x[n] - solution.logDenominator(static_cast<Index>(n)));
        sw += w;
        swx += w * s.x[n] * s.x[n];
    }
    // var(x²) = 2/κ², so σ(⟨x²⟩) ≈ √2/κ/√(2N) with all 8000 samples near-equally weighted; 5σ.
    EXPECT_NEAR(swx / sw, 1.0 / 1.8, 5.0 * std::sqrt(2.0) / 1.8 / std::sqrt(2.0 * kPerState));
}

TEST(Mbar, DisjointStatesHaveNoOverlap)
{
    // Two narrow states 100 widths apart share no sample: the overlap's second eigenvalue is 1.
    const Index n = 200;
    core::random::RandomStream rng(5, core::random::StreamId::Test);
    std::vector<double> x;
    for (Index i = 0; i < n; ++i) x.push_back(rng.gaussian(1.0));
    for (Index i = 0; i < n; ++i) x.push_back(100.0 + rng.gaussian(1.0));
    Eigen::MatrixXd logQ(2 * n, 2);
    for (Index i = 0; i < 2 * n; ++i) {
        logQ(i, 0) = -0.5 * x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
        logQ(i, 1) = -0.5 * (x[static_cast<std::size_t>(i)] - 100.0) * (x[static_cast<std::size_t>(i)] - 100.0);
    }
    const std::vector<Index> counts{n, n};
    const auto solution = solveMbar(logQ, counts);
    EXPECT_LT(mbarOverlap(logQ, solution, counts).scalar, 1e-6);
}

TEST(Mbar, RejectsCountsThatDoNotMatch)
{
    const Eigen::MatrixXd logQ = Eigen::MatrixXd::Zero(10, 2);
    EXPECT_THROW(solveMbar(logQ, {5, 4}), core::InputError);
    EXPECT_THROW(solveMbar(logQ, {10, 0}), core::InputError);
    EXPECT_THROW(solveMbar(logQ, {10}), core::InputError);
}
