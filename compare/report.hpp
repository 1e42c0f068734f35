// SPDX-License-Identifier: MIT
/// The outputs of compare: summary.json, report.md, index.html and the gnuplot figures.
#pragma once

#include "comparison.hpp"

#include <string>

namespace compare {

/// Writes into the existing directory `dir`: summary.json, report.md, index.html, the figure data
/// (*.dat), the gnuplot script figures.gp and, by running `gnuplot figures.gp` there, the figures
/// energy_distribution.{png,svg} and energy_curve.{png,svg}.
/// @throws core::InputError if a file cannot be written or gnuplot fails
void writeReport(const Comparison& comparison, const std::string& dir, const std::string& codeVersion);

} // namespace compare
