// SPDX-License-Identifier: MIT
/// The Edwards measure on a toy landscape with enumerable stationary points (physics.md §10 item
/// 13): annealing T_aux → 0 at fixed T* on U = (T_aux/T*)E + c_J E'² with the engine's BAOAB
/// gives occupations ∝ e^{−E_ν/T*}/|E''_ν| — maxima included, since E_J only asks for E' = 0.
#include "core/box.hpp"
#include "core/edwards/schedule.hpp"
#include "core/integrate/langevin.hpp"
#include "core/particle_system.hpp"
#include "core/random/random_stream.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>

using core::Index;

namespace {

/// A periodic 1D landscape on [0, 6) whose slope E'(x) is piecewise linear between kinks at
/// x = 0, 1, 2, 5 with values −1, +1, −1, +1: stationary points at 0.5 (minimum, E'' = 2),
/// 1.5 (maximum, −2), 3.5 (minimum, 2/3), 5.5 (maximum, −2) with E = 0, 0.5, −0.5, 0.5.
/// Inside each basin E' is exactly linear, so the Gaussian (T_aux → 0) weights hold up to the
/// basins' tails, and U is exactly harmonic there (BAOAB samples it without Δt bias).
struct Zigzag {
    static constexpr double kLength = 6.0;
    static constexpr std::array<double, 5> kKink{0.0, 1.0, 2.0, 5.0, 6.0};
    static constexpr std::array<double, 5> kSlope{-1.0, 1.0, -1.0, 1.0, -1.0};
    static constexpr std::array<double, 4> kPoint{0.5, 1.5, 3.5, 5.5};
    static constexpr std::array<double, 4> kEnergy{0.0, 0.5, -0.5, 0.5};
    static constexpr std::array<double, 4> kCurvature{2.0, -2.0, 2.0 / 3.0, -2.0};

    static int segmentOf(double x)
    {
        int m = 0;
        while (m < 3 && x >= kKink[static_cast<std::size_t>(m + 1)]) ++m;
        return m;
    }
    /// E'(x) and E''(x) for x in [0, 6).
    static std::pair<double, double> slope(double x)
    {
        const auto m = static_cast<std::size_t>(segmentOf(x));
        const double s = (kSlope[m + 1] - kSlope[m]) / (kKink[m + 1] - kKink[m]);
        return {kSlope[m] + s * (x - kKink[m]), s};
    }
    /// E(x): E(0.5) = 0 and ∫E' piecewise.
    static double energy(double x)
    {
        double e = 0.25; // E(0) = E(0.5) − ∫_0^0.5 E' = 0 + 0.25
        for (std::size_t m = 0; m < 4; ++m) {
            const double s = (kSlope[m + 1] - kSlope[m]) / (kKink[m + 1] - kKink[m]);
            const double end = std::min(x, kKink[m + 1]);
            const double h = end - kKink[m];
            if (h <= 0.0) break;
            e += kSlope[m] * h + 0.5 * s * h * h;
        }
        return e;
    }
    static int nearestPoint(double x)
    {
        int best = 0;
        for (int k = 1; k < 4; ++k)
            if (std::abs(x - kPoint[static_cast<std::size_t>(k)]) < std::abs(x - kPoint[static_cast<std::size_t>(best)])) best = k;
        return best;
    }
};

} // namespace

TEST(EdwardsToy, LandscapeIsConsistent)
{
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_NEAR(Zigzag::slope(Zigzag::kPoint[k]).first, 0.0, 1e-15);
        EXPECT_DOUBLE_EQ(Zigzag::slope(Zigzag::kPoint[k]).second, Zigzag::kCurvature[k]);
        EXPECT_NEAR(Zigzag::energy(Zigzag::kPoint[k]), Zigzag::kEnergy[k], 1e-14);
    }
    EXPECT_NEAR(Zigzag::energy(6.0 - 1e-12), Zigzag::energy(0.0), 1e-11); // periodic
}

