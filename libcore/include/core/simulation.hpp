// SPDX-License-Identifier: MIT
/// Simulation<Law>: particles, box, contact law, neighbour list and contact store stepped together.
#pragma once

#include "core/box.hpp"
#include "core/contact/contact_forces.hpp"
#include "core/integrate/langevin.hpp"
#include "core/integrate/time_step.hpp"
#include "core/integrate/velocity_verlet.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/particle_system.hpp"
#include "core/probe_force.hpp"

#include <cmath>
#include <string>
#include <optional>
#include <sstream>
#include <vector>

namespace core {

/// The complete dynamical state of a Simulation, for checkpoints: restoring it and stepping on
/// gives bit-identical results to never having stopped (forces, contact springs, the neighbour
/// list's pair order and reference, and the noise generator are all part of it).
struct SimulationState {
    ParticleSystem particles;
    Box box{Vec3::Ones()};
    double timeStep = 0.0;
    double shearRate = 0.0;
    double drag = 0.0;
    double time = 0.0;
    Index step = 0;
    double skin = 0.0;
    neighbor::NeighborList::State neighbors;
    std::vector<double> history;   ///< contact-store slots as raw doubles (empty without history)
    std::optional<integrate::Langevin> bath;
    std::uint64_t bathSeed = 0;
    std::vector<unsigned char> noise; ///< generator state of the Langevin stream
};

/// One MD system with a compiled contact law. Integrates the SLLOD equations with velocity
/// Verlet, or BAOAB when a Langevin bath is set; the optional drag −b c (emulsion / bubble model,
/// physics.md §4.2 (ii)) acts on the peculiar velocity. Every force evaluation is checked by the
/// StabilityMonitor, so a run stops with a diagnosis instead of producing NaN.
template <class Law>
class Simulation {
public:
    /// @param skin neighbour-list skin [m]; @param timeStep Δt [s] (see integrate::chooseTimeStep)
    Simulation(ParticleSystem particles, Box box, Law law, double skin, double timeStep)
        : particles_(std::move(particles)), box_(box), law_(law), neighbors_(skin)
    {
        if constexpr (Law::needsRotation) {
            if (!particles_.hasRotation()) particles_.enableRotation();
        }
        setTimeStep(timeStep);
        integrate::wrapAll(particles_, box_);
        computeForces(false);
    }

    /// Continues from a saved state without evaluating forces (that would advance the springs).
    static Simulation fromState(const SimulationState& state, Law law)
    {
        Simulation sim(state.particles, state.box, law, state.skin);
        sim.dt_ = state.timeStep;
        sim.shearRate_ = state.shearRate;
        sim.drag_ = state.drag;
        sim.time_ = state.time;
        sim.step_ = state.step;
        sim.neighbors_.restore(state.neighbors, sim.particles_);
        if constexpr (Law::hasHistory) {
            using History = typename Law::History;
            constexpr std::size_t perSlot = History::kValues;
            if (state.history.size() != perSlot * state.neighbors.pairs.size())
                throw InputError("checkpoint: contact history has " + std::to_string(state.history.size()) +
                                 " values for " + std::to_string(state.neighbors.pairs.size()) + " pairs");
            std::vector<History> slots(state.neighbors.pairs.size());
            for (std::size_t k = 0; k < slots.size(); ++k) slots[k].load(state.history.data() + perSlot * k);
            sim.store_.restore(std::move(slots));
        }
        if (state.bath) {
            sim.setThermostat(state.bath, state.bathSeed);
            sim.noise_->setState(state.noise);
        }
        return sim;
    }

    /// The state to checkpoint (see SimulationState).
    SimulationState state() const
    {
        SimulationState out;
        out.particles = particles_;
        out.box = box_;
        out.timeStep = dt_;
        out.shearRate = shearRate_;
        out.drag = drag_;
        out.time = time_;
        out.step = step_;
        out.skin = neighbors_.skin();
        out.neighbors = neighbors_.state();
        if constexpr (Law::hasHistory) {
            const auto& slots = store_.slots();
            constexpr std::size_t perSlot = Law::History::kValues;
            out.history.resize(slots.size() * perSlot);
            for (std::size_t k = 0; k < slots.size(); ++k) slots[k].save(out.history.data() + perSlot * k);
        }
        out.bath = bath_;
        out.bathSeed = bathSeed_;
        if (noise_) out.noise = noise_->state();
        return out;
    }

    ParticleSystem& particles() { return particles_; }
    const ParticleSystem& particles() const { return particles_; }
    Box& box() { return box_; }
    const Box& box() const { return box_; }
    const Law& law() const { return law_; }
    /// Replaces the law's constants (a preparation at another μ); the contact history is kept.
    void setLaw(const Law& law) { law_ = law; }
    const neighbor::NeighborList& neighbors() const { return neighbors_; }
    contact::ContactStoreFor<Law>& contactStore() { return store_; }
    integrate::StabilityMonitor& monitor() { return monitor_; }

    double timeStep() const { return dt_; }
    double shearRate() const { return shearRate_; }
    double time() const { return time_; }
    Index stepCount() const { return step_; }
    /// Summary of the latest force evaluation (energy, virial, contacts only if it observed).
    const contact::ContactSummary& summary() const { return summary_; }
    /// Pairs in contact at the latest observing force evaluation.
    const std::vector<neighbor::Pair>& contactPairs() const { return contactPairs_; }

