// SPDX-License-Identifier: MIT
/// Binary collisions of two glass spheres in a large periodic box (physics.md §2, §8, §10 item 2):
/// Hertz restitution, contact time and peak overlap against the closed forms, the speed-independent
/// restitution of the constant-damping-ratio law, and the conservation laws of the pair loop and
/// the Verlet integrator (linear momentum, Newton III, angular momentum with friction and spin).
#include "core/box.hpp"
#include "core/contact/contact_law.hpp"
#include "core/contact/material.hpp"
#include "core/observe/thermo.hpp"
#include "core/particle_system.hpp"
#include "core/simulation.hpp"

#include "approx.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace {

using core::Box;
using core::Index;
using core::ParticleSystem;
using core::Simulation;
using core::Vec3;
using core::contact::FrictionlessHertz;
using core::contact::Hertz;
using core::contact::HertzMindlin;
using core::contact::HertzMindlinRescaled;
using core::contact::Material;
using core::contact::Mindlin;
using core::contact::MindlinRescaled;
using core::contact::NoFriction;

constexpr double kLargeRadius = 50e-6;             // R_L of the glass beads [m]
constexpr double kSmallRadius = 0.818 * kLargeRadius; // R_S = 0.818 R_L (physics.md §1.1)
constexpr double kBoxLength = 20.0 * kLargeRadius; // ≫ 2R_L + skin: nothing wraps, no second image
constexpr double kSkin = 0.5 * kLargeRadius;       // neighbour skin; the pair stays listed throughout
constexpr double kStepsPerContact = 200.0;         // Δt = t_H/200, as the brief suggests
// Free flight before the contact opens. The half step puts the onset in mid-step, so that whether
// it falls in step 10 or 11 is not decided by round-off.
constexpr double kApproachSteps = 10.5;
// ω Δt at the peak overlap: ω² = k_n(δ_max)/m* = (15/8)(v/δ_max)², Δt = 2.9433 δ_max/(200 v).
constexpr double kOmegaDt = 0.0202;

// Σ m v and Σ L change only by the round-off of ~300 kicks of ±h F (a few ulp per kick).
constexpr double kRoundoff = 1e-12;
// Undamped restitution: velocity Verlet is symplectic, so once the pair is apart (V = 0) its
// shadow energy equals the true energy; what remains comes from the C² onset of V ∝ δ^{5/2} and
// scales as Δt^{5/2} (worst entry phase: 7e-6, 1.3e-6, 2.2e-7 at t_H/100, /200, /400). 1e-5 is
// still 40× below (ωΔt)² = 4e-4, so a scheme that is not time-reversible (explicit Euler gives
// 1 − e = −2.8e-2) fails.
constexpr double kUndampedRestitution = 1e-5;
// Contact time against the exact closed form: the crossings are interpolated linearly between
// steps (exact in free flight) and the Verlet phase error is O((ωΔt)²/4) = 1e-4 (measured
// −1.3e-5 at every entry phase).
constexpr double kContactTimeExact = 1e-4;
// physics.md §10 item 2: within 1% of the rounded constant 2.87 (the exact one is 0.06% lower).
constexpr double kContactTimeRounded = 1e-2;
// Peak overlap: sampling δ_max − ½|δ̈|τ² at |τ| ≤ Δt/2 misses at most (5/4)(2.9433/200)²/8
// = 3.4e-5 of δ_max, plus the O((ωΔt)²/4) = 1e-4 Verlet amplitude error (measured within
// ±2.3e-5 over all entry phases).
constexpr double kPeakOverlap = 1e-4;
// Damped restitution: the viscous force sees the half-step velocity and the opening (F = 0) is
// resolved to a step, a first-order error ≤ ζ ωΔt (worst entry phase 0.3 ζ ωΔt; it halves with
// Δt and converges to the ODE value).
double dampedRestitutionTolerance(double dampingRatio) { return dampingRatio * kOmegaDt; }

const Material kGlass{};

/// t_H/(m*²/(R*E*²v))^{1/5} for the Hertz law of hertz.hpp, from the energy integral:
/// t_H = 2(δ_max/v)∫₀¹dx/√(1−x^{5/2}) = (4/5)B(2/5, 1/2)(δ_max/v), δ_max/v = (15/16)^{2/5}(…)^{1/5},
/// i.e. 2.8683… (LIGGGHTS' 2.87 rounded; 2.9433 δ_max/v, physics.md §8).
double exactContactTimeConstant()
{
    const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    return 0.8 * beta * std::pow(15.0 / 16.0, 0.4);
}

