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

} // namespace core::observe
