// SPDX-License-Identifier: MIT
/// The tiny-box ensembles on the real code path (EdwardsSampler with all images, FIRE quench,
/// classifyEndState), against the enumerated catalogue of stationary points shipped in
/// data/reference/small_box_stationary.txt (enumerate_stationary's table).
#pragma once

#include "core/edwards/edwards_sampler.hpp"
#include "core/edwards/end_state.hpp"
#include "core/edwards/replica_exchange.hpp"
#include "core/enumerate/metropolis.hpp"
#include "core/enumerate/stationary_catalogue.hpp"
#include "core/enumerate/stationary_enumeration.hpp"
#include "core/minimize/inherent_structure.hpp"
#include "core/random/random_stream.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace test {

using core::Index;

/// The system of the enumeration: 4 + 4 glass spheres (R_L = 50 µm, R_S = 0.818 R_L), φ = 0.75.
inline core::enumerate::SmallSystem smallBox()
{
    return core::enumerate::makeSmallSystem({}, core::contact::Material{});
}

/// The classes of enumerate_stationary's text table (positions and spectra are in the .h5 only).
inline std::vector<core::enumerate::StationaryRecord> readCatalogueTable(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw core::InputError("cannot read " + path);
    std::vector<core::enumerate::StationaryRecord> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        core::enumerate::StationaryRecord r;
        Index id, extra;
        s >> id >> r.energy >> r.index >> r.zeroModes >> extra >> r.logPseudoDeterminant >> r.marginality >> r.contacts >>
            r.rattlers >> r.symmetryNumber >> r.timesFound >> r.firstFound;
        out.push_back(r);
    }
    return out;
}
/// The class with this index and E within kIdentify·E, or −1.
inline int identify(const std::vector<core::enumerate::StationaryRecord>& catalogue, double energy, Index index)
{
    constexpr double kIdentify = 1e-6; // converged quenches/Newton ends agree with the table to ~1e-9 relative
    int best = -1;
    double bestGap = kIdentify * energy;
    for (std::size_t k = 0; k < catalogue.size(); ++k) {
        if (catalogue[k].index != index) continue;
        const double gap = std::abs(catalogue[k].energy - energy);
        if (gap < bestGap) {
            bestGap = gap;
            best = static_cast<int>(k);
        }
    }
    return best;
}

/// Uniform random positions in the box, quenched to a minimum (all images).
inline core::ParticleSystem quenchedStart(const core::enumerate::SmallSystem& s, std::uint64_t seed)
{
    core::ParticleSystem p = s.particles;
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    for (Index i = 0; i < p.size(); ++i)
        for (int a = 0; a < 3; ++a) p.position(a, i) = s.box.length().x() * rng.uniform();
    core::minimize::quenchToMinimum(s.hertz, p, s.box, 1e-6, 1e-9, 20000, true);
    p.velocity.setZero();
    return p;
}

/// Occupations of the quenched minima of one run at one T.
struct InherentRun {
    std::vector<double> counts; ///< per catalogue class
    double meanEnergy = 0.0;    ///< ⟨E_IS⟩ over the quenches of the run [J]
    Index quenches = 0;
    Index unidentified = 0;     ///< quenches whose minimum is not in the catalogue
};

/// Quenches (FIRE, all images) a copy of a sample and books its minimum in `run`.
inline void bookQuench(const core::enumerate::SmallSystem& s, const std::vector<core::enumerate::StationaryRecord>& catalogue,
                       core::ParticleSystem sample, InherentRun& run)
{
    sample.velocity.setZero();
    const auto is = core::minimize::quenchToMinimum(s.hertz, sample, s.box, 1e-6, 1e-10, 50000, true);
    ++run.quenches;
    run.meanEnergy += is.energy;
    const int k = is.converged ? identify(catalogue, is.energy, 0) : -1;
    if (k < 0)
        ++run.unidentified;
    else
        run.counts[static_cast<std::size_t>(k)] += 1.0;
}

