// SPDX-License-Identifier: MIT
/// FIRE: the fast inertial relaxation engine (Bitzek et al., PRL 97, 170201 (2006)).
#pragma once

#include "core/types.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace core::minimize {

/// FIRE parameters, the published defaults except the time steps (in the caller's units).
struct FireParams {
    double timeStep = 0.0;     ///< initial Δt [s]
    double maxTimeStep = 0.0;  ///< Δt_max [s], ~10 Δt in the paper
    double forceTolerance = 0.0; ///< stop when max_i |F_i| < this [N]
    Index maxSteps = 10000;
    Index delaySteps = 5;       ///< N_min: steps with P > 0 before Δt grows
    double increase = 1.1;      ///< f_inc
    double decrease = 0.5;      ///< f_dec
    double mixing = 0.1;        ///< α_start
    double mixingDecay = 0.99;  ///< f_α
};

struct FireResult {
    Index steps = 0;
    double maxForce = 0.0;  ///< max_i |F_i| at the end [N]
    double energy = 0.0;    ///< at the end [J]
    bool converged = false;
};

/// Minimises the energy that `evaluate(x, force)` returns (filling force = −∇E at x) from x, in
/// place, with FIRE on velocity Verlet with the given inverse masses.
template <class Evaluate>
FireResult fireMinimize(Eigen::Matrix3Xd& x, const Eigen::VectorXd& inverseMass, const FireParams& p, Evaluate&& evaluate)
{
    Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, x.cols());
    Eigen::Matrix3Xd f(3, x.cols());
    FireResult out;
    out.energy = evaluate(x, f);
    const Eigen::RowVectorXd invM = inverseMass.transpose();
    double dt = p.timeStep;
    double alpha = p.mixing;
    Index positive = 0;
    for (out.steps = 0; out.steps < p.maxSteps; ++out.steps) {
        out.maxForce = f.colwise().norm().maxCoeff();
        if (out.maxForce < p.forceTolerance) {
            out.converged = true;
            break;
        }
        const double power = f.cwiseProduct(v).sum();
        if (power > 0.0) {
            const double vNorm = v.norm(), fNorm = f.norm();
            v = (1.0 - alpha) * v + alpha * (vNorm / fNorm) * f;
            if (++positive > p.delaySteps) {
                dt = std::min(dt * p.increase, p.maxTimeStep);
                alpha *= p.mixingDecay;
            }
        } else {
            // Uphill: stop, shrink the step and restart the mixing.
            v.setZero();
            dt *= p.decrease;
            alpha = p.mixing;
            positive = 0;
        }
        v += 0.5 * dt * (f.array().rowwise() * invM.array()).matrix();
        x += dt * v;
        out.energy = evaluate(x, f);
        v += 0.5 * dt * (f.array().rowwise() * invM.array()).matrix();
    }
    return out;
}

} // namespace core::minimize
