// SPDX-License-Identifier: MIT
/// quenchToMinimum against a minimum known in closed form: a compressed FCC crystal of equal
/// spheres, shaken, must come back to the lattice energy 6N·V(δ₀) (12 neighbours, each pair once),
/// also in a Lees–Edwards box whose offset is a lattice vector.
#include "core/minimize/inherent_structure.hpp"

#include "crystal_fixture.hpp"

#include "core/integrate/velocity_verlet.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

void shake(core::ParticleSystem& p, const core::Box& box, double amplitude)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    for (core::Index i = 0; i < p.size(); ++i) p.position.col(i) += core::Vec3(u(rng), u(rng), u(rng));
    core::integrate::wrapAll(p, box);
}

} // namespace

TEST(InherentStructure, ShakenCrystalReturnsToTheLatticeEnergy)
{
    test::Crystal c = test::compressedFcc(2, 0.0);
    shake(c.particles, c.box, 0.5e-6); // half the overlap δ₀ = 1 µm: inside the crystal's basin, E rises ~30%
    const auto r = core::minimize::quenchToMinimum(c.hertz, c.particles, c.box, 10e-6);
    ASSERT_TRUE(r.converged);
    EXPECT_GT(r.startEnergy, 1.1 * c.latticeEnergy); // the shaking did raise E
    // At max|F| < 1e-9 <F_n> the distance to the minimum is ~1e-9 δ₀, so E is exact to ~1e-12.
    EXPECT_NEAR(r.energy / c.latticeEnergy, 1.0, 1e-9);
    EXPECT_LT(r.maxForce, 1e-9 * r.meanContactForce);
}

TEST(InherentStructure, QuenchAcrossLeesEdwardsImages)
{
    test::Crystal c = test::compressedFcc(2, 1.0); // the y faces slide by one cell: the same lattice
    shake(c.particles, c.box, 0.5e-6);
    const auto r = core::minimize::quenchToMinimum(c.hertz, c.particles, c.box, 10e-6);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.energy / c.latticeEnergy, 1.0, 1e-9);
}

TEST(InherentStructure, SeparatedSpheresHaveZeroEnergyAndNeedNoSteps)
{
    test::Crystal c = test::compressedFcc(2, 0.0);
    c.box = core::Box(core::Vec3::Constant(1.0)); // far apart: no contacts
    for (core::Index i = 0; i < c.particles.size(); ++i) c.particles.position.col(i) = core::Vec3(0.03 * i, 0.5, 0.5);
    const auto r = core::minimize::quenchToMinimum(c.hertz, c.particles, c.box, 10e-6);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.steps, 0);
    EXPECT_EQ(r.energy, 0.0);
}