struct Pair {
    double radiusI;
    double radiusJ;
    double massI;
    double massJ;
    double effectiveMass() const { return massI * massJ / (massI + massJ); }
    double effectiveRadius() const { return radiusI * radiusJ / (radiusI + radiusJ); }
};

Pair makePair(double radiusI, double radiusJ)
{
    const double volume = (4.0 / 3.0) * std::numbers::pi;
    return {radiusI, radiusJ, kGlass.density * volume * radiusI * radiusI * radiusI,
            kGlass.density * volume * radiusJ * radiusJ * radiusJ};
}

/// (m*²/(R* E*² v))^{1/5} [s].
double hertzTimeScale(const Pair& pair, double speed)
{
    const double m = pair.effectiveMass();
    const double e = kGlass.effectiveModulus();
    return std::pow(m * m / (pair.effectiveRadius() * e * e * speed), 0.2);
}

/// δ_max = (15 m* v²/(16 E* √R*))^{2/5} [m].
double peakOverlap(const Pair& pair, double speed)
{
    return std::pow(15.0 * pair.effectiveMass() * speed * speed /
                        (16.0 * kGlass.effectiveModulus() * std::sqrt(pair.effectiveRadius())),
                    0.4);
}

struct Collision {
    double restitution = 0.0;       ///< −(c_i − c_j)·n after / before
    double contactTime = 0.0;       ///< time with δ > 0, crossings interpolated [s]
    double maxOverlap = 0.0;        ///< largest on-step δ [m]
    double maxMomentumError = 0.0;  ///< max_t |P(t) − P(0)| / Σ m|c|
    double maxNewtonThird = 0.0;    ///< max_t |F_i + F_j| / |F_i|
    double kineticBefore = 0.0;     ///< translational + rotational [J]
    double kineticAfter = 0.0;
    double maxAngularMomentumError = 0.0; ///< max_t |L(t) − L(0)| / L_scale
    Vec3 spinChangeI = Vec3::Zero();      ///< ω_i after − before [rad/s]
};

/// Total angular momentum about the centre of mass, orbital part from minimum-image positions
/// relative to particle 0, and the scale Σ m|ρ||c| + Σ I|ω| it is compared with.
std::pair<Vec3, double> angularMomentum(const ParticleSystem& ps, const Box& box)
{
    const Index n = ps.size();
    Vec3 centre = Vec3::Zero();
    double totalMass = 0.0;
    for (Index p = 0; p < n; ++p) {
        centre += ps.mass[p] * box.separation(ps.position.col(p), ps.position.col(0)).dr;
        totalMass += ps.mass[p];
    }
    centre /= totalMass;
    Vec3 l = Vec3::Zero();
    double scale = 0.0;
    for (Index p = 0; p < n; ++p) {
        const Vec3 rho = box.separation(ps.position.col(p), ps.position.col(0)).dr - centre;
        const Vec3 c = ps.velocity.col(p);
        l += ps.mass[p] * rho.cross(c);
        scale += ps.mass[p] * rho.norm() * c.norm();
        if (ps.hasRotation()) {
            l += ps.inertia[p] * ps.angularVelocity.col(p);
            scale += ps.inertia[p] * ps.angularVelocity.col(p).norm();
        }
    }
    return {l, scale};
}

double kinetic(const ParticleSystem& ps)
{
    return core::observe::kineticEnergy(ps) + core::observe::rotationalEnergy(ps);
}

