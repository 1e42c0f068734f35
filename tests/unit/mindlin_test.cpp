// SPDX-License-Identifier: MIT
/// Mindlin tangential spring: stiffness, Coulomb sliding, elastic unloading, tangent-plane rotation.
#include "core/contact/material.hpp"
#include "core/contact/mindlin.hpp"

#include "approx.hpp"
#include "contact_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

using core::Vec3;
using core::contact::ContactGeometry;
using core::contact::Material;
using core::contact::Mindlin;

namespace {
constexpr double kRoundoff = 1e-12; // closed-form arithmetic
constexpr double kRadius = test::kBeadRadius;

Mindlin glassMindlin(double friction)
{
    const Material glass;
    return Mindlin{{glass.effectiveShearModulus(), friction}};
}

ContactGeometry sliding(Vec3 normal, Vec3 velocity, double overlap = 1e-7)
{
    return test::beadContact(normal, overlap, velocity);
}
} // namespace

TEST(MindlinSpring, StiffnessIsEightGStarA)
{
    const Mindlin mindlin = glassMindlin(0.3);
    const Material glass;
    const ContactGeometry g = sliding(Vec3::UnitX(), Vec3(0, 1e-3, 0));
    Mindlin::History history;
    const double dt = 1e-9;
    const Vec3 force = mindlin.evaluate(g, 1.0, history, dt);
    const double kt = 8.0 * glass.shearModulus / (2.0 * (2.0 - glass.poissonRatio)) * std::sqrt(g.effectiveRadius * g.overlap);
    EXPECT_TRUE(test::approxRelative(force.y(), -kt * 1e-3 * dt, kRoundoff, 0.0));
    EXPECT_EQ(force.x(), 0.0); // no normal component
    // Ratio to the Hertz prefactor (F_n = (4/3)E* a δ, LAMMPS' k_n): 3(1−ν)/(2−ν) = 4/3 at ν = 0.2
    // (physics.md §2.1, anchors/lammps/in.contact).
    const double knPrefactor = (4.0 / 3.0) * glass.effectiveModulus() * std::sqrt(g.effectiveRadius * g.overlap);
    EXPECT_NEAR(kt / knPrefactor, 4.0 / 3.0, kRoundoff);
}

TEST(MindlinSpring, SlidesAtTheCoulombLimitAndUnloadsElastically)
{
    const double mu = 0.3;
    const double normalForce = 0.02;
    const Mindlin mindlin = glassMindlin(mu);
    const double dt = 1e-8;
    Mindlin::History history;
    ContactGeometry g = sliding(Vec3::UnitX(), Vec3(0, 0, 0.05));
    Vec3 force;
    for (int s = 0; s < 2000; ++s) force = mindlin.evaluate(g, normalForce, history, dt);
    EXPECT_NEAR(force.norm(), mu * normalForce, kRoundoff * normalForce);
    EXPECT_LT(force.z(), 0.0); // opposes the sliding of i relative to j
    const double kt = mindlin.stiffness(g.overlap, g.effectiveRadius);
    EXPECT_NEAR((kt * history.displacement + force).norm(), 0.0, kRoundoff * normalForce);
    // Reverse the motion for one step: the spring unloads with slope k_t from the cone.
    g.relativeVelocity = Vec3(0, 0, -0.05);
    core::contact::completeGeometry(g);
    const Vec3 unloaded = mindlin.evaluate(g, normalForce, history, dt);
    EXPECT_NEAR(unloaded.z() - force.z(), kt * 0.05 * dt, 1e-9 * kt * 0.05 * dt);
}

TEST(MindlinSpring, FrictionlessLimitGivesNoForce)
{
    const Mindlin mindlin = glassMindlin(0.0);
    Mindlin::History history;
    const Vec3 force = mindlin.evaluate(sliding(Vec3::UnitX(), Vec3(0, 1, 0)), 1.0, history, 1e-8);
    EXPECT_EQ(force.norm(), 0.0);
    EXPECT_EQ(history.displacement.norm(), 0.0);
}

TEST(MindlinSpring, HistoryIsTurnedIntoTheNewTangentPlaneKeepingItsLength)
{
    const Mindlin mindlin = glassMindlin(10.0); // no sliding
    Mindlin::History history;
    history.displacement = Vec3(0, 2e-9, 0);
    // The pair has rotated: the new normal has a component along the old spring.
    const Vec3 normal = Vec3(1, 0.3, 0).normalized();
    mindlin.evaluate(sliding(normal, Vec3::Zero()), 1.0, history, 1e-9);
    EXPECT_NEAR(history.displacement.dot(normal), 0.0, 1e-24);
    EXPECT_NEAR(history.displacement.norm(), 2e-9, 2e-9 * kRoundoff);
}
