// SPDX-License-Identifier: MIT
/// Known answers from an independent code: the anchors' step-0 contact statistics of their LAMMPS
/// data files (../shared/anchors/lammps/results/obs_*_contacts.csv, computed by the anchors'
/// pure-Python tools/contacts.py and equal to LAMMPS's own virial to 10 digits).
#include "core/contact/contact_forces.hpp"
#include "core/observe/thermo.hpp"

#include "scenes.hpp"

#include <gtest/gtest.h>

namespace {

struct AnchorState {
    const char* file;
    double coordination;   ///< Z = 2 contacts/N (rattlers included)
    double pressure;       ///< elastic contact pressure, reduced units
    double shearStress;    ///< elastic −P_xy, reduced units
    double energyPerParticle;
    double maxOverlap;     ///< max δ/d_L
};

// Step-0 rows of obs_<sys>_contacts.csv: Z, P_el, sxy_el, Eel_per_N, dmax.
constexpr AnchorState kAnchors[] = {
    {"sheared_f0_phi0.6623.data", 6.968, 4.608375044, 0.5012390083, 0.03179351588, 0.02010427822},
    {"sheared_f1_phi0.6623.data", 6.326, 38.98525157, 11.7728087, 1.315127545, 0.09335344752},
    {"sheared_drag_N200_phi0.66.data", 6.86, 3.939499742, 0.05740587037, 0.02466980559, 0.01436098626},
};
// The CSV holds 10 significant digits; our arithmetic agrees to round-off beyond that.
constexpr double kPrintedDigits = 2e-9;

} // namespace

TEST(AnchorState, ElasticStressEnergyAndContactsMatchTheIndependentCode)
{
    const auto glass = test::glass(0.0); // elastic part only: the CSV's P_el, sxy_el exclude damping
    const auto units = core::io::hertzReducedUnits(1e-4, glass.density, glass.effectiveModulus());
    const double stressUnit = units.mass / (units.length * units.time * units.time);
    const double energyUnit = stressUnit * units.length * units.length * units.length;
    for (const AnchorState& anchor : kAnchors) {
        auto data = test::readPacking(anchor.file, glass);
        core::neighbor::NeighborList list(1e-5);
        list.build(data.particles, data.box);
        core::contact::ContactStoreFor<core::contact::FrictionlessHertz> store;
        std::vector<core::neighbor::Pair> contacts;
        data.particles.force.setZero();
        const auto summary = core::contact::accumulateContactForces<true>(test::frictionless(glass), data.particles,
                                                                           data.box, list, store, 0.0, 1e-9, &contacts);
        const auto p = core::observe::pressureTensor(data.particles, data.box, summary.virial);
        const double n = static_cast<double>(data.particles.size());
        EXPECT_NEAR(2.0 * static_cast<double>(contacts.size()) / n, anchor.coordination, 1e-12) << anchor.file;
        EXPECT_NEAR(p.contactPressure() / stressUnit / anchor.pressure, 1.0, kPrintedDigits) << anchor.file;
        EXPECT_NEAR(p.contactShearStress() / stressUnit / anchor.shearStress, 1.0, kPrintedDigits) << anchor.file;
        EXPECT_NEAR(summary.elasticEnergy / energyUnit / n / anchor.energyPerParticle, 1.0, kPrintedDigits) << anchor.file;
        // The deepest overlap δ/d_L (absolute, unlike the monitor's δ/(R_i + R_j)).
        double deepest = 0.0;
        for (const auto& pair : contacts) {
            const double r = data.box.separation(data.particles.position.col(pair.i), data.particles.position.col(pair.j)).dr.norm();
            deepest = std::max(deepest, data.particles.radius[pair.i] + data.particles.radius[pair.j] - r);
        }
        EXPECT_NEAR(deepest / units.length / anchor.maxOverlap, 1.0, 1e-8) << anchor.file; // δ = (R_i+R_j) − r cancels ~1 digit
    }
}

TEST(Coordination, RattlersAreRemovedUntilNoneIsLeft)
{
    // Particles 0–3 form a tetrahedron, each also touching the hub 4 (4 contacts each). The hub
    // touches 5, which with 6 and 7 forms a loose triangle: degrees 3, 2, 2. Removing them leaves
    // the hub with exactly 4, so it stays; with the frictional criterion (2) nobody is removed.
    std::vector<core::neighbor::Pair> pairs{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3},
                                            {0, 4}, {1, 4}, {2, 4}, {3, 4}, {4, 5}, {5, 6}, {5, 7}, {6, 7}};
    const auto z = core::observe::coordination(pairs, 8, 4);
    // Particles 5, 6, 7 have 3, 2, 2 contacts: all rattlers; 4 then keeps 4 contacts.
    EXPECT_EQ(z.rattlers, 3);
    EXPECT_EQ(z.contacts, 10);
    EXPECT_DOUBLE_EQ(z.meanContacts, 2.0 * 10 / 5);
    const auto frictional = core::observe::coordination(pairs, 8, 2);
    EXPECT_EQ(frictional.rattlers, 0);
}
