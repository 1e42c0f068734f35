// SPDX-License-Identifier: MIT
/// ReplicaConfig: every option of replica_exchange, its defaults, and the one options description.
#pragma once

#include "core/contact/material.hpp"
#include "core/types.hpp"

#include <boost/program_options.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace edwards_anneal {

/// The resolved configuration of one replica-exchange run. SI units, except the ladder's
/// temperatures and T* (in units of ladder.temperature-unit).
struct ReplicaConfig {
    std::string scene; ///< scene (INI) file the keys were read from, if any
    std::string out;   ///< HDF5 output file
    bool resume = false;
    bool help = false;
    bool version = false;     ///< --version
    std::string helpText;     ///< the --help page (filled when help is asked)

    double checkpointInterval = 300.0; ///< run.checkpoint-interval [s of wall time]
    core::Index steps = 100000;        ///< run.steps: production steps of every replica
    core::contact::Material material;
    std::string from; ///< packing.from: a file with /prepared

    std::string mode = "canonical";                  ///< ladder.mode: canonical | makse-kurchan
    std::string temperatures = "1 2 4";              ///< ladder.temperatures, whitespace- or comma-separated
    std::string temperatureUnit = "particle-energy"; ///< ladder.temperature-unit: particle-energy | an energy in J
    double tStar = 1.0;                              ///< ladder.T-star (makse-kurchan)
    core::Index swapEvery = 100;                     ///< ladder.swap-every [steps]
    std::string start = "cold";                      ///< ladder.start: cold (the packing) | hot
    core::Index hotSteps = 20000;                    ///< ladder.hot-steps: steps at the top T before production (hot)

    core::Index sampleEvery = 100;     ///< measure.sample-every [steps]
    core::Index quenchEvery = 5000;    ///< measure.quench-every [steps]
    double quenchTolerance = 1e-9;     ///< measure.quench-tolerance: max|F| < tol ⟨F_n⟩
    core::Index quenchMaxSteps = 20000; ///< measure.quench-max-steps
    int basins = 1;                    ///< measure.basins: the Hessian, cages and stress of every quenched minimum (the flat measure's input)
    double discard = 0.2;              ///< measure.discard: fraction of the production dropped from averages

    double jammedCoefficient = 0.0; ///< sampler.c-J [m/N] (makse-kurchan); 0: 1/⟨k_n⟩
    double frictionRatio = 0.01;    ///< sampler.friction-ratio γ/ω_max
    double omegaDt = 0.2;           ///< sampler.omega-dt
    core::Index recheckEvery = 500; ///< sampler.recheck-every
    std::uint64_t seed = 1;         ///< sampler.seed: run seed (noise of every replica, swap acceptance)
    double skin = 5e-6;             ///< neighbor.skin [m]
};

boost::program_options::options_description describe(ReplicaConfig& config);

/// Parses argv (and the --scene file, which the command line overrides) into a validated config.
/// @throws core::InputError naming the key, the value and what is allowed
ReplicaConfig parseReplica(int argc, const char* const argv[]);

void validate(const ReplicaConfig& config);

/// The ladder's temperatures as numbers (in the temperature unit), in the order given.
/// @throws core::InputError naming ladder.temperatures when an entry is not a number
std::vector<double> ladderTemperatures(const ReplicaConfig& config);

std::vector<std::pair<std::string, std::string>> resolvedKeys(const ReplicaConfig& config);
std::vector<std::pair<std::string, std::string>> replicaKeyUnits();

} // namespace edwards_anneal
