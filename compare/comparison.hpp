// SPDX-License-Identifier: MIT
/// Comparison: every number of one ergodicity test, computed from the inputs of both sides.
#pragma once

#include "compactivity.hpp"
#include "energy_distribution.hpp"
#include "ergodicity_test.hpp"
#include "inputs.hpp"

#include <cstdint>
#include <vector>

namespace compare {

/// Settings of the statistics (compare's command-line options).
struct ComparisonSettings {
    EnergyKind energy = EnergyKind::Elastic; ///< which energy both sides are compared on
    Index bins = 30;              ///< histogram bins
    Index blocks = 20;            ///< blocks of each shear energy series (errors, bootstrap)
    double discard = 0.0;         ///< fraction of each energy series dropped at its start (transient)
    double coverage = 0.95;       ///< central probability of the shear interval for the leaf test
    double confidence = 0.95;     ///< confidence of the verdict
    std::size_t replicas = 2000;  ///< bootstrap replicas
    std::uint64_t seed = 1;       ///< bootstrap RNG seed
};

/// The standard error of X_E when only a prefix of the (first) shear run is used.
struct PrefixError {
    double fraction;      ///< fraction of the energy series used [1]
    double time;          ///< simulated time of that prefix [s]
    double standardError; ///< bootstrap standard error of X_E [J]; NaN without a root
};

/// One leaf of the anneal and whether its E_final lies inside the shear distribution.
struct LeafVerdict {
    Leaf leaf;
    std::string source; ///< the anneal file
    bool inside;
};

struct Comparison {
    ComparisonSettings settings;
    std::vector<ShearInput> shear;
    std::vector<AnnealInput> anneal;
    EnergyDistribution distribution;   ///< of every shear series, pooled [J]
    std::vector<double> shearBlockMeans; ///< the blocks of every series [J]
    double effectiveTemperature = 0.0; ///< inverse-variance mean over the shear files [J]
    double effectiveTemperatureError = 0.0;
    std::vector<LadderPoint> ladder;   ///< E_final(T*) of all leaves [J]
    std::string curveMethod;
    Compactivity compactivity;
    Ratio ratio{};
    Verdict verdict{};
    std::vector<LeafVerdict> leaves;
    std::vector<PrefixError> compactivityErrorVsTime; ///< X_E error on prefixes 1/8 … 1 of the first shear run
    /// Where ⟨E⟩_shear lies against the ladder's means: "inside" their range (X_E exists), "above"
    /// every one (X_E beyond the hottest T*, if at all) or "below" every one.
    std::string shearEnergyPosition;
};

/// Checks that the inputs describe the same system, then computes every number.
/// @throws core::InputError for disjoint systems or too little data
Comparison compareSides(std::vector<ShearInput> shear, std::vector<AnnealInput> anneal,
                        const ComparisonSettings& settings);

} // namespace compare
