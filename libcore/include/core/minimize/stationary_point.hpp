// SPDX-License-Identifier: MIT
/// Stationary points of any index: Newton–Raphson in the Hessian's eigenbasis with a per-mode
/// trust radius, accepting only steps that lower the merit function ½|∇E|².
///
/// Why Newton and not a minimiser: the Makse–Kurchan measure (physics.md §6.3) lives on every
/// stationary point of E, saddles included, so classifying an annealed state needs a search that
/// converges to the stationary point it is near, whatever its index. The Newton step
/// h = −H⁺g is a descent direction of ½|g|² (its derivative along h is gᵀHh = −|g|² < 0 on the
/// non-zero modes), and so is any step whose components are cut towards zero by a trust radius;
/// shrinking the radius until the merit falls makes it fall monotonically. The search therefore ends
/// in one of two ways, both reported: at a stationary point of E (|g| → 0, quadratically once
/// near a non-degenerate one), or stalled at a point where no step along −H⁺g lowers |g|², i.e.
/// near a local minimum of |∇E|² with ∇E ≠ 0 — the "quasi-stationary" points of Doye & Wales,
/// J. Chem. Phys. 116, 3777 (2002), where g lies in soft or zero modes of H.
#pragma once

#include "core/types.hpp"

#include <Eigen/Core>

#include <functional>

namespace core::minimize {

/// E(x), filling ∇E(x) (size n) and the dense Hessian (n×n) at x; x is a flat vector of
/// coordinates (for particles: 3p + α, the column-major order of a Matrix3Xd) [J, N, N/m].
using DenseLandscape = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian)>;

struct StationaryPointParams {
    double forceTolerance = 0.0;   ///< converged when max over particles of |∇_i E| < this [N]
    double maxDisplacement = 0.0;  ///< largest move of one particle in one step [m] (trust radius)
    double zeroModeTolerance = 1e-10; ///< |λ| ≤ this·max|λ| is a zero mode (translations, rattlers): not stepped along
    Index maxIterations = 200;
    int maxHalvings = 40;          ///< the search counts as stalled once the trust radius has halved this often
    Index stallWindow = 10;        ///< ... or once |∇E|² has fallen by less than stallDecrease over this many iterations
    double stallDecrease = 0.01;
};

/// The spectrum of a symmetric Hessian split as the classification needs it.
struct HessianSpectrum {
    Index negativeModes = 0;  ///< λ < −zero threshold: the index
    Index zeroModes = 0;      ///< |λ| ≤ zero threshold (3 translations, 3 per rattler)
    double logPseudoDeterminant = 0.0; ///< ln |det′H| = Σ ln|λ| over the non-zero modes, H in N/m
    double smallestNonZero = 0.0; ///< min |λ| over the non-zero modes [N/m]: marginal when ≪ maxAbs
    double maxAbs = 0.0;      ///< max |λ| [N/m]
};

/// Splits the eigenvalues `lambda` of a Hessian into negative, zero and positive modes, with the
/// zero threshold zeroModeTolerance·max|λ|.
HessianSpectrum splitSpectrum(const Eigen::VectorXd& lambda, double zeroModeTolerance);

enum class SearchEnd {
    Converged, ///< max force below the tolerance: a stationary point of E
    Stalled,   ///< no step along −H⁺g lowers |∇E|² (or only by < 1% in 10 iterations): near a local
               ///< minimum of |∇E|² with ∇E ≠ 0
    MaxIterations,
};

struct StationaryPoint {
    SearchEnd end = SearchEnd::MaxIterations;
    Index iterations = 0;
    double startEnergy = 0.0;   ///< E at the start [J]
    double energy = 0.0;        ///< E at the end [J]
    double startMaxForce = 0.0; ///< max_i |∇_i E| at the start [N]
    double maxForce = 0.0;      ///< at the end [N]
    double distance = 0.0;      ///< |x_end − x_start| over all coordinates [m]
    double maxDisplacement = 0.0; ///< max_i |Δr_i| [m]
    HessianSpectrum spectrum;   ///< of the Hessian at the end point
    bool converged() const { return end == SearchEnd::Converged; }
};

/// Searches from x (in place; on return x is the end point) for the stationary point of E it is
/// near. `dimension` groups the coordinates per particle for the force and displacement norms
/// (3 for spheres, 1 for a 1D toy).
StationaryPoint findStationaryPoint(Eigen::VectorXd& x, const DenseLandscape& landscape,
                                    const StationaryPointParams& params, int dimension = 3);

} // namespace core::minimize
