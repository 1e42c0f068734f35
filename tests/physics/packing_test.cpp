// SPDX-License-Identifier: MIT
/// Packing preparation: insertion without overlap, jammed and unjammed states from the protocol.
#include "core/observe/thermo.hpp"
#include "core/prepare/packing.hpp"

#include "scenes.hpp"

#include <gtest/gtest.h>

using core::Index;
using core::Simulation;
using core::contact::FrictionlessHertz;
namespace prepare = core::prepare;

namespace {

prepare::PackingSpec smallSpec(Index n)
{
    prepare::PackingSpec spec;
    spec.count = n;
    spec.seed = 42;
    return spec;
}

template <class Law>
Simulation<Law> startSimulation(const prepare::PackingSpec& spec, const core::contact::Material& m, const Law& law)
{
    prepare::Insertion start = prepare::insertRandomly(spec, m.density);
    Simulation<Law> sim(std::move(start.particles), start.box, law, 1e-5,
                        core::integrate::chooseTimeStep(m, start.particles, 0.0));
    const double tau = prepare::preparationTimeUnit(spec, m);
    sim.setDrag(sim.particles().mass.maxCoeff() / tau);
    return sim;
}

} // namespace

TEST(RandomInsertion, PlacesEverySphereWithoutOverlapAtTheRequestedPhi)
{
    const auto spec = smallSpec(400);
    const auto start = prepare::insertRandomly(spec, 2500.0);
    EXPECT_NEAR(core::observe::volumeFraction(start.particles, start.box), spec.insertionPhi, 1e-12);
    EXPECT_EQ((start.particles.species.array() == core::kLarge).count(), 200);
    for (Index i = 0; i < start.particles.size(); ++i)
        for (Index j = i + 1; j < start.particles.size(); ++j) {
            const double contact = start.particles.radius[i] + start.particles.radius[j];
            ASSERT_GE(start.box.separation(start.particles.position.col(i), start.particles.position.col(j)).dr.norm(), contact);
        }
}

TEST(RandomInsertion, RejectsImpossibleRequestsWithTheKeyInTheMessage)
{
    auto spec = smallSpec(100);
    spec.insertionPhi = 0.5;
    try {
        prepare::insertRandomly(spec, 2500.0);
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("packing.insertion-phi"), std::string::npos) << e.what();
    }
    spec = smallSpec(1);
    EXPECT_THROW(prepare::insertRandomly(spec, 2500.0), core::InputError);
}

TEST(PackingProtocol, FrictionlessCompressionAboveJammingGivesARigidPacking)
{
    const auto glass = test::glass(0.2);
    const auto spec = smallSpec(200);
    auto sim = startSimulation(spec, glass, test::frictionless(glass));
    const double tau = prepare::preparationTimeUnit(spec, glass);
    const auto state = prepare::compress(sim, glass, tau, 0.70, prepare::Protocol{});
    EXPECT_NEAR(state.phi, 0.70, 1e-9);
    EXPECT_TRUE(state.converged);
    // Well above φ_J ≈ 0.64: P/E* ~ 1e-3 and Z above the isostatic 2d = 6 (rattlers removed).
    EXPECT_GT(state.pressure / glass.effectiveModulus(), 1e-4);
    EXPECT_GT(state.coordination, 6.0);
    EXPECT_LT(state.kineticEnergy, 1e-5 * state.elasticEnergy);
}

TEST(PackingProtocol, ExpansionBelowJammingLosesPressureAndContacts)
{
    const auto glass = test::glass(0.2);
    const auto spec = smallSpec(200);
    auto sim = startSimulation(spec, glass, test::frictionless(glass));
    const double tau = prepare::preparationTimeUnit(spec, glass);
    prepare::Protocol protocol;
    protocol.expansionStep = 0.01;
    const auto jammed = prepare::compress(sim, glass, tau, 0.66, protocol);
    ASSERT_GT(jammed.pressure, 0.0);
    const auto fluid = prepare::expand(sim, glass, tau, 0.60, protocol);
    EXPECT_NEAR(fluid.phi, 0.60, 1e-9);
    EXPECT_LT(fluid.pressure, 1e-9 * glass.effectiveModulus());
    EXPECT_EQ(fluid.coordination, 0.0);
}

TEST(PackingProtocol, FrictionalPackingJamsBelowTheFrictionlessPoint)
{
    // With μ = 0.3 the packing jams near φ ≈ 0.59 (the anchors), so φ = 0.62 — unjammed without
    // friction — is rigid with friction, with Z between the frictional isostatic d + 1 = 4 and 6.
    auto glass = test::glass(0.2);
    const auto spec = smallSpec(200);
    auto sim = startSimulation(spec, glass, test::frictional(glass));
    const double tau = prepare::preparationTimeUnit(spec, glass);
    const auto state = prepare::compress(sim, glass, tau, 0.62, prepare::Protocol{});
    EXPECT_GT(state.pressure / glass.effectiveModulus(), 1e-5);
    EXPECT_GT(state.coordination, 4.0);
    EXPECT_LT(state.coordination, 6.5);
}
