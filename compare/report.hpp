// SPDX-License-Identifier: MIT
/// The outputs of compare: summary.json, report.md, index.html and the gnuplot figures.
#pragma once

#include "comparison.hpp"
#include "convergence.hpp"
#include "flat_measure_report.hpp"
#include "rates.hpp"

#include <optional>
#include <string>

namespace compare {

/// What the report says beyond one comparison: the control on the other energy, the convergence
/// in annealing length and the errors extrapolated to a longer study.
struct ReportContext {
    const Comparison* control = nullptr; ///< the same test on the other EnergyKind (null: not available)
    std::string controlDirectory;        ///< its full report, relative to `dir`
    std::string controlNote;             ///< why there is no control, when there is none
    const Comparison* shorter = nullptr; ///< the same ladder annealed for a shorter time (null: none given)
    const ConvergenceAssessment* convergence = nullptr; ///< against the shorter ladder and heating (null: neither given)
    double targetStrain = 0.0;           ///< extrapolate the errors to a shear run of this strain (0: no extrapolation)
    Index targetSeeds = 0;               ///< ... and to this many seeds per T* (0: as now)
    const FlatMeasureAnalysis* flat = nullptr; ///< the flat measure from the ensemble's minima (null: not computed)
    std::string flatNote;                ///< why it was not computed
    std::optional<OtherMeasure> paperMethod; ///< the Makse–Kurchan protocol's answer, beside the others
    const RateStudy* rates = nullptr;   ///< the test at other shear rates (null: one rate)
};

/// Writes into the existing directory `dir`: summary.json, report.md, index.html, the figure data
/// (*.dat), the gnuplot script figures.gp and, by running `gnuplot figures.gp` there, the figures
/// energy_distribution.{png,svg} and energy_curve.{png,svg}.
/// @throws core::InputError if a file cannot be written or gnuplot fails
void writeReport(const Comparison& comparison, const std::string& dir, const std::string& codeVersion,
                 const ReportContext& context = {});

} // namespace compare