    void setTimeStep(double dt)
    {
        if (!(dt > 0.0) || !std::isfinite(dt)) {
            std::ostringstream msg;
            msg << "time step is " << dt << " s; it must be finite and > 0";
            throw InputError(msg.str());
        }
        dt_ = dt;
        checkDrag();
    }
    /// Shear rate γ̇ [1/s] of the Lees–Edwards flow (0: no shear).
    void setShearRate(double rate)
    {
        if (!std::isfinite(rate)) throw InputError("shear rate is not finite");
        shearRate_ = rate;
    }
    /// Drag coefficient b [kg/s] of the force −b c on every particle (0: none).
    void setDrag(double coefficient)
    {
        if (!(coefficient >= 0.0) || !std::isfinite(coefficient)) {
            std::ostringstream msg;
            msg << "drag coefficient is " << coefficient << " kg/s; it must be finite and >= 0";
            throw InputError(msg.str());
        }
        drag_ = coefficient;
        checkDrag();
    }
    double drag() const { return drag_; }
    /// Sets (or removes) the constant probe force f ε_i ẑ of the mobility measurement. A run
    /// without it carries no charges and pays nothing.
    void setProbeForce(std::optional<ProbeForce> probe) { probe_ = std::move(probe); }
    const std::optional<ProbeForce>& probeForce() const { return probe_; }
    /// Threads of the pair loop (OpenMP); results are reproducible for a fixed count.
    void setThreads(int threads) { threads_ = std::max(1, threads); }
    int threads() const { return threads_; }
    /// Sets (or, with nullopt, removes) the Langevin bath; its noise comes from its own stream.
    void setThermostat(std::optional<integrate::Langevin> bath, std::uint64_t seed)
    {
        bath_ = bath;
        bathSeed_ = seed;
        if (bath_) noise_.emplace(seed, random::StreamId::Langevin);
    }

    /// Advances one step. With `observe`, the force evaluation at the new positions also records
    /// the elastic energy, the virial and the contact pairs.
    const contact::ContactSummary& step(bool observe = false)
    {
        const auto forces = [&] { computeForces(observe); };
        if (bath_)
            integrate::baoabStep(particles_, box_, dt_, shearRate_, *bath_, *noise_, forces);
        else
            integrate::velocityVerletStep(particles_, box_, dt_, shearRate_, forces);
        ++step_;
        time_ += dt_;
        return summary_;
    }
    void run(Index steps)
    {
        for (Index s = 0; s < steps; ++s) step(false);
    }
    /// Re-evaluates the forces at the current state with observables (tangential springs are
    /// advanced by v_t dt as at every evaluation; call it only between steps that need it).
    const contact::ContactSummary& observeNow()
    {
        computeForces(true);
        return summary_;
    }

private:
    /// For fromState(): everything set by the caller, no force evaluation.
    Simulation(ParticleSystem particles, Box box, Law law, double skin)
        : particles_(std::move(particles)), box_(box), law_(law), neighbors_(skin)
    {
    }

    void computeForces(bool observe)
    {
        if (neighbors_.needsRebuild(particles_, box_)) {
            if constexpr (Law::hasHistory) {
                const std::vector<neighbor::Pair> previous = neighbors_.pairs();
                neighbors_.build(particles_, box_);
                store_.remap(previous, neighbors_.pairs());
            } else {
                neighbors_.build(particles_, box_);
            }
        }
        particles_.force.setZero();
        if constexpr (Law::needsRotation) particles_.torque.setZero();
        if (observe) {
            contactPairs_.clear();
            summary_ = contact::accumulateContactForces<true>(law_, particles_, box_, neighbors_, store_,
                                                              shearRate_, dt_, &contactPairs_, threads_, &buffers_);
        } else {
            summary_ = contact::accumulateContactForces<false>(law_, particles_, box_, neighbors_,
                                                               store_, shearRate_, dt_, nullptr, threads_, &buffers_);
        }
        if (drag_ > 0.0) particles_.force.noalias() -= drag_ * particles_.velocity;
        if (probe_) probe_->apply(particles_);
        monitor_.check(summary_, particles_, dt_, step_);
    }

    void checkDrag() const
    {
        // The drag is applied explicitly with half-step velocities: it needs Δt ≪ m/b.
        constexpr double kMaxDragDt = 0.05;
        if (drag_ > 0.0 && particles_.size() > 0 &&
            drag_ * dt_ / particles_.mass.minCoeff() > kMaxDragDt) {
            std::ostringstream msg;
            msg << "drag coefficient " << drag_ << " kg/s with time step " << dt_
                << " s gives b*dt/m_min = " << drag_ * dt_ / particles_.mass.minCoeff()
                << "; it must stay below " << kMaxDragDt;
            throw InputError(msg.str());
        }
    }

    ParticleSystem particles_;
    Box box_;
    Law law_;
    neighbor::NeighborList neighbors_;
    [[no_unique_address]] contact::ContactStoreFor<Law> store_;
    integrate::StabilityMonitor monitor_;
    contact::ContactSummary summary_;
    std::vector<neighbor::Pair> contactPairs_;
    std::optional<integrate::Langevin> bath_;
    std::optional<random::RandomStream> noise_;
    std::uint64_t bathSeed_ = 0;
    int threads_ = 1;
    contact::ThreadBuffers buffers_;
    std::optional<ProbeForce> probe_;
    double dt_ = 0.0;
    double shearRate_ = 0.0;
    double drag_ = 0.0;
    double time_ = 0.0;
    Index step_ = 0;
};

} // namespace core
