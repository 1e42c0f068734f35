// SPDX-License-Identifier: MIT
/// Fuzzes compare's readers (compare/inputs.cpp): readShear on a shear_md output, readAnneal on an
/// edwards_anneal output and on a replica_exchange one (readEnsemble). The input picks the kind of
/// file, the energy and the number of blocks, then damages a valid file of that kind
/// (h5_template.hpp: structure-aware, the file stays valid HDF5). An accepted input must describe a
/// system compare can check against another: N >= 1 and a finite φ > 0.
#include "fuzz_support.hpp"
#include "h5_template.hpp"

#include "inputs.hpp"

#include <cmath>

namespace {

using fuzz::H5Entry;

/// What every program writes that compare reads: identity and the system's size (4 spheres in a
/// 400 µm cube).
std::vector<H5Entry> identity(const char* program, bool withEdges)
{
    std::vector<H5Entry> t{
        fuzz::stringAttribute("/", "program", program),
        fuzz::attribute("/", "schema_version", 1, H5Entry::Type::Int64),
        fuzz::stringAttribute("/", "code_version", "0.1.0+fuzz"),
        fuzz::dataset("/particles/all/radius", {5e-5, 4e-5, 5e-5, 4e-5}, {4}),
    };
    if (withEdges)
        t.push_back(fuzz::dataset("/particles/all/box/edges/value", {4e-4, 0, 0, 1e-5, 4e-4, 0, 0, 0, 4e-4}, {1, 3, 3}));
    return t;
}

std::vector<H5Entry> shearTemplate()
{
    std::vector<H5Entry> t = identity("shear_md", true);
    const std::vector<double> times{1e-4, 2e-4, 3e-4, 4e-4, 5e-4};
    const std::vector<H5Entry> results{
        fuzz::dataset("/results/all/T_eff", {2e-12}, {}),
        fuzz::dataset("/results/all/T_eff_err", {1e-13}, {}),
        fuzz::dataset("/results/pressure", {2.6e7}, {}),
        fuzz::dataset("/results/shear_rate", {10.0}, {}),
        fuzz::dataset("/observables/elastic_energy/value", {1e-9, 1.1e-9, 0.9e-9, 1.05e-9, 1e-9}, {5}),
        fuzz::dataset("/observables/elastic_energy/time", times, {5}),
        fuzz::dataset("/observables/inherent_energy/value", {5e-10, 6e-10, 5.5e-10, 5.2e-10, 5.1e-10}, {5}),
        fuzz::dataset("/observables/inherent_energy/time", times, {5}),
        fuzz::dataset("/results/error_vs_time/time", {2e-4, 4e-4}, {2}),
        fuzz::dataset("/results/error_vs_time/T_eff_err", {2e-13, 1e-13}, {2}),
    };
    t.insert(t.end(), results.begin(), results.end());
    return t;
}

std::vector<H5Entry> annealTemplate()
{
    std::vector<H5Entry> t = identity("edwards_anneal", true);
    t.push_back(fuzz::attribute("/paths", "temperature_unit", 1e-12));
    t.push_back(fuzz::stringDataset("/parameters/schedule",
                                    "[path trunk]\nsegment = steps=100 T_star=1 T_aux=1\n"
                                    "[path cold]\nparent = trunk\nsegment = steps=100 T_aux=->1e-12\n"
                                    "[path hot]\nparent = trunk\nsegment = steps=100 T_star=->3\n"));
    for (const std::string name : {"trunk", "cold", "hot"}) {
        const std::string r = "/results/paths/" + name;
        const bool leaf = name != "trunk";
        t.push_back(fuzz::attribute(r, "leaf", leaf ? 1 : 0, H5Entry::Type::Int64));
        t.push_back(fuzz::stringAttribute(r, "end_state", leaf ? "quasi-stationary" : "running"));
        t.push_back(fuzz::dataset(r + "/T_star", {name == "hot" ? 3.0 : 1.0}, {}));
        t.push_back(fuzz::dataset(r + "/E_final", {1e-9}, {}));
        t.push_back(fuzz::dataset(r + "/E_inherent", {5e-10}, {}));
        t.push_back(fuzz::dataset(r + "/is_minimum", {0.0}, {}));
        t.push_back(fuzz::dataset("/paths/" + name + "/E/value", {2e-9, 1.5e-9, 1e-9}, {3}));
        t.push_back(fuzz::dataset("/paths/" + name + "/T_aux/value", {1.0, 1e-6, 1e-12}, {3}));
    }
    return t;
}

std::vector<H5Entry> ensembleTemplate()
{
    std::vector<H5Entry> t = identity("replica_exchange", false);
    constexpr int kQuenches = 10;
    constexpr int kRungs = 3;
    std::vector<double> energy, converged, step;
    for (int q = 0; q < kQuenches; ++q) {
        step.push_back(100.0 * (q + 1));
        for (int k = 0; k < kRungs; ++k) {
            energy.push_back(1e-10 * (k + 1) + 1e-12 * q);
            converged.push_back(q == 3 && k == 1 ? 0.0 : 1.0);
        }
    }
    const std::vector<H5Entry> rest{
        fuzz::dataset("/prepared/box_length", {4e-4, 4e-4, 4e-4}, {3}),
        fuzz::stringAttribute("/ladder", "mode", "canonical"),
        fuzz::attribute("/ladder", "temperature_unit", 1e-12),
        fuzz::dataset("/ladder/temperature", {60, 80, 120}, {kRungs}),
        fuzz::dataset("/ladder/inherent/E_inherent/value", energy, {kQuenches, kRungs}),
        fuzz::intDataset("/ladder/inherent/E_inherent/step", step, {kQuenches}),
        fuzz::dataset("/ladder/inherent/converged/value", converged, {kQuenches, kRungs}),
        fuzz::stringAttribute("/parameters", "measure.discard", "0.2"),
        fuzz::stringAttribute("/parameters", "run.steps", "1000"),
    };
    t.insert(t.end(), rest.begin(), rest.end());
    return t;
}

void checkSystem(const std::string& path, core::Index particles, double phi)
{
    fuzz::require(particles >= 1, "an accepted input has particles");
    fuzz::require(std::isfinite(phi) && phi > 0.0, "an accepted input has a finite volume fraction > 0");
    (void)path;
}

void read(int kind, compare::EnergyKind energy, core::Index blocks, const std::string& path)
{
    if (kind == 0) {
        const compare::ShearInput s = compare::readShear(path, energy);
        checkSystem(path, s.particles, s.phi);
        compare::checkSameSystem({s, s}, {});
    } else {
        const compare::AnnealInput a = compare::readAnneal(path, energy, blocks);
        checkSystem(path, a.particles, a.phi);
        fuzz::require(!a.leaves.empty() && a.leaves.size() == a.leafTrunk.size(), "every leaf has its trunk");
        compare::checkSameSystem({}, {a, a});
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::vector<H5Entry> kTemplates[] = {shearTemplate(), annealTemplate(), ensembleTemplate()};
    static const bool kTemplatesRead = [] {
        // Each template unchanged must be read: otherwise the fuzzer would only ever see rejections.
        for (int kind = 0; kind < 3; ++kind) {
            const std::string path = fuzz::scratchPath("template.h5");
            fuzz::writeEntries(kTemplates[kind], path);
            read(kind, kind == 2 ? compare::EnergyKind::Inherent : compare::EnergyKind::Elastic, 4, path);
        }
        return true;
    }();
    (void)kTemplatesRead;
    FuzzedDataProvider in(data, size);
    const int kind = in.ConsumeIntegralInRange<int>(0, 2);
    const bool otherEnergy = in.ConsumeBool();
    const compare::EnergyKind energy = (kind == 2) != otherEnergy ? compare::EnergyKind::Inherent : compare::EnergyKind::Elastic;
    const core::Index blocks = otherEnergy ? in.ConsumeIntegralInRange<core::Index>(-2, 12) : 4;
    std::vector<H5Entry> entries = kTemplates[kind];
    fuzz::damage(entries, in);
    const std::string path = fuzz::scratchPath("input.h5");
    fuzz::writeEntries(entries, path);
    try {
        read(kind, energy, blocks, path);
    } catch (const core::InputError& e) {
        fuzz::requireMessage(e);
    }
    return 0;
}
