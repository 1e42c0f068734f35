// SPDX-License-Identifier: MIT
/// Packing preparation: random insertion, isotropic compression, relaxation and expansion.
#pragma once

#include "core/box.hpp"
#include "core/contact/material.hpp"
#include "core/integrate/time_step.hpp"
#include "core/observe/thermo.hpp"
#include "core/particle_system.hpp"
#include "core/simulation.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace core::prepare {

/// The bidisperse assembly of the paper (physics.md §1.1): N spheres, a fraction of them large.
struct PackingSpec {
    Index count = 1000;          ///< N ≥ 2
    double largeRadius = 50e-6;  ///< R_L [m]: "grains of 100 microns" read as the large diameter
    double sizeRatio = 0.818;    ///< R_S/R_L in (0, 1]
    double largeFraction = 0.5;  ///< fraction of large spheres in [0, 1]
    double insertionPhi = 0.25;  ///< φ of the random, non-overlapping start
    std::uint64_t seed = 1;      ///< seed of the insertion stream
};

/// Checks the spec; throws InputError naming the offending key.
void validate(const PackingSpec& spec);

/// A box and spheres placed uniformly at random without overlap (random sequential addition).
struct Insertion {
    ParticleSystem particles;
    Box box;
};

/// Places spec.count spheres in a cubic box at spec.insertionPhi, numbered in rows along the flow
/// (flowRowOrder).
/// @throws InputError when a sphere cannot be placed after many attempts (φ too high to insert)
Insertion insertRandomly(const PackingSpec& spec, double density);

/// The particles ordered in rows along the flow: by z, then by y, in slabs `slab` thick, then by
/// x (returns the old index of each new position). Neighbours then sit near each other in memory,
/// and shear, which moves particles along x, keeps each row's members, so the order lasts as the
/// strain grows. In random order the pair loop waits on memory once the particles leave the
/// cache: bench/scaling measures 2.4-3.2x the cost per particle-step at N = 10⁵, 1.1x in rows.
std::vector<Index> flowRowOrder(const Eigen::Matrix3Xd& position, double slab);

/// The reference time of the preparation, τ = d_L √(10⁴ ρ/((4/3)E*)): the LAMMPS anchor's time
/// unit (k_n = 10⁴ in units ρ d_L²/τ²), about 53 contact times at the anchor's time step. For
/// glass beads of 100 µm it is 2.3 µs.
double preparationTimeUnit(const PackingSpec& spec, const contact::Material& material);

/// Preparation protocol, in units of preparationTimeUnit() (defaults follow the LAMMPS anchor's
/// in.prep: 100 τ of compression and 20 τ of relaxation with a global drag of rate ≈ 1/τ).
struct Protocol {
    double compressionTime = 100.0;  ///< duration of the compression from insertion to φ
    double dampingTime = 1.0;        ///< m_L/b of the global drag −b c used throughout
    double relaxationWindow = 5.0;   ///< length of one stationarity window
    double minRelaxationTime = 20.0; ///< relax at least this long
    double maxRelaxationTime = 400.0;///< and at most this long
    double expansionStep = 0.002;    ///< Δφ per expansion step
    double stationaryTolerance = 1e-3; ///< |ΔP|/P between windows for a stationary state
};

/// Properties of a prepared state (physics.md §3).
struct PackingState {
    double phi = 0.0;                ///< volume fraction
    double pressure = 0.0;           ///< contact pressure [Pa]
    double coordination = 0.0;       ///< Z, rattlers excluded
    Index rattlers = 0;
    double elasticEnergy = 0.0;      ///< [J]
    double kineticEnergy = 0.0;      ///< translational + rotational [J]
    double maxRelativeOverlap = 0.0; ///< max δ/(R_i + R_j)
    bool converged = true;           ///< relaxation reached a stationary state
    double time = 0.0;               ///< simulated time spent [s]
};

/// Callback for progress reports: (stage name, fraction done in [0, 1]).
using Progress = std::function<void(const char*, double)>;

