// SPDX-License-Identifier: MIT
/// Hertz normal law: closed form, Makse's form, −dV/dδ, stiffness, damping and extreme overlaps.
#include "core/contact/hertz.hpp"
#include "core/contact/material.hpp"

#include "approx.hpp"
#include "contact_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

using core::Vec3;
using core::contact::ContactGeometry;
using core::contact::Hertz;
using core::contact::Material;

namespace {
constexpr double kRoundoff = 1e-12;          // closed-form double arithmetic
constexpr double kFiniteDifference = 1e-8;   // central difference, h = 1e-5 δ: O(h²) ≈ 1e-10
constexpr double kRadius = test::kBeadRadius; // glass bead, R_L = 50 µm

Hertz glassHertz(double dampingRatio = 0.0)
{
    const Material glass;
    return Hertz{{glass.effectiveModulus(), dampingRatio}};
}

ContactGeometry geometryAt(double overlap, Vec3 relativeVelocity = Vec3::Zero())
{
    return test::beadContact(Vec3::UnitX(), overlap, relativeVelocity);
}
} // namespace

TEST(HertzForce, MatchesTheClosedForm)
{
    const Hertz hertz = glassHertz();
    const Material glass;
    const double overlap = 1e-7;
    const double rStar = 0.5 * kRadius;
    const double expected = (4.0 / 3.0) * glass.shearModulus / (1.0 - glass.poissonRatio) *
                            std::sqrt(rStar) * std::pow(overlap, 1.5);
    EXPECT_TRUE(test::approxRelative(hertz.evaluate(geometryAt(overlap)).magnitude, expected, kRoundoff, 0.0));
}

TEST(HertzForce, MakseFormWithHalfOverlapGivesTheSameNumber)
{
    // Makse: F = (2/3) k_n R^{1/2} w^{3/2}, k_n = 4G/(1−ν), R = 2R1R2/(R1+R2), w = δ/2 (physics.md §2.1).
    const Material glass;
    const double r1 = kRadius;
    const double r2 = 0.818 * kRadius;
    const double overlap = 3e-7;
    const double kn = 4.0 * glass.shearModulus / (1.0 - glass.poissonRatio);
    const double makse = (2.0 / 3.0) * kn * std::sqrt(2.0 * r1 * r2 / (r1 + r2)) * std::pow(0.5 * overlap, 1.5);
    const Hertz hertz = glassHertz();
    EXPECT_TRUE(test::approxRelative(hertz.elasticForce(overlap, r1 * r2 / (r1 + r2)), makse, kRoundoff, 0.0));
}

TEST(HertzForce, IsMinusTheDerivativeOfTheEnergy)
{
    const Hertz hertz = glassHertz();
    const double rStar = 0.5 * kRadius;
    for (const double overlap : {1e-12 * 2 * kRadius, 1e-9, 1e-7, 5e-6}) {
        const double h = 1e-5 * overlap;
        const double derivative = (hertz.energy(overlap + h, rStar) - hertz.energy(overlap - h, rStar)) / (2 * h);
        EXPECT_TRUE(test::approxRelative(hertz.elasticForce(overlap, rStar), derivative, kFiniteDifference, 0.0))
            << "overlap " << overlap;
        const double dF = (hertz.elasticForce(overlap + h, rStar) - hertz.elasticForce(overlap - h, rStar)) / (2 * h);
        EXPECT_TRUE(test::approxRelative(hertz.stiffness(overlap, rStar), dF, kFiniteDifference, 0.0));
    }
}

TEST(HertzForce, FiniteAndCorrectAtTinyAndHugeOverlaps)
{
    // δ = 1e-12 d (just formed) and δ = 0.15 d (beyond the largest overlap of the φ = 0.7251
    // frictional packing, 0.14 d_L): the closed form must hold to round-off, never NaN.
    const Hertz hertz = glassHertz(0.3);
    const double rStar = 0.5 * kRadius;
    for (const double relative : {1e-12, 0.15}) {
        const double overlap = relative * 2 * kRadius;
        const auto fn = hertz.evaluate(geometryAt(overlap, Vec3(-1e-3, 0, 0)));
        EXPECT_TRUE(std::isfinite(fn.magnitude));
        EXPECT_GT(fn.magnitude, hertz.elasticForce(overlap, rStar)); // approaching: damping adds
        EXPECT_TRUE(test::approxRelative(fn.stiffness, 2 * glassHertz().params.effectiveModulus *
                                                           std::sqrt(rStar * overlap), kRoundoff, 0.0));
    }
}

TEST(HertzDamping, IsTheConstantRatioViscousForce)
{
    const double zeta = 0.25;
    const Hertz hertz = glassHertz(zeta);
    const double overlap = 2e-7;
    const double speed = 0.01; // approaching along −n
    const ContactGeometry g = geometryAt(overlap, Vec3(-speed, 0, 0));
    const double k = hertz.stiffness(overlap, g.effectiveRadius);
    const double expected = hertz.elasticForce(overlap, g.effectiveRadius) + 2 * zeta * std::sqrt(g.effectiveMass * k) * speed;
    EXPECT_TRUE(test::approxRelative(hertz.evaluate(g).magnitude, expected, kRoundoff, 0.0));
}

TEST(HertzDamping, NeverPullsASeparatingPairTogether)
{
    const Hertz hertz = glassHertz(0.9);
    const ContactGeometry g = geometryAt(1e-10, Vec3(10.0, 0, 0)); // separating fast, tiny overlap
    EXPECT_EQ(hertz.evaluate(g).magnitude, 0.0);
}

TEST(HertzRestitution, UndampedIsElasticAndDampingLowersIt)
{
    EXPECT_EQ(core::contact::restitutionCoefficient(0.0), 1.0);
    const double e1 = core::contact::restitutionCoefficient(0.1);
    const double e2 = core::contact::restitutionCoefficient(0.3);
    EXPECT_LT(e1, 1.0);
    EXPECT_LT(e2, e1);
    EXPECT_GT(e2, 0.0);
    // The inverse recovers ζ.
    EXPECT_NEAR(core::contact::dampingRatioForRestitution(e1), 0.1, 1e-8);
}
