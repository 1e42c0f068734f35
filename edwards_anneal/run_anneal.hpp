// SPDX-License-Identifier: MIT
/// runAnneal: prepare (or load) the packing and run every path of an annealing schedule, with
/// HDF5 output, branch states shared through the file, and checkpoints.
#pragma once

#include "anneal_config.hpp"

namespace edwards_anneal {

/// Version of the layout of edwards_anneal's output (/paths, /results/paths, /prepared).
inline constexpr int kSchemaVersion = 1;

/// Runs the whole schedule; returns the exit code (0).
/// @throws core::InputError for a bad schedule or input file, core::NumericalError on a blow-up
int runAnneal(const AnnealConfig& config);

} // namespace edwards_anneal
