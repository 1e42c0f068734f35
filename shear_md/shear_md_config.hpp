// SPDX-License-Identifier: MIT
/// ShearMdConfig: every option of shear_md, its defaults, and the one options description.
#pragma once

#include "core/contact/material.hpp"
#include "core/prepare/packing.hpp"

#include <boost/program_options.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace shear_md {

/// The resolved configuration of one run. SI units throughout.
struct ShearMdConfig {
    std::string scene;            ///< scene (INI) file the keys were read from, if any
    std::string out;              ///< HDF5 output file
    bool resume = false;          ///< continue `out` from its checkpoint
    bool help = false;
    bool version = false;     ///< --version
    std::string helpText;     ///< the --help page (filled when help is asked)

    std::string stages = "prepare,shear"; ///< run.stages: prepare, shear, or both
    int threads = 1;              ///< run.threads (OpenMP)
    double checkpointInterval = 300.0; ///< run.checkpoint-interval: wall seconds between checkpoints

    core::prepare::PackingSpec packing;
    core::contact::Material material;
    std::string tangentialSpring = "rescaled"; ///< contact.tangential-spring: rescaled | total-displacement
    core::prepare::Protocol protocol;
    double phi = 0.6623;          ///< packing.phi
    double expandFrom = 0.6428;   ///< packing.expand-from
    /// prepare.friction: "contact" (contact.friction throughout) or μ of the preparation alone
    std::string preparationFrictionKey = "contact";
    std::string from;             ///< packing.from: start from this prepared packing (.h5 or LAMMPS .data)
    double fromLengthUnit = 0.0;  ///< packing.from-length-unit: SI length of one LAMMPS length unit (0 = d_L)

    double inertialNumber = 1e-3; ///< shear.inertial-number
    double shearRate = 0.0;       ///< shear.rate [1/s]; 0 = from the inertial number
    double strain = 0.02;         ///< shear.strain
    double drag = 0.0;            ///< shear.drag: b [kg/s] of −b(v − γ̇ y x̂)
    double duration = 0.0;        ///< shear.duration [s]: run this long instead of to shear.strain (0 = use the strain)
    int relaxAfter = 0;           ///< shear.relax-after (0/1): stop the shear and relax with the preparation's drag
    double skin = 10e-6;          ///< neighbor.skin [m]
    double temperature = 0.0;     ///< thermostat.temperature [J]: BAOAB bath on peculiar velocities (0 = none)
    double bathFriction = 0.0;    ///< thermostat.friction γ [1/s]
    int msdFlag = 0;              ///< measure.msd (0/1): MSD along z per species, D_z
    double probeForce = 0.0;      ///< measure.probe-force f [N]: charges ±1, mobility χ_z and T_eff (0 = none)
    double maxLag = 0.0;          ///< measure.max-lag [s]: longest lag of the correlators (0 = a sixteenth of the run)
    double discardStrain = 0.0;   ///< measure.discard-strain: the start-up sheared before anything is measured (the series still record it)
    double fitFrom = 0.5;         ///< measure.fit-from: slopes fitted on lags in [fit-from·max-lag, max-lag]
    std::uint64_t chargeSeed = 1; ///< measure.charge-seed
    double switchOnForce = 0.0;   ///< measure.switch-on-force f [N]: replicas with the force switched on (0 = none)
    int switchOnRealisations = 20; ///< measure.switch-on-realisations
    double isfForce = 0.0;        ///< measure.isf-force f_k [N]: ISF route, force −f_k ε sin(kz) on replicas (0 = none)
    int isfMode = 0;              ///< measure.isf-n: k = 2πn/L_z (0 = the S(k) peak)
    int isfRealisations = 20;     ///< measure.isf-realisations
    std::string scanForces;       ///< measure.scan-forces: "f1,f2,..." [N], mobility linearity scan (empty = none)
    std::string isfScanForces;    ///< measure.isf-scan-forces: "f1,f2,..." [N], ISF amplitude scan (empty = none)
    double scanLag = 0.0;         ///< measure.scan-lag [s]: duration of each scan realisation (0 = measure.max-lag)
    int scanRealisations = 10;    ///< measure.scan-realisations: switch-on origins per force of a scan
    int inherentEvery = 0;        ///< measure.inherent-every: observations between quenches to the inherent structure (0 = none)
    int samples = 200;            ///< output.samples: observations during the shear
    double snapshotStrain = 0.0;  ///< output.snapshot-strain: strain between snapshots (0 = first and last only)
    std::string xyz;              ///< output.xyz: extended-XYZ file of the final state (optional)
    std::string lammps;           ///< output.lammps: LAMMPS data file of the final state (optional)

    bool measuresMsd() const
    {
        return msdFlag == 1 || probeForce > 0.0 || switchOnForce > 0.0 || isfForce > 0.0 || !scanForces.empty() ||
               !isfScanForces.empty();
    }
    bool measuresIsf() const { return isfForce > 0.0 || !isfScanForces.empty(); }
    bool prepareStage() const { return stages.find("prepare") != std::string::npos; }
    bool shearStage() const { return stages.find("shear") != std::string::npos; }
};

/// The options description bound to `config`: keys are section.key, the same on the command line
/// and in a scene file; the help text gives unit, default and allowed range.
boost::program_options::options_description describe(ShearMdConfig& config);

/// Parses argv (and the --scene file, which the command line overrides) into a validated config.
/// @throws core::InputError naming the key, the value and what is allowed
ShearMdConfig parse(int argc, const char* const argv[]);

/// Checks ranges that the option parser cannot; throws core::InputError naming the key.
void validate(const ShearMdConfig& config);

/// μ while the packing is made (prepare.friction; "contact" gives contact.friction).
/// @throws core::InputError when it is not a number in [0, contact.friction]
double preparationFriction(const ShearMdConfig& config);

/// The forces of a scan key ("f1,f2,..." in N), ascending.
/// @throws core::InputError naming `key` unless there are >= 2 finite forces > 0
std::vector<double> forceList(const char* key, const std::string& text);

/// Every resolved key = value (scene keys only), for the output file and the summary.
std::vector<std::pair<std::string, std::string>> resolvedKeys(const ShearMdConfig& config);
/// Unit of each key, for the output file.
std::vector<std::pair<std::string, std::string>> keyUnits();

} // namespace shear_md