/// Sphere i approaches sphere j (at rest) along +x with speed v; j sits at `impact` (y, z) off
/// the line of i's centre. Optional initial spins. Runs until the pair has been apart for a few
/// steps and measures the collision.
template <class Law>
Collision collide(const Law& law, const Pair& pair, double speed, const Vec3& impact = Vec3::Zero(),
                  const Vec3& spinI = Vec3::Zero(), const Vec3& spinJ = Vec3::Zero())
{
    ParticleSystem ps(2);
    Eigen::VectorXd radii(2);
    radii << pair.radiusI, pair.radiusJ;
    Eigen::VectorXi species(2);
    species << (pair.radiusI == kLargeRadius ? core::kLarge : core::kSmall),
        (pair.radiusJ == kLargeRadius ? core::kLarge : core::kSmall);
    ps.setSpheres(radii, species, kGlass.density);
    const double contact = pair.radiusI + pair.radiusJ;
    const double dt = exactContactTimeConstant() * hertzTimeScale(pair, speed) / kStepsPerContact;
    const double lateral = impact.norm();
    const double approach = std::sqrt(contact * contact - lateral * lateral); // x-distance at contact
    const Vec3 centre = Vec3::Constant(0.5 * kBoxLength);
    ps.position.col(0) = centre - Vec3(0.5 * approach + kApproachSteps * speed * dt, 0.0, 0.0);
    ps.position.col(1) = centre + Vec3(0.5 * approach, impact.y(), impact.z());
    ps.velocity.col(0) = Vec3(speed, 0.0, 0.0);
    if constexpr (Law::needsRotation) {
        ps.enableRotation();
        ps.angularVelocity.col(0) = spinI;
        ps.angularVelocity.col(1) = spinJ;
    }

    Simulation<Law> sim(std::move(ps), Box(Vec3::Constant(kBoxLength)), law, kSkin, dt);
    const ParticleSystem& p = sim.particles();
    const Box& box = sim.box();

    const auto separation = [&] { return box.separation(p.position.col(0), p.position.col(1)).dr; };
    const auto normalSpeed = [&] {
        const Vec3 dr = separation();
        return (p.velocity.col(0) - p.velocity.col(1)).dot(dr.normalized()); // < 0 approaching
    };

    Collision out;
    const double approachSpeed = -normalSpeed();
    out.kineticBefore = kinetic(p);
    const Vec3 momentum0 = p.momentum();
    const double momentumScale = p.mass[0] * p.velocity.col(0).norm() + p.mass[1] * p.velocity.col(1).norm();
    const auto [angular0, angularScale] = angularMomentum(p, box);
    const Vec3 spin0 = p.hasRotation() ? Vec3(p.angularVelocity.col(0)) : Vec3::Zero();

    double previousOverlap = contact - separation().norm();
    double entry = -1.0;
    double exit = -1.0;
    int stepsApart = 0;
    const auto maxSteps = static_cast<Index>(20.0 * kStepsPerContact);
    for (Index s = 0; s < maxSteps && stepsApart < 5; ++s) {
        const double before = sim.time();
        sim.step();
        const double overlap = contact - separation().norm();
        if (previousOverlap <= 0.0 && overlap > 0.0 && entry < 0.0)
            entry = before + sim.timeStep() * (-previousOverlap) / (overlap - previousOverlap);
        if (previousOverlap > 0.0 && overlap <= 0.0 && exit < 0.0)
            exit = before + sim.timeStep() * previousOverlap / (previousOverlap - overlap);
        if (exit >= 0.0) ++stepsApart;
        previousOverlap = overlap;
        out.maxOverlap = std::max(out.maxOverlap, overlap);

        out.maxMomentumError = std::max(out.maxMomentumError, (p.momentum() - momentum0).norm() / momentumScale);
        const double fi = p.force.col(0).norm();
        if (fi > 0.0)
            out.maxNewtonThird = std::max(out.maxNewtonThird, (p.force.col(0) + p.force.col(1)).norm() / fi);
        const auto [angular, scale] = angularMomentum(p, box);
        out.maxAngularMomentumError =
            std::max(out.maxAngularMomentumError, (angular - angular0).norm() / std::max(scale, angularScale));
    }
    EXPECT_GE(entry, 0.0) << "the spheres never touched";
    EXPECT_GE(exit, 0.0) << "the spheres did not separate within " << maxSteps << " steps";
    out.contactTime = exit - entry;
    out.restitution = normalSpeed() / approachSpeed;
    out.kineticAfter = kinetic(p);
    if (p.hasRotation()) out.spinChangeI = p.angularVelocity.col(0) - spin0;
    return out;
}

FrictionlessHertz frictionless(double dampingRatio)
{
    return FrictionlessHertz{Hertz{{kGlass.effectiveModulus(), dampingRatio}}, NoFriction{}};
}

struct NamedPair {
    const char* name;
    Pair pair;
};

const NamedPair kPairs[] = {{"large-small", makePair(kLargeRadius, kSmallRadius)},
                            {"large-large", makePair(kLargeRadius, kLargeRadius)}};
