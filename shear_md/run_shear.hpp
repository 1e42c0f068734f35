// SPDX-License-Identifier: MIT
/// runShear<Law>: prepare a packing, shear it, and summarise what was measured.
#pragma once

#include "shear_md_config.hpp"

#include "core/integrate/time_step.hpp"
#include "core/observe/block_average.hpp"
#include "core/observe/thermo.hpp"
#include "core/prepare/packing.hpp"
#include "core/simulation.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <unistd.h>

namespace shear_md {

/// Prints a one-line progress report with an ETA on stderr when it is a terminal.
class ProgressLine {
public:
    ProgressLine() : terminal_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}
    void operator()(const char* stage, double fraction) const
    {
        if (!terminal_) return;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double eta = fraction > 1e-6 ? elapsed * (1.0 - fraction) / fraction : 0.0;
        std::cerr << "\r" << std::setw(9) << stage << " " << std::fixed << std::setprecision(1)
                  << 100.0 * fraction << "%  elapsed " << elapsed << " s  ETA " << eta << " s   " << std::flush;
    }
    void done() const
    {
        if (terminal_) std::cerr << "\r" << std::string(70, ' ') << "\r" << std::flush;
    }

private:
    bool terminal_;
    std::chrono::steady_clock::time_point start_;
};

inline void printState(const char* label, const core::prepare::PackingState& s, double modulus)
{
    std::cout << label << ": phi = " << std::setprecision(5) << s.phi << "  P = " << std::setprecision(4)
              << s.pressure << " Pa (P/E* = " << s.pressure / modulus << ")  Z = " << std::setprecision(4)
              << s.coordination << " (" << s.rattlers << " rattlers)  E_el = " << s.elasticEnergy
              << " J  max overlap = " << s.maxRelativeOverlap << " (R_i+R_j)"
              << (s.converged ? "" : "  [relaxation not converged]") << "\n";
}

/// The whole run for one compiled contact law.
template <class Law>
int runShear(const ShearMdConfig& config, const Law& law)
{
    using namespace core;
    const ProgressLine progress;
    const auto wallStart = std::chrono::steady_clock::now();
    const double tau = prepare::preparationTimeUnit(config.packing, config.material);

    prepare::Insertion start = prepare::insertRandomly(config.packing, config.material.density);
    const double dt0 = integrate::chooseTimeStep(config.material, start.particles, 0.0);
    Simulation<Law> sim(std::move(start.particles), start.box, law, config.skin, dt0);
    const double largeMass = sim.particles().mass.maxCoeff();
    sim.setDrag(largeMass / (config.protocol.dampingTime * tau));

    const double compressTo = std::max(config.phi, config.expandFrom);
    prepare::PackingState state =
        prepare::compress(sim, config.material, tau, compressTo, config.protocol, std::cref(progress));
    if (config.phi < compressTo) {
        printState("jammed at", state, config.material.effectiveModulus());
        state = prepare::expand(sim, config.material, tau, config.phi, config.protocol, std::cref(progress));
    }
    progress.done();
    printState("prepared", state, config.material.effectiveModulus());

    // Shear: peculiar velocities at rest mean the affine profile u = γ̇ y x̂ from the start.
    const double diameter = 2.0 * config.packing.largeRadius;
    double rate = config.shearRate;
    if (rate == 0.0) {
        if (!(state.pressure > 0.0))
            throw InputError("the prepared packing has no pressure, so shear.inertial-number cannot set the rate; give shear.rate");
        rate = config.inertialNumber / (diameter * std::sqrt(config.material.density / state.pressure));
    }
    sim.particles().velocity.setZero();
    if (sim.particles().hasRotation()) sim.particles().angularVelocity.setZero();
    sim.setDrag(config.drag);
    sim.setShearRate(rate);
    const double overlapRef = 1.5 * state.maxRelativeOverlap * 2.0 * sim.particles().radius.maxCoeff();
    sim.setTimeStep(integrate::chooseTimeStep(config.material, sim.particles(), overlapRef));
    const auto steps = static_cast<Index>(std::ceil(config.strain / (rate * sim.timeStep())));
    const Index every = std::max<Index>(1, steps / config.samples);

    const Index blockSamples = std::max<Index>(1, config.samples / 10);
    observe::BlockAverage pressure(blockSamples), shearStress(blockSamples), energy(blockSamples),
        coordinationNumber(blockSamples), kineticT(blockSamples);
    const auto shearStart = std::chrono::steady_clock::now();
    for (Index s = 1; s <= steps; ++s) {
        const bool observe = s % every == 0;
        const auto& summary = sim.step(observe);
        if (!observe) continue;
        const auto p = observe::pressureTensor(sim.particles(), sim.box(), summary.virial);
        pressure.add(p.contactPressure());
        shearStress.add(p.contactShearStress());
        energy.add(summary.elasticEnergy);
        coordinationNumber.add(observe::coordination(sim.contactPairs(), sim.particles().size(),
                                                     prepare::minContactsOf<Law>()).meanContacts);
        kineticT.add(observe::kineticTemperature(sim.particles()));
        progress("shear", static_cast<double>(s) / static_cast<double>(steps));
    }
    progress.done();
    const double shearWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - shearStart).count();
    const double totalWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

    const auto show = [](const char* name, const observe::BlockAverage& b, const char* unit) {
        const auto e = b.estimate();
        std::cout << "  " << std::left << std::setw(9) << name << std::right << std::setprecision(5) << e.mean
                  << " +- " << std::setprecision(2) << e.standardError << " " << unit << "  (" << e.blocks
                  << " blocks)\n";
    };
    const double meanP = pressure.estimate().mean;
    const double contactTime = M_PI * sim.timeStep() * integrate::TimeStepRule::kCollectiveFactor /
                               integrate::TimeStepRule::kTargetOmegaDt;
    std::cout << "sheared: rate = " << std::setprecision(4) << rate << " 1/s to strain " << sim.box().strain()
              << " in " << steps << " steps of dt = " << sim.timeStep() << " s\n"
              << "  phi      " << std::setprecision(5) << observe::volumeFraction(sim.particles(), sim.box()) << "\n";
    show("P", pressure, "Pa");
    show("sigma_xy", shearStress, "Pa");
    show("Z", coordinationNumber, "");
    show("E_el", energy, "J");
    show("T_K", kineticT, "J");
    std::cout << "  sigma_xy/P = " << std::setprecision(4) << shearStress.estimate().mean / meanP
              << ", P/E* = " << meanP / config.material.effectiveModulus()
              << ", inertial number I = " << rate * diameter * std::sqrt(config.material.density / meanP)
              << ", rate x contact time = " << rate * contactTime << "\n"
              << "timing: shear " << std::setprecision(3) << shearWall << " s ("
              << 1e9 * shearWall / (static_cast<double>(steps) * static_cast<double>(sim.particles().size()))
              << " ns per particle-step), total " << totalWall << " s\n";
    return 0;
}

} // namespace shear_md
