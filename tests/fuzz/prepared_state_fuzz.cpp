// SPDX-License-Identifier: MIT
/// Fuzzes core::io::readState on /prepared, the reader of packing.from = prep.h5 (shear_md,
/// edwards_anneal, replica_exchange) and, on /checkpoint, of every --resume. The input damages a
/// valid prepared state of four spheres (h5_template.hpp: structure-aware, the file stays valid
/// HDF5). An accepted state must then be usable the two ways the programs use it: as the start of
/// a new Simulation (packing.from) and restored with Simulation::fromState (a resume, frictional
/// so that the contact springs are read as well).
#include "fuzz_support.hpp"
#include "h5_template.hpp"

#include "core/contact/contact_law.hpp"
#include "core/integrate/time_step.hpp"
#include "core/io/checkpoint.hpp"
#include "core/simulation.hpp"

namespace {

using fuzz::H5Entry;

constexpr double kSkin = 5e-6; // [m], edwards_anneal's neighbor.skin

/// writeState's layout (core/io/checkpoint.cpp) for four spheres of radius 50 µm and 40 µm in a
/// 400 µm cube, with rotation, one neighbour pair, its spring and a Langevin bath. The harness
/// checks at start-up that readState accepts it unchanged.
std::vector<H5Entry> preparedTemplate()
{
    const std::string g = "/prepared";
    const std::vector<double> position{5e-5, 5e-5, 5e-5, 1.4e-4, 6e-5, 5e-5, 2.5e-4, 2.5e-4, 2.5e-4, 3.5e-4, 1e-4, 3e-4};
    const std::vector<double> small(12, 1e-3);
    const std::vector<double> radius{5e-5, 4e-5, 5e-5, 4e-5};
    std::vector<double> mass;
    for (double r : radius) mass.push_back(2500.0 * 4.0 / 3.0 * 3.141592653589793 * r * r * r);
    std::vector<H5Entry> t{
        fuzz::attribute(g, "checkpoint_version", 1, H5Entry::Type::Int64),
        fuzz::attribute(g, "particles", 4, H5Entry::Type::Int64),
        fuzz::attribute(g, "rotation", 1, H5Entry::Type::Int64),
        fuzz::dataset(g + "/position", position, {4, 3}),
        fuzz::dataset(g + "/velocity", small, {4, 3}),
        fuzz::dataset(g + "/force", small, {4, 3}),
        fuzz::intDataset(g + "/image", {0, 0, 0, 1, 0, -1, 0, 2, 0, 0, 0, 0}, {4, 3}),
        fuzz::dataset(g + "/radius", radius, {4}),
        fuzz::dataset(g + "/mass", mass, {4}),
        fuzz::intDataset(g + "/species", {1, 0, 1, 0}, {4}),
        fuzz::dataset(g + "/angular_velocity", small, {4, 3}),
        fuzz::dataset(g + "/torque", small, {4, 3}),
        fuzz::dataset(g + "/box_length", {4e-4, 4e-4, 4e-4}, {3}),
        fuzz::attribute(g, "box_offset", 1e-5),
        fuzz::attribute(g, "strain", 0.025),
        fuzz::attribute(g, "time_step", 1e-8),
        fuzz::attribute(g, "shear_rate", 10.0),
        fuzz::attribute(g, "drag", 0.0),
        fuzz::attribute(g, "time", 1e-4),
        fuzz::attribute(g, "step", 10000, H5Entry::Type::Int64),
        fuzz::attribute(g, "skin", kSkin),
        fuzz::intDataset(g + "/neighbor_pairs", {0, 1}, {1, 2}),
        fuzz::dataset(g + "/neighbor_reference_position", position, {4, 3}),
        fuzz::attribute(g, "neighbor_reference_strain", 0.02),
        fuzz::attribute(g, "neighbor_max_radius", 5e-5),
        fuzz::attribute(g, "neighbor_builds", 3, H5Entry::Type::Int64),
        fuzz::dataset(g + "/contact_history", {1e-7, 0.0, 0.0}, {3}),
        fuzz::attribute(g, "has_bath", 1, H5Entry::Type::Int64),
        fuzz::attribute(g, "bath_temperature", 1e-15),
        fuzz::attribute(g, "bath_friction", 100.0),
        fuzz::attribute(g, "bath_seed", 7, H5Entry::Type::UInt64),
    };
    // The generator state as writeState stores it: one int64 per byte of the GSL state.
    const std::vector<unsigned char> noise = core::random::RandomStream(7, core::random::StreamId::Langevin).state();
    t.push_back(fuzz::intDataset(g + "/noise_state", std::vector<double>(noise.begin(), noise.end()),
                                 {static_cast<core::Index>(noise.size())}));
    return t;
}

/// What shear_md does with packing.from (run_shear.hpp loadOrInsert, initialSimulation), then
/// what a resume does (Simulation::fromState). A NumericalError is the programs' diagnosed stop
/// (exit code 3) for a state the integrator cannot take, not a crash.
void use(const core::SimulationState& s)
{
    using namespace core;
    const contact::Material material;
    try {
        const contact::FrictionlessHertz law{contact::Hertz{{material.effectiveModulus(), material.dampingRatio}}, {}};
        Simulation<contact::FrictionlessHertz> start(s.particles, s.box, law, kSkin,
                                                     integrate::chooseTimeStep(material, s.particles, 0.0));
        (void)start;
    } catch (const NumericalError&) {
    }
    const contact::HertzMindlin frictional{contact::Hertz{{material.effectiveModulus(), material.dampingRatio}},
                                           {material.effectiveShearModulus(), material.friction}};
    (void)Simulation<contact::HertzMindlin>::fromState(s, frictional);
}

void readAndUse(const std::string& path)
{
    const core::io::H5File in = core::io::H5File::openReadOnly(path);
    if (!in.hasObject("/prepared")) return; // the programs' own message: "holds no prepared packing"
    use(core::io::readState(in, "/prepared"));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::vector<H5Entry> kTemplate = [] {
        const std::vector<H5Entry> t = preparedTemplate();
        const std::string path = fuzz::scratchPath("template.h5");
        fuzz::writeEntries(t, path);
        readAndUse(path); // throws, and so fails at once, if the template is no longer a valid state
        return t;
    }();
    std::vector<H5Entry> entries = kTemplate;
    FuzzedDataProvider in(data, size);
    fuzz::damage(entries, in);
    const std::string path = fuzz::scratchPath("prepared.h5");
    fuzz::writeEntries(entries, path);
    try {
        readAndUse(path);
    } catch (const core::InputError& e) {
        fuzz::requireMessage(e);
    }
    return 0;
}