TEST(EdwardsToy, AnnealedOccupationsFollowTheEdwardsWeights)
{
    constexpr Index kWalkers = 4000;
    constexpr double kTStar = 2.0;
    constexpr double kJammed = 1.0; // c_J; the E_J barrier between basins is c_J max E'² = 1
    // Non-interacting walkers, one per particle, moving along x (y and z feel no force).
    core::ParticleSystem walkers(kWalkers);
    walkers.mass.setOnes();
    walkers.inverseMass.setOnes();
    core::Box box(core::Vec3(Zigzag::kLength, 100.0, 100.0));
    core::random::RandomStream start(21, core::random::StreamId::Test);
    for (Index w = 0; w < kWalkers; ++w) walkers.position.col(w) = core::Vec3(Zigzag::kLength * start.uniform(), 50.0, 50.0);
    core::random::RandomStream noise(22, core::random::StreamId::Langevin);
    double a = 1.0;
    const auto forces = [&] {
        for (Index w = 0; w < kWalkers; ++w) {
            const auto [g, c] = Zigzag::slope(walkers.position(0, w));
            walkers.force(0, w) = -(a * g + 2.0 * kJammed * g * c);
            walkers.force(1, w) = walkers.force(2, w) = 0.0;
        }
    };
    forces();
    // T_aux from 2 (above the barrier: free crossing) slowly to 2e-3 (crossing frozen at ~0.1),
    // then fast to 2e-14, at fixed T*. ω_max² = a·2 + 2c_J·4 ≤ 10, so ω_max Δt ≤ 0.16.
    const auto schedule = core::edwards::parseSchedule("[path toy]\n"
                                                       "segment = steps=4000 T_star=2 T_aux=2\n"
                                                       "segment = steps=48000 T_aux=->2e-3\n"
                                                       "segment = steps=4000 T_aux=->2e-14\n",
                                                       "toy");
    constexpr double kDt = 0.05;
    core::integrate::Langevin bath{2.0, 1.0};
    for (const auto& seg : schedule.paths.front().segments) {
        for (Index k = 1; k <= seg.steps; ++k) {
            bath.temperature = seg.tAuxAt(k);
            a = bath.temperature / seg.tStarAt(k);
            core::integrate::baoabStep(walkers, box, kDt, 0.0, bath, noise, forces);
        }
    }
    std::array<double, 4> count{};
    double meanEnergy = 0.0;
    for (Index w = 0; w < kWalkers; ++w) {
        const double x = walkers.position(0, w);
        const int nu = Zigzag::nearestPoint(x);
        EXPECT_LT(std::abs(x - Zigzag::kPoint[static_cast<std::size_t>(nu)]), 1e-4) << "walker " << w << " is not at a stationary point";
        count[static_cast<std::size_t>(nu)] += 1.0;
        meanEnergy += Zigzag::energy(x) / kWalkers;
    }
    // Predictions: Edwards weights, and two wrong ones the test must be able to tell apart.
    std::array<double, 4> edwards{}, noCurvature{}, noBoltzmann{};
    double se = 0.0, sn = 0.0, sb = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        edwards[k] = std::exp(-Zigzag::kEnergy[k] / kTStar) / std::abs(Zigzag::kCurvature[k]);
        noCurvature[k] = std::exp(-Zigzag::kEnergy[k] / kTStar);
        noBoltzmann[k] = 1.0 / std::abs(Zigzag::kCurvature[k]);
        se += edwards[k], sn += noCurvature[k], sb += noBoltzmann[k];
    }
    double expectedEnergy = 0.0, worstWrongCurvature = 0.0, worstWrongBoltzmann = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        const double p = edwards[k] / se;
        const double sigma = std::sqrt(p * (1.0 - p) / kWalkers); // binomial error of one occupation
        const double measured = count[k] / kWalkers;
        // 4σ: four correlated comparisons, and the freezing at T_aux ≈ 0.1 shifts the weights by
        // (1 + T_aux/(2c_J T*|E''|))^{-1/2}, ≤ 2% relative (≤ 0.9σ here).
        EXPECT_NEAR(measured, p, 4.0 * sigma) << "stationary point " << k << ": " << count[k] << " walkers";
        worstWrongCurvature = std::max(worstWrongCurvature, std::abs(measured - noCurvature[k] / sn) / sigma);
        worstWrongBoltzmann = std::max(worstWrongBoltzmann, std::abs(measured - noBoltzmann[k] / sb) / sigma);
        expectedEnergy += p * Zigzag::kEnergy[k];
        std::cout << "stationary point " << k << ": occupation " << measured << ", Edwards " << p << " +- " << sigma << "\n";
    }
    EXPECT_GT(worstWrongCurvature, 8.0) << "the test cannot tell e^{-E/T*} from e^{-E/T*}/|E''|";
    EXPECT_GT(worstWrongBoltzmann, 8.0) << "the test cannot tell 1/|E''| from e^{-E/T*}/|E''|";
    // <E>(T*) against the weighted sum over the enumerated points; σ_E from the spread of E_ν.
    double varE = 0.0;
    for (std::size_t k = 0; k < 4; ++k) varE += edwards[k] / se * std::pow(Zigzag::kEnergy[k] - expectedEnergy, 2);
    EXPECT_NEAR(meanEnergy, expectedEnergy, 4.0 * std::sqrt(varE / kWalkers));
}