/// The ergodicity test's sampler on the tiny box: canonical replica exchange (makeEdwardsReplicas
/// in ExchangeMode::Canonical, all images, swaps every swapEvery steps) over `temperatures`, from
/// a random quenched start, run for equilibrationSteps.
inline core::edwards::ReplicaExchange<core::edwards::EdwardsReplica> smallBoxExchange(const core::enumerate::SmallSystem& s,
                                                                                     const std::vector<double>& temperatures,
                                                                                     std::uint64_t seed, Index equilibrationSteps,
                                                                                     Index swapEvery = 50)
{
    core::edwards::SamplerParams params;
    params.allImages = true;
    core::SimulationState start;
    start.particles = quenchedStart(s, seed);
    start.box = s.box;
    auto replicas = core::edwards::makeEdwardsReplicas(start, s.hertz, params, core::edwards::ExchangeMode::Canonical, 0.0,
                                                       temperatures, seed);
    for (auto& r : replicas) r.sampler().recheckTimeStep();
    core::edwards::ReplicaExchange<core::edwards::EdwardsReplica> exchange(
        std::move(replicas), core::edwards::ExchangeLadder(temperatures, seed), swapEvery);
    for (Index k = 0; k < equilibrationSteps; ++k) exchange.step();
    return exchange;
}

/// Occupations of the quenched minima at every rung of one canonical replica-exchange run
/// (smallBoxExchange): the replica at each rung is quenched every stepsBetween steps.
inline std::vector<InherentRun> sampleInherentStructures(const core::enumerate::SmallSystem& s,
                                                         const std::vector<core::enumerate::StationaryRecord>& catalogue,
                                                         const std::vector<double>& temperatures, std::uint64_t seed,
                                                         Index equilibrationSteps, Index quenches, Index stepsBetween,
                                                         Index swapEvery = 50)
{
    auto exchange = smallBoxExchange(s, temperatures, seed, equilibrationSteps, swapEvery);
    std::vector<InherentRun> out(temperatures.size());
    for (auto& run : out) run.counts.assign(catalogue.size(), 0.0);
    for (Index q = 0; q < quenches; ++q) {
        for (Index k = 0; k < stepsBetween; ++k) exchange.step();
        for (std::size_t rung = 0; rung < out.size(); ++rung)
            bookQuench(s, catalogue, exchange.atRung(static_cast<Index>(rung)).sampler().particles(), out[rung]);
    }
    for (auto& run : out) run.meanEnergy /= static_cast<double>(quenches);
    return out;
}

/// The same ensemble from the exact reference: Metropolis Monte Carlo of e^{−E/T} (no time step,
/// no forces), quenched by the same FIRE. Also returns T_conf = ⟨|∇E|²⟩/⟨∇²E⟩ (every 10th sweep),
/// which equals T for any sampler of e^{−E/T} (physics.md §7.2).
struct MetropolisRun {
    InherentRun inherent;
    double forceSquared = 0.0; ///< Σ|∇E|² over the T_conf samples [N²]
    double laplacian = 0.0;    ///< Σ∇²E over the same samples [N/m]
    double acceptance = 0.0;
};

inline MetropolisRun sampleInherentStructuresMetropolis(const core::enumerate::SmallSystem& s,
                                                        const std::vector<core::enumerate::StationaryRecord>& catalogue,
                                                        double temperature, std::uint64_t seed, Index equilibrationSweeps,
                                                        Index quenches, Index sweepsBetween)
{
    core::enumerate::MetropolisSampler mc(s, quenchedStart(s, seed), temperature, seed);
    mc.equilibrate(equilibrationSweeps);
    MetropolisRun out;
    out.inherent.counts.assign(catalogue.size(), 0.0);
    core::edwards::Landscape l;
    for (Index q = 0; q < quenches; ++q) {
        for (Index k = 1; k <= sweepsBetween; ++k) {
            mc.sweep();
            if (k % 10 != 0) continue;
            core::edwards::evaluateLandscapeAllImages(s.hertz, mc.particles(), s.box, 0.0, l);
            out.forceSquared += l.force.squaredNorm();
            out.laplacian += l.laplacian;
        }
        bookQuench(s, catalogue, mc.particles(), out.inherent);
    }
    out.inherent.meanEnergy /= static_cast<double>(quenches);
    out.acceptance = mc.acceptance();
    return out;
}

