// SPDX-License-Identifier: MIT
/// lammps_state: what grantherm's reader finds in a LAMMPS data file, in the file's reduced units
/// (the step-0 half of tests/clients/lammps_round_trip.sh).
///   lammps_state <file.data> <d_L [m]> <density [kg/m³]> <E* [Pa]> <shear rate [1/τ]>
/// The file's units are shear_md's (hertzReducedUnits: length d_L, mass ρ d_L³, k_n = 10⁴). Prints
/// one line: `P_vir p sxy s ke_pec k erot e`. P_vir and sxy = −P_xy are the contact stress of the
/// positions alone (velocities zero, no tangential history, no damping: the pure configuration,
/// which is what LAMMPS's step 0 gives with γ_n = 0 and no history). ke_pec is ½Σm(v − γ̇ y x̂)²
/// and erot ½ΣIω² of the file's Velocities section, as LAMMPS's temp/deform and erotate/sphere
/// measure them.
#include "core/contact/contact_law.hpp"
#include "core/io/lammps_data.hpp"
#include "core/observe/thermo.hpp"
#include "core/simulation.hpp"

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 6) {
        std::cerr << "usage: lammps_state <file.data> <d_L [m]> <density [kg/m3]> <E* [Pa]> <shear rate [1/tau]>\n";
        return 2;
    }
    try {
        using namespace core;
        const auto units = io::hertzReducedUnits(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]));
        const double rate = std::atof(argv[5]) / units.time;
        io::LammpsData data = io::readLammpsData(argv[1], units, rate);
        ParticleSystem moving = data.particles;
        moving.enableRotation();
        moving.angularVelocity = data.angularVelocity;
        const double energyUnit = units.mass * units.length * units.length / (units.time * units.time);
        const double stressUnit = units.mass / (units.length * units.time * units.time);

        ParticleSystem still = data.particles;
        still.velocity.setZero();
        const contact::FrictionlessHertz law{contact::Hertz{{std::atof(argv[4]), 0.0}}, {}};
        // (The time step does not enter a force evaluation at rest.)
        Simulation<contact::FrictionlessHertz> sim(still, data.box, law, 0.1 * units.length, 1e-3 * units.time);
        const auto p = observe::pressureTensor(sim.particles(), sim.box(), sim.observeNow().virial);
        std::cout << std::setprecision(17) << "P_vir " << p.contactPressure() / stressUnit << " sxy "
                  << p.contactShearStress() / stressUnit << " ke_pec " << observe::kineticEnergy(moving) / energyUnit
                  << " erot " << observe::rotationalEnergy(moving) / energyUnit << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "lammps_state: " << e.what() << "\n";
        return 2;
    }
}
