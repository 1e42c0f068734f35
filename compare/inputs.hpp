// SPDX-License-Identifier: MIT
/// Readers of the two sides of the ergodicity test: shear_md's T_eff and energy series, and
/// edwards_anneal's leaves, with the checks that they describe the same system.
#pragma once

#include "compactivity.hpp"

#include "core/types.hpp"

#include <string>
#include <vector>

namespace compare {

/// What compare takes from one shear_md output (README "shear_md", results contract).
struct ShearInput {
    std::string path;
    std::string codeVersion;
    core::Index particles = 0;
    double phi = 0.0;                     ///< volume fraction [1]
    std::string effectiveTemperatureName; ///< "all/T_eff" or "all/T_eff_switch_on"
    double effectiveTemperature = 0.0;    ///< T_eff [J]
    double effectiveTemperatureError = 0.0; ///< its standard error [J]
    std::vector<double> energy;           ///< /observables/elastic_energy/value [J]
    std::vector<double> time;             ///< its sampling times [s]
    std::vector<double> prefixTime;       ///< /results/error_vs_time/time: run-time prefixes [s] (may be empty)
    std::vector<double> prefixEffectiveTemperatureError; ///< T_eff_err on each prefix [J]
};

/// E along one annealing path (edwards_anneal /paths/<name>/{T_aux,E}/value), for the paper's
/// annealing figure.
struct AnnealPath {
    std::string name;
    std::vector<double> auxiliaryTemperature; ///< T_aux at each sample [J]
    std::vector<double> energy;               ///< E at each sample [J]
};

/// What compare takes from one edwards_anneal output.
struct AnnealInput {
    std::string path;
    std::string codeVersion;
    core::Index particles = 0;
    double phi = 0.0;               ///< volume fraction of the prepared packing [1]
    double temperatureUnit = 0.0;   ///< the schedule's temperature unit [J]
    std::vector<Leaf> leaves;       ///< every path with attribute leaf = 1
    std::vector<AnnealPath> paths;  ///< every path (leaves and branches) with its E series
};

/// @throws core::InputError naming the file: not HDF5, `program` ≠ shear_md, an unknown
///         schema_version, no T_eff (neither all/T_eff nor all/T_eff_switch_on), no energy series
ShearInput readShear(const std::string& path);
/// @throws core::InputError naming the file: not HDF5, `program` ≠ edwards_anneal, an unknown
///         schema_version, no /results/paths or no leaf
AnnealInput readAnneal(const std::string& path);

/// @throws core::InputError when two inputs differ in particle count or in φ (by more than 1e-3
///         absolute: the packing protocol stops within 1e-4 of its target)
void checkSameSystem(const std::vector<ShearInput>& shear, const std::vector<AnnealInput>& anneal);

} // namespace compare
