// SPDX-License-Identifier: MIT
/// The flat (Edwards) measure, the paper's, from the inherent-structure ensemble's quenched minima:
/// its compactivity X_E (core/edwards/flat_measure.hpp with the harmonic basins of the Hessians),
/// what decides it (the trend of ln det′H with E), and like with like (the residual stress of the
/// shear's inherent structures against the ensemble's).
#pragma once

#include "comparison.hpp"
#include "inputs.hpp"

#include "core/edwards/flat_measure.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace compare {

/// How L = ln det′H of the quenched minima depends on their energy at one rung (or pooled within
/// rungs): in the harmonic limit 1/X_flat = 1/T + ½ ∂_E μ_L + ⅛ ∂_E σ²_L at the peak of P_T(E)
/// (physics.md §6.3b).
struct HessianTrend {
    double temperature = 0.0;    ///< [J]; NaN for the pooled line
    Index samples = 0;
    double meanEnergy = 0.0;     ///< ⟨E_IS⟩ [J]
    double energySpread = 0.0;   ///< sd of E_IS [J]
    double meanLogDet = 0.0;     ///< μ_L [1]
    double slope = 0.0, slopeError = 0.0; ///< ∂_E μ_L [1/J]
    double variance = 0.0;       ///< σ²_L at fixed E (the residual variance) [1]
    double varianceSlope = 0.0, varianceSlopeError = 0.0; ///< ∂_E σ²_L [1/J]
};

/// The distribution of the inherent structures' pressure and residual shear stress.
struct StressSummary {
    Index samples = 0;
    double meanPressure = 0.0, sdPressure = 0.0, lowPressure = 0.0, highPressure = 0.0;             ///< [Pa]; low/high: 2.5% and 97.5%
    double meanShearStress = 0.0, sdShearStress = 0.0, lowShearStress = 0.0, highShearStress = 0.0; ///< [Pa]
};

struct FlatMeasureAnalysis {
    /// The flat measure with the harmonic basin model (Hessian + rattler cages, no anharmonic
    /// part: its thermodynamic integration is not affordable at N = 200, see docs/ergodicity-test.md).
    core::edwards::FlatMeasureEstimate estimate;
    Index minima = 0, saddles = 0, floppy = 0, empty = 0; ///< quenches by basin kind; only minima enter
    std::vector<HessianTrend> trends;   ///< per rung
    HessianTrend pooled;                ///< within rungs, over the rungs within a factor 1.5 of X_IS (all without X_IS)
    std::vector<Index> pooledRungs;     ///< which rungs those are
    Index crossingRung = -1;            ///< the rung nearest X_IS (−1 without X_IS)
    /// ½ ∂_E μ_L + ⅛ ∂_E σ²_L from the pooled trend [1/J], and X from 1/X = 1/X_IS + that (the
    /// harmonic-Gaussian approximation of the flat X_E; NaN when 1/X ≤ 0) [J].
    double inverseShift = 0.0, inverseShiftError = 0.0;
    double harmonicGaussianCompactivity = 0.0, harmonicGaussianError = 0.0;
    /// ⟨E⟩ − E_IS over E_IS at the crossing rung, from the files' /results: how far above its
    /// minimum the sampled configuration lies (≫ 1: the harmonic basin is not the basin there).
    double thermalExcess = 0.0;
    StressSummary shear, ensembleAtCrossing, ensembleAll;
    /// X_IS of the ensemble restricted to the quenches inside the shear's central 95% of σ_xy and
    /// of P (like with like) [J], with its bootstrap error and the samples kept.
    double conditionedCompactivity = 0.0, conditionedError = 0.0;
    Index conditionedSamples = 0;
    std::string conditionedNote;        ///< why there is none, when there is none
};

/// @param files the ensemble runs of the estimate (the same ladder), read by readEnsembleQuenches
/// @param inherent the comparison on inherent energies (its ⟨E⟩_shear is the target, its X the X_IS)
/// @throws core::InputError when the files' ladders differ
FlatMeasureAnalysis analyseFlatMeasure(const std::vector<EnsembleQuenches>& files, const Comparison& inherent, Index bootstrap,
                                       std::uint64_t seed);

} // namespace compare
