// SPDX-License-Identifier: MIT
/// Herschel–Bulkley flow curve σ = σ₀ + A γ̇ⁿ fitted by weighted non-linear least squares.
#pragma once

#include <vector>

namespace core::observe {

/// Parameters of σ_xy = σ₀ + A γ̇ⁿ with their standard errors and the reduced χ².
struct HerschelBulkley {
    double yieldStress = 0.0;      ///< σ₀ [Pa]
    double yieldStressError = 0.0;
    double consistency = 0.0;      ///< A [Pa sⁿ]
    double consistencyError = 0.0;
    double exponent = 0.0;         ///< n
    double exponentError = 0.0;
    double reducedChiSquare = 0.0;
    int points = 0;
};

/// Fits σ(γ̇) with weights 1/σ_err² (GSL multifit_nlinear, trust region). The parameter errors are
/// the covariance errors scaled by √χ²_red when χ²_red > 1.
/// @pre at least 4 points, rates > 0, errors > 0; @throws InputError otherwise or if the fit fails
HerschelBulkley fitHerschelBulkley(const std::vector<double>& shearRate, const std::vector<double>& stress,
                                   const std::vector<double>& stressError);

} // namespace core::observe
