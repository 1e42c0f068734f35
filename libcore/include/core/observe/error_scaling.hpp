// SPDX-License-Identifier: MIT
/// Error against run time: block errors of a series on growing prefixes, and the log–log slope
/// of error against time, −½ once the error is statistical (prefix ≫ τ_int).
#pragma once

#include "core/types.hpp"

#include <span>
#include <vector>

namespace core::observe {

/// The standard error of the mean of the first fraction·n samples of `series`, each from
/// `blocks` block means (estimateFromBlocks); NaN where a prefix has fewer than 2·blocks samples.
/// @param fractions in (0, 1], increasing
std::vector<double> prefixBlockErrors(std::span<const double> series, std::span<const double> fractions, Index blocks);

/// Slope of ln(error) against ln(time) by unweighted least squares (GSL gsl_fit_linear) over the
/// finite, positive points, with the standard error from the residuals. The prefixes are nested,
/// so their errors are correlated and slopeError is indicative: on AR(1) series it is 0.58 of the
/// slopes' true scatter (tests/unit/error_scaling_test.cpp).
struct ErrorScaling {
    double slope = 0.0;
    double slopeError = 0.0;
    Index points = 0; ///< points used; slope and error are NaN below 3
};
ErrorScaling errorScaling(std::span<const double> time, std::span<const double> error);

} // namespace core::observe
