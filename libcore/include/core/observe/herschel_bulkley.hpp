// SPDX-License-Identifier: MIT
/// Herschel–Bulkley flow curve σ = σ₀ + A γ̇ⁿ fitted by weighted non-linear least squares.
#pragma once

#include <string>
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
    /// Empty when the fit converged; otherwise why not, and every number above is NaN (a
    /// measurement that cannot be made, not an input error: e.g. σ nearly flat in γ̇, where σ₀ and
    /// A γ̇ⁿ with n → 0 cannot be told apart).
    std::string failure;
};

/// Fits σ(γ̇) with weights 1/σ_err² (GSL multifit_nlinear, trust region). The parameter errors are
/// the covariance errors scaled by √χ²_red when χ²_red > 1.
/// @pre at least 4 points, rates > 0, errors > 0; @throws InputError otherwise (a fit that does not
/// converge is returned with `failure` set)
HerschelBulkley fitHerschelBulkley(const std::vector<double>& shearRate, const std::vector<double>& stress,
                                   const std::vector<double>& stressError);

} // namespace core::observe