/// Where a preparation stands between two of its steps: everything its loops carry. A preparation
/// continued from a checkpoint of the simulation and this cursor runs bit-identically.
struct PreparationCursor {
    enum Phase { kCompress = 0, kRelax = 1, kExpand = 2 };
    int phase = kCompress;
    double startLength = 0.0;  ///< compression: box length along x at its start (0: not started) [m]
    double finalLength = 0.0;  ///< compression: box length along x at its end [m]
    double elapsed = 0.0;      ///< compression: simulated time so far [s]
    Index sinceAdapt = 0;      ///< compression: steps taken (Δt is adapted every 200)
    bool relaxing = false;     ///< a relaxation is under way
    double relaxStart = 0.0;   ///< its start time [s]
    PackingState previous;     ///< the state at the end of its last window
    Index windowSteps = 0;     ///< steps of the current window (0: none begun)
    Index windowDone = 0;      ///< of which taken
    double expansionPhi = 0.0; ///< expansion: φ of the current step
};

/// Called at points of a preparation where its state is all in the simulation and the cursor
/// (no Δt adaptation pending on the last step's summary); it may write a checkpoint.
using PreparationCheckpoint = std::function<void(const PreparationCursor&)>;

/// Fewest contacts of a non-rattler: d + 1 = 4 without friction, 2 with (see observe::coordination).
template <class Law>
constexpr int minContactsOf() { return Law::hasHistory ? 2 : 4; }

/// Measures the state of a simulation with one observing step.
template <class Law>
PackingState measure(Simulation<Law>& sim)
{
    const auto& summary = sim.step(true);
    PackingState state;
    state.phi = observe::volumeFraction(sim.particles(), sim.box());
    state.pressure = observe::pressureTensor(sim.particles(), sim.box(), summary.virial).contactPressure();
    const auto z = observe::coordination(sim.contactPairs(), sim.particles().size(), minContactsOf<Law>());
    state.coordination = z.meanContacts;
    state.rattlers = z.rattlers;
    state.elasticEnergy = summary.elasticEnergy;
    state.kineticEnergy = observe::kineticEnergy(sim.particles()) + observe::rotationalEnergy(sim.particles());
    state.maxRelativeOverlap = summary.maxRelativeOverlap;
    state.time = sim.time();
    return state;
}

/// Re-chooses Δt from the largest overlap δ/(R_i + R_j) (with 50% head-room for its growth).
template <class Law>
void adaptTimeStep(Simulation<Law>& sim, const contact::Material& material, double maxRelativeOverlap)
{
    const auto& ps = sim.particles();
    const double overlap = 1.5 * maxRelativeOverlap * 2.0 * ps.radius.maxCoeff();
    sim.setTimeStep(integrate::chooseTimeStep(material, ps, overlap));
}

/// Re-chooses Δt from the largest overlap of the last step.
template <class Law>
void adaptTimeStep(Simulation<Law>& sim, const contact::Material& material)
{
    adaptTimeStep(sim, material, sim.summary().maxRelativeOverlap);
}

/// Relaxes at constant volume with the drag until kinetic energy, pressure and coordination are
/// stationary: P changes by less than the tolerance between two windows and the kinetic energy
/// is below 1e-6 of the elastic energy; or, below jamming, the pressure has vanished
/// (P < 1e-9 E*). Stops after protocol.maxRelaxationTime regardless (state.converged = false).
template <class Law>
PackingState relax(Simulation<Law>& sim, const contact::Material& material, double timeUnit,
                   const Protocol& protocol, const Progress& progress = {}, PreparationCursor* cursor = nullptr,
                   const PreparationCheckpoint& checkpoint = {})
{
    PreparationCursor local;
    PreparationCursor& c = cursor ? *cursor : local;
    if (!c.relaxing) {
        c.relaxStart = sim.time();
        c.previous = measure(sim);
        c.relaxing = true;
        c.windowSteps = 0;
    }
    for (;;) {
        if (c.windowSteps == 0) {
            // The overlap of the last window's observing step (its summary is not checkpointed).
            adaptTimeStep(sim, material, c.previous.maxRelativeOverlap);
            c.windowSteps = static_cast<Index>(std::ceil(protocol.relaxationWindow * timeUnit / sim.timeStep()));
            c.windowDone = 0;
        }
        // The window in chunks of 200 steps, a checkpoint offered between them.
        while (c.windowDone < c.windowSteps) {
            const Index chunk = std::min<Index>(200, c.windowSteps - c.windowDone);
            sim.run(chunk);
            c.windowDone += chunk;
            if (checkpoint && c.windowDone < c.windowSteps) checkpoint(c);
        }
        c.windowSteps = 0;
        PackingState now = measure(sim);
        const double elapsed = (sim.time() - c.relaxStart) / timeUnit;
        if (progress) progress("relax", std::min(elapsed / protocol.maxRelaxationTime, 1.0));
        const bool unjammed = now.pressure < 1e-9 * material.effectiveModulus();
        const bool calm = now.kineticEnergy < 1e-6 * std::max(now.elasticEnergy, 1e-300);
        const bool steady = std::abs(now.pressure - c.previous.pressure) <= protocol.stationaryTolerance * now.pressure &&
                            std::abs(now.coordination - c.previous.coordination) < 0.01;
        if (elapsed >= protocol.minRelaxationTime && ((calm && steady) || unjammed)) {
            c.relaxing = false;
            return now;
        }
        if (elapsed >= protocol.maxRelaxationTime) {
            now.converged = false;
            c.relaxing = false;
            return now;
        }
        c.previous = now;
        if (checkpoint) checkpoint(c);
    }
}

