// SPDX-License-Identifier: MIT
/// AnnealConfig: every option of edwards_anneal, its defaults, and the one options description.
#pragma once

#include "core/contact/material.hpp"
#include "core/edwards/edwards_sampler.hpp"
#include "core/prepare/packing.hpp"

#include <boost/program_options.hpp>

#include <string>
#include <utility>
#include <vector>

namespace edwards_anneal {

/// The resolved configuration of one run. SI units, except the schedule's temperatures (in the
/// schedule's temperature unit).
struct AnnealConfig {
    std::string scene;     ///< scene (INI) file the keys were read from, if any
    std::string schedule;  ///< annealing schedule file (data/schedules/)
    std::string out;       ///< HDF5 output file
    bool resume = false;
    bool help = false;
    bool version = false;     ///< --version
    std::string helpText;     ///< the --help page (filled when help is asked)

    double checkpointInterval = 300.0; ///< run.checkpoint-interval [s of wall time]
    core::prepare::PackingSpec packing{200, 50e-6, 0.818, 0.5, 0.25, 1};
    core::contact::Material material;
    core::prepare::Protocol protocol;
    double phi = 0.66;               ///< packing.phi
    std::string from;                ///< packing.from: a file with /prepared (shear_md run.stages=prepare or an earlier run)

    double jammedCoefficient = 0.0;  ///< sampler.c-J [m/N]; 0: 1/⟨k_n⟩ of the prepared packing
    double frictionRatio = 0.004;    ///< sampler.friction-ratio γ/ω_max
    double omegaDt = 0.2;            ///< sampler.omega-dt
    core::Index recheckEvery = 500;  ///< sampler.recheck-every
    std::uint64_t seed = 1;          ///< sampler.seed: run seed of the Langevin noise
    double skin = 5e-6;              ///< neighbor.skin [m]
    double minimumTolerance = 1e-6;  ///< minimum.tolerance: eigenvalues above −tol·λ_max count as ≥ 0
};

boost::program_options::options_description describe(AnnealConfig& config);

/// Parses argv (and the --scene file, which the command line overrides) into a validated config.
/// @throws core::InputError naming the key, the value and what is allowed
AnnealConfig parse(int argc, const char* const argv[]);

void validate(const AnnealConfig& config);

std::vector<std::pair<std::string, std::string>> resolvedKeys(const AnnealConfig& config);
std::vector<std::pair<std::string, std::string>> keyUnits();

} // namespace edwards_anneal
