// SPDX-License-Identifier: MIT
/// scaling: cost per particle-step against N for the paper's frictional state (φ = 0.6623,
/// rescaled Mindlin, sheared at 1e-3/τ), with the memory per particle and the share of the
/// neighbour-list rebuilds.
///   scaling <sheared_f1_phi0.6623.data> [steps]
/// The 1000-sphere anchor packing is tiled nx × 1 × nz (1×1, 10×1, 10×10: N = 10³, 10⁴, 10⁵); the
/// Lees–Edwards images stay consistent because tiles repeat along x and z only. Each N runs thrice:
/// in tile order (each tile's particles contiguous, so every neighbour is near in memory), with
/// the particles shuffled into a random order (as in a data file written in random order), and in
/// rows along the flow (core::prepare::flowRowOrder). Prints a Markdown table.
#include "core/contact/contact_law.hpp"
#include "core/io/lammps_data.hpp"
#include "core/prepare/packing.hpp"
#include "core/simulation.hpp"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using core::Index;
using Law = core::contact::HertzMindlinRescaled;

/// Bytes the heap holds now (glibc): arena in use plus mmapped blocks.
double heapBytes()
{
    const struct mallinfo2 m = mallinfo2();
    return static_cast<double>(m.uordblks + m.hblkhd);
}

enum class Order { kTiles, kRandom, kSorted };
const char* nameOf(Order o) { return o == Order::kTiles ? "tiles" : o == Order::kRandom ? "random" : "sorted (z, y rows)"; }

/// The packing repeated nx × 1 × nz times, its particles in tile order, at random, or in rows along
/// the flow (core::prepare::flowRowOrder).
core::io::LammpsData tiled(const core::io::LammpsData& one, int nx, int nz, Order how)
{
    const Index n = one.particles.size();
    const Index total = n * nx * nz;
    const core::Vec3 length = one.box.length();
    std::vector<Index> order(static_cast<std::size_t>(total));
    std::iota(order.begin(), order.end(), Index{0});
    if (how == Order::kRandom) std::shuffle(order.begin(), order.end(), std::mt19937_64(12345));
    if (how == Order::kSorted) {
        Eigen::Matrix3Xd position(3, total);
        for (Index k = 0; k < total; ++k)
            position.col(k) = one.particles.position.col(k % n) +
                              core::Vec3{static_cast<double>((k / n) % nx) * length.x(), 0.0,
                                         static_cast<double>((k / n) / nx) * length.z()};
        order = core::prepare::flowRowOrder(position, 2.0 * one.particles.radius.maxCoeff());
    }
    core::io::LammpsData out;
    out.box = core::Box({nx * length.x(), length.y(), nz * length.z()});
    out.box.setStrain(one.box.strain()); // offset mod nx L_x: consistent, tiles repeat along x
    out.particles = core::ParticleSystem(total);
    core::ParticleSystem& p = out.particles;
    const core::ParticleSystem& q = one.particles;
    Eigen::VectorXd radius(total);
    Eigen::VectorXi species(total);
    for (Index k = 0; k < total; ++k) {
        const Index source = order[static_cast<std::size_t>(k)];
        radius[k] = q.radius[source % n];
        species[k] = q.species[source % n];
    }
    const double density = q.mass[0] / ((4.0 / 3.0) * std::numbers::pi * std::pow(q.radius[0], 3));
    p.setSpheres(radius, species, density);
    for (Index k = 0; k < total; ++k) {
        const Index source = order[static_cast<std::size_t>(k)];
        const Index copy = source / n;
        const Index i = source % n;
        const core::Vec3 shift{static_cast<double>(copy % nx) * length.x(), 0.0,
                               static_cast<double>(copy / nx) * length.z()};
        p.position.col(k) = q.position.col(i) + shift;
        p.velocity.col(k) = q.velocity.col(i);
        p.mass[k] = q.mass[i];
        p.inverseMass[k] = q.inverseMass[i];
    }
    return out;
}

