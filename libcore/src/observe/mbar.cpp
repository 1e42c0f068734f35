// SPDX-License-Identifier: MIT
/// MBAR by Newton's method in log space.
#include "core/observe/mbar.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <string>

namespace core::observe {

namespace {

/// ln Σ_k exp(a_k + b_k) over finite entries; −∞ when there is none.
double logSumExp(const double* a, const double* b, Index k, Index strideA)
{
    double top = -std::numeric_limits<double>::infinity();
    for (Index s = 0; s < k; ++s) top = std::max(top, a[s * strideA] + b[s]);
    if (!std::isfinite(top)) return top;
    double sum = 0.0;
    for (Index s = 0; s < k; ++s) sum += std::exp(a[s * strideA] + b[s] - top);
    return top + std::log(sum);
}

/// D_n = ln Σ_l N_l e^{f_l + ln q_l(n)} and the objective F(f) = Σ_n D_n − Σ_k N_k f_k.
double objective(const Eigen::MatrixXd& logQ, const Eigen::VectorXd& logCounts, const Eigen::VectorXd& counts,
                 const Eigen::VectorXd& f, Eigen::VectorXd& denominator)
{
    const Index k = logQ.cols();
    const Eigen::VectorXd shift = f + logCounts;
    denominator.resize(logQ.rows());
    for (Index n = 0; n < logQ.rows(); ++n) denominator(n) = logSumExp(&logQ(n, 0), shift.data(), k, logQ.rows());
    return denominator.sum() - counts.dot(f);
}

/// WᵀW (K × K) by a loop over the samples: K is small, and a threaded GEMM for it costs more in
/// synchronisation than the sums (measured: 23 ms against 0.2 ms per call with the other core busy).
Eigen::MatrixXd gram(const Eigen::MatrixXd& w)
{
    const Index k = w.cols();
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(k, k);
    for (Index a = 0; a < k; ++a)
        for (Index b = a; b < k; ++b) {
            double s = 0.0;
            for (Index n = 0; n < w.rows(); ++n) s += w(n, a) * w(n, b);
            g(a, b) = g(b, a) = s;
        }
    return g;
}

} // namespace

MbarSolution solveMbar(const Eigen::MatrixXd& logQ, const std::vector<Index>& samplesPerState, double tolerance, Index maxIterations,
                       const Eigen::VectorXd* start)
{
    const Index k = logQ.cols();
    if (static_cast<Index>(samplesPerState.size()) != k || k < 1)
        throw InputError("MBAR: " + std::to_string(samplesPerState.size()) + " sample counts for " + std::to_string(k) + " states");
    Eigen::VectorXd counts(k), logCounts(k);
    Index total = 0;
    for (Index s = 0; s < k; ++s) {
        if (samplesPerState[static_cast<std::size_t>(s)] < 1) throw InputError("MBAR: state " + std::to_string(s) + " has no samples");
        counts(s) = static_cast<double>(samplesPerState[static_cast<std::size_t>(s)]);
        logCounts(s) = std::log(counts(s));
        total += samplesPerState[static_cast<std::size_t>(s)];
    }
    if (total != logQ.rows()) throw InputError("MBAR: the counts add up to " + std::to_string(total) + ", not to the " +
                                               std::to_string(logQ.rows()) + " samples");
    MbarSolution out;
    out.freeEnergy = start ? *start : Eigen::VectorXd::Zero(k);
    if (!start) { // the zeroth-order guess: every sample weighted alike, f_k = −ln Σ_n q_k(n) + ln N
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(logQ.rows());
        for (Index s = 0; s < k; ++s)
            out.freeEnergy(s) = -logSumExp(&logQ(0, s), zero.data(), logQ.rows(), 1) + std::log(static_cast<double>(logQ.rows()));
    }
    out.freeEnergy.array() -= out.freeEnergy(0);
    Eigen::VectorXd d;
    double value = objective(logQ, logCounts, counts, out.freeEnergy, d);
    Eigen::MatrixXd w(logQ.rows(), k);
    for (out.iterations = 0; out.iterations < maxIterations; ++out.iterations) {
        // W_nk = e^{f_k + ln q_k(n) − D_n}; gradient N_k(Σ_n W_nk − 1); Hessian N_k δ_kj Σ_n W_nk − N_k N_j Σ_n W_nk W_nj.
        for (Index n = 0; n < logQ.rows(); ++n)
            for (Index s = 0; s < k; ++s) w(n, s) = std::exp(out.freeEnergy(s) + logQ(n, s) - d(n));
        const Eigen::VectorXd columnSums = w.colwise().sum().transpose();
        out.gradientNorm = (columnSums.array() - 1.0).abs().maxCoeff();
        if (out.gradientNorm < tolerance) {
            out.converged = true;
            break;
        }
        if (k == 1) break;
        const Eigen::VectorXd gradient = counts.cwiseProduct(columnSums - Eigen::VectorXd::Ones(k));
        Eigen::MatrixXd hessian = -(counts.asDiagonal() * gram(w) * counts.asDiagonal());
        hessian.diagonal() += counts.cwiseProduct(columnSums);
        // f_0 = 0 fixes the free direction (a common shift of every f).
        const Eigen::VectorXd step = -hessian.bottomRightCorner(k - 1, k - 1).ldlt().solve(gradient.tail(k - 1));
        if (!step.allFinite() || step.cwiseAbs().maxCoeff() < 1e-13) break; // nothing left to gain
        // Backtracking, with the objective's round-off (|F| ~ Σ_n |D_n|, ~1e-16 relative) allowed:
        // near the solution the decrease is below it and the full Newton step is taken.
        const double roundoff = 1e-12 * (std::abs(value) + 1.0);
        Eigen::VectorXd trial = out.freeEnergy, trialD;
        double scale = 1.0, trialValue = value;
        bool descended = false;
        for (int halving = 0; halving < 40 && !descended; ++halving, scale *= 0.5) {
            trial.tail(k - 1) = out.freeEnergy.tail(k - 1) + scale * step;
            trialValue = objective(logQ, logCounts, counts, trial, trialD);
            descended = trialValue <= value + 1e-4 * scale * gradient.tail(k - 1).dot(step) + roundoff;
        }
        if (!descended) break;
        out.freeEnergy = trial;
        d = trialD;
        value = trialValue;
    }
    out.logDenominator = d;
    return out;
}

MbarOverlap mbarOverlap(const Eigen::MatrixXd& logQ, const MbarSolution& solution, const std::vector<Index>& samplesPerState)
{
    const Index k = logQ.cols();
    Eigen::MatrixXd w(logQ.rows(), k);
    for (Index n = 0; n < logQ.rows(); ++n)
        for (Index s = 0; s < k; ++s) w(n, s) = std::exp(solution.freeEnergy(s) + logQ(n, s) - solution.logDenominator(n));
    Eigen::VectorXd counts(k);
    for (Index s = 0; s < k; ++s) counts(s) = static_cast<double>(samplesPerState[static_cast<std::size_t>(s)]);
    MbarOverlap out;
    const Eigen::MatrixXd g = gram(w);
    out.matrix = g * counts.asDiagonal();
    if (k < 2) {
        out.scalar = 1.0;
        return out;
    }
    // O is similar to a symmetric matrix (D^{1/2} Wᵀ W D^{1/2}): real eigenvalues, the largest 1.
    const Eigen::MatrixXd symmetric = counts.cwiseSqrt().asDiagonal() * g * counts.cwiseSqrt().asDiagonal();
    const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric, Eigen::EigenvaluesOnly).eigenvalues();
    out.scalar = 1.0 - lambda(k - 2);
    return out;
}

} // namespace core::observe
