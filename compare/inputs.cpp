// SPDX-License-Identifier: MIT
/// Reading shear_md and edwards_anneal outputs for compare, with clear errors for wrong inputs.
#include "inputs.hpp"

#include "core/edwards/schedule.hpp"
#include "core/io/h5_file.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>
#include <set>
#include <sstream>

namespace compare {

namespace {

// The layout versions this reader knows (shear_md kSchemaVersion, edwards_anneal's).
constexpr std::int64_t kKnownSchemaVersion = 1;
// φ of two packings of the same system agree to the packing protocol's tolerance (1e-4).
constexpr double kPhiTolerance = 1e-3;

void checkKind(const core::io::H5File& f, const std::string& path, const std::string& program)
{
    const std::string got = f.hasAttribute("/", "program") ? f.stringAttribute("/", "program") : "(none)";
    if (got != program)
        throw core::InputError(path + ": a file of the wrong kind: program = '" + got + "', expected '" + program + "'");
    const std::int64_t version = f.intAttribute("/", "schema_version");
    if (version != kKnownSchemaVersion)
        throw core::InputError(path + ": schema_version " + std::to_string(version) + " is not known (this compare reads " +
                               std::to_string(kKnownSchemaVersion) + ")");
}

double scalar(const core::io::H5File& f, const std::string& path, const std::string& object)
{
    if (!f.hasObject(object)) throw core::InputError(path + ": missing result " + object);
    const std::vector<double> values = f.readDoubles(object).values;
    if (values.empty()) throw core::InputError(path + ": result " + object + " is empty; one number is required");
    return values.front();
}

/// A number written as a string attribute of /parameters (the resolved keys).
double parameter(const core::io::H5File& f, const std::string& path, const std::string& key)
{
    const std::string text = f.stringAttribute("/parameters", key);
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value))
        throw core::InputError(path + ": /parameters " + key + " = '" + text + "' is not a finite number");
    return value;
}

std::string codeVersion(const core::io::H5File& f)
{
    return f.hasAttribute("/", "code_version") ? f.stringAttribute("/", "code_version") : "unknown";
}

// The system of a file, from its particles (every program writes /particles/all/radius and the
// H5MD box; a run started from packing.from has no /prepared or /packing of its own): N and
// φ = Σ 4πr³/3 / det(edges) of the first snapshot, one definition for all sides.
struct SystemSize {
    core::Index particles;
    double phi;
};

SystemSize systemSize(const core::io::H5File& f, const std::string& path)
{
    if (!f.hasObject("/particles/all/radius")) throw core::InputError(path + ": missing /particles/all/radius (the system's size)");
    const std::vector<double> radius = f.readDoubles("/particles/all/radius").values;
    if (radius.empty()) throw core::InputError(path + ": /particles/all/radius is empty (no particles)");
    for (double r : radius)
        if (!(r > 0.0) || !std::isfinite(r)) {
            std::ostringstream m;
            m << path << ": /particles/all/radius holds " << r << "; every radius must be > 0 and finite";
            throw core::InputError(m.str());
        }
    double volume = 0.0;
    const std::vector<double> e = f.hasObject("/particles/all/box/edges/value") ? f.readDoubles("/particles/all/box/edges/value").values
                                                                                : std::vector<double>{};
    if (e.size() >= 9) {
        volume = std::abs(e[0] * (e[4] * e[8] - e[5] * e[7]) - e[1] * (e[3] * e[8] - e[5] * e[6]) + e[2] * (e[3] * e[7] - e[4] * e[6]));
    } else if (f.hasObject("/prepared/box_length")) {
        // replica_exchange writes no snapshot: its box is the prepared packing's (fixed volume).
        const std::vector<double> l = f.readDoubles("/prepared/box_length").values;
        if (l.size() != 3) throw core::InputError(path + ": /prepared/box_length holds " + std::to_string(l.size()) + " numbers; 3 are required");
        volume = l[0] * l[1] * l[2];
    } else {
        throw core::InputError(path + ": neither a frame of /particles/all/box/edges/value nor /prepared/box_length (the system's size)");
    }
    double spheres = 0.0;
    for (double r : radius) spheres += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double phi = spheres / volume;
    // A NaN φ would pass checkSameSystem's tolerance test against any other input.
    if (!(volume > 0.0) || !std::isfinite(phi) || !(phi > 0.0)) {
        std::ostringstream m;
        m << path << ": the box volume " << volume << " m^3 gives the volume fraction " << phi
          << "; a finite volume fraction > 0 is required";
        throw core::InputError(m.str());
    }
    return {static_cast<core::Index>(radius.size()), phi};
}

