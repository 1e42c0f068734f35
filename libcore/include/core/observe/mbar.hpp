// SPDX-License-Identifier: MIT
/// The multistate Bennett acceptance ratio (MBAR; Shirts & Chodera, J. Chem. Phys. 129, 124105
/// (2008)): samples drawn from K states, pooled into one estimate of each state's normalisation and
/// of averages in any other state whose unnormalised weight can be evaluated on the samples.
///
/// Why MBAR: the inherent-structure ensemble is sampled at a ladder of temperatures, and the flat
/// measure lies outside every rung; MBAR is the minimum-variance way to combine all rungs (the
/// multiple-histogram method of Ferrenberg & Swendsen is its binned limit). Everything is in log
/// space: weights spread over hundreds of e-folds at N = 200.
#pragma once

#include "core/types.hpp"

#include <Eigen/Core>

#include <vector>

namespace core::observe {

struct MbarSolution {
    Eigen::VectorXd freeEnergy;     ///< f_k = −ln Z_k, with f_0 = 0 [1]
    Eigen::VectorXd logDenominator; ///< per sample n: D_n = ln Σ_l N_l q_l(n) e^{f_l}
    Index iterations = 0;
    bool converged = false;
    double gradientNorm = 0.0;      ///< max_k |Σ_n W_nk − 1| at the end
};

/// Solves the MBAR equations e^{−f_k} = Σ_n q_k(n) / Σ_l N_l q_l(n) e^{f_l} by Newton's method on
/// their convex objective (with backtracking), from `start` when given (warm starts of a bootstrap).
/// @param logQ samples × states: ln q_k(n), the unnormalised log-probability of sample n in state k
///        (any finite values; −∞ allowed where a state cannot produce the sample)
/// @param samplesPerState N_k, the number of samples drawn from state k (Σ N_k = rows of logQ)
/// @throws InputError on mismatched sizes or a state without samples
MbarSolution solveMbar(const Eigen::MatrixXd& logQ, const std::vector<Index>& samplesPerState, double tolerance = 1e-9,
                       Index maxIterations = 200, const Eigen::VectorXd* start = nullptr);

/// The overlap matrix O = Wᵀ W diag(N) of a solution (rows sum to 1) and its scalar overlap
/// 1 − λ₂ (Klimovich, Shirts & Mobley, J. Comput. Aided Mol. Des. 29, 397 (2015)): 0 when the
/// states split into groups that share no samples; pymbar warns below 0.03.
struct MbarOverlap {
    Eigen::MatrixXd matrix;
    double scalar = 0.0;
};
MbarOverlap mbarOverlap(const Eigen::MatrixXd& logQ, const MbarSolution& solution, const std::vector<Index>& samplesPerState);

} // namespace core::observe
