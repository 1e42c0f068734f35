// SPDX-License-Identifier: MIT
/// S(k_z), its peak (how shear_md chooses the ISF's n) and the per-species self-intermediate
/// scattering function, on configurations whose answers are exact.
#include "core/observe/self_scattering.hpp"
#include "core/particle_system.hpp"
#include "core/random/random_stream.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr double kRoundoff = 1e-10;
constexpr double kLength = 1e-3; ///< L_z [m]

/// N particles on `layers` equally spaced planes z = (l + ½) L_z/layers, species alternating.
core::ParticleSystem layered(int particles, int layers)
{
    core::ParticleSystem p(particles);
    for (int i = 0; i < particles; ++i) {
        p.position(2, i) = ((i % layers) + 0.5) * kLength / layers;
        p.species[i] = i % 2 == 0 ? core::kSmall : core::kLarge;
    }
    return p;
}

} // namespace

TEST(StructureFactorZ, LayersGiveABraggPeakOfNAndZeroBetween)
{
    const auto p = layered(60, 6);
    // Σ_j e^{ik z_j} over 6 planes of 10: at k = 2π·6/L_z every term is ±1 alike, S = N; at
    // k = 2πn/L_z with n not a multiple of 6 the planes' phases cancel, S = 0.
    EXPECT_NEAR(core::observe::structureFactorZ(p, 2.0 * M_PI * 6 / kLength), 60.0, kRoundoff * 60.0);
    for (int n : {1, 2, 3, 4, 5, 7})
        EXPECT_NEAR(core::observe::structureFactorZ(p, 2.0 * M_PI * n / kLength), 0.0, kRoundoff) << "n = " << n;
    // Per species: the 30 small ones sit on planes 0, 2, 4 (period L_z/3), so n = 3 is their peak.
    EXPECT_NEAR(core::observe::structureFactorZ(p, 2.0 * M_PI * 3 / kLength, core::kSmall), 30.0, kRoundoff * 30.0);
}

TEST(StructureFactorZ, PeakPicksTheLayeringOfNoisyPlanes)
{
    // 8 planes with Gaussian scatter of 3% of their spacing, 10 configurations: the peak over
    // n = 1..20 is n = 8 (S ≈ N e^{−k²σ²} ≈ 0.97 N there, O(1) elsewhere); uniform z has no
    // such peak: the n it returns carries S of order 1.
    core::random::RandomStream rng(5, core::random::StreamId::Test);
    const int particles = 80, configurations = 10;
    Eigen::MatrixXd z(particles, configurations), uniform(particles, configurations);
    for (int c = 0; c < configurations; ++c)
        for (int i = 0; i < particles; ++i) {
            z(i, c) = ((i % 8) + 0.5) * kLength / 8 + rng.gaussian(0.03 * kLength / 8);
            uniform(i, c) = kLength * rng.uniform();
        }
    EXPECT_EQ(core::observe::structureFactorPeak(z, kLength, 20), 8);
    const auto meanS = [&](const Eigen::MatrixXd& zs, int n) {
        double s = 0.0;
        for (int c = 0; c < configurations; ++c) {
            core::ParticleSystem p(particles);
            p.position.row(2) = zs.col(c).transpose();
            s += core::observe::structureFactorZ(p, 2.0 * M_PI * n / kLength) / configurations;
        }
        return s;
    };
    // The layered peak: N e^{−k²σ²} = 0.965 N in expectation; 0.9 N leaves the noise of 10 configurations.
    EXPECT_GT(meanS(z, 8), 0.9 * particles);
    // Uniform z: the largest of 20 means of 10 exponentials of mean 1 is a few, far below 0.1 N = 8.
    const int n = core::observe::structureFactorPeak(uniform, kLength, 20);
    EXPECT_LT(meanS(uniform, n), 0.1 * particles);
}

TEST(SelfScattering, EachSpeciesDecaysWithItsOwnDisplacement)
{
    // Species move by different fixed steps per sample (as particles of unequal mobility would):
    // small ones by a, large ones by b. F_s(k, lag) of each is then exactly cos(k·lag·step), and
    // the mean over all is their average: a per-species bookkeeping error (species swapped,
    // mixed, or weighted by count) shows at once.
    const int particles = 10;
    Eigen::VectorXi species(particles);
    for (int i = 0; i < particles; ++i) species[i] = i < 4 ? core::kSmall : core::kLarge; // 4 small, 6 large
    const double k = 2.0 * M_PI * 3 / kLength;
    const double a = 0.01 * kLength, b = 0.03 * kLength;
    core::observe::SelfScattering fs(k, 5, 1, species);
    for (int t = 0; t < 40; ++t) {
        Eigen::VectorXd z(particles);
        for (int i = 0; i < particles; ++i) z[i] = 0.1 * kLength * i + t * (species[i] == core::kSmall ? a : b);
        fs.add(z);
    }
    const Eigen::VectorXd small = fs.mean(core::kSmall), large = fs.mean(core::kLarge), all = fs.mean();
    for (int lag = 0; lag <= 5; ++lag) {
        EXPECT_NEAR(small[lag], std::cos(k * lag * a), kRoundoff) << "lag " << lag;
        EXPECT_NEAR(large[lag], std::cos(k * lag * b), kRoundoff) << "lag " << lag;
        EXPECT_NEAR(all[lag], 0.4 * std::cos(k * lag * a) + 0.6 * std::cos(k * lag * b), kRoundoff) << "lag " << lag;
    }
}
