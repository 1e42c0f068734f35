// SPDX-License-Identifier: MIT
/// The relaxation after the shear (shear.relax-after): the flow stops and the packing relaxes with
/// the preparation's drag, by the preparation's criteria. The paper's test of "no yield stress": a
/// packing without one loses its shear stress, and, below jamming, its pressure.
#pragma once

#include "results.hpp"

#include "core/io/h5_file.hpp"
#include "core/observe/thermo.hpp"
#include "core/prepare/cursor_counters.hpp"
#include "core/prepare/packing.hpp"
#include "core/simulation.hpp"

#include <map>
#include <optional>
#include <string>

namespace shear_md {

/// Checkpoint stage of the relaxation after the shear (0: the preparation, 1: the shear).
inline constexpr double kRelaxationStage = 2.0;

/// True when the counters are those of a checkpoint taken during the relaxation after the shear.
inline bool inRelaxation(const std::map<std::string, double>& counters)
{
    const auto stage = counters.find("stage");
    return stage != counters.end() && stage->second == kRelaxationStage;
}

/// The state the relaxation ends in, measured by one observing step after it.
struct RelaxedState {
    double pressure = 0.0;      ///< contact pressure tr(P_contact)/3 [Pa]
    double shearStress = 0.0;   ///< contact shear stress sigma_xy = −P_xy [Pa] (the sign of /results/sigma_xy)
    double coordination = 0.0;  ///< Z, rattlers excluded
    double kineticEnergy = 0.0; ///< translational + rotational kinetic energy [J]
    double elasticEnergy = 0.0; ///< Hertz elastic energy [J]
    bool converged = false;     ///< stationary (or unjammed) before prepare.max-relaxation-time
    bool unjammed = false;      ///< P < 1e-9 E*
    double time = 0.0;          ///< simulated time the relaxation took [s]
};

/// Stops the flow: γ̇ = 0, so the peculiar velocities become the velocities and the Lees–Edwards
/// offset stays where the shear left it; removes the probe force and the Langevin bath (the
/// packing relaxes to rest); switches on the preparation's global drag m_L/(dampingTime·τ).
/// @param dampingTime prepare.damping-time [τ]; @param tau the preparation's time unit [s]
template <class Law>
void stopShear(core::Simulation<Law>& sim, double dampingTime, double tau)
{
    sim.setShearRate(0.0);
    sim.setProbeForce(std::nullopt);
    sim.setThermostat(std::nullopt, 0);
    sim.setDrag(sim.particles().mass.maxCoeff() / (dampingTime * tau));
}

/// Relaxes from `cursor` (fresh, or read from a stage-2 checkpoint) with core::prepare::relax,
/// then measures the state with one observing step (its pressure tensor gives P and sigma_xy).
template <class Law>
RelaxedState relaxAfterShear(core::Simulation<Law>& sim, const core::contact::Material& material, double tau,
                             const core::prepare::Protocol& protocol, core::prepare::PreparationCursor& cursor,
                             const core::prepare::Progress& progress, const core::prepare::PreparationCheckpoint& checkpoint)
{
    using namespace core;
    const prepare::PackingState relaxed = prepare::relax(sim, material, tau, protocol, progress, &cursor, checkpoint);
    const prepare::PackingState now = prepare::measure(sim);
    const auto p = observe::pressureTensor(sim.particles(), sim.box(), sim.summary().virial);
    RelaxedState r;
    r.pressure = p.contactPressure();
    r.shearStress = p.contactShearStress();
    r.coordination = now.coordination;
    r.kineticEnergy = now.kineticEnergy;
    r.elasticEnergy = now.elasticEnergy;
    r.converged = relaxed.converged;
    r.unjammed = r.pressure < 1e-9 * material.effectiveModulus();
    r.time = relaxed.time - cursor.relaxStart;
    return r;
}

/// Writes /results/relaxed/* (single states: error 0).
inline void writeRelaxed(core::io::H5File& file, const RelaxedState& r)
{
    writeResult(file, "relaxed/pressure", r.pressure, 0.0, "Pa", "contact pressure after the relaxation that follows the shear");
    writeResult(file, "relaxed/shear_stress", r.shearStress, 0.0, "Pa",
                "contact shear stress sigma_xy = -P_xy after the relaxation (the sign of /results/sigma_xy)");
    writeResult(file, "relaxed/coordination", r.coordination, 0.0, "1", "Z after the relaxation, rattlers excluded");
    writeResult(file, "relaxed/kinetic_energy", r.kineticEnergy, 0.0, "J", "translational + rotational kinetic energy after the relaxation");
    writeResult(file, "relaxed/elastic_energy", r.elasticEnergy, 0.0, "J", "Hertz elastic energy after the relaxation");
    writeResult(file, "relaxed/converged", r.converged ? 1.0 : 0.0, 0.0, "1",
                "1 if the relaxation became stationary (or unjammed) before prepare.max-relaxation-time");
    writeResult(file, "relaxed/unjammed", r.unjammed ? 1.0 : 0.0, 0.0, "1", "1 if the relaxed pressure is below 1e-9 E*");
    writeResult(file, "relaxed/time", r.time, 0.0, "s", "simulated time the relaxation took");
}

} // namespace shear_md
