// SPDX-License-Identifier: MIT
/// ShearMdConfig: every option of shear_md, its defaults, and the one options description.
#pragma once

#include "core/contact/material.hpp"
#include "core/prepare/packing.hpp"

#include <boost/program_options.hpp>

#include <string>

namespace shear_md {

/// The resolved configuration of one run. SI units throughout.
struct ShearMdConfig {
    core::prepare::PackingSpec packing;
    core::contact::Material material;
    core::prepare::Protocol protocol;
    double phi = 0.6623;          ///< target volume fraction
    double expandFrom = 0.6428;   ///< states below this φ are made by expanding from it
    double inertialNumber = 1e-3; ///< I = γ̇ d_L √(ρ/P); used unless shearRate is set
    double shearRate = 0.0;       ///< γ̇ [1/s]; 0 means "from the inertial number"
    double strain = 0.02;         ///< strain to shear
    double drag = 0.0;            ///< drag coefficient b [kg/s] of −b c during shear (emulsions)
    double skin = 10e-6;          ///< neighbour skin [m] (0.1 d_L)
    int samples = 200;            ///< observations during the shear
    bool help = false;
};

/// The options description bound to `config`: keys are section.key, the same on the command line
/// and in a scene file; the help text gives unit, default and allowed range.
boost::program_options::options_description describe(ShearMdConfig& config);

/// Parses argv into a validated config; throws core::InputError naming the key on bad input.
ShearMdConfig parse(int argc, const char* const argv[]);

/// Checks ranges that the option parser cannot; throws core::InputError naming the key.
void validate(const ShearMdConfig& config);

} // namespace shear_md