// The parts both kinds of input share: the kind check, the file, its code version and its system.
template <class Input>
void readIdentity(const core::io::H5File& f, const std::string& path, const std::string& program, Input& in)
{
    checkKind(f, path, program);
    in.path = path;
    in.codeVersion = codeVersion(f);
    const SystemSize size = systemSize(f, path);
    in.particles = size.particles;
    in.phi = size.phi;
}

// The trunk of every leaf and the cost of the ladder, from the schedule the file was run with: a
// leaf's trunk is the root of its tree (a child starts from its parent's end state, so the leaves
// below one root share its trajectory and are not independent).
void readTrunks(const core::io::H5File& f, const std::string& path, AnnealInput& a)
{
    a.leafTrunk.clear();
    if (!f.hasObject("/parameters/schedule")) {
        for (const Leaf& l : a.leaves) a.leafTrunk.push_back(path + ":" + l.name);
        a.trunks = static_cast<core::Index>(a.leaves.size());
        return;
    }
    const core::edwards::AnnealingSchedule schedule = core::edwards::parseSchedule(f.readString("/parameters/schedule"), path);
    std::map<std::string, std::string> parent;
    double ramped = 0.0, total = 0.0;
    for (const core::edwards::PathSpec& p : schedule.paths) {
        parent[p.name] = p.parent;
        for (const core::edwards::Segment& s : p.segments) {
            total += static_cast<double>(s.steps);
            if (s.tStarStart != s.tStarEnd || s.tAuxStart != s.tAuxEnd) ramped += static_cast<double>(s.steps);
        }
    }
    std::set<std::string> roots;
    for (const Leaf& l : a.leaves) {
        std::string root = l.name;
        while (parent.count(root) && !parent[root].empty()) root = parent[root];
        roots.insert(root);
        a.leafTrunk.push_back(path + ":" + root);
    }
    a.trunks = static_cast<core::Index>(roots.size());
    a.annealingSteps = ramped;
    a.totalSteps = total;
}

} // namespace

const char* nameOf(EnergyKind kind) { return kind == EnergyKind::Inherent ? "inherent" : "elastic"; }

ShearInput readShear(const std::string& path, EnergyKind kind)
{
    const core::io::H5File f = core::io::H5File::openReadOnly(path);
    ShearInput s;
    readIdentity(f, path, "shear_md", s);
    // The permanent-probe estimate is the paper's; the switch-on one is used when it is the only one.
    for (const char* name : {"all/T_eff", "all/T_eff_switch_on"}) {
        if (f.hasObject(std::string("/results/") + name)) {
            s.effectiveTemperatureName = name;
            break;
        }
    }
    if (s.effectiveTemperatureName.empty())
        throw core::InputError(path + ": missing result /results/all/T_eff (and /results/all/T_eff_switch_on): "
                                      "run shear_md with measure.msd = 1 and measure.probe-force or measure.switch-on-force");
    s.effectiveTemperature = scalar(f, path, "/results/" + s.effectiveTemperatureName);
    s.effectiveTemperatureError = scalar(f, path, "/results/" + s.effectiveTemperatureName + "_err");
    s.pressure = scalar(f, path, "/results/pressure");
    s.shearRate = scalar(f, path, "/results/shear_rate");
    const std::vector<double> radius = f.readDoubles("/particles/all/radius").values;
    s.largeDiameter = 2.0 * *std::max_element(radius.begin(), radius.end());
    s.energyName = kind == EnergyKind::Inherent ? "inherent_energy" : "elastic_energy";
    const std::string series = "/observables/" + s.energyName;
    if (!f.hasObject(series + "/value"))
        throw core::InputError(path + ": missing result " + series + " (the energy series)" +
                               (kind == EnergyKind::Inherent
                                    ? ": run shear_md with measure.inherent-every > 0, or compare with --energy elastic"
                                    : ""));
    s.energy = f.readDoubles(series + "/value").values;
    s.time = f.readDoubles(series + "/time").values;
    // Error against run time, when shear_md wrote it (older or non-measuring runs have none).
    if (f.hasObject("/results/error_vs_time/time") && f.hasObject("/results/error_vs_time/T_eff_err")) {
        s.prefixTime = f.readDoubles("/results/error_vs_time/time").values;
        s.prefixEffectiveTemperatureError = f.readDoubles("/results/error_vs_time/T_eff_err").values;
    }
    if (kind == EnergyKind::Inherent && f.hasObject("/observables/inherent_shear_stress/value")) {
        s.inherentPressure = f.readDoubles("/observables/inherent_pressure/value").values;
        s.inherentShearStress = f.readDoubles("/observables/inherent_shear_stress/value").values;
    }
    if (s.energy.size() < 4)
        throw core::InputError(path + ": " + series + " holds " + std::to_string(s.energy.size()) +
                               " samples; at least 4 are needed");
    return s;
}

