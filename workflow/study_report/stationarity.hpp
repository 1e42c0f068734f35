// SPDX-License-Identifier: MIT
/// Whether the measured part of a run is a steady state: the first block mean of σ_xy, P and E
/// against the mean of the others (shear_md's /results/<name>_first_block_deviation, a t with
/// n − 2 dof for a stationary run). A start-up not yet over when the measurement begins shows as a
/// deviation both significant and large; the fixed discard (grid.discard_strain) is then too
/// short for that run.
#pragma once

#include "result_file.hpp"

#include <string>
#include <vector>

namespace study {

/// A deviation counts when it exceeds this many standard errors (t with 6 dof for 8 blocks:
/// beyond 4 with probability 0.7%, so about 2% of stationary points are flagged by chance on one
/// of their three observables, and lose nothing but their data)...
constexpr double kDriftSigmas = 4.0;
/// ...and this fraction of the observable's mean (a drift smaller than that moves no verdict).
constexpr double kDriftFraction = 0.05;

/// One observable's check: its name, mean over the measured run, and first block − the others.
struct DriftCheck {
    std::string name;
    Measured mean, firstBlockDeviation;
};

/// "stationary", "not stationary (…)" naming every observable that drifts, or "not checked" when
/// none of the differences is finite (runs that predate the datasets).
std::string stationarity(const std::vector<DriftCheck>& checks);

} // namespace study
