// SPDX-License-Identifier: MIT
/// Weighted straight-line fits of long-time slopes (D_z from the MSD, χ_z from the AD).
#pragma once

#include "core/types.hpp"

#include <Eigen/Core>

namespace core::observe {

/// y = intercept + slope·x fitted by weighted least squares (GSL gsl_fit_wlinear).
struct LinearFit {
    double slope = 0.0;
    double slopeError = 0.0;   ///< standard error of the slope
    double intercept = 0.0;
    double reducedChiSquare = 0.0;
    Index points = 0;
};

/// Fits the points with lo ≤ x ≤ hi, weights 1/σ². The slope error is the parameter error scaled
/// by √χ²_red when χ²_red > 1 (the usual correction when the σ underestimate the scatter); note
/// that the σ of a multiple-origin correlator are correlated across lags, so this error is a
/// lower bound — the block errors of the final estimates come from independent blocks instead.
/// @throws InputError with fewer than 3 points in the window
LinearFit fitLine(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& sigma,
                  double lo, double hi);

/// Mean slope over independent realisations and its standard error from their spread.
struct SlopeEstimate {
    double slope = 0.0;
    double slopeError = 0.0;
    Index realisations = 0;
};

/// Fits each row of `rows` (one realisation, against x) by an unweighted line on lo ≤ x ≤ hi and
/// returns the mean slope with the standard error of the mean over rows: an honest error, unlike
/// the fit error of the mean curve, whose lags are correlated.
/// @throws InputError with fewer than 2 rows or fewer than 3 points in the window
SlopeEstimate slopeOverRealisations(const Eigen::VectorXd& x, const Eigen::MatrixXd& rows, double lo, double hi);

} // namespace core::observe