AnnealInput readAnneal(const std::string& path, EnergyKind kind, core::Index ensembleBlocks)
{
    {
        const core::io::H5File f = core::io::H5File::openReadOnly(path);
        if (f.hasAttribute("/", "program") && f.stringAttribute("/", "program") == "replica_exchange") {
            if (kind != EnergyKind::Inherent)
                throw core::InputError(path + ": a replica_exchange (inherent-structure ensemble) file holds inherent-structure "
                                              "energies only; compare it with --energy inherent");
            return readEnsemble(path, ensembleBlocks);
        }
    }
    const core::io::H5File f = core::io::H5File::openReadOnly(path);
    AnnealInput a;
    readIdentity(f, path, "edwards_anneal", a);
    if (!f.hasObject("/results/paths")) throw core::InputError(path + ": missing result /results/paths");
    a.temperatureUnit = f.doubleAttribute("/paths", "temperature_unit");
    for (const std::string& name : f.childNames("/results/paths")) {
        const std::string group = "/results/paths/" + name;
        if (f.intAttribute(group, "leaf") != 1) continue;
        const std::string energy = group + (kind == EnergyKind::Inherent ? "/E_inherent" : "/E_final");
        if (!f.hasObject(energy))
            throw core::InputError(path + ": missing result " + energy + " (an edwards_anneal older than the inherent structures?)");
        if (!f.hasAttribute(group, "end_state"))
            throw core::InputError(path + ": missing attribute end_state of " + group + " (an edwards_anneal older than the end-state classification?)");
        a.leaves.push_back({name, scalar(f, path, group + "/T_star"), scalar(f, path, energy),
                            scalar(f, path, group + "/is_minimum") > 0.5, f.stringAttribute(group, "end_state")});
    }
    if (a.leaves.empty()) throw core::InputError(path + ": missing result: no leaf path under /results/paths");
    readTrunks(f, path, a);
    for (const std::string& name : f.childNames("/paths")) {
        const std::string group = "/paths/" + name;
        if (!f.hasObject(group + "/E/value") || !f.hasObject(group + "/T_aux/value")) continue;
        a.paths.push_back({name, f.readDoubles(group + "/T_aux/value").values, f.readDoubles(group + "/E/value").values});
    }
    return a;
}

namespace {

/// The quenches of the production after measure.discard, split into `blocks` consecutive blocks
/// (the remainder at the end dropped): per block, the quench (frame) indices.
std::vector<std::vector<std::size_t>> ensembleBlocks(const core::io::H5File& f, const std::string& path, core::Index blocks)
{
    if (blocks < 2) throw core::InputError("--ensemble-blocks = " + std::to_string(blocks) + " is out of range; allowed: >= 2");
    const std::vector<std::int64_t> step = f.readInts("/ladder/inherent/E_inherent/step").values;
    const double discard = parameter(f, path, "measure.discard");
    const double steps = parameter(f, path, "run.steps");
    std::vector<std::size_t> kept;
    for (std::size_t q = 0; q < step.size(); ++q)
        if (static_cast<double>(step[q]) > discard * steps) kept.push_back(q);
    const std::size_t perBlock = kept.size() / static_cast<std::size_t>(blocks);
    if (perBlock < 2)
        throw core::InputError(path + ": " + std::to_string(kept.size()) + " quenches after measure.discard, too few for " +
                               std::to_string(blocks) + " blocks of at least 2 (--ensemble-blocks)");
    std::vector<std::vector<std::size_t>> out(static_cast<std::size_t>(blocks));
    for (std::size_t b = 0; b < out.size(); ++b)
        out[b].assign(kept.begin() + static_cast<std::ptrdiff_t>(b * perBlock), kept.begin() + static_cast<std::ptrdiff_t>((b + 1) * perBlock));
    return out;
}

void requireCanonicalEnsemble(const core::io::H5File& f, const std::string& path)
{
    const std::string mode = f.stringAttribute("/ladder", "mode");
    if (mode != "canonical")
        throw core::InputError(path + ": replica_exchange mode " + mode + "; compare takes the canonical mode (the inherent-structure ensemble)");
}

} // namespace

bool hasBasinData(const std::string& path)
{
    return core::io::H5File::openReadOnly(path).hasObject("/ladder/inherent/log_det_hessian/value");
}

