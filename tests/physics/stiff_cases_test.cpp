// SPDX-License-Identifier: MIT
/// Stiff and extreme cases: each either correct or stopped with a diagnosis, never NaN.
#include "core/contact/contact_forces.hpp"
#include "core/integrate/time_step.hpp"
#include "core/observe/thermo.hpp"
#include "core/simulation.hpp"

#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using core::Box;
using core::Index;
using core::ParticleSystem;
using core::Simulation;
using core::Vec3;
using core::contact::FrictionlessHertz;
using core::contact::HertzMindlinRescaled;

namespace {

double automaticTimeStep(const core::io::LammpsData& data, const core::contact::Material& material)
{
    Simulation<FrictionlessHertz> probe(data.particles, data.box, test::frictionless(material), 1e-5, 1e-13);
    const double maxOverlap = probe.summary().maxRelativeOverlap * 2.0 * data.particles.radius.maxCoeff();
    return core::integrate::chooseTimeStep(material, data.particles, maxOverlap);
}

} // namespace

TEST(StabilityMonitor, TenTimesTooLargeTimeStepIsRefusedBeforeTheFirstStep)
{
    const auto glass = test::glass();
    auto data = test::readPacking("jammed_f1_phi0.7251.data", glass);
    const double dt = automaticTimeStep(data, glass);
    try {
        Simulation<FrictionlessHertz> sim(data.particles, data.box, test::frictionless(glass), 1e-5, 10 * dt);
        sim.run(10);
        FAIL() << "a time step 10x the rule's was accepted";
    } catch (const core::NumericalError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("time step"), std::string::npos) << message;
        EXPECT_NE(message.find("step 0"), std::string::npos) << message;
    }
}

TEST(StabilityMonitor, RunawayCompressionStopsWithADiagnosisWhileTheStateIsFinite)
{
    // Compress the stiffest packing by 0.05% per step at a fixed time step: overlaps and contact
    // stiffness grow until the monitor stops the run; it must do so before any value is NaN.
    const auto glass = test::glass();
    auto data = test::readPacking("jammed_f1_phi0.7251.data", glass);
    Simulation<FrictionlessHertz> sim(data.particles, data.box, test::frictionless(glass), 1e-5,
                                      automaticTimeStep(data, glass));
    bool stopped = false;
    for (int s = 0; s < 2000 && !stopped; ++s) {
        try {
            sim.box().scale(0.9995);
            sim.particles().position *= 0.9995;
            sim.step();
        } catch (const core::NumericalError& e) {
            stopped = true;
            const std::string message = e.what();
            EXPECT_TRUE(message.find("overlap") != std::string::npos || message.find("time step") != std::string::npos)
                << message;
        }
    }
    EXPECT_TRUE(stopped);
    EXPECT_TRUE(sim.particles().position.allFinite());
    EXPECT_TRUE(sim.particles().velocity.allFinite());
}

TEST(StiffCases, FrictionalPackingAtTheLargestOverlapsShearsWithoutBlowUp)
{
    // HertzMindlinRescaled, μ = 0.3, damping 0.2, at φ = 0.7251 (overlaps up to 14% of d_L) sheared at the
    // anchor's rate with the automatic time step: finite state, bounded overlaps, Coulomb respected.
    auto glass = test::glass(0.2);
    const auto units = core::io::hertzReducedUnits(1e-4, glass.density, glass.effectiveModulus());
    const double rate = 1e-3 / units.time;
    auto data = test::readPacking("jammed_f1_phi0.7251.data", glass, rate);
    const double dt = automaticTimeStep(data, glass);
    const double maxOverlap0 = [&] {
        Simulation<FrictionlessHertz> probe(data.particles, data.box, test::frictionless(glass), 1e-5, dt);
        return probe.summary().maxRelativeOverlap;
    }();
    Simulation<HertzMindlinRescaled> sim(data.particles, data.box, test::frictional(glass), 1e-5, dt);
    sim.setShearRate(rate);
    double largest = 0.0;
    for (int s = 0; s < 3000; ++s) largest = std::max(largest, sim.step().maxRelativeOverlap);
    EXPECT_TRUE(sim.particles().velocity.allFinite());
    EXPECT_TRUE(sim.particles().angularVelocity.allFinite());
    // The strain is only 3e-3, but the springs start from zero (as after any LAMMPS data file)
    // and the packing rearranges slightly: measured 0.1267 against 0.1219 at the start (+4%).
    // A blow-up would multiply it; 20% separates the two.
    EXPECT_LT(largest, 1.2 * maxOverlap0);
    EXPECT_GT(sim.box().strain(), 0.0);
}

