// SPDX-License-Identifier: MIT
/// Material validation and the restitution coefficient of the damped Hertz collision.
#include "core/contact/material.hpp"

#include "core/types.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <sstream>

namespace core::contact {

namespace {

// Dimensionless damped Hertz collision. With x = δ/δ_s, τ = t ω_s and the scales chosen so that
// the elastic force is x^{3/2}: x'' = −x^{3/2} − 2ζ (3/2)^{1/2} x^{1/4} x' (k_n = (3/2) x^{1/2} in
// these units, m* = 1). Start at x = 0 with x' = 1; the collision ends when the force vanishes.
struct CollisionParams {
    double zeta;
};

int collisionRhs(double /*t*/, const double y[], double dydt[], void* params)
{
    const double zeta = static_cast<CollisionParams*>(params)->zeta;
    const double x = std::max(y[0], 0.0);
    const double stiffness = 1.5 * std::sqrt(x);
    dydt[0] = y[1];
    dydt[1] = -x * std::sqrt(x) - 2.0 * zeta * std::sqrt(stiffness) * y[1];
    return GSL_SUCCESS;
}

} // namespace

void validate(const Material& material)
{
    requireInRange(material.shearModulus > 0.0 && std::isfinite(material.shearModulus), "material.shear-modulus",
            material.shearModulus, "a finite G > 0 Pa");
    requireInRange(material.poissonRatio > -1.0 && material.poissonRatio < 0.5, "material.poisson-ratio",
            material.poissonRatio, "-1 < nu < 0.5");
    requireInRange(material.density > 0.0 && std::isfinite(material.density), "material.density",
            material.density, "a finite density > 0 kg/m^3");
    requireInRange(material.friction >= 0.0 && std::isfinite(material.friction), "contact.friction",
            material.friction, "a finite mu >= 0");
    requireInRange(material.dampingRatio >= 0.0 && material.dampingRatio < 1.0, "contact.damping-ratio",
            material.dampingRatio, "0 <= zeta < 1");
}

double restitutionCoefficient(double dampingRatio)
{
    if (dampingRatio == 0.0) return 1.0;
    CollisionParams params{dampingRatio};
    gsl_odeiv2_system sys{collisionRhs, nullptr, 2, &params};
    gsl_odeiv2_driver* driver = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4, 1e-12, 1e-12);
    double t = 0.0;
    double y[2] = {0.0, 1.0};
    double previous[2] = {0.0, 1.0};
    double tPrevious = 0.0;
    const double stepSize = 1e-3;
    // Integrate until the total force x^{3/2} + damping turns attractive (the contact opens).
    for (int n = 0; n < 1000000; ++n) {
        previous[0] = y[0];
        previous[1] = y[1];
        tPrevious = t;
        gsl_odeiv2_driver_apply(driver, &t, t + stepSize, y);
        const double x = std::max(y[0], 0.0);
        const double force = x * std::sqrt(x) + 2.0 * dampingRatio * std::sqrt(1.5 * std::sqrt(x)) * y[1];
        if (y[0] <= 0.0 || force <= 0.0) break;
    }
    // Refine the opening instant by bisection on the last interval.
    double lo = tPrevious;
    double hi = t;
    double yLo[2] = {previous[0], previous[1]};
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        double tt = lo;
        double yy[2] = {yLo[0], yLo[1]};
        gsl_odeiv2_driver_reset(driver);
        gsl_odeiv2_driver_apply(driver, &tt, mid, yy);
        const double x = std::max(yy[0], 0.0);
        const double force = x * std::sqrt(x) + 2.0 * dampingRatio * std::sqrt(1.5 * std::sqrt(x)) * yy[1];
        if (yy[0] <= 0.0 || force <= 0.0) {
            hi = mid;
            y[0] = yy[0];
            y[1] = yy[1];
        } else {
            lo = mid;
            yLo[0] = yy[0];
            yLo[1] = yy[1];
        }
    }
    gsl_odeiv2_driver_free(driver);
    return -y[1];
}

double dampingRatioForRestitution(double restitution)
{
    requireInRange(restitution > 0.0 && restitution <= 1.0, "contact.restitution", restitution, "0 < e <= 1");
    if (restitution == 1.0) return 0.0;
    gsl_function f;
    f.function = [](double zeta, void* target) {
        return restitutionCoefficient(zeta) - *static_cast<double*>(target);
    };
    f.params = &restitution;
    gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    double lo = 1e-6;
    double hi = 0.999;
    gsl_root_fsolver_set(solver, &f, lo, hi);
    double zeta = 0.5;
    for (int it = 0; it < 200; ++it) {
        gsl_root_fsolver_iterate(solver);
        zeta = gsl_root_fsolver_root(solver);
        lo = gsl_root_fsolver_x_lower(solver);
        hi = gsl_root_fsolver_x_upper(solver);
        if (gsl_root_test_interval(lo, hi, 0.0, 1e-10) == GSL_SUCCESS) break;
    }
    gsl_root_fsolver_free(solver);
    return zeta;
}

} // namespace core::contact
