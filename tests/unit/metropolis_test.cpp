// SPDX-License-Identifier: MIT
/// The Metropolis reference sampler of the tiny box: its bookkeeping and its input checks (that it
/// samples e^{−E/T} is the physics test's T_conf = T, tests/physics/small_box_ensembles_test.cpp).
#include "core/enumerate/metropolis.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

core::enumerate::SmallSystem jammedSmallBox()
{
    auto s = core::enumerate::makeSmallSystem({}, core::contact::Material{});
    // A simple cubic arrangement of the 8 spheres: at φ = 0.75 every pair of neighbours overlaps.
    const double half = 0.5 * s.box.length().x();
    for (core::Index i = 0; i < 8; ++i)
        for (int a = 0; a < 3; ++a) s.particles.position(a, i) = ((i >> a) & 1) * half + 0.01 * half * std::sin(3.0 * i + a);
    return s;
}

} // namespace

TEST(MetropolisSampler, RunningEnergyEqualsTheRecomputedOne)
{
    const auto s = jammedSmallBox();
    core::enumerate::MetropolisSampler mc(s, s.particles, 1e-5, 7);
    ASSERT_GT(mc.energy(), 0.0);
    mc.equilibrate(200);
    for (int k = 0; k < 2000; ++k) mc.sweep();
    // 16000 accepted-or-not ΔE summed: rounding only (each ΔE is exact to ~1e-16 of E).
    EXPECT_NEAR(mc.energy(), mc.recomputedEnergy(), 1e-10 * mc.recomputedEnergy());
    EXPECT_GT(mc.acceptance(), 0.0);
}

TEST(MetropolisSampler, EquilibrationTunesTheStepToTheTargetAcceptance)
{
    const auto s = jammedSmallBox();
    core::enumerate::MetropolisSampler mc(s, s.particles, 1e-5, 3);
    mc.equilibrate(2000, 0.3);
    for (int k = 0; k < 2000; ++k) mc.sweep();
    // 16000 moves: binomial σ ≈ 0.004. The step left by the last blocks carries their noise
    // (160 moves each, σ ≈ 0.036 of acceptance, × e^{2·0.036} on the step); 0.05 covers it.
    EXPECT_NEAR(mc.acceptance(), 0.3, 0.05);
    EXPECT_LT(mc.stepLength(), s.particles.radius.minCoeff());
}

TEST(MetropolisSampler, RejectsAnImpossibleTemperature)
{
    const auto s = jammedSmallBox();
    EXPECT_THROW(core::enumerate::MetropolisSampler(s, s.particles, 0.0, 1), core::InputError);
    EXPECT_THROW(core::enumerate::MetropolisSampler(s, s.particles, NAN, 1), core::InputError);
    core::enumerate::MetropolisSampler mc(s, s.particles, 1e-5, 1);
    EXPECT_THROW(mc.equilibrate(20, 1.0), core::InputError);
}
