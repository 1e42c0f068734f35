// SPDX-License-Identifier: MIT
/// AnnealConfig: option description, scene-file parsing and validation.
#include "anneal_config.hpp"

#include "core/run/options.hpp"
#include "core/run/shared_keys.hpp"

#include <cmath>
#include <filesystem>

namespace po = boost::program_options;

namespace edwards_anneal {

namespace {

const std::vector<core::run::KeySpec>& keyTable()
{
    // its own keys, then the shared ones (core/run/shared_keys.hpp)
    static const std::vector<core::run::KeySpec> keys = core::run::withShared({
        {"run.checkpoint-interval", "s", "> 0 (wall-clock seconds)"},
        {"contact.damping-ratio", "", "0 <= zeta < 1 (preparation only: the landscape has no damping)"},
        {"packing.phi", "", "insertion-phi < phi <= 0.80 (jammed: the sampler needs contacts)"},
        {"packing.from", "", "an existing .h5 with /prepared (shear_md run.stages=prepare, or edwards_anneal output)"},
        {"sampler.c-J", "m/N", ">= 0 (0: 1/<k_n> of the prepared packing, so E_J ~ E)"},
        {"sampler.friction-ratio", "", "0 < gamma/omega_max <= 1"},
        {"sampler.omega-dt", "", "0 < omega_max dt <= 0.5"},
        {"sampler.recheck-every", "", ">= 1 (steps between re-checks of dt)"},
        {"sampler.seed", "", "any unsigned integer (run seed of the Langevin noise)"},
        {"neighbor.skin", "m", "> 0"},
        {"minimum.tolerance", "", "0 < tol < 1 (Hessian eigenvalues above -tol lambda_max count as >= 0)"},
    }, {&core::run::materialKeys(), &core::run::packingKeys()});
    return keys;
}

void require(bool ok, const char* key, double value)
{
    core::requireInRange(ok, key, value, core::run::keyOf(keyTable(), key).allowed);
}

} // namespace

po::options_description describe(AnnealConfig& c)
{
    po::options_description d("edwards_anneal options: every key is also a scene-file key ([section] key = value);\nthe command line wins over the scene");
    const auto key = [&](const char* name, auto* target, const char* what) {
        d.add_options()(name, core::run::defaulted(target), core::run::helpText(keyTable(), name, what).c_str());
    };
    key("run.checkpoint-interval", &c.checkpointInterval, "wall time between checkpoints");
    core::run::describeParticleKeys(d, c.packing);
    core::run::describeMaterialKeys(d, c.material);
    key("contact.damping-ratio", &c.material.dampingRatio, "normal damping ratio zeta of the preparation");
    key("packing.phi", &c.phi, "target volume fraction");
    core::run::describeInsertionKeys(d, c.packing);
    key("packing.from", &c.from, "start from this prepared packing instead of preparing one");
    core::run::describePreparationKeys(d, c.protocol);
    key("sampler.c-J", &c.jammedCoefficient, "c_J of E_J = c_J sum_i |F_i|^2");
    key("sampler.friction-ratio", &c.frictionRatio, "Langevin friction gamma in units of omega_max of U");
    key("sampler.omega-dt", &c.omegaDt, "omega_max dt at every re-check of the time step");
    key("sampler.recheck-every", &c.recheckEvery, "steps between re-checks of the time step");
    key("sampler.seed", &c.seed, "run seed of the Langevin noise (mixed with each path's name and seed)");
    key("neighbor.skin", &c.skin, "Verlet-list skin");
    key("minimum.tolerance", &c.minimumTolerance, "relative tolerance of the minimum test");
    return d;
}

AnnealConfig parse(int argc, const char* const argv[])
{
    return core::run::parseProgram<AnnealConfig>(argc, argv, "edwards_anneal", "--schedule FILE --out FILE.h5 [--scene FILE] [--resume] [--section.key value ...]",
                                          [](AnnealConfig& c) { return describe(c); }, [](const AnnealConfig& c) { validate(c); },
                                          [](po::options_description& cli, AnnealConfig& c) {
                                              cli.add_options()("schedule", po::value(&c.schedule),
                                                                "annealing schedule file (data/schedules/*.ini)");
                                          });
}

void validate(const AnnealConfig& c)
{
    require(c.checkpointInterval > 0.0 && std::isfinite(c.checkpointInterval), "run.checkpoint-interval", c.checkpointInterval);
    core::prepare::validate(c.packing);
    core::contact::Material m = c.material;
    m.friction = 0.0;
    core::contact::validate(m);
    require(c.phi > c.packing.insertionPhi && c.phi <= 0.80, "packing.phi", c.phi);
    if (!c.from.empty() && !std::filesystem::is_regular_file(c.from))
        throw core::InputError("packing.from = '" + c.from + "' does not exist; allowed: " +
                               core::run::keyOf(keyTable(), "packing.from").allowed);
    require(c.protocol.compressionTime > 0.0 && std::isfinite(c.protocol.compressionTime), "prepare.compression-time", c.protocol.compressionTime);
    require(c.protocol.dampingTime > 0.0 && std::isfinite(c.protocol.dampingTime), "prepare.damping-time", c.protocol.dampingTime);
    require(c.protocol.minRelaxationTime >= 0.0 && std::isfinite(c.protocol.minRelaxationTime), "prepare.min-relaxation-time", c.protocol.minRelaxationTime);
    require(c.protocol.maxRelaxationTime >= c.protocol.minRelaxationTime && std::isfinite(c.protocol.maxRelaxationTime), "prepare.max-relaxation-time", c.protocol.maxRelaxationTime);
    require(c.jammedCoefficient >= 0.0 && std::isfinite(c.jammedCoefficient), "sampler.c-J", c.jammedCoefficient);
    require(c.frictionRatio > 0.0 && c.frictionRatio <= 1.0, "sampler.friction-ratio", c.frictionRatio);
    require(c.omegaDt > 0.0 && c.omegaDt <= 0.5, "sampler.omega-dt", c.omegaDt);
    require(c.recheckEvery >= 1, "sampler.recheck-every", static_cast<double>(c.recheckEvery));
    require(c.skin > 0.0 && std::isfinite(c.skin), "neighbor.skin", c.skin);
    require(c.minimumTolerance > 0.0 && c.minimumTolerance < 1.0, "minimum.tolerance", c.minimumTolerance);
    if (c.schedule.empty()) throw core::InputError("--schedule is missing: give an annealing schedule (data/schedules/*.ini)");
    core::run::requireOutput(c.out, c.resume);
}

std::vector<std::pair<std::string, std::string>> resolvedKeys(const AnnealConfig& c)
{
    AnnealConfig copy = c;
    return core::run::resolvedKeys(describe(copy), "edwards_anneal");
}

std::vector<std::pair<std::string, std::string>> keyUnits()
{
    AnnealConfig defaults; // in the order of the description, as resolvedKeys lists them
    return core::run::keyUnits(describe(defaults), keyTable());
}

} // namespace edwards_anneal
