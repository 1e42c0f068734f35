// SPDX-License-Identifier: MIT
/// ReplicaConfig: option description, scene-file parsing and validation.
#include "replica_config.hpp"

#include "core/run/options.hpp"
#include "core/run/shared_keys.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace po = boost::program_options;

namespace edwards_anneal {

namespace {

const std::vector<core::run::KeySpec>& keyTable()
{
    // its own keys, then the shared ones (core/run/shared_keys.hpp)
    static const std::vector<core::run::KeySpec> keys = core::run::withShared({
        {"run.checkpoint-interval", "s", "> 0 (wall-clock seconds)"},
        {"run.steps", "", ">= 20 ladder.swap-every (production steps of every replica)"},
        {"packing.from", "", "an existing .h5 with /prepared (shear_md run.stages=prepare, or edwards_anneal output)"},
        {"ladder.mode", "", "canonical (e^{-E/T}, the inherent-structure ensemble) | makse-kurchan (fixed T*, ladder in T_aux)"},
        {"ladder.temperatures", "temperature-unit", "at least 2 numbers > 0, strictly increasing (T, or T_aux in makse-kurchan)"},
        {"ladder.temperature-unit", "J", "particle-energy (E/N of the packing) or an energy > 0 in J"},
        {"ladder.T-star", "temperature-unit", "> 0 (makse-kurchan only)"},
        {"ladder.swap-every", "", ">= 1 (steps between swap rounds)"},
        {"ladder.start", "", "cold (every replica from the packing) | hot (first ladder.hot-steps at the top temperature)"},
        {"ladder.hot-steps", "", ">= 1 (ladder.start = hot)"},
        {"measure.sample-every", "", ">= 1 (steps)"},
        {"measure.quench-every", "", "a multiple of measure.sample-every (steps between inherent-structure quenches)"},
        {"measure.quench-tolerance", "", "0 < tol < 1 (FIRE stops at max|F| < tol <F_n>)"},
        {"measure.quench-max-steps", "", ">= 1"},
        {"measure.discard", "", "0 <= fraction < 1 (of the production, dropped from the averages)"},
        {"measure.basins", "", "0 or 1 (1: ~40 ms more per quench at N = 200; canonical mode)"},
        {"sampler.c-J", "m/N", ">= 0 (makse-kurchan; 0: 1/<k_n> of the packing; canonical uses 0)"},
        {"sampler.friction-ratio", "", "0 < gamma/omega_max <= 1"},
        {"sampler.omega-dt", "", "0 < omega_max dt <= 0.5"},
        {"sampler.recheck-every", "", ">= 1 (steps between re-checks of dt)"},
        {"sampler.seed", "", "any unsigned integer (run seed: every replica's noise and the swap acceptance)"},
        {"neighbor.skin", "m", "> 0"},
    }, {&core::run::materialKeys()});
    return keys;
}

void require(bool ok, const char* key, double value)
{
    core::requireInRange(ok, key, value, core::run::keyOf(keyTable(), key).allowed);
}

void requireWord(bool ok, const char* key, const std::string& value)
{
    if (!ok)
        throw core::InputError(std::string(key) + " = '" + value + "'; allowed: " + core::run::keyOf(keyTable(), key).allowed);
}

} // namespace

po::options_description describe(ReplicaConfig& c)
{
    po::options_description d("replica_exchange options: every key is also a scene-file key ([section] key = value);\nthe command line wins over the scene");
    const auto key = [&](const char* name, auto* target, const char* what) {
        d.add_options()(name, core::run::defaulted(target), core::run::helpText(keyTable(), name, what).c_str());
    };
    key("run.checkpoint-interval", &c.checkpointInterval, "wall time between checkpoints");
    key("run.steps", &c.steps, "production steps of every replica");
    core::run::describeMaterialKeys(d, c.material);
    key("packing.from", &c.from, "the prepared packing every replica starts from (required)");
    key("ladder.mode", &c.mode, "the measure of each rung");
    key("ladder.temperatures", &c.temperatures, "the rungs' temperatures");
    key("ladder.temperature-unit", &c.temperatureUnit, "unit of the ladder's temperatures and T*");
    key("ladder.T-star", &c.tStar, "T* of the makse-kurchan measure exp(-E/T* - E_J/T_aux)");
    key("ladder.swap-every", &c.swapEvery, "steps between rounds of neighbour swaps (even and odd pairs alternate)");
    key("ladder.start", &c.start, "initial state of the replicas");
    key("ladder.hot-steps", &c.hotSteps, "steps of every replica at the highest temperature before production (hot start)");
    key("measure.sample-every", &c.sampleEvery, "steps between samples of E, E_J, T_conf per rung");
    key("measure.quench-every", &c.quenchEvery, "steps between FIRE quenches of a copy of every rung (E_inherent)");
    key("measure.quench-tolerance", &c.quenchTolerance, "force tolerance of the quench, relative to <F_n>");
    key("measure.quench-max-steps", &c.quenchMaxSteps, "FIRE steps after which a quench counts as not converged");
    key("measure.discard", &c.discard, "fraction of the production discarded from the averages (equilibration)");
    key("measure.basins", &c.basins, "the harmonic basin of every quenched minimum: backbone ln det'H, modes, rattlers, cages, stress (the flat measure's input)");
    key("sampler.c-J", &c.jammedCoefficient, "c_J of E_J = c_J sum_i |F_i|^2");
    key("sampler.friction-ratio", &c.frictionRatio, "Langevin friction gamma in units of omega_max");
    key("sampler.omega-dt", &c.omegaDt, "omega_max dt at every re-check of the time step");
    key("sampler.recheck-every", &c.recheckEvery, "steps between re-checks of the time step");
    key("sampler.seed", &c.seed, "run seed");
    key("neighbor.skin", &c.skin, "Verlet-list skin");
    return d;
}

ReplicaConfig parseReplica(int argc, const char* const argv[])
{
    return core::run::parseProgram<ReplicaConfig>(argc, argv, "replica_exchange", "--packing.from PREP.h5 --out FILE.h5 [--scene FILE] [--resume] [--section.key value ...]",
                                          [](ReplicaConfig& c) { return describe(c); }, [](const ReplicaConfig& c) { validate(c); });
}

std::vector<double> ladderTemperatures(const ReplicaConfig& c)
{
    std::string text = c.temperatures;
    for (char& ch : text)
        if (ch == ',') ch = ' ';
    std::istringstream in(text);
    std::vector<double> out;
    std::string word;
    while (in >> word) {
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(word, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != word.size())
            throw core::InputError("ladder.temperatures = '" + c.temperatures + "': '" + word + "' is not a number; allowed: " +
                                   core::run::keyOf(keyTable(), "ladder.temperatures").allowed);
        out.push_back(v);
    }
    return out;
}

void validate(const ReplicaConfig& c)
{
    require(c.checkpointInterval > 0.0 && std::isfinite(c.checkpointInterval), "run.checkpoint-interval", c.checkpointInterval);
    core::contact::Material m = c.material;
    m.friction = 0.0;
    core::contact::validate(m);
    requireWord(c.mode == "canonical" || c.mode == "makse-kurchan", "ladder.mode", c.mode);
    const std::vector<double> t = ladderTemperatures(c);
    const std::string allowed = core::run::keyOf(keyTable(), "ladder.temperatures").allowed;
    if (t.size() < 2)
        throw core::InputError("ladder.temperatures = '" + c.temperatures + "' has " + std::to_string(t.size()) +
                               " temperature(s); allowed: " + allowed);
    for (std::size_t k = 0; k < t.size(); ++k) {
        std::ostringstream msg;
        msg << "ladder.temperatures = '" << c.temperatures << "': ";
        if (!(t[k] > 0.0) || !std::isfinite(t[k])) {
            msg << "temperature " << k + 1 << " is " << t[k] << "; allowed: " << allowed;
            throw core::InputError(msg.str());
        }
        if (k > 0 && !(t[k] > t[k - 1])) {
            msg << "not sorted: temperature " << k + 1 << " (" << t[k] << ") is not above temperature " << k << " (" << t[k - 1]
                << "); allowed: " << allowed;
            throw core::InputError(msg.str());
        }
    }
    if (c.temperatureUnit != "particle-energy") {
        std::size_t used = 0;
        double u = 0.0;
        try {
            u = std::stod(c.temperatureUnit, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        requireWord(used == c.temperatureUnit.size() && u > 0.0 && std::isfinite(u), "ladder.temperature-unit", c.temperatureUnit);
    }
    require(c.tStar > 0.0 && std::isfinite(c.tStar), "ladder.T-star", c.tStar);
    require(c.swapEvery >= 1, "ladder.swap-every", static_cast<double>(c.swapEvery));
    requireWord(c.start == "cold" || c.start == "hot", "ladder.start", c.start);
    require(c.hotSteps >= 1, "ladder.hot-steps", static_cast<double>(c.hotSteps));
    require(c.steps >= 20 * c.swapEvery, "run.steps", static_cast<double>(c.steps));
    require(c.sampleEvery >= 1, "measure.sample-every", static_cast<double>(c.sampleEvery));
    if (c.quenchEvery < c.sampleEvery || c.quenchEvery % c.sampleEvery != 0)
        throw core::InputError("measure.quench-every = " + std::to_string(c.quenchEvery) + " with measure.sample-every = " +
                               std::to_string(c.sampleEvery) + "; allowed: " +
                               core::run::keyOf(keyTable(), "measure.quench-every").allowed);
    require(c.quenchTolerance > 0.0 && c.quenchTolerance < 1.0, "measure.quench-tolerance", c.quenchTolerance);
    require(c.quenchMaxSteps >= 1, "measure.quench-max-steps", static_cast<double>(c.quenchMaxSteps));
    require(c.discard >= 0.0 && c.discard < 1.0, "measure.discard", c.discard);
    require(c.basins == 0 || c.basins == 1, "measure.basins", c.basins);
    require(c.jammedCoefficient >= 0.0 && std::isfinite(c.jammedCoefficient), "sampler.c-J", c.jammedCoefficient);
    require(c.frictionRatio > 0.0 && c.frictionRatio <= 1.0, "sampler.friction-ratio", c.frictionRatio);
    require(c.omegaDt > 0.0 && c.omegaDt <= 0.5, "sampler.omega-dt", c.omegaDt);
    require(c.recheckEvery >= 1, "sampler.recheck-every", static_cast<double>(c.recheckEvery));
    require(c.skin > 0.0 && std::isfinite(c.skin), "neighbor.skin", c.skin);
    if (c.from.empty())
        throw core::InputError("packing.from is missing; allowed: " + std::string(core::run::keyOf(keyTable(), "packing.from").allowed));
    if (!std::filesystem::is_regular_file(c.from))
        throw core::InputError("packing.from = '" + c.from + "' does not exist; allowed: " +
                               core::run::keyOf(keyTable(), "packing.from").allowed);
    core::run::requireOutput(c.out, c.resume);
}

std::vector<std::pair<std::string, std::string>> resolvedKeys(const ReplicaConfig& c)
{
    ReplicaConfig copy = c;
    return core::run::resolvedKeys(describe(copy), "replica_exchange");
}

std::vector<std::pair<std::string, std::string>> replicaKeyUnits()
{
    ReplicaConfig defaults; // in the order of the description, as resolvedKeys lists them
    return core::run::keyUnits(describe(defaults), keyTable());
}

} // namespace edwards_anneal
