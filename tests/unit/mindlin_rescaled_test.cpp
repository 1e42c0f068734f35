// SPDX-License-Identifier: MIT
/// Rescaled Mindlin spring (force form): stiffness, the unloading rescale, Coulomb sliding, the
/// checkpoint form, and passivity over a sticking load–unload cycle, where the total-displacement
/// form creates ∮ ½|ξ|² dk_t.
#include "core/contact/material.hpp"
#include "core/contact/mindlin.hpp"
#include "core/contact/mindlin_rescaled.hpp"

#include "contact_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using core::Vec3;
using core::contact::ContactGeometry;
using core::contact::Material;
using core::contact::Mindlin;
using core::contact::MindlinRescaled;

namespace {
constexpr double kRoundoff = 1e-12; // closed-form arithmetic
constexpr double kOverlap = 1e-7;   // δ [m], 0.1% of d
constexpr double kStickingNormalForce = 1.0; // [N]: μ F_n far above any spring force here

const Material kGlass;

MindlinRescaled rescaledSpring(double friction) { return MindlinRescaled{{kGlass.effectiveShearModulus(), friction}}; }

ContactGeometry contact(double overlap, Vec3 velocity) { return test::beadContact(Vec3::UnitX(), overlap, velocity); }

/// A sticking load–unload cycle: δ(t) = δ₀(1 − ½ sin ωt) and a tangential slip ξ_y(t) = A(1 − cos ωt)
/// that returns to its start, in `steps` steps. Returns the energy the spring created,
/// Σ F_t·v_t Δt (work done on the grains) + the energy still stored at the end; a passive spring
/// gives ≤ 0. `stored(history, g)` is that spring's elastic energy.
template <class Spring, class Stored>
double energyCreatedOverCycle(const Spring& spring, int steps, Stored stored)
{
    constexpr double kAmplitude = 1e-9; // A [m]: spring force ~ 1e-4 N
    const double period = 1e-6;
    const double omega = 2.0 * std::numbers::pi / period;
    const double dt = period / steps;
    typename Spring::History history;
    double delivered = 0.0;
    ContactGeometry g = contact(kOverlap, Vec3::Zero());
    for (int s = 0; s < steps; ++s) {
        const double t = (s + 0.5) * dt; // midpoint: the slip rate over the step
        g = contact(kOverlap * (1.0 - 0.5 * std::sin(omega * t)), Vec3(0.0, kAmplitude * omega * std::sin(omega * t), 0.0));
        const Vec3 force = spring.evaluate(g, kStickingNormalForce, history, dt);
        delivered += force.dot(g.relativeVelocity) * dt;
    }
    return delivered + stored(history, g);
}

/// ∮ ½ξ² dk_t for the cycle above, by the trapezoidal rule on a fine grid [J].
double totalDisplacementCreation()
{
    constexpr int kGrid = 200000;
    const double amplitude = 1e-9;
    const Mindlin reference{{kGlass.effectiveShearModulus(), 0.0}};
    const auto k = [&](double phase) { return reference.stiffness(kOverlap * (1.0 - 0.5 * std::sin(phase)), 0.5 * test::kBeadRadius); };
    double sum = 0.0;
    for (int i = 0; i < kGrid; ++i) {
        const double p0 = 2.0 * std::numbers::pi * i / kGrid;
        const double p1 = 2.0 * std::numbers::pi * (i + 1) / kGrid;
        const double xi0 = amplitude * (1.0 - std::cos(p0));
        const double xi1 = amplitude * (1.0 - std::cos(p1));
        sum += 0.25 * (xi0 * xi0 + xi1 * xi1) * (k(p1) - k(p0));
    }
    return sum;
}
} // namespace

TEST(MindlinRescaledSpring, FirstStepIsEightGStarATimesTheSlip)
{
    const MindlinRescaled spring = rescaledSpring(0.3);
    const ContactGeometry g = contact(kOverlap, Vec3(0, 1e-3, 0));
    MindlinRescaled::History history;
    const double dt = 1e-9;
    const Vec3 force = spring.evaluate(g, 1.0, history, dt);
    const double kt = 8.0 * kGlass.effectiveShearModulus() * std::sqrt(g.effectiveRadius * g.overlap);
    EXPECT_NEAR(force.y(), -kt * 1e-3 * dt, kRoundoff * kt * 1e-3 * dt);
    EXPECT_EQ(force.x(), 0.0);
    EXPECT_DOUBLE_EQ(history.contactRadius, g.contactRadius);
}

