// SPDX-License-Identifier: MIT
/// Diagnostics of a set of importance weights given by their logarithms: whether a reweighted
/// average can be trusted.
///
/// Why three numbers: the Kish effective sample size says how many samples carry the average; the
/// largest weight's share says whether one sample decides it; the Pareto tail index k̂ of the
/// largest weights (Vehtari, Simpson, Gelman, Yao & Gabry, "Pareto smoothed importance sampling",
/// JMLR 25, 1 (2024)) says whether the weights' variance exists at all (k̂ ≥ ½: infinite variance;
/// k̂ ≥ 0.7: the estimate is unreliable at any practical sample size). A heavy tail can hide behind
/// a fine-looking ESS, so all three are reported and all three gate a verdict.
#pragma once

#include "core/types.hpp"

#include <span>
#include <string>

namespace core::observe {

struct ImportanceDiagnostics {
    Index samples = 0;
    double effectiveSamples = 0.0; ///< (Σw)²/Σw² (Kish)
    double largestShare = 0.0;     ///< max w / Σw
    double paretoShape = 0.0;      ///< k̂ of the generalised Pareto fit to the largest weights (NaN below 10 tail samples or 10 distinct tail values)
    Index tailSamples = 0;         ///< M = min(n/5, 3√n) largest weights in the fit
};

/// Thresholds of a trustworthy reweighting (stated in docs/ergodicity-test.md).
struct ImportanceThresholds {
    double minEffectiveSamples = 50.0;
    double maxLargestShare = 0.1;
    double maxParetoShape = 0.7;   ///< Vehtari et al.: above 0.7 the estimate is unreliable
};

/// The diagnostics of the weights w_n = exp(logWeights_n) (any common offset; computed in log space).
/// Non-finite entries are treated as zero weights. @pre at least one finite entry
ImportanceDiagnostics diagnoseLogWeights(std::span<const double> logWeights);

/// The empty string when `d` passes `thresholds`, else the reason ("effective sample size 3.1 < 50; ...").
std::string failedThresholds(const ImportanceDiagnostics& d, const ImportanceThresholds& thresholds);

/// Shape k of a generalised Pareto distribution fitted to `exceedances` (x > 0, any order) by the
/// empirical-Bayes estimator of Zhang & Stephens, Technometrics 51, 316 (2009), with the weak prior
/// toward ½ of Vehtari et al. (k > 0: a heavy tail; k = 0 exponential). @pre ≥ 2 values, all > 0
double generalisedParetoShape(std::span<const double> exceedances);

} // namespace core::observe
