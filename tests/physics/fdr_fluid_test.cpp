// SPDX-License-Identifier: MIT
/// Equilibrium FDR in an interacting thermostatted fluid (physics.md §10 items 7 and 8): T_eff = T
/// by the mobility route and by the ISF route; and the negative controls that must break them,
/// unbalanced charges and a wavenumber not commensurate with the box.
#include "core/probe_force.hpp"

#include "interacting_fluid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

using namespace test::fluid;

namespace {

// Realisations per test (the CTest budget), chosen so that σ(T_eff)/T ≤ 8% by the spread over
// realisations: measured 6.6% (mobility) and 8.3% (ISF) at 120. GRANTHERM_FLUID_REALISATIONS
// overrides them all for a study of the errors.
Index realisations(Index ciSize)
{
    const char* env = std::getenv("GRANTHERM_FLUID_REALISATIONS");
    return env ? std::max<Index>(4, std::atol(env)) : ciSize;
}
// Two-sided bound on a Gaussian error: 4σ fails by chance once in 16000; no constant is added, so
// a T_eff off by 4σ ≤ 32% fails.
constexpr double kSigmas = 4.0;
// The largest error on T_eff/T at which the test still means something.
constexpr double kMaxError = 0.08;

} // namespace

TEST(InteractingFluid, MobilityAndIsfRoutesGiveTeffEqualsT)
{
    const FluidRun run = runFluid(101, 1.0, realisations(160));
    // The fluid must interact: free particles would have D = T/(m γ) per species; the mean over
    // the two species' masses bounds D from above.
    ASSERT_GT(run.msd.msd[kLags], 2.0 * kDiameter * kDiameter) << "not diffusive over the window";

    const Measured teff = mobilityTemperature(run);
    EXPECT_NEAR(teff.value, 1.0, kSigmas * teff.error);
    EXPECT_LT(teff.error, kMaxError) << "too noisy to test anything";

    // The parametric plot: MSD f/(2T AD) = 1 at every time, ballistic ones included.
    for (const Index lag : {Index{5}, Index{50}, Index{200}, kLags}) {
        const Measured ratio = parametricRatio(run, lag);
        EXPECT_NEAR(ratio.value, 1.0, kSigmas * ratio.error + kDiscretisation) << "lag " << lag;
    }

    // ISF route at k = 2π/L_z: 2Tχ_k = 1 − F_s at all lags, and the parametric slope −1/(2T).
    const double violation = isfViolation(run, kSigmas);
    std::cout << "  ISF: k d_L = " << run.wavenumber * kDiameter << ", F_s(t_max) = " << run.fs[kLags]
              << ", violation of 2T chi_k = 1 - F_s: " << violation << " allowed deviations\n";
    EXPECT_LE(violation, 1.0);
    EXPECT_LT(run.fs[kLags], 0.5) << "F_s must decay for the test to mean anything";
    const Measured teffIsf = isfTemperature(run);
    EXPECT_NEAR(teffIsf.value, 1.0, kSigmas * teffIsf.error);
    EXPECT_LT(teffIsf.error, kMaxError) << "too noisy to test anything";
}

TEST(InteractingFluid, IsfRelationFailsVisiblyForANonCommensurateWavenumber)
{
    // k = 2π·0.25/L_z: cos kz jumps from 0 to 1 and the force −f ε sin(kz) from 1 to 0 across the z
    // faces; ⟨cos k(z(t) + z(0))⟩ no longer vanishes and a particle crossing the boundary changes
    // cos kz by O(1). The relation must break by at least 3 of the allowed deviations that the
    // commensurate k of the test above stays within. Measured at 240 realisations: 4.55 at
    // n = 0.25 (2.87 at 0.375, 2.31 at 0.5, 1.25 at 0.75). This control needs only the ISF
    // replicas, so it affords more realisations.
    const FluidRun run = runFluid(102, 0.25, realisations(240), false);
    const double violation = isfViolation(run, kSigmas);
    std::cout << "non-commensurate k: violation of 2T chi_k = 1 - F_s: " << violation << " allowed deviations\n";
    EXPECT_GE(violation, 3.0);
}

TEST(InteractingFluid, UnbalancedChargesBreakTheEinsteinRelation)
{
    // All charges +1: the force pushes the centre of mass, and what responds is the collective
    // drift, whose mobility is that of a free particle, 1/(mγ), untouched by the collisions
    // that slow the self-diffusion. D/χ then falls well below T; balanced charges (the test
    // above) give T.
    auto sim = thermalFluid(103);
    const Eigen::VectorXd charge = Eigen::VectorXd::Ones(kParticles);
    sim.setProbeForce(core::ProbeForce{kForce, charge});
    constexpr Index kSamples = 8 * kLags;
    core::observe::EinsteinMeasurement einstein(sim.particles(), charge, kForce, kLags, 10, kSamples / 4);
    for (Index s = 1; s <= kSamples * kStride; ++s) {
        sim.step();
        if (s % kStride == 0) einstein.add(sim.particles(), sim.box().length().z());
    }
    const auto e = einstein.estimate(core::observe::kAll, kStride * kTimeStep, 0.5);
    const double meanMass = sim.particles().mass.mean();
    std::cout << "unbalanced charges: T_eff/T = " << e.temperature / kTemperature << " +- " << e.temperatureError / kTemperature
              << ", chi_z m gamma = " << e.mobility * meanMass * kFriction << "\n";
    EXPECT_LT(e.temperature / kTemperature, 1.0 - 5.0 * e.temperatureError / kTemperature);
    EXPECT_LT(e.temperature / kTemperature, 0.9);
}

TEST(InteractingFluid, GentleShearKeepsTeffEqualsT)
{
    // The Berthier–Barrat limit (physics.md §10 item 10): Lees–Edwards shear at γ̇ τ_α ≈ 0.05
    // (τ_α ≈ d_L²/D ≈ 1.7 µs), the bath acting on the peculiar velocities: T_eff → T by the
    // mobility route and 2Tχ_k = 1 − F_s, with the same bounds as at rest.
    const FluidRun run = runFluid(104, 1.0, realisations(120), true, 3e4);
    const Measured teff = mobilityTemperature(run);
    EXPECT_NEAR(teff.value, 1.0, kSigmas * teff.error);
    EXPECT_LT(teff.error, kMaxError) << "too noisy to test anything";
    EXPECT_LE(isfViolation(run, kSigmas), 1.0);
}