TEST(MindlinRescaledSpring, KeepsItsForceOnLoadingAndScalesItWithTheContactRadiusOnUnloading)
{
    const MindlinRescaled spring = rescaledSpring(10.0);
    MindlinRescaled::History history;
    const double dt = 1e-9;
    const Vec3 loaded = spring.evaluate(contact(kOverlap, Vec3(0, 0, 1e-2)), kStickingNormalForce, history, dt);
    // Loading to 4δ at rest: the force stays (the new stiffness acts only on new slip).
    const Vec3 compressed = spring.evaluate(contact(4.0 * kOverlap, Vec3::Zero()), kStickingNormalForce, history, dt);
    EXPECT_NEAR((compressed - loaded).norm(), 0.0, kRoundoff * loaded.norm());
    // Unloading back to δ/4 at rest: a = √(R*δ) falls by 4, and so does the force.
    const Vec3 unloaded = spring.evaluate(contact(0.25 * kOverlap, Vec3::Zero()), kStickingNormalForce, history, dt);
    EXPECT_NEAR((unloaded - 0.25 * loaded).norm(), 0.0, kRoundoff * loaded.norm());
}

TEST(MindlinRescaledSpring, SlidesOnTheCoulombCone)
{
    const double mu = 0.3;
    const double normalForce = 0.02;
    const MindlinRescaled spring = rescaledSpring(mu);
    MindlinRescaled::History history;
    Vec3 force;
    for (int s = 0; s < 2000; ++s) force = spring.evaluate(contact(kOverlap, Vec3(0, 0, 0.05)), normalForce, history, 1e-8);
    EXPECT_NEAR(force.norm(), mu * normalForce, kRoundoff * normalForce);
    EXPECT_LT(force.z(), 0.0); // opposes the sliding of i relative to j
    // Without friction there is no force at all.
    MindlinRescaled::History none;
    EXPECT_EQ(rescaledSpring(0.0).evaluate(contact(kOverlap, Vec3(0, 1, 0)), 1.0, none, 1e-8).norm(), 0.0);
}

TEST(MindlinRescaledSpring, CheckpointFormRoundTrips)
{
    MindlinRescaled::History history{Vec3(1.0, -2.0, 3.0), 4.5e-6};
    double flat[MindlinRescaled::History::kValues];
    history.save(flat);
    MindlinRescaled::History back;
    back.load(flat);
    EXPECT_EQ(back.force, history.force);
    EXPECT_EQ(back.contactRadius, history.contactRadius);
}

TEST(MindlinRescaledSpring, CreatesNoEnergyOverAStickingLoadUnloadCycle)
{
    // The same cycle with the total-displacement spring creates ∮½ξ²dk_t > 0 (its slip is large
    // while k_t grows): the measure below detects a non-passive spring.
    const Mindlin total{{kGlass.effectiveShearModulus(), 10.0}};
    const double reference = totalDisplacementCreation();
    ASSERT_GT(reference, 0.0);
    const double created = energyCreatedOverCycle(total, 20000, [&](const Mindlin::History& h, const ContactGeometry& g) {
        return 0.5 * total.stiffness(g.overlap, g.effectiveRadius) * h.displacement.squaredNorm();
    });
    // Midpoint slip rates: the sum is within 6e-4 of the integral at 2e4 steps (measured).
    EXPECT_NEAR(created, reference, 1e-2 * reference);

    // The rescaled spring on the same cycle. Each step removes ½k_t|v_t|²Δt² exactly, so passivity
    // holds without a discretisation allowance. It dissipates 0.67 of the total-displacement spring's
    // gain on unloading (measured).
    const MindlinRescaled rescaled = rescaledSpring(10.0);
    const double createdRescaled =
        energyCreatedOverCycle(rescaled, 20000, [&](const MindlinRescaled::History& h, const ContactGeometry& g) {
            return h.force.squaredNorm() / (2.0 * rescaled.stiffness(g.overlap, g.effectiveRadius));
        });
    EXPECT_LE(createdRescaled, kRoundoff * reference) << "the rescaled spring created " << createdRescaled << " J";
    EXPECT_LT(createdRescaled, -0.1 * reference) << "no dissipation on unloading";
}
