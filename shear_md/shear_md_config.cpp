// SPDX-License-Identifier: MIT
/// ShearMdConfig: option description, scene-file parsing and validation.
#include "shear_md_config.hpp"

#include "core/run/options.hpp"
#include "core/run/shared_keys.hpp"
#include "core/version.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

namespace po = boost::program_options;

namespace shear_md {

namespace {

const std::vector<core::run::KeySpec>& keyTable()
{
    // its own keys, then the shared ones (core/run/shared_keys.hpp)
    static const std::vector<core::run::KeySpec> keys = core::run::withShared({
        {"run.stages", "", "prepare, shear, or prepare,shear"},
        {"run.threads", "", "1 to 256"},
        {"run.checkpoint-interval", "s", "> 0 (wall-clock seconds)"},
        {"contact.friction", "", ">= 0 (0 selects the frictionless law, no tangential history)"},
        {"contact.damping-ratio", "", "0 <= zeta < 1"},
        {"contact.tangential-spring", "", "rescaled (LAMMPS mindlin_rescale/force) or total-displacement (LAMMPS mindlin)"},
        {"packing.phi", "", "insertion-phi < phi <= 0.80"},
        {"packing.expand-from", "", "0 < phi <= 0.80"},
        {"packing.from", "", "an existing .h5 (from run.stages=prepare) or LAMMPS .data file"},
        {"packing.from-length-unit", "m", ">= 0 (0: one LAMMPS length unit is d_L)"},
        {"prepare.expansion-step", "", "0 < dphi <= 0.05"},
        {"prepare.friction", "", "contact (contact.friction throughout) or a number 0 <= mu <= contact.friction"},
        {"shear.inertial-number", "", ">= 0; sets the rate when shear.rate = 0 (0 with shear.rate = 0: no shear)"},
        {"shear.rate", "1/s", ">= 0 (0: from the inertial number)"},
        {"shear.strain", "", "> 0, or 0 with shear.duration > 0"},
        {"shear.drag", "kg/s", ">= 0"},
        {"shear.duration", "s", ">= 0 (0: run to shear.strain; needed when there is no shear)"},
        {"shear.relax-after", "", "0 or 1 (1 needs the shear stage)"},
        {"thermostat.temperature", "J", ">= 0 (0: no thermostat)"},
        {"thermostat.friction", "1/s", "> 0 when thermostat.temperature > 0"},
        {"measure.msd", "", "0 or 1"},
        {"measure.probe-force", "N", ">= 0 (0: no probe force, no charges)"},
        {"measure.max-lag", "s", ">= 0 (0: a sixteenth of the measured run)"},
        {"measure.discard-strain", "", ">= 0 and below shear.strain (needs shear.strain)"},
        {"measure.fit-from", "", "0 <= fraction < 1"},
        {"measure.charge-seed", "", "any unsigned integer"},
        {"measure.switch-on-force", "N", ">= 0 (0: none); not together with measure.probe-force"},
        {"measure.switch-on-realisations", "", ">= 2"},
        {"measure.isf-force", "N", ">= 0 (0: none); not together with measure.probe-force"},
        {"measure.isf-n", "", ">= 0 (0: the peak of S(k_z) over commensurate k)"},
        {"measure.isf-realisations", "", ">= 2"},
        {"measure.scan-forces", "N", "empty, or >= 2 comma-separated forces > 0"},
        {"measure.isf-scan-forces", "N", "empty, or >= 2 comma-separated forces > 0"},
        {"measure.scan-realisations", "", ">= 2"},
        {"measure.scan-lag", "s", ">= 0 (0: measure.max-lag)"},
        {"measure.inherent-every", "", ">= 0 observations between quenches (0: none); frictionless scenes only"},
        {"neighbor.skin", "m", "> 0"},
        {"output.samples", "", ">= 10"},
        {"output.snapshot-strain", "", ">= 0 (0: first and last state only)"},
        {"output.xyz", "", "a writable path, or empty"},
        {"output.lammps", "", "a writable path, or empty (atom_style sphere, units of packing.from-length-unit)"},
    }, {&core::run::materialKeys(), &core::run::packingKeys()});
    return keys;
}

const core::run::KeySpec& keyOf(const std::string& name) { return core::run::keyOf(keyTable(), name); }

std::string helpText(const char* name, const char* what) { return core::run::helpText(keyTable(), name, what); }

void require(bool ok, const char* key, double value) { core::requireInRange(ok, key, value, keyOf(key).allowed); }

} // namespace

po::options_description describe(ShearMdConfig& c)
{
    po::options_description d("shear_md options: every key is also a scene-file key ([section] key = value);\nthe command line wins over the scene");
    const auto key = [&](const char* name, auto* target, const char* what) {
        d.add_options()(name, core::run::defaulted(target), helpText(name, what).c_str());
    };
    key("run.stages", &c.stages, "stages to run");
    key("run.threads", &c.threads, "OpenMP threads of the pair loop");
    key("run.checkpoint-interval", &c.checkpointInterval, "wall time between checkpoints");
    core::run::describeParticleKeys(d, c.packing);
    core::run::describeMaterialKeys(d, c.material);
    key("contact.friction", &c.material.friction, "Coulomb friction coefficient mu");
    key("contact.damping-ratio", &c.material.dampingRatio, "normal damping ratio zeta");
    key("contact.tangential-spring", &c.tangentialSpring,
        "Mindlin spring form: force history rescaled with the contact radius on unloading (never creates energy), "
        "or the accumulated tangential displacement");
    key("packing.phi", &c.phi, "target volume fraction");
    key("packing.expand-from", &c.expandFrom, "states below this phi are made by expanding a packing compressed to it");
    core::run::describeInsertionKeys(d, c.packing);
    key("packing.from", &c.from, "start from this prepared packing instead of preparing one");
    key("packing.from-length-unit", &c.fromLengthUnit, "SI length of one LAMMPS length unit");
    core::run::describePreparationKeys(d, c.protocol);
    key("prepare.expansion-step", &c.protocol.expansionStep, "phi decrement per expansion step");
    key("prepare.friction", &c.preparationFrictionKey,
        "Coulomb mu while the packing is made; the shear uses contact.friction. 0 compresses frictionless and "
        "switches friction on at the target phi, so frictional states below frictional jamming exist");
    key("shear.inertial-number", &c.inertialNumber, "inertial number I = rate d_L sqrt(rho/P)");
    key("shear.rate", &c.shearRate, "shear rate");
    key("shear.strain", &c.strain, "strain to shear");
    key("shear.drag", &c.drag, "drag coefficient b of the force -b(v - rate y x)");
    key("shear.duration", &c.duration, "duration of the shear stage instead of a strain");
    key("shear.relax-after", &c.relaxAfter,
        "1: after the shear and its results, stop the flow (rate 0, peculiar velocities kept), remove the probe force and "
        "the bath, switch on the preparation's drag m_L/(prepare.damping-time tau) and relax as the preparation does; "
        "writes /results/relaxed/* (a packing without a yield stress loses its shear stress)");
    key("thermostat.temperature", &c.temperature, "temperature of a Langevin bath on peculiar velocities");
    key("thermostat.friction", &c.bathFriction, "friction rate of the bath");
    d.add_options()("measure.msd", core::run::defaulted(&c.msdFlag), helpText("measure.msd", "measure the MSD along z and D_z per species").c_str());
    key("measure.probe-force", &c.probeForce, "probe force f on each particle, +-f along z (mobility, T_eff)");
    key("measure.max-lag", &c.maxLag, "longest lag of the MSD and AD");
    key("measure.discard-strain", &c.discardStrain, "strain of the start-up: the measurements (correlators, switch-on and ISF realisations, block averages, error-against-time prefixes, E_IS blocks) start after it; the series record it");
    key("measure.fit-from", &c.fitFrom, "start of the slope-fit window, as a fraction of max-lag");
    key("measure.charge-seed", &c.chargeSeed, "seed of the probe charges");
    key("measure.switch-on-force", &c.switchOnForce, "force of the switch-on protocol, on replicas of the unperturbed run");
    key("measure.switch-on-realisations", &c.switchOnRealisations, "number of switch-on realisations");
    key("measure.isf-force", &c.isfForce, "force amplitude f_k of the ISF perturbation -f_k eps sin(k z)");
    key("measure.isf-n", &c.isfMode, "wave number index n of k = 2 pi n / L_z");
    key("measure.isf-realisations", &c.isfRealisations, "number of ISF switch-on realisations");
    key("measure.scan-forces", &c.scanForces, "forces of the mobility linear-response scan; the largest linear one is used unless a force is given");
    key("measure.isf-scan-forces", &c.isfScanForces, "amplitudes of the ISF linear-response scan; the largest linear one is used unless measure.isf-force is given");
    key("measure.scan-realisations", &c.scanRealisations, "switch-on origins per force of a scan");
    key("measure.scan-lag", &c.scanLag, "duration of each scan realisation; the response R(t)/f is compared at its end");
    key("measure.inherent-every", &c.inherentEvery, "observations between FIRE quenches of a copy of the state to its inherent structure (E at the minimum below)");
    key("neighbor.skin", &c.skin, "Verlet-list skin");
    key("output.samples", &c.samples, "observations during the shear");
    key("output.snapshot-strain", &c.snapshotStrain, "strain between particle snapshots");
    key("output.xyz", &c.xyz, "extended-XYZ file of the final state");
    key("output.lammps", &c.lammps, "LAMMPS data file of the final state");
    return d;
}

ShearMdConfig parse(int argc, const char* const argv[])
{
    return core::run::parseProgram<ShearMdConfig>(argc, argv, "shear_md", "[--scene FILE] --out FILE.h5 [--resume] [--section.key value ...]",
                                          [](ShearMdConfig& c) { return describe(c); }, [](const ShearMdConfig& c) { validate(c); });
}

double preparationFriction(const ShearMdConfig& c)
{
    if (c.preparationFrictionKey == "contact") return c.material.friction;
    std::size_t used = 0;
    double mu = std::numeric_limits<double>::quiet_NaN();
    try {
        mu = std::stod(c.preparationFrictionKey, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != c.preparationFrictionKey.size() || !(mu >= 0.0 && mu <= c.material.friction))
        throw core::InputError("prepare.friction = '" + c.preparationFrictionKey + "' with contact.friction = " +
                               core::run::asWritten(c.material.friction) + "; allowed: " + keyOf("prepare.friction").allowed);
    return mu;
}

void validate(const ShearMdConfig& c)
{
    if (!c.prepareStage() && !c.shearStage())
        throw core::InputError("run.stages = '" + c.stages + "'; allowed: " + keyOf("run.stages").allowed);
    {
        std::string rest = c.stages;
        for (const char* word : {"prepare", "shear", ","}) {
            for (auto pos = rest.find(word); pos != std::string::npos; pos = rest.find(word)) rest.erase(pos, std::strlen(word));
        }
        if (!rest.empty())
            throw core::InputError("run.stages = '" + c.stages + "'; allowed: " + keyOf("run.stages").allowed);
    }
    require(c.threads >= 1 && c.threads <= 256, "run.threads", c.threads);
    if (c.threads > 1 && !core::builtWithOpenMP())
        throw core::InputError("run.threads = " + std::to_string(c.threads) +
                               "; this build has no OpenMP, so the only allowed value is 1 (rebuild with OpenMP for threads)");
    require(c.checkpointInterval > 0.0 && std::isfinite(c.checkpointInterval), "run.checkpoint-interval", c.checkpointInterval);
    core::prepare::validate(c.packing);
    core::contact::validate(c.material);
    if (c.tangentialSpring != "rescaled" && c.tangentialSpring != "total-displacement")
        throw core::InputError("contact.tangential-spring = '" + c.tangentialSpring + "'; allowed: " +
                               keyOf("contact.tangential-spring").allowed);
    (void)preparationFriction(c);
    require(c.phi > c.packing.insertionPhi && c.phi <= 0.80, "packing.phi", c.phi);
    require(c.expandFrom > 0.0 && c.expandFrom <= 0.80, "packing.expand-from", c.expandFrom);
    require(c.fromLengthUnit >= 0.0 && std::isfinite(c.fromLengthUnit), "packing.from-length-unit", c.fromLengthUnit);
    if (!c.from.empty() && !std::filesystem::is_regular_file(c.from))
        throw core::InputError("packing.from = '" + c.from + "' does not exist; allowed: " + keyOf("packing.from").allowed);
    if (c.from.empty() && !c.prepareStage())
        throw core::InputError("run.stages = '" + c.stages + "' without a prepare stage needs packing.from (a prepared packing)");
    require(c.protocol.compressionTime > 0.0 && std::isfinite(c.protocol.compressionTime), "prepare.compression-time", c.protocol.compressionTime);
    require(c.protocol.dampingTime > 0.0 && std::isfinite(c.protocol.dampingTime), "prepare.damping-time", c.protocol.dampingTime);
    require(c.protocol.minRelaxationTime >= 0.0 && std::isfinite(c.protocol.minRelaxationTime), "prepare.min-relaxation-time", c.protocol.minRelaxationTime);
    require(c.protocol.maxRelaxationTime >= c.protocol.minRelaxationTime && std::isfinite(c.protocol.maxRelaxationTime), "prepare.max-relaxation-time", c.protocol.maxRelaxationTime);
    require(c.protocol.expansionStep > 0.0 && c.protocol.expansionStep <= 0.05, "prepare.expansion-step", c.protocol.expansionStep);
    require(c.inertialNumber >= 0.0 && std::isfinite(c.inertialNumber), "shear.inertial-number", c.inertialNumber);
    require(c.duration >= 0.0 && std::isfinite(c.duration), "shear.duration", c.duration);
    require(c.relaxAfter == 0 || c.relaxAfter == 1, "shear.relax-after", c.relaxAfter);
    if (c.relaxAfter == 1 && !c.shearStage())
        throw core::InputError("shear.relax-after = 1 with run.stages = '" + c.stages + "': the relaxation follows the shear; "
                               "allowed: " + keyOf("shear.relax-after").allowed);
    if (c.inertialNumber == 0.0 && c.shearRate == 0.0 && c.duration == 0.0 && c.shearStage())
        throw core::InputError("shear.inertial-number = 0 and shear.rate = 0 (no shear) need shear.duration > 0");
    require(c.temperature >= 0.0 && std::isfinite(c.temperature), "thermostat.temperature", c.temperature);
    require(c.temperature == 0.0 || (c.bathFriction > 0.0 && std::isfinite(c.bathFriction)), "thermostat.friction", c.bathFriction);
    require(c.msdFlag == 0 || c.msdFlag == 1, "measure.msd", c.msdFlag);
    require(c.probeForce >= 0.0 && std::isfinite(c.probeForce), "measure.probe-force", c.probeForce);
    require(c.maxLag >= 0.0 && std::isfinite(c.maxLag), "measure.max-lag", c.maxLag);
    require(c.discardStrain >= 0.0 && std::isfinite(c.discardStrain) && (c.discardStrain == 0.0 || (c.duration == 0.0 && c.discardStrain < c.strain)),
            "measure.discard-strain", c.discardStrain);
    require(c.fitFrom >= 0.0 && c.fitFrom < 1.0, "measure.fit-from", c.fitFrom);
    require(c.switchOnForce >= 0.0 && std::isfinite(c.switchOnForce), "measure.switch-on-force", c.switchOnForce);
    require(c.switchOnRealisations >= 2, "measure.switch-on-realisations", c.switchOnRealisations);
    require(c.isfForce >= 0.0 && std::isfinite(c.isfForce), "measure.isf-force", c.isfForce);
    require(c.isfMode >= 0, "measure.isf-n", c.isfMode);
    require(c.isfRealisations >= 2, "measure.isf-realisations", c.isfRealisations);
    require(c.scanRealisations >= 2, "measure.scan-realisations", c.scanRealisations);
    require(c.scanLag >= 0.0 && std::isfinite(c.scanLag), "measure.scan-lag", c.scanLag);
    require(c.inherentEvery >= 0, "measure.inherent-every", c.inherentEvery);
    if (c.inherentEvery > 0 && c.material.friction > 0.0)
        throw core::InputError("measure.inherent-every needs a frictionless scene (contact.friction = 0): with friction the minimum of E "
                               "is not the mechanically stable state");
    if (!c.scanForces.empty()) forceList("measure.scan-forces", c.scanForces);
    if (!c.isfScanForces.empty()) forceList("measure.isf-scan-forces", c.isfScanForces);
    if (c.measuresIsf() && c.probeForce > 0.0)
        throw core::InputError("measure.isf-force (or isf-scan-forces) needs an unperturbed main run: it cannot be combined with measure.probe-force");
    if (c.switchOnForce > 0.0 && c.probeForce > 0.0)
        throw core::InputError("measure.switch-on-force needs an unperturbed main run: it cannot be combined with measure.probe-force");
    require(c.shearRate >= 0.0 && std::isfinite(c.shearRate), "shear.rate", c.shearRate);
    require(c.strain >= 0.0 && std::isfinite(c.strain), "shear.strain", c.strain);
    if (c.shearStage() && c.strain == 0.0 && c.duration == 0.0)
        throw core::InputError(std::string("shear.strain = 0 and shear.duration = 0: the shear stage would take no step and measure nothing; "
                               "allowed: ") + keyOf("shear.strain").allowed);
    require(c.drag >= 0.0 && std::isfinite(c.drag), "shear.drag", c.drag);
    require(c.skin > 0.0 && std::isfinite(c.skin), "neighbor.skin", c.skin);
    require(c.samples >= 10, "output.samples", c.samples);
    require(c.snapshotStrain >= 0.0 && std::isfinite(c.snapshotStrain), "output.snapshot-strain", c.snapshotStrain);
    core::run::requireOutput(c.out, c.resume);
}

std::vector<double> forceList(const char* key, const std::string& text)
{
    std::vector<double> forces;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        std::size_t used = 0;
        double f = std::numeric_limits<double>::quiet_NaN();
        try {
            f = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos || !(f > 0.0) || !std::isfinite(f))
            throw core::InputError(std::string(key) + " = '" + text + "': '" + item + "' is not a force > 0; allowed: " +
                                   keyOf(key).allowed);
        forces.push_back(f);
    }
    if (forces.size() < 2)
        throw core::InputError(std::string(key) + " = '" + text + "'; allowed: " + keyOf(key).allowed);
    std::sort(forces.begin(), forces.end());
    return forces;
}

std::vector<std::pair<std::string, std::string>> resolvedKeys(const ShearMdConfig& c)
{
    // describe() makes the current values the defaults: parsing an empty command line then
    // yields every key with its resolved value, in the order of the description.
    ShearMdConfig copy = c;
    return core::run::resolvedKeys(describe(copy), "shear_md");
}

std::vector<std::pair<std::string, std::string>> keyUnits()
{
    ShearMdConfig defaults; // in the order of the description, as resolvedKeys lists them
    return core::run::keyUnits(describe(defaults), keyTable());
}

} // namespace shear_md