constexpr double kSpeeds[] = {0.01, 0.1, 1.0}; // [m/s]

} // namespace

TEST(CollisionHertz, UndampedRestitutionIsOne)
{
    for (const auto& [name, pair] : kPairs) {
        for (const double v : kSpeeds) {
            const Collision c = collide(frictionless(0.0), pair, v);
            EXPECT_TRUE(test::approxRelative(c.restitution, 1.0, kUndampedRestitution))
                << name << " v = " << v << " m/s: e = " << c.restitution << ", 1 − e = " << 1.0 - c.restitution;
        }
    }
}

TEST(CollisionHertz, UndampedContactTimeMatchesHertzClosedForm)
{
    const double exactConstant = exactContactTimeConstant();
    EXPECT_NEAR(exactConstant, 2.8683, 1e-4); // the closed form itself: (4/5)B(2/5,1/2)(15/16)^{2/5}
    for (const auto& [name, pair] : kPairs) {
        for (const double v : kSpeeds) {
            const Collision c = collide(frictionless(0.0), pair, v);
            const double scale = hertzTimeScale(pair, v);
            EXPECT_TRUE(test::approxRelative(c.contactTime, exactConstant * scale, kContactTimeExact, 0.0))
                << name << " v = " << v << " m/s: t_c = " << c.contactTime << " s, exact "
                << exactConstant * scale << " s, relative error "
                << c.contactTime / (exactConstant * scale) - 1.0;
            EXPECT_TRUE(test::approxRelative(c.contactTime, 2.87 * scale, kContactTimeRounded, 0.0))
                << name << " v = " << v << " m/s: t_c = " << c.contactTime << " s vs 2.87(...)^{1/5} = "
                << 2.87 * scale << " s";
        }
    }
}

TEST(CollisionHertz, UndampedPeakOverlapMatchesHertzClosedForm)
{
    for (const auto& [name, pair] : kPairs) {
        for (const double v : kSpeeds) {
            const Collision c = collide(frictionless(0.0), pair, v);
            const double expected = peakOverlap(pair, v);
            EXPECT_TRUE(test::approxRelative(c.maxOverlap, expected, kPeakOverlap, 0.0))
                << name << " v = " << v << " m/s: δ_max = " << c.maxOverlap << " m, expected " << expected
                << " m, relative error " << c.maxOverlap / expected - 1.0;
        }
    }
}

TEST(CollisionHertz, DampedRestitutionMatchesTheOdeSolutionAtEverySpeed)
{
    const Pair pair = kPairs[0].pair;
    for (const double zeta : {0.1, 0.3}) {
        const double expected = core::contact::restitutionCoefficient(zeta);
        const double tolerance = dampedRestitutionTolerance(zeta);
        EXPECT_LT(expected, 1.0 - 10.0 * tolerance) << "ζ = " << zeta << " must dissipate visibly";
        const Collision slow = collide(frictionless(zeta), pair, 0.01);
        const Collision fast = collide(frictionless(zeta), pair, 1.0);
        EXPECT_TRUE(test::approxRelative(slow.restitution, expected, tolerance))
            << "ζ = " << zeta << ", v = 0.01 m/s: e = " << slow.restitution << ", ODE " << expected;
        EXPECT_TRUE(test::approxRelative(fast.restitution, expected, tolerance))
            << "ζ = " << zeta << ", v = 1 m/s: e = " << fast.restitution << ", ODE " << expected;
        // The constant-damping-ratio law is scale free: e does not depend on the impact speed.
        EXPECT_TRUE(test::approxRelative(slow.restitution, fast.restitution, tolerance))
            << "ζ = " << zeta << ": e(0.01 m/s) = " << slow.restitution << ", e(1 m/s) = " << fast.restitution;
    }
}

TEST(CollisionHertz, ConservesMomentumAndObeysNewtonThird)
{
    for (const double zeta : {0.0, 0.3}) {
        for (const auto& [name, pair] : kPairs) {
            for (const double v : kSpeeds) {
                const Collision c = collide(frictionless(zeta), pair, v);
                EXPECT_LE(c.maxMomentumError, kRoundoff) << name << " ζ = " << zeta << " v = " << v;
                EXPECT_LE(c.maxNewtonThird, kRoundoff) << name << " ζ = " << zeta << " v = " << v;
            }
        }
    }
}

