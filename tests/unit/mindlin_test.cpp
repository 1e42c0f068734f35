// SPDX-License-Identifier: MIT
/// Mindlin tangential spring: stiffness, Coulomb sliding, elastic unloading, tangent-plane rotation,
/// and the lever arms R − δ/2 that make spins at the vorticity cancel the flow's rotation.
#include "core/contact/contact_forces.hpp"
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

namespace {

/// |ξ| of a pair of equal glass beads on the stretching axis n = (1, 1, 0)/√2 of the shear flow
/// u = γ̇ y x̂, at rest in the peculiar frame and spinning at ω ẑ, after `evaluations` passes of the
/// pair loop (each adds v_t Δt to ξ; the positions do not move) [m].
double springAfterEvaluations(double spin, double overlap, int evaluations, double shearRate, double dt)
{
    using namespace core;
    const Material glass;
    const contact::HertzMindlin law{{glass.effectiveModulus(), 0.0}, {glass.effectiveShearModulus(), 0.3}};
    const Box box(Vec3::Constant(20.0 * kRadius));
    ParticleSystem p(2);
    p.setSpheres(Eigen::VectorXd::Constant(2, kRadius), Eigen::VectorXi::Zero(2), glass.density);
    p.enableRotation();
    const Vec3 n = Vec3(1.0, 1.0, 0.0).normalized();
    p.position.col(1) = Vec3::Constant(10.0 * kRadius);
    p.position.col(0) = p.position.col(1) + (2.0 * kRadius - overlap) * n; // dr = r_0 − r_1 along +n
    p.angularVelocity.col(0) = p.angularVelocity.col(1) = Vec3(0.0, 0.0, spin);
    neighbor::NeighborList list(10e-6);
    list.build(p, box);
    contact::ContactStoreFor<contact::HertzMindlin> store;
    store.restore(std::vector<contact::Mindlin::History>(list.pairs().size()));
    for (int k = 0; k < evaluations; ++k) {
        p.force.setZero();
        p.torque.setZero();
        contact::accumulateContactForces<false>(law, p, box, list, store, shearRate, dt);
    }
    return store[0].displacement.norm();
}

} // namespace

TEST(MindlinLeverArms, SpinsAtTheVorticityLeaveTheSpringUnstretchedOnTheStretchingAxis)
{
    // The affine velocity difference γ̇ dr_y x̂ is a strain E·dr plus a rotation Ω × dr, Ω = −γ̇/2 ẑ.
    // On the stretching axis E·n ∥ n, so only the rotation is tangential. Spins ω = Ω turn the
    // contact points by n × (a_i + a_j) Ω, which cancels Ω × dr exactly when the lever arms sum to
    // the centre distance, a_i + a_j = 2R − δ = r: the spring must not grow. Without the spins it
    // grows by (γ̇/2) r Δt per evaluation; with arms R instead of R − δ/2 the residual would be
    // (γ̇/2) δ Δt, a fraction δ/r = 1% of that.
    constexpr double kShearRate = 100.0;  // [1/s]
    constexpr double kDt = 1e-8;          // [s]
    constexpr int kEvaluations = 100;
    const double overlap = 0.01 * 2.0 * kRadius;
    const double r = 2.0 * kRadius - overlap;
    const double unspun = springAfterEvaluations(0.0, overlap, kEvaluations, kShearRate, kDt);
    EXPECT_NEAR(unspun, 0.5 * kShearRate * r * kDt * kEvaluations, 1e-9 * unspun);
    const double spun = springAfterEvaluations(-0.5 * kShearRate, overlap, kEvaluations, kShearRate, kDt);
    // Rounding only (≈ 1e-16 of the unspun growth per evaluation), far below the 1e-2 a wrong
    // lever arm would leave.
    EXPECT_LT(spun, 1e-9 * unspun);
    // Spinning the other way doubles the growth: the sign of ω enters as the theory says.
    const double counter = springAfterEvaluations(0.5 * kShearRate, overlap, kEvaluations, kShearRate, kDt);
    EXPECT_NEAR(counter, 2.0 * unspun, 1e-9 * unspun);
}