/// Compresses isotropically and affinely (box and positions scaled together, velocities kept:
/// LAMMPS fix deform ... remap x) from the current φ to targetPhi over protocol.compressionTime,
/// with the global drag on, then relaxes.
template <class Law>
PackingState compress(Simulation<Law>& sim, const contact::Material& material, double timeUnit,
                      double targetPhi, const Protocol& protocol, const Progress& progress = {},
                      PreparationCursor* cursor = nullptr, const PreparationCheckpoint& checkpoint = {})
{
    PreparationCursor local;
    PreparationCursor& c = cursor ? *cursor : local;
    if (c.phase == PreparationCursor::kCompress) {
        if (c.startLength == 0.0) {
            const double solid = sim.particles().solidVolume();
            c.startLength = sim.box().length().x();
            c.finalLength = std::cbrt(solid / targetPhi * c.startLength * c.startLength /
                                      (sim.box().length().y() * sim.box().length().z()));
        }
        const double duration = protocol.compressionTime * timeUnit;
        while (c.elapsed < duration) {
            if (c.sinceAdapt++ % 200 == 0) adaptTimeStep(sim, material);
            const double dt = std::min(sim.timeStep(), duration - c.elapsed);
            const double now = c.startLength + (c.finalLength - c.startLength) * c.elapsed / duration;
            c.elapsed += dt;
            const double next = c.startLength + (c.finalLength - c.startLength) * c.elapsed / duration;
            const double factor = next / now;
            sim.box().scale(factor);
            sim.particles().position *= factor;
            sim.step(false);
            if (progress && c.sinceAdapt % 2000 == 0) progress("compress", c.elapsed / duration);
            // Just after an adaptation (the next one, which reads the last step's summary, is 199
            // steps away): a checkpoint offered every 200 steps.
            if (checkpoint && c.sinceAdapt % 200 == 1) checkpoint(c);
        }
        c.phase = PreparationCursor::kRelax;
    }
    return relax(sim, material, timeUnit, protocol, progress, &c, checkpoint);
}

/// Expands a packing to targetPhi < φ in steps of protocol.expansionStep, relaxing after each
/// (the protocol of Makse et al. 2000 for states below jamming).
template <class Law>
PackingState expand(Simulation<Law>& sim, const contact::Material& material, double timeUnit,
                    double targetPhi, const Protocol& protocol, const Progress& progress = {},
                    PreparationCursor* cursor = nullptr, const PreparationCheckpoint& checkpoint = {})
{
    PreparationCursor local;
    PreparationCursor& c = cursor ? *cursor : local;
    const double solid = sim.particles().solidVolume();
    PackingState state;
    if (c.phase != PreparationCursor::kExpand) {
        c.phase = PreparationCursor::kExpand;
        c.relaxing = false;
        c.expansionPhi = observe::volumeFraction(sim.particles(), sim.box());
        state = measure(sim);
    }
    // Continued inside the relaxation of an expansion step: finish it first.
    if (c.relaxing) state = relax(sim, material, timeUnit, protocol, progress, &c, checkpoint);
    while (c.expansionPhi > targetPhi * (1.0 + 1e-12)) {
        const double nextPhi = std::max(targetPhi, c.expansionPhi - protocol.expansionStep);
        const double factor = std::cbrt(solid / nextPhi / sim.box().volume());
        sim.box().scale(factor);
        sim.particles().position *= factor;
        c.expansionPhi = nextPhi;
        state = relax(sim, material, timeUnit, protocol, progress, &c, checkpoint);
    }
    return state;
}

} // namespace core::prepare
