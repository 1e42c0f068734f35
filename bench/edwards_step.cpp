// SPDX-License-Identifier: MIT
/// edwards_step: the cost of one Edwards sampler step against a plain frictionless Hertz MD step of
/// the same packing (target: ≤ 2.5×), one thread each.
///   edwards_step <file.data> <steps> [repetitions = 3]
/// Prints a Markdown table: ns per particle-step and the ratio to plain MD from the same state.
/// The sampler step is EdwardsSampler::step() with its Δt re-checks when due (as a replica or a
/// path takes it):
/// elastic E and F over the neighbour list, ∇E_J = −2c_J·H·F over the contacts (Makse–Kurchan
/// only), BAOAB with its Gaussian noise. The plain step is Simulation<FrictionlessHertz> velocity
/// Verlet, undamped, unsheared, at the sampler's Δt.
#include "core/contact/contact_law.hpp"
#include "core/edwards/edwards_sampler.hpp"
#include "core/io/lammps_data.hpp"
#include "core/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double nsPerParticleStep(Clock::time_point start, long steps, core::Index particles)
{
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return 1e9 * seconds / (static_cast<double>(steps) * static_cast<double>(particles));
}

struct Cost {
    double nsPerParticleStep = 0.0;
    double timeStep = 0.0;         ///< [s]
    core::Index builds = 0;        ///< neighbour-list builds during the timed steps
    core::ParticleSystem end;      ///< the state reached (the plain step is timed from it)
};

/// `steps` sampler steps at (T*, T_aux) with c_J, timed after 2000 to settle.
Cost samplerCost(const core::io::LammpsData& data, const core::contact::Hertz& hertz, double jammedCoefficient,
                 double tStar, double tAux, long steps)
{
    core::edwards::SamplerParams params;
    params.jammedCoefficient = jammedCoefficient;
    core::edwards::EdwardsSampler sampler(data.particles, data.box, hertz, params, tStar, tAux);
    sampler.setNoiseSeed(1);
    sampler.recheckTimeStep();
    const auto advance = [&](long n) {
        for (long k = 0; k < n; ++k) {
            if (sampler.recheckDue()) sampler.recheckTimeStep();
            sampler.step();
        }
    };
    advance(2000);
    const core::Index builds = sampler.neighbors().builds();
    const auto start = Clock::now();
    advance(steps);
    return {nsPerParticleStep(start, steps, data.particles.size()), sampler.timeStep(), sampler.neighbors().builds() - builds,
            sampler.particles()};
}

/// `steps` plain velocity-Verlet steps from `start` (undamped, unsheared Hertz).
Cost plainCost(const core::io::LammpsData& data, const core::ParticleSystem& start, const core::contact::Hertz& hertz,
               double timeStep, long steps)
{
    core::Simulation<core::contact::FrictionlessHertz> sim(start, data.box, core::contact::FrictionlessHertz{hertz, {}}, 10e-6,
                                                           timeStep);
    sim.run(500);
    const core::Index builds = sim.neighbors().builds();
    const auto t0 = Clock::now();
    sim.run(steps);
    return {nsPerParticleStep(t0, steps, data.particles.size()), timeStep, sim.neighbors().builds() - builds, start};
}

void print(const char* name, const char* state, const Cost& c, const Cost& plain)
{
    std::cout << std::fixed << std::setprecision(1) << "| " << name << " | " << state << " | " << c.nsPerParticleStep << " | "
              << std::setprecision(2) << c.nsPerParticleStep / plain.nsPerParticleStep << "x | " << c.builds << " |\n";
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 3 || argc > 4) {
        std::cerr << "usage: edwards_step <file.data> <steps> [repetitions]\n";
        return 2;
    }
    const long steps = std::atol(argv[2]);
    const int reps = argc > 3 ? std::atoi(argv[3]) : 3;
    if (steps < 1 || reps < 1) {
        std::cerr << "edwards_step: steps = " << argv[2] << ", repetitions = " << reps << "; allowed: >= 1 each\n";
        return 2;
    }
    try {
        using namespace core;
        contact::Material m; // glass, undamped: the landscape has no damping
        m.dampingRatio = 0.0;
        const contact::Hertz hertz{{m.effectiveModulus(), 0.0}};
        const auto units = io::hertzReducedUnits(1e-4, m.density, m.effectiveModulus());
        const auto data = io::readLammpsData(argv[1], units, 0.0);
        const Index n = data.particles.size();
        // c_J = 1/⟨k_n⟩ as edwards_anneal's default; T* of the order of the study's, T_aux 100× lower.
        edwards::Landscape l;
        {
            edwards::EdwardsSampler probe(data.particles, data.box, hertz, {}, 1.0, 1.0);
            l = probe.landscape();
        }
        double k = 0.0;
        for (const auto& c : l.contacts) k += c.secondDerivative;
        const double cJ = static_cast<double>(l.contacts.size()) / k;
        const double tStar = 10.0 * l.energy / static_cast<double>(n);
        // Cold: T = T*/100 (the packing barely moves); hot: T = T* (neighbour rebuilds every few
        // steps). Each sampler is timed against plain MD from the state it reached, alternately,
        // `reps` times; the medians are printed (machine noise is ±30% run to run here).
        struct Case {
            double jammedCoefficient, tStar, tAux;
            std::vector<Cost> sampler, plain;
        };
        std::vector<Case> cases = {{cJ, tStar, 1e-2 * tStar, {}, {}}, {0.0, 1e-2 * tStar, 1e-2 * tStar, {}, {}}, {0.0, tStar, tStar, {}, {}}, {0.0, 3 * tStar, 3 * tStar, {}, {}}};
        for (int r = 0; r < reps; ++r)
            for (Case& c : cases) {
                c.sampler.push_back(samplerCost(data, hertz, c.jammedCoefficient, c.tStar, c.tAux, steps));
                c.plain.push_back(plainCost(data, c.sampler.back().end, hertz, c.sampler.back().timeStep, steps));
            }
        const auto median = [](std::vector<Cost> v) {
            std::sort(v.begin(), v.end(), [](const Cost& a, const Cost& b) { return a.nsPerParticleStep < b.nsPerParticleStep; });
            return v[v.size() / 2];
        };
        const Cost makseKurchan = median(cases[0].sampler), plainMakseKurchan = median(cases[0].plain);
        const Cost cold = median(cases[1].sampler), plainCold = median(cases[1].plain);
        const Cost hot = median(cases[2].sampler), plainHot = median(cases[2].plain);
        const Cost hotter = median(cases[3].sampler), plainHotter = median(cases[3].plain);
        std::cout << "| step | state | ns/(particle step) | vs plain MD, same state | neighbour builds |\n|---|---|---|---|---|\n";
        print("plain velocity Verlet", "Makse-Kurchan end", plainMakseKurchan, plainMakseKurchan);
        print("Edwards sampler, Makse-Kurchan (c_J = 1/<k_n>)", "T_aux = T*/100", makseKurchan, plainMakseKurchan);
        print("plain velocity Verlet", "cold", plainCold, plainCold);
        print("Edwards sampler, canonical (c_J = 0)", "T = T*/100", cold, plainCold);
        print("plain velocity Verlet", "hot", plainHot, plainHot);
        print("Edwards sampler, canonical (c_J = 0)", "T = T* = 10 E/N", hot, plainHot);
        print("plain velocity Verlet", "hotter", plainHotter, plainHotter);
        print("Edwards sampler, canonical (c_J = 0)", "T = 3 T* = 30 E/N", hotter, plainHotter);
    } catch (const std::exception& e) {
        std::cerr << "edwards_step: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
