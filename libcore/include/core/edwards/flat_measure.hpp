// SPDX-License-Identifier: MIT
/// The flat (Edwards) measure over mechanically stable packings, estimated from the quenched
/// samples of the thermal inherent-structure ensemble, and its compactivity X_E.
///
/// The measure the paper names ("a flat average over jammed states", "equally probable") is
/// P_X(ν) ∝ e^{−E_ν/X}, each labelled minimum counted once; 1/X(E) = d ln Ω/dE with
/// Ω(E) = Σ_ν δ(E − E_ν). The replica-exchange sampler draws minima with P_T(ν) ∝ e^{−E_ν/T} z_ν(T)
/// (z_ν: the basin's vibrational partition function), so, minimum by minimum (physics.md §6.3b),
///   P_X(ν) ∝ P_T(ν) e^{E_ν(1/T − 1/X)} / z_ν(T).
/// All rungs are combined by MBAR over the states q_k(ν) = e^{−E_ν/T_k} z_ν(T_k). A labelled
/// minimum's copies under permutation of equal spheres and the cubic group share its z, so the
/// reweighting counts each labelled minimum once: 1/σ per class, automatically.
///
/// X_E is read two independent ways: where ⟨E⟩_flat,X equals the target (the shear's ⟨E_IS⟩),
/// and from the slope d ln Ω/dE of the reweighted density of minima at the target. Either is
/// reported only when the reweighting passes its diagnostics (importance_weights.hpp), the rungs
/// overlap, and the single rungs agree with the pooled answer; otherwise "not determined" with
/// the reason, never a number.
#pragma once

#include "core/observe/importance_weights.hpp"
#include "core/types.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace core::edwards {

/// One quenched sample of the ensemble (a minimum that entered the flat weights).
struct FlatSample {
    Index rung = 0;     ///< the rung (temperature) it was drawn at
    Index block = 0;    ///< its independent trunk: the unit the bootstrap resamples
    double energy = 0.0; ///< E_ν [J]
};

struct FlatMeasureSettings {
    std::vector<double> temperatures; ///< T_k of the rungs [J], increasing
    double targetEnergy = 0.0;        ///< the shear's ⟨E_IS⟩ [J]
    Index bootstrap = 200;            ///< replicas over blocks
    std::uint64_t seed = 1;
    Index curvePoints = 41;           ///< points of ⟨E⟩_flat(X), log-spaced over the rungs' range × [1/30, 30] ...
    std::vector<double> curveCompactivity; ///< ... or these X [J] when given
    /// The basin model's own uncertainty: when set, bootstrap replica r uses perturbedBasin(r) (a
    /// draw of ln z from its error, e.g. of the thermodynamic integration) instead of logBasin.
    std::function<Eigen::MatrixXd(Index replica)> perturbedBasin;
    Index densityBins = 24;           ///< bins of ln Ω(E) over the sampled energies
    observe::ImportanceThresholds thresholds;
    double minOverlap = 0.03;         ///< scalar MBAR overlap of the rungs below which nothing is determined
    double consistencyLevel = 0.01;   ///< p-value of the single-rung agreement below which the basin model is rejected
};

/// A value with its bootstrap standard error; NaN where not determined.
struct Bootstrapped {
    double value = 0.0;
    double error = 0.0;
};

struct FlatMeasureEstimate {
    bool determined = false;
    std::string reason;               ///< why not determined (empty when determined)

    Bootstrapped compactivity;        ///< X with ⟨E⟩_flat,X = target [J]
    Bootstrapped entropySlope;        ///< d ln Ω/dE at the target [1/J]
    Bootstrapped compactivityFromSlope; ///< 1/(d ln Ω/dE) [J], NaN when the slope is ≤ 0
    /// Where the target lies: "inside", "above the peak of Ω(E)" (no positive X), "below every sampled minimum".
    std::string targetPosition;

    observe::ImportanceDiagnostics diagnostics; ///< of the flat weights at X (at the rungs' top T when X is not found)
    double rungOverlap = 0.0;         ///< scalar MBAR overlap 1 − λ₂
    Index samples = 0;
    Index blocks = 0;
    bool mbarConverged = false;

    /// Single rungs: ⟨E⟩_flat at X from each rung's samples alone (NaN where its own weights fail the
    /// thresholds), with bootstrap errors, and the χ² p-value of their agreement with the pooled one.
    std::vector<Bootstrapped> singleRungEnergy;
    double consistencyPValue = 0.0;
    Index consistencyRungs = 0;

    // Curves for the report.
    std::vector<double> curveCompactivity;   ///< X [J]
    std::vector<Bootstrapped> curveEnergy;   ///< ⟨E⟩_flat,X [J]
    std::vector<observe::ImportanceDiagnostics> curveDiagnostics; ///< of the flat weights at each X
    std::vector<double> densityEnergy;       ///< bin centres [J]
    std::vector<Bootstrapped> logDensity;    ///< ln Ω(E) per bin, less ln Σ_b Ω_b [ln(1/J)]
    std::vector<double> densityEffectiveSamples; ///< Kish ESS of the flat (X → ∞) weights in each bin
};

/// ⟨E⟩ over the flat measure at compactivity X from a solved pooling: ln w_n = −E_n/X − D_n.
double flatMeanEnergy(const std::vector<FlatSample>& samples, const Eigen::VectorXd& logDenominator, double compactivity);

/// The estimate. @param logBasin samples × rungs: ln z_n(T_k) of every sample at every rung's T, up
/// to a constant common to all samples (basin_harmonics.hpp, plus the anharmonic part of
/// basin_integration.hpp where it is known).
/// @throws InputError on inconsistent sizes, fewer than 2 blocks, a rung without samples or a
///         non-finite entry
FlatMeasureEstimate estimateFlatMeasure(const std::vector<FlatSample>& samples, const Eigen::MatrixXd& logBasin,
                                        const FlatMeasureSettings& settings);

} // namespace core::edwards
