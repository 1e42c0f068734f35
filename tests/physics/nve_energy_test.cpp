// SPDX-License-Identifier: MIT
/// NVE energy conservation with the automatic time step: bounded drift, Δt² scaling, stiff cases.
#include "core/integrate/time_step.hpp"
#include "core/observe/thermo.hpp"
#include "core/simulation.hpp"

#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using core::Index;
using core::Simulation;
using core::contact::FrictionlessHertz;

namespace {

struct Drift {
    double maxError;     ///< max_t |E(t) − E(0)| / KE(0): the Verlet energy oscillation
    double secular;      ///< |⟨E⟩_last tenth − ⟨E⟩_first tenth| / KE(0): the systematic drift
    double dt;
    double momentum;     ///< |Σ m c| / Σ m |c| at the end
};

/// Runs NVE (no damping, no shear) for `duration` seconds from the φ = 0.7251 frictional packing
/// (the largest overlaps of the anchors, up to 14% of d_L) with thermal velocities, and reports
/// the largest energy error relative to the initial kinetic energy.
Drift runNve(const core::contact::Material& material, double dtFactor, double duration)
{
    auto data = test::readPacking("jammed_f1_phi0.7251.data", material);
    const auto law = test::frictionless(material);
    Simulation<FrictionlessHertz> probe(data.particles, data.box, law, 1e-5, 1e-12);
    const double maxOverlap = probe.summary().maxRelativeOverlap * 2.0 * data.particles.radius.maxCoeff();
    const double dtAuto = core::integrate::chooseTimeStep(material, data.particles, maxOverlap);
    const double elastic = probe.observeNow().elasticEnergy;
    // Kinetic energy 1e-3 of the elastic energy: particles rattle in their cages without
    // unjamming, so every contact stays loaded and stiff.
    test::thermalize(data.particles, 2.0 / 3.0 * 1e-3 * elastic / static_cast<double>(data.particles.size()), 5);
    Simulation<FrictionlessHertz> sim(data.particles, data.box, law, 1e-5, dtAuto * dtFactor);
    const double kinetic0 = core::observe::kineticEnergy(sim.particles());
    const double e0 = kinetic0 + sim.observeNow().elasticEnergy;
    const auto steps = static_cast<Index>(std::llround(duration / sim.timeStep()));
    double maxError = 0.0;
    double first = 0.0;
    double last = 0.0;
    const Index tenth = std::max<Index>(1, steps / 10);
    for (Index s = 0; s < steps; ++s) {
        const double elasticNow = sim.step(true).elasticEnergy; // E_el and KE at the same time t + dt
        const double e = core::observe::kineticEnergy(sim.particles()) + elasticNow;
        maxError = std::max(maxError, std::abs(e - e0) / kinetic0);
        if (s < tenth) first += e / static_cast<double>(tenth);
        if (s >= steps - tenth) last += e / static_cast<double>(tenth);
    }
    const auto& ps = sim.particles();
    const double scale = (ps.velocity.colwise().norm().transpose().cwiseProduct(ps.mass)).sum();
    return {maxError, std::abs(last - first) / kinetic0, sim.timeStep(), ps.momentum().norm() / scale};
}

// Measured once (commit introducing this test): max |ΔE|/KE0 = 5.9e-2 at the automatic Δt over
// 2000 steps (5.9e-5 of the total energy, KE0 = 1e-3 E_el), and 1.5e-2 at Δt/2. The bound leaves
// a factor 2.5; a time step 1.6× larger than the rule's would already exceed it.
constexpr double kOscillationBound = 0.15;
// The change of the mean energy between the first and the last tenth of the run: measured 3.4e-2
// at Δt and 8.8e-3 at Δt/2 (also ∝ Δt²: the equipartition transient of the random start changes
// the shadow-energy offset, there is no run-away). Bound with a factor ~2.5.
constexpr double kSecularBound = 0.08;
// Verlet's energy error is O(Δt²): halving Δt divides it by 4; allow 3–5.5 for the O(Δt⁴) terms
// and the different sampling of the oscillation.
constexpr double kMinOrderRatio = 3.0;
constexpr double kMaxOrderRatio = 5.5;
// Σ m c is conserved pair by pair (Newton III): relative round-off of N·ε.
constexpr double kMomentumRoundoff = 1e-12;

} // namespace

TEST(NveEnergy, DriftIsBoundedAndScalesAsDtSquaredOnTheStiffestPacking)
{
    const auto glass = test::glass();
    auto probe = runNve(glass, 1.0, 0.0);
    const double duration = 2000 * probe.dt;
    const Drift full = runNve(glass, 1.0, duration);
    const Drift half = runNve(glass, 0.5, duration);
    RecordProperty("drift_full", std::to_string(full.maxError));
    RecordProperty("drift_half", std::to_string(half.maxError));
    std::cout << "NVE phi=0.7251 glass: dt = " << full.dt << " s, max|dE|/KE0 = " << full.maxError
              << " (secular " << full.secular << "), at dt/2: " << half.maxError << " (secular "
              << half.secular << "), ratio " << full.maxError / half.maxError << "\n";
    EXPECT_LT(full.maxError, kOscillationBound);
    EXPECT_LT(full.secular, kSecularBound);
    EXPECT_GT(full.maxError / half.maxError, kMinOrderRatio);
    EXPECT_LT(full.maxError / half.maxError, kMaxOrderRatio);
    EXPECT_LT(full.momentum, kMomentumRoundoff);
}

TEST(NveEnergy, HundredTimesStifferMaterialHoldsTheSameBound)
{
    auto stiff = test::glass();
    stiff.shearModulus *= 100.0;
    const auto probe = runNve(stiff, 1.0, 0.0);
    const Drift full = runNve(stiff, 1.0, 2000 * probe.dt);
    std::cout << "NVE phi=0.7251 100x stiffer: dt = " << full.dt << " s, max|dE|/KE0 = " << full.maxError
              << " (secular " << full.secular << ")\n";
    // The rule scales Δt with the contact frequency (here 10× smaller), so the relative error is
    // the same as for glass: Hertz dynamics at fixed geometry only changes the time unit.
    EXPECT_LT(full.maxError, kOscillationBound);
    EXPECT_LT(full.secular, kSecularBound);
    const auto glassProbe = runNve(test::glass(), 1.0, 0.0);
    EXPECT_NEAR(full.dt / glassProbe.dt, 0.1, 1e-9);
}
