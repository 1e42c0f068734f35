// SPDX-License-Identifier: MIT
/// The test at several shear rates: T_eff, the shear's ⟨E_IS⟩ and X/T_eff at each, the trend of
/// ln T_eff and of ln(X/T_eff) with ln γ̇ toward γ̇ → 0 (the paper's claim is for gentle shear), and
/// the verdict at the slowest rate.
#pragma once

#include "comparison.hpp"
#include "flat_measure_analysis.hpp"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace compare {

struct RateRow {
    std::string path;
    double shearRate = 0.0;      ///< [1/s]
    double inertialNumber = 0.0; ///< I = γ̇ d √(ρ/P) [1]
    double strain = 0.0;         ///< spanned by its energy series [1]
    double effectiveTemperature = 0.0, effectiveTemperatureError = 0.0; ///< [J]
    double inherentEnergy = 0.0, inherentEnergyError = 0.0;             ///< ⟨E_IS⟩_shear [J]
    Ratio inherentRatio{};       ///< X_IS/T_eff at this rate
    std::string inherentVerdict;
    double inherentCompactivity = 0.0, inherentCompactivityError = 0.0; ///< X_IS from this rate's ⟨E_IS⟩ [J]
};

/// The trend of y = ln(quantity) on x = ln γ̇ (weighted least squares, weights from the errors).
struct RateTrend {
    double slope = 0.0, slopeError = 0.0;
    Index points = 0;
};

struct RateStudy {
    std::vector<RateRow> rows;        ///< by increasing rate
    RateTrend effectiveTemperature;   ///< d ln T_eff / d ln γ̇
    RateTrend inherentRatio;          ///< d ln(X_IS/T_eff) / d ln γ̇
    /// X_IS/T_eff extrapolated to γ̇ → 0 is not attempted: with a slope consistent with 0 the
    /// slowest rate is the answer; otherwise the report gives the slope and the slowest rate.
    std::size_t slowest = 0;
};

/// One comparison per shear file (the same ensemble, the same settings), and the trends.
/// @param shearPaths shear_md outputs at different rates (inherent energies), at least 2
RateStudy studyRates(const std::vector<std::string>& shearPaths, const std::vector<AnnealInput>& ensemble, const ComparisonSettings& settings);

std::string ratesText(const RateStudy& r, const FlatMeasureAnalysis* flat, bool html);
void writeRatesJson(std::ostream& j, const RateStudy& r);

} // namespace compare
