// SPDX-License-Identifier: MIT
/// Google Benchmark kernels: the pair loop of each law, the neighbour build, a whole step.
///   build-bench/bench/kernels --benchmark_repetitions=5 (GRANTHERM_DATA_DIR holds the packings)
#include "core/contact/contact_forces.hpp"
#include "core/io/lammps_data.hpp"
#include "core/simulation.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

core::io::LammpsData packing(bool frictional)
{
    const core::contact::Material glass;
    const auto units = core::io::hertzReducedUnits(1e-4, glass.density, glass.effectiveModulus());
    const std::string file = std::string(GRANTHERM_DATA_DIR) + "/packings/sheared_f" + (frictional ? "1" : "0") +
                             "_phi0.6623.data";
    return core::io::readLammpsData(file, units, 1e-3 / units.time);
}

template <class Law>
Law lawFor(const core::contact::Material& m)
{
    const core::contact::Hertz normal{{m.effectiveModulus(), 0.21}};
    if constexpr (Law::hasHistory)
        return Law{normal, {m.effectiveShearModulus(), 0.3}};
    else
        return Law{normal, {}};
}

template <class Law>
void pairLoop(benchmark::State& state)
{
    const core::contact::Material glass;
    auto data = packing(Law::hasHistory);
    const Law law = lawFor<Law>(glass);
    if constexpr (Law::needsRotation) data.particles.enableRotation();
    core::neighbor::NeighborList list(1e-5);
    list.build(data.particles, data.box);
    core::contact::ContactStoreFor<Law> store;
    store.remap({}, list.pairs());
    for (auto _ : state) {
        data.particles.force.setZero();
        if constexpr (Law::needsRotation) data.particles.torque.setZero();
        auto summary = core::contact::accumulateContactForces<false>(law, data.particles, data.box, list, store, 0.0, 1e-9);
        benchmark::DoNotOptimize(summary);
    }
    state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(data.particles.size()),
                                                           benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
}

void neighborBuild(benchmark::State& state)
{
    const auto data = packing(false);
    core::neighbor::NeighborList list(1e-5);
    for (auto _ : state) {
        list.build(data.particles, data.box);
        benchmark::DoNotOptimize(list.pairs().data());
    }
}

template <class Law>
void wholeStep(benchmark::State& state)
{
    const core::contact::Material glass;
    const auto units = core::io::hertzReducedUnits(1e-4, glass.density, glass.effectiveModulus());
    auto data = packing(Law::hasHistory);
    core::Simulation<Law> sim(data.particles, data.box, lawFor<Law>(glass), 0.1 * units.length, 1e-3 * units.time);
    sim.setShearRate(1e-3 / units.time);
    sim.setThreads(static_cast<int>(state.range(0)));
    for (auto _ : state) sim.step();
    state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(sim.particles().size()),
                                                           benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
}

} // namespace

BENCHMARK(pairLoop<core::contact::FrictionlessHertz>);
BENCHMARK(pairLoop<core::contact::HertzMindlinRescaled>);
BENCHMARK(pairLoop<core::contact::HertzMindlin>);
BENCHMARK(neighborBuild);
BENCHMARK(wholeStep<core::contact::FrictionlessHertz>)->Arg(1)->Arg(2);
BENCHMARK(wholeStep<core::contact::HertzMindlinRescaled>)->Arg(1)->Arg(2);
BENCHMARK_MAIN();
