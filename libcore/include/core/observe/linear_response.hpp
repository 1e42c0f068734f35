// SPDX-License-Identifier: MIT
/// The linear-response scan: which probe forces give a response proportional to the force.
#pragma once

#include <vector>

namespace core::observe {

/// Response per unit force measured at one force amplitude, e.g. the long-time slope of AD/f
/// (the mobility χ_z) or AD(t*)/f at a fixed time, with its standard error.
struct ResponseAtForce {
    double force;     ///< f [N], > 0
    double response;  ///< R(f)/f
    double error;     ///< standard error of response
};

/// Outcome of the scan: the forces inside the linear range and the flagged ones.
struct LinearRange {
    double smallestForce = 0.0;
    double largestForce = 0.0;          ///< largest force still in the linear range
    double response = 0.0;              ///< weighted mean R/f over the linear range (f → 0 limit)
    double responseError = 0.0;
    std::vector<double> accepted;       ///< forces in the linear range, ascending
    std::vector<double> rejected;       ///< forces outside it (not silently used)
};

/// Walks the forces upwards from the smallest and accepts each whose R/f agrees with the weighted
/// mean of those accepted so far within `sigmas` combined standard errors or within `tolerance`
/// relative (the paper's "curves collapse within numerical error"): a force is non-linear when
/// its deviation is both significant and larger than the tolerance. The same test against the
/// smallest force alone catches a gradual drift that the running mean would follow. The first force that fails
/// closes the range: every larger force is rejected too, because non-linearity grows with f.
/// @pre at least 2 forces
LinearRange detectLinearRange(std::vector<ResponseAtForce> scan, double sigmas = 3.0, double tolerance = 0.05);

} // namespace core::observe