struct Row {
    Index n;
    const char* order;
    double nsPerParticleStep;
    Index builds;
    double buildShare;
    double bytesPerParticle;
    double twoThreadSpeedup = 0.0; ///< one-thread over two-thread time (rows order only; 0: not measured)
};

Row measure(const core::io::LammpsData& data, const char* order, long steps, double tau, double length, int threads = 1)
{
    const core::contact::Material m;
    const core::contact::Hertz normal{{m.effectiveModulus(), 0.21}};
    const Law law{normal, {m.effectiveShearModulus(), 0.3}};
    const double before = heapBytes();
    core::Simulation<Law> sim(data.particles, data.box, law, 0.1 * length, 1e-3 * tau);
    sim.setShearRate(1e-3 / tau);
    sim.setThreads(threads);
    sim.run(50); // warm-up: first build, caches, pages
    const double bytes = heapBytes() - before;
    const Index buildsBefore = sim.neighbors().builds();
    const auto start = std::chrono::steady_clock::now();
    sim.run(steps);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Index builds = sim.neighbors().builds() - buildsBefore;
    // One rebuild timed alone on the final state (the list build; the history remap comes on top).
    core::neighbor::NeighborList list(0.1 * length);
    const int repeats = 3;
    const auto b0 = std::chrono::steady_clock::now();
    for (int r = 0; r < repeats; ++r) list.build(sim.particles(), sim.box());
    const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - b0).count() / repeats;
    const auto n = sim.particles().size();
    return {n, order, 1e9 * seconds / (static_cast<double>(steps) * static_cast<double>(n)), builds,
            static_cast<double>(builds) * buildSeconds / seconds, bytes / static_cast<double>(n)};
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::cerr << "usage: scaling <sheared_f1_phi0.6623.data> [steps]\n";
        return 2;
    }
    const long steps = argc > 2 ? std::atol(argv[2]) : 2000;
    if (steps < 1) {
        std::cerr << "scaling: steps = " << argv[2] << "; allowed: >= 1\n";
        return 2;
    }
    try {
        const core::contact::Material glass;
        const auto units = core::io::hertzReducedUnits(1e-4, glass.density, glass.effectiveModulus());
        const auto one = core::io::readLammpsData(argv[1], units, 1e-3 / units.time);
        std::vector<Row> rows;
        for (const auto& [nx, nz] : {std::pair{1, 1}, std::pair{10, 1}, std::pair{10, 10}})
            for (const Order how : {Order::kTiles, Order::kRandom, Order::kSorted}) {
                const auto data = tiled(one, nx, nz, how);
                rows.push_back(measure(data, nameOf(how), steps, units.time, units.length));
                if (how == Order::kSorted)
                    rows.back().twoThreadSpeedup =
                        rows.back().nsPerParticleStep /
                        measure(data, nameOf(how), steps, units.time, units.length, 2).nsPerParticleStep;
            }
        const double reference = rows[1].nsPerParticleStep; // N = 10³, random order
        std::printf("| N | particle order | ns/(particle step) | vs N = 1000 (random) | neighbour builds | build share | heap bytes/particle | two threads: speed-up |\n");
        std::printf("|---|---|---|---|---|---|---|---|\n");
        for (const Row& r : rows) {
            char speedup[32] = "-";
            if (r.twoThreadSpeedup > 0.0) std::snprintf(speedup, sizeof speedup, "%.2fx", r.twoThreadSpeedup);
            std::printf("| %ld | %s | %.1f | %.2fx | %ld | %.1f%% | %.0f | %s |\n", static_cast<long>(r.n), r.order,
                        r.nsPerParticleStep, r.nsPerParticleStep / reference, static_cast<long>(r.builds),
                        100.0 * r.buildShare, r.bytesPerParticle, speedup);
        }
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "scaling: " << e.what() << "\n";
        return 2;
    }
}