namespace {
template <class Law>
void expectObliqueFrictionalCollisionConservesMomentaAndDissipates(const Law& law)
{
    const Pair pair = kPairs[0].pair;
    const double contact = pair.radiusI + pair.radiusJ;
    const double v = 0.1;
    // Impact parameter 0.36 (R_i + R_j), off the x axis in both y and z, and spins about several
    // axes: the slip velocity and the torques are three-dimensional, and the slip (≈ 2v at the
    // contact point) is large enough for gross sliding, where Coulomb friction must dissipate.
    const Vec3 impact(0.0, 0.3 * contact, 0.2 * contact);
    const Vec3 spinI = Vec3(1.0, -2.0, 0.0) * (v / pair.radiusI);
    const Vec3 spinJ = Vec3(0.5, 0.0, 1.0) * (v / pair.radiusJ);
    const Collision c = collide(law, pair, v, impact, spinI, spinJ);

    EXPECT_LE(c.maxMomentumError, kRoundoff);
    EXPECT_LE(c.maxNewtonThird, kRoundoff); // tangential force included
    EXPECT_LE(c.maxAngularMomentumError, kRoundoff)
        << "orbital Σ m ρ×c + spin Σ Iω about the centre of mass must be conserved";
    EXPECT_LE(c.kineticAfter, c.kineticBefore)
        << "friction must not create energy: before " << c.kineticBefore << " J, after " << c.kineticAfter << " J";
    // The contact must actually have been frictional: a tangential impulse changed the spin and
    // sliding dissipated a visible part of the energy (ζ = 0, so the normal part is elastic).
    EXPECT_GT(c.spinChangeI.norm(), 0.05 * v / pair.radiusI) << "no tangential impulse";
    EXPECT_LT(c.kineticAfter, 0.99 * c.kineticBefore) << "no frictional dissipation";
}
} // namespace

TEST(CollisionHertzMindlin, ObliqueFrictionalCollisionConservesMomentaAndDissipates)
{
    const Hertz elastic{{kGlass.effectiveModulus(), 0.0}};
    expectObliqueFrictionalCollisionConservesMomentaAndDissipates(
        HertzMindlinRescaled{elastic, MindlinRescaled{{kGlass.effectiveShearModulus(), 0.3}}});
    expectObliqueFrictionalCollisionConservesMomentaAndDissipates(
        HertzMindlin{elastic, Mindlin{{kGlass.effectiveShearModulus(), 0.3}}});
}

// The sticking regime (small impact parameter, no spin, ζ = 0). The default rescaled spring
// (mindlin_rescaled.hpp) is passive, so the pair must leave with at most its impact energy. The
// total-displacement spring F_t = −k_t(δ) ξ of mindlin.hpp is not: ΔE_kin = ∫ ½|ξ|² dk_t ≠ 0 over
// a stick cycle, and this collision gains +2.5e-4 of its kinetic energy (converged to 2.458e-4 as
// Δt goes from t_H/107 to t_H/1700: the model, not the integrator). Both are asserted, so that the
// first check is known to detect a spring that creates energy.
TEST(CollisionHertzMindlin, StickingObliqueCollisionCreatesNoEnergyWithTheRescaledSpring)
{
    const Pair pair = kPairs[0].pair;
    const Vec3 impact(0.0, 0.2 * (pair.radiusI + pair.radiusJ), 0.0);
    const HertzMindlinRescaled rescaled{Hertz{{kGlass.effectiveModulus(), 0.0}},
                                        MindlinRescaled{{kGlass.effectiveShearModulus(), 0.3}}};
    const Collision c = collide(rescaled, pair, 0.1, impact);
    EXPECT_LE(c.kineticAfter, c.kineticBefore) << "relative gain " << c.kineticAfter / c.kineticBefore - 1.0;
    EXPECT_GT(c.spinChangeI.norm(), 0.0) << "no tangential impulse";

    const HertzMindlin total{Hertz{{kGlass.effectiveModulus(), 0.0}}, Mindlin{{kGlass.effectiveShearModulus(), 0.3}}};
    const Collision t = collide(total, pair, 0.1, impact);
    // Half the converged gain: the Δt dependence between t_H/107 and t_H/1700 is far smaller.
    EXPECT_GT(t.kineticAfter / t.kineticBefore - 1.0, 1.2e-4) << "the total-displacement spring should gain energy here";
}
