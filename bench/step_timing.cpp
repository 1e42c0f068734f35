// SPDX-License-Identifier: MIT
/// step_timing: ns per particle-step of sheared MD from a LAMMPS data file (anchor parameters).
///   step_timing <file.data> <friction 0|1|total> <steps> [drag b in m_unit/τ] [threads]
/// friction 1 is shear_md's default rescaled Mindlin spring, `total` the total-displacement one
/// (LAMMPS `mindlin`).
/// Prints one line: ns per particle-step, steps/s, neighbour builds, and the contact pressure,
/// shear stress and elastic energy at the end (in the anchor's reduced units) for the physics check.
#include "core/contact/contact_law.hpp"
#include "core/io/lammps_data.hpp"
#include "core/integrate/time_step.hpp"
#include "core/observe/thermo.hpp"
#include "core/simulation.hpp"
#include "core/version.hpp"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

template <class Law>
int run(const std::string& file, const Law& law, const core::contact::Material& m, long steps, double drag)
{
    using namespace core;
    // The anchor's reduced units mapped onto glass: k_n = 1e4 ↔ (4/3)E*, d_L = 100 µm.
    const auto units = io::hertzReducedUnits(1e-4, m.density, m.effectiveModulus());
    const double rate = 1e-3 / units.time;
    auto data = io::readLammpsData(file, units, rate);
    Simulation<Law> sim(data.particles, data.box, law, 0.1 * units.length, 1e-3 * units.time);
    sim.setShearRate(rate);
    sim.setDrag(drag * units.mass / units.time);
#ifdef _OPENMP
    sim.setThreads(omp_get_max_threads());
#endif
    const auto start = std::chrono::steady_clock::now();
    sim.run(steps - 1);
    const auto& summary = sim.step(true);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto p = observe::pressureTensor(sim.particles(), sim.box(), summary.virial);
    const double stressUnit = units.mass / (units.length * units.time * units.time);
    const double energyUnit = units.mass * units.length * units.length / (units.time * units.time);
    std::cout << 1e9 * seconds / (static_cast<double>(steps) * static_cast<double>(sim.particles().size()))
              << " ns/particle-step  " << static_cast<double>(steps) / seconds << " steps/s  builds "
              << sim.neighbors().builds() << "  P_vir " << p.contactPressure() / stressUnit << "  sxy "
              << p.contactShearStress() / stressUnit << "  E_el/N "
              << summary.elasticEnergy / energyUnit / static_cast<double>(sim.particles().size()) << "\n";
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 4) {
        std::cerr << "usage: step_timing <file.data> <friction 0|1|total> <steps> [drag] [threads]\n";
        return 2;
    }
    const std::string file = argv[1];
    const std::string friction = argv[2];
    if (friction != "0" && friction != "1" && friction != "total") {
        std::cerr << "step_timing: friction = '" << friction << "'; allowed: 0, 1 (rescaled Mindlin) or total (total-displacement Mindlin)\n";
        return 2;
    }
    const long steps = std::atol(argv[3]);
    const double drag = argc > 4 ? std::atof(argv[4]) : 0.0;
    const int threads = argc > 5 ? std::atoi(argv[5]) : 1;
    if (threads < 1 || (threads > 1 && !core::builtWithOpenMP())) {
        std::cerr << "step_timing: threads = " << threads << "; allowed: 1" << (core::builtWithOpenMP() ? " to the cores you have" : " (this build has no OpenMP)") << "\n";
        return 2;
    }
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    // The anchor's material: k_n = 1e4 ↔ E* for ν = 0.2, γ_n = 500 ↔ ζ ≈ 0.21 at the mean overlap.
    core::contact::Material m;
    m.dampingRatio = 0.21;
    try {
        const core::contact::Hertz normal{{m.effectiveModulus(), m.dampingRatio}};
        if (friction == "0") return run(file, core::contact::FrictionlessHertz{normal, {}}, m, steps, drag);
        if (friction == "total") return run(file, core::contact::HertzMindlin{normal, {m.effectiveShearModulus(), 0.3}}, m, steps, drag);
        return run(file, core::contact::HertzMindlinRescaled{normal, {m.effectiveShearModulus(), 0.3}}, m, steps, drag);
    } catch (const std::exception& e) {
        std::cerr << "step_timing: " << e.what() << "\n";
        return 2;
    }
}