EnsembleQuenches readEnsembleQuenches(const std::string& path, core::Index blocks)
{
    const core::io::H5File f = core::io::H5File::openReadOnly(path);
    checkKind(f, path, "replica_exchange");
    requireCanonicalEnsemble(f, path);
    if (!f.hasObject("/ladder/inherent/log_det_hessian/value"))
        throw core::InputError(path + ": no basin data under /ladder/inherent (the flat measure needs replica_exchange measure.basins = 1)");
    EnsembleQuenches out;
    out.path = path;
    out.temperatureUnit = f.doubleAttribute("/ladder", "temperature_unit");
    out.temperatures = f.readDoubles("/ladder/temperature").values;
    out.meanEnergy = f.readDoubles("/results/E").values;
    const std::size_t rungs = out.temperatures.size();
    const auto read = [&](const char* name) {
        std::vector<double> v = f.readDoubles(std::string("/ladder/inherent/") + name + "/value").values;
        if (v.size() % rungs != 0) throw core::InputError(path + ": /ladder/inherent/" + std::string(name) + " does not hold one value per rung and quench");
        return v;
    };
    const std::vector<double> energy = read("E_inherent"), kind = read("basin_kind"), logDet = read("log_det_hessian"),
                              modes = read("modes"), rattlers = read("rattlers"), cage = read("log_cage_volume"), pressure = read("pressure"),
                              shear = read("shear_stress");
    const auto blocked = ensembleBlocks(f, path, blocks);
    for (std::size_t b = 0; b < blocked.size(); ++b)
        for (const std::size_t q : blocked[b])
            for (std::size_t k = 0; k < rungs; ++k) {
                const std::size_t i = q * rungs + k;
                out.quenches.push_back({static_cast<core::Index>(k), static_cast<core::Index>(b), energy[i], static_cast<int>(kind[i]), logDet[i],
                                        static_cast<core::Index>(modes[i]), static_cast<core::Index>(rattlers[i]), cage[i], pressure[i], shear[i]});
            }
    return out;
}

AnnealInput readEnsemble(const std::string& path, core::Index blocks)
{
    const core::io::H5File f = core::io::H5File::openReadOnly(path);
    AnnealInput a;
    readIdentity(f, path, "replica_exchange", a);
    a.program = "replica_exchange";
    requireCanonicalEnsemble(f, path);
    a.temperatureUnit = f.doubleAttribute("/ladder", "temperature_unit");
    const std::vector<double> temperature = f.readDoubles("/ladder/temperature").values;
    const std::vector<double> energy = f.readDoubles("/ladder/inherent/E_inherent/value").values;
    const std::vector<double> converged = f.readDoubles("/ladder/inherent/converged/value").values;
    const std::vector<std::int64_t> step = f.readInts("/ladder/inherent/E_inherent/step").values;
    const std::size_t rungs = temperature.size();
    if (rungs < 2 || energy.size() != step.size() * rungs || converged.size() != energy.size())
        throw core::InputError(path + ": /ladder/inherent/E_inherent does not hold one value per rung and quench");
    const double discard = parameter(f, path, "measure.discard");
    const double steps = parameter(f, path, "run.steps");
    // The quenches of the production after the discarded start, as replica_exchange's own averages.
    const auto blocked = ensembleBlocks(f, path, blocks);
    for (core::Index b = 0; b < blocks; ++b) {
        const std::string trunk = path + ":block" + std::to_string(b);
        ++a.trunks;
        for (std::size_t k = 0; k < rungs; ++k) {
            double sum = 0.0;
            std::size_t n = 0;
            for (const std::size_t q : blocked[static_cast<std::size_t>(b)]) {
                if (converged[q * rungs + k] < 0.5) continue;
                sum += energy[q * rungs + k];
                ++n;
            }
            if (n == 0) throw core::InputError(path + ": no converged quench at rung " + std::to_string(k) + " in block " + std::to_string(b));
            a.leaves.push_back({"block" + std::to_string(b) + "/T" + std::to_string(k), temperature[k], sum / static_cast<double>(n), true, "minimum"});
            a.leafTrunk.push_back(trunk);
        }
    }
    a.annealingSteps = a.totalSteps = (1.0 - discard) * steps * static_cast<double>(rungs);
    return a;
}

void checkSameSystem(const std::vector<ShearInput>& shear, const std::vector<AnnealInput>& anneal)
{
    struct System {
        std::string path;
        core::Index particles;
        double phi;
    };
    std::vector<System> all;
    for (const auto& s : shear) all.push_back({s.path, s.particles, s.phi});
    for (const auto& a : anneal) all.push_back({a.path, a.particles, a.phi});
    for (const System& s : all) {
        const System& r = all.front();
        if (s.particles != r.particles || std::abs(s.phi - r.phi) > kPhiTolerance) {
            std::ostringstream m;
            m << "disjoint systems: " << r.path << " has N = " << r.particles << ", phi = " << r.phi << " but " << s.path
              << " has N = " << s.particles << ", phi = " << s.phi;
            throw core::InputError(m.str());
        }
    }
}

} // namespace compare