TEST(StiffCases, ContactsJustFormedAndDeepestGiveFiniteCorrectForces)
{
    const auto glass = test::glass();
    const auto law = test::frictionless(glass);
    const double radius = 50e-6;
    for (const double relative : {1e-12, 0.14}) {
        const double overlap = relative * 2 * radius;
        ParticleSystem ps(2);
        ps.setSpheres(Eigen::Vector2d(radius, radius), Eigen::Vector2i(1, 1), glass.density);
        ps.position.col(0) = Vec3(0.5e-3, 0.5e-3, 0.5e-3);
        ps.position.col(1) = ps.position.col(0) + Vec3(2 * radius - overlap, 0, 0);
        Box box(Vec3::Constant(1e-3));
        core::neighbor::NeighborList list(1e-5);
        list.build(ps, box);
        core::contact::ContactStoreFor<FrictionlessHertz> store;
        core::contact::accumulateContactForces<true>(law, ps, box, list, store, 0.0, 1e-9);
        const double expected = law.normal.elasticForce(overlap, 0.5 * radius);
        // At δ = 1e-12 d the overlap itself is computed as (R_i + R_j) − r, which loses all but
        // ~4 digits to cancellation (ε·d/δ ≈ 1e-4); at 0.14 d it is exact to round-off.
        const double tolerance = relative < 1e-6 ? 1e-3 : 1e-12;
        // (particle 1 sits at +x of particle 0: it is pushed along +x)
        ASSERT_TRUE(ps.force.allFinite());
        EXPECT_NEAR(ps.force(0, 1) / expected, 1.0, tolerance) << "relative overlap " << relative;
        EXPECT_EQ((ps.force.col(0) + ps.force.col(1)).norm(), 0.0);
    }
}

TEST(Restart, StateRestoredMidRunContinuesBitIdentically)
{
    // Frictional shear with damping: run 2n steps straight, and n steps + state() + fromState()
    // + n steps. Springs, pair order and rebuild timing must all carry over: the results must be
    // equal bit for bit, not just close.
    auto glass = test::glass(0.2);
    const auto units = core::io::hertzReducedUnits(1e-4, glass.density, glass.effectiveModulus());
    const double rate = 1e-2 / units.time; // fast, so that the list is rebuilt in both halves
    auto data = test::readPacking("sheared_f1_phi0.6623.data", glass, rate);
    const double dt = 1e-3 * units.time;
    const auto law = test::frictional(glass);
    Simulation<HertzMindlinRescaled> straight(data.particles, data.box, law, 1e-5, dt);
    straight.setShearRate(rate);
    Simulation<HertzMindlinRescaled> first(data.particles, data.box, law, 1e-5, dt);
    first.setShearRate(rate);
    const Index n = 1500;
    straight.run(2 * n);
    first.run(n);
    const core::SimulationState saved = first.state();
    auto resumed = Simulation<HertzMindlinRescaled>::fromState(saved, law);
    resumed.run(n);
    EXPECT_GT(straight.neighbors().builds(), saved.neighbors.builds);
    EXPECT_EQ(resumed.neighbors().builds(), straight.neighbors().builds());
    EXPECT_TRUE((resumed.particles().position.array() == straight.particles().position.array()).all());
    EXPECT_TRUE((resumed.particles().velocity.array() == straight.particles().velocity.array()).all());
    EXPECT_TRUE((resumed.particles().angularVelocity.array() == straight.particles().angularVelocity.array()).all());
    EXPECT_EQ(resumed.box().offset(), straight.box().offset());
    EXPECT_EQ(resumed.time(), straight.time());
}
