// SPDX-License-Identifier: MIT
/// The report's first answer: the flat (Edwards) measure, the paper's, beside the thermal
/// inherent-structure ensemble and the Makse–Kurchan protocol, each under its own name; and the
/// flat measure's own sections (diagnostics, ln det′H against E, the stress of both sides).
#pragma once

#include "comparison.hpp"
#include "flat_measure_analysis.hpp"

#include <optional>
#include <ostream>
#include <string>

namespace compare {

/// Another measure's answer, from its own compare report (summary.json).
struct OtherMeasure {
    std::string name;         ///< e.g. "Makse–Kurchan protocol (the paper's method)"
    std::string directory;    ///< its report, relative to this one
    double compactivity = 0.0, compactivityError = 0.0; ///< [J]
    double ratio = 0.0, ratioError = 0.0;
    std::string verdict;      ///< consistent / inconsistent / undetermined
    std::string convergence;  ///< its convergence verdict ("" when not checked)
};

/// Reads X_E, the ratio, the verdict and the convergence verdict of a compare summary.json (Boost.PropertyTree).
/// @throws core::InputError naming the file when it cannot be read or lacks a key
OtherMeasure readMeasureSummary(const std::string& path, const std::string& name, const std::string& directory);

/// The flat measure's X_E/T_eff and verdict (NaN and "not determined" when it is not determined).
struct FlatVerdict {
    Ratio ratio{};
    Verdict verdict{};
    bool determined = false;
};
FlatVerdict flatVerdict(const FlatMeasureAnalysis& flat, const Comparison& c);

/// The opening paragraph and the side-by-side table of the measures.
std::string measuresText(const Comparison& c, const FlatMeasureAnalysis* flat, const std::string& flatNote,
                         const std::optional<OtherMeasure>& paperMethod, bool html);
/// The flat measure's sections: the reweighting's diagnostics, ln det′H against E and what it does
/// to X, and the stress of the shear's inherent structures against the ensemble's.
std::string flatMeasureSections(const Comparison& c, const FlatMeasureAnalysis& flat, bool html);
/// "flat_measure" and "measures" of summary.json (each a line ending with ",\n").
void writeFlatMeasureJson(std::ostream& j, const Comparison& c, const FlatMeasureAnalysis* flat, const std::string& flatNote,
                          const std::optional<OtherMeasure>& paperMethod);
/// The terminal's line for the flat measure.
std::string flatMeasureLine(const Comparison& c, const FlatMeasureAnalysis* flat, const std::string& flatNote);

} // namespace compare
