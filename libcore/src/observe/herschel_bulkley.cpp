// SPDX-License-Identifier: MIT
/// Herschel–Bulkley fit with GSL's non-linear least squares.
#include "core/observe/herschel_bulkley.hpp"

#include "core/types.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>

namespace core::observe {

namespace {

struct Data {
    const std::vector<double>* rate;
    const std::vector<double>* stress;
    const std::vector<double>* error;
};

// Residuals r_k = (σ₀ + A γ̇ⁿ − σ_k)/err_k, parameters (σ₀, ln A, n): ln A keeps A > 0 and the
// problem well scaled across decades of γ̇.
int residuals(const gsl_vector* p, void* params, gsl_vector* f)
{
    const auto* d = static_cast<const Data*>(params);
    const double sigma0 = gsl_vector_get(p, 0);
    const double a = std::exp(gsl_vector_get(p, 1));
    const double n = gsl_vector_get(p, 2);
    for (std::size_t k = 0; k < d->rate->size(); ++k) {
        const double model = sigma0 + a * std::pow((*d->rate)[k], n);
        gsl_vector_set(f, k, (model - (*d->stress)[k]) / (*d->error)[k]);
    }
    return GSL_SUCCESS;
}

int jacobian(const gsl_vector* p, void* params, gsl_matrix* j)
{
    const auto* d = static_cast<const Data*>(params);
    const double a = std::exp(gsl_vector_get(p, 1));
    const double n = gsl_vector_get(p, 2);
    for (std::size_t k = 0; k < d->rate->size(); ++k) {
        const double rate = (*d->rate)[k];
        const double power = std::pow(rate, n);
        const double e = (*d->error)[k];
        gsl_matrix_set(j, k, 0, 1.0 / e);
        gsl_matrix_set(j, k, 1, a * power / e);
        gsl_matrix_set(j, k, 2, a * power * std::log(rate) / e);
    }
    return GSL_SUCCESS;
}

} // namespace

HerschelBulkley fitHerschelBulkley(const std::vector<double>& shearRate, const std::vector<double>& stress,
                                   const std::vector<double>& stressError)
{
    const std::size_t m = shearRate.size();
    if (m < 4 || stress.size() != m || stressError.size() != m)
        throw InputError("Herschel-Bulkley fit needs at least 4 (rate, stress, error) points of equal count");
    for (std::size_t k = 0; k < m; ++k)
        if (!(shearRate[k] > 0.0) || !(stressError[k] > 0.0) || !std::isfinite(stress[k]))
            throw InputError("Herschel-Bulkley fit: point " + std::to_string(k) + " needs rate > 0, error > 0 and a finite stress");

    // Start: σ₀ from the smallest stress, n = 0.5, A from the largest rate.
    const auto low = std::min_element(shearRate.begin(), shearRate.end()) - shearRate.begin();
    const auto high = std::max_element(shearRate.begin(), shearRate.end()) - shearRate.begin();
    const double sigma0 = 0.5 * stress[static_cast<std::size_t>(low)];
    const double aStart = std::max(stress[static_cast<std::size_t>(high)] - sigma0, 1e-300) /
                          std::sqrt(shearRate[static_cast<std::size_t>(high)]);
    double start[3] = {sigma0, std::log(aStart), 0.5};

    Data data{&shearRate, &stress, &stressError};
    gsl_multifit_nlinear_fdf fdf{};
    fdf.f = residuals;
    fdf.df = jacobian;
    fdf.n = m;
    fdf.p = 3;
    fdf.params = &data;
    gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, m, 3);
    gsl_vector_view x0 = gsl_vector_view_array(start, 3);
    gsl_multifit_nlinear_init(&x0.vector, &fdf, w);
    int info = 0;
    const int status = gsl_multifit_nlinear_driver(5000, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &info, w);
    gsl_matrix* jac = gsl_multifit_nlinear_jac(w);
    gsl_matrix* covariance = gsl_matrix_alloc(3, 3);
    gsl_multifit_nlinear_covar(jac, 0.0, covariance);
    double chi2 = 0.0;
    gsl_blas_ddot(gsl_multifit_nlinear_residual(w), gsl_multifit_nlinear_residual(w), &chi2);
    const gsl_vector* x = gsl_multifit_nlinear_position(w);

    HerschelBulkley out;
    out.points = static_cast<int>(m);
    out.reducedChiSquare = chi2 / static_cast<double>(m - 3);
    const double scale = std::sqrt(std::max(1.0, out.reducedChiSquare));
    out.yieldStress = gsl_vector_get(x, 0);
    out.yieldStressError = scale * std::sqrt(gsl_matrix_get(covariance, 0, 0));
    out.consistency = std::exp(gsl_vector_get(x, 1));
    out.consistencyError = out.consistency * scale * std::sqrt(gsl_matrix_get(covariance, 1, 1));
    out.exponent = gsl_vector_get(x, 2);
    out.exponentError = scale * std::sqrt(gsl_matrix_get(covariance, 2, 2));
    gsl_matrix_free(covariance);
    gsl_multifit_nlinear_free(w);
    if (status != GSL_SUCCESS || !std::isfinite(out.exponent) || !std::isfinite(out.yieldStressError)) {
        HerschelBulkley failed;
        failed.points = out.points;
        failed.yieldStress = failed.yieldStressError = failed.consistency = failed.consistencyError = NAN;
        failed.exponent = failed.exponentError = failed.reducedChiSquare = NAN;
        failed.failure = std::string("the fit did not converge (GSL: ") + gsl_strerror(status) + ", n = " + std::to_string(out.exponent) +
                         " at the last iterate); sigma_0 and A rate^n cannot be told apart from these points";
        return failed;
    }
    return out;
}

} // namespace core::observe
