// SPDX-License-Identifier: MIT
/// Newton–Raphson search for stationary points of any index (see the header for why it converges).
#include "core/minimize/stationary_point.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace core::minimize {

namespace {

/// max over particles of the norm of one particle's block of v.
double maxBlockNorm(const Eigen::VectorXd& v, int dimension)
{
    double out = 0.0;
    for (Index p = 0; p * dimension < v.size(); ++p) out = std::max(out, v.segment(p * dimension, dimension).norm());
    return out;
}

/// Armijo constant of the merit ½|g|²: a step must lower it by at least this fraction of its
/// first-order decrease.
constexpr double kArmijo = 1e-4;

} // namespace

HessianSpectrum splitSpectrum(const Eigen::VectorXd& lambda, double zeroModeTolerance)
{
    HessianSpectrum s;
    s.maxAbs = lambda.cwiseAbs().maxCoeff();
    const double zero = zeroModeTolerance * s.maxAbs;
    s.smallestNonZero = s.maxAbs;
    for (const double v : lambda) {
        if (std::abs(v) <= zero) {
            ++s.zeroModes;
            continue;
        }
        if (v < 0.0) ++s.negativeModes;
        s.logPseudoDeterminant += std::log(std::abs(v));
        s.smallestNonZero = std::min(s.smallestNonZero, std::abs(v));
    }
    return s;
}

StationaryPoint findStationaryPoint(Eigen::VectorXd& x, const DenseLandscape& landscape,
                                    const StationaryPointParams& params, int dimension)
{
    requireInRange(params.forceTolerance > 0.0, "stationary-point force tolerance", params.forceTolerance, "> 0 N");
    requireInRange(params.maxDisplacement > 0.0, "stationary-point maximum displacement", params.maxDisplacement, "> 0 m");
    const Eigen::VectorXd start = x;
    Eigen::VectorXd g(x.size()), trialG(x.size());
    Eigen::MatrixXd h(x.size(), x.size()), trialH(x.size(), x.size());
    StationaryPoint out;
    double energy = landscape(x, g, h);
    out.startEnergy = energy;
    out.startMaxForce = maxBlockNorm(g, dimension);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen;
    // Trust radius of one mode's step: halved on every rejected trial and kept for the next
    // iterations, doubled (up to maxDisplacement) after an accepted step that it cut.
    double radius = params.maxDisplacement;
    const double smallestRadius = std::ldexp(params.maxDisplacement, -params.maxHalvings);
    std::vector<double> meritHistory;
    for (out.iterations = 0; out.iterations < params.maxIterations; ++out.iterations) {
        if (maxBlockNorm(g, dimension) < params.forceTolerance) {
            out.end = SearchEnd::Converged;
            break;
        }
        // Creeping is stalling: near a quasi-stationary point every accepted step is cut to a
        // tiny radius by the soft mode, and |g|² barely moves.
        meritHistory.push_back(g.squaredNorm());
        const std::size_t window = static_cast<std::size_t>(params.stallWindow);
        if (meritHistory.size() > window &&
            meritHistory.back() > (1.0 - params.stallDecrease) * meritHistory[meritHistory.size() - 1 - window]) {
            out.end = SearchEnd::Stalled;
            break;
        }
        eigen.compute(h);
        const Eigen::VectorXd& lambda = eigen.eigenvalues();
        const double zero = params.zeroModeTolerance * lambda.cwiseAbs().maxCoeff();
        const Eigen::VectorXd gradientModes = eigen.eigenvectors().transpose() * g;
        const double merit = g.squaredNorm();
        bool accepted = false;
        while (!accepted && radius >= smallestRadius) {
            // Newton step per mode, each component capped at the trust radius (eigenvector
            // following): a soft mode's huge step is cut without shrinking the stiff modes'.
            // Every component stays a fraction c_k ∈ (0, 1] of −g_k/λ_k, so the step is a descent
            // direction of ½|g|² with first-order decrease Σ c_k g_k².
            Eigen::VectorXd modal = gradientModes;
            double decrease = 0.0;
            bool cut = false;
            for (Index k = 0; k < modal.size(); ++k) {
                if (std::abs(lambda(k)) <= zero || modal(k) == 0.0) {
                    modal(k) = 0.0;
                    continue;
                }
                const double newton = -modal(k) / lambda(k);
                const double capped = std::clamp(newton, -radius, radius);
                cut = cut || capped != newton;
                decrease += modal(k) * modal(k) * (capped / newton);
                modal(k) = capped;
            }
            Eigen::VectorXd step = eigen.eigenvectors() * modal;
            const double longest = maxBlockNorm(step, dimension);
            if (longest > params.maxDisplacement) {
                step *= params.maxDisplacement / longest;
                decrease *= params.maxDisplacement / longest;
                cut = true;
            }
            const Eigen::VectorXd trial = x + step;
            const double trialEnergy = landscape(trial, trialG, trialH);
            if (trialG.squaredNorm() <= merit - 2.0 * kArmijo * decrease) {
                x = trial;
                energy = trialEnergy;
                g.swap(trialG);
                h.swap(trialH);
                accepted = true;
                if (cut) radius = std::min(2.0 * radius, params.maxDisplacement);
            } else {
                radius *= 0.5;
            }
        }
        if (!accepted) {
            out.end = SearchEnd::Stalled;
            break;
        }
    }
    out.energy = energy;
    out.maxForce = maxBlockNorm(g, dimension);
    out.distance = (x - start).norm();
    out.maxDisplacement = maxBlockNorm(x - start, dimension);
    out.spectrum = splitSpectrum(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h, Eigen::EigenvaluesOnly).eigenvalues(),
                                 params.zeroModeTolerance);
    return out;
}

} // namespace core::minimize