/// c_J = 1/⟨k_n⟩ of the lowest minimum found from a few quenches, as edwards_anneal's default
/// (so that E_J ~ E) [m/N].
inline double defaultJammedCoefficient(const core::enumerate::SmallSystem& s)
{
    const core::ParticleSystem p = quenchedStart(s, 11);
    core::edwards::Landscape l;
    core::edwards::evaluateLandscapeAllImages(s.hertz, p, s.box, 1.0, l);
    double k = 0.0;
    for (const auto& c : l.contacts) k += c.secondDerivative;
    return static_cast<double>(l.contacts.size()) / k;
}

/// One Makse–Kurchan annealing path at fixed T*: T_aux falls geometrically from tAuxStart to
/// tAuxEnd over `steps`, from a random quenched start; E and the nearest stationary point are
/// recorded at each of `checkpoints` T_aux values (decades), and the end state classified.
struct AnnealPath {
    std::vector<double> energyAt;  ///< E at each checkpoint [J]
    std::vector<int> classAt;      ///< catalogue class of the Newton end point from there (−1: none)
    core::edwards::EndState end;
    int endClass = -1;             ///< catalogue class of the end state's nearest stationary point
};

inline AnnealPath annealMakseKurchan(const core::enumerate::SmallSystem& s,
                                     const std::vector<core::enumerate::StationaryRecord>& catalogue, double tStar,
                                     double tAuxStart, double tAuxEnd, Index steps, double cJ, std::uint64_t seed,
                                     const std::vector<double>& checkpoints)
{
    core::edwards::SamplerParams params;
    params.jammedCoefficient = cJ;
    params.allImages = true;
    core::edwards::EdwardsSampler sampler(quenchedStart(s, seed), s.box, s.hertz, params, tStar, tAuxStart);
    sampler.setNoiseSeed(seed);
    core::edwards::EndStateParams ep;
    ep.allImages = true;
    ep.jammedCoefficient = cJ;
    ep.forceTolerance = 1e-8;
    ep.newtonIterations = 200;
    AnnealPath out;
    std::size_t next = 0;
    const double ratio = std::log(tAuxEnd / tAuxStart);
    for (Index k = 0; k <= steps; ++k) {
        const double tAux = tAuxStart * std::exp(ratio * static_cast<double>(k) / static_cast<double>(steps));
        while (next < checkpoints.size() && tAux <= checkpoints[next] * (1.0 + 1e-9)) {
            out.energyAt.push_back(sampler.landscape().energy);
            const auto e = core::edwards::classifyEndState(s.hertz, sampler.particles(), s.box, ep);
            out.classAt.push_back(e.nearest.converged() ? identify(catalogue, e.nearest.energy, e.nearest.spectrum.negativeModes) : -1);
            ++next;
        }
        if (k == steps) break;
        sampler.setTemperatures(tStar, tAux);
        if (sampler.recheckDue() || k == 0) {
            const double ahead = tAuxStart * std::exp(ratio * static_cast<double>(k + 500) / static_cast<double>(steps));
            sampler.recheckTimeStep(ahead / tStar);
        }
        sampler.step();
    }
    out.end = core::edwards::classifyEndState(s.hertz, sampler.particles(), s.box, ep);
    out.endClass = out.end.nearest.converged() ? identify(catalogue, out.end.nearest.energy, out.end.nearest.spectrum.negativeModes) : -1;
    return out;
}

} // namespace test
