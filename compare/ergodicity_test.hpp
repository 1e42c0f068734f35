// SPDX-License-Identifier: MIT
/// The ergodicity test X_E ≈ T_eff: the compactivity of the shear energy with a bootstrap error,
/// the ratio X_E/T_eff with its propagated error and the verdict at a stated confidence.
#pragma once

#include "compactivity.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace compare {

/// X_E = the T* with E_final(T*) = ⟨E⟩_shear and its bootstrap standard error.
struct Compactivity {
    double value = 0.0;            ///< X_E [J]; NaN when ⟨E⟩_shear lies outside E_final(T*)
    double standardError = 0.0;    ///< sd of the bootstrap replicas [J]; NaN when value is NaN
    std::size_t replicas = 0;      ///< bootstrap replicas drawn
    std::size_t failedReplicas = 0; ///< replicas whose ⟨E⟩ fell outside their curve (no X_E)
    std::vector<double> samples;   ///< X_E of the successful replicas [J]
};

/// X_E from the ladder and the shear block means, with the bootstrap (GSL mt19937, seed `seed`):
/// each replica resamples, with replacement, the seeds within every T* and the shear blocks, and
/// inverts the replica's curve at the replica's ⟨E⟩. The blocks must be long against the
/// correlation time of E for the blocks to be exchangeable.
/// @pre ≥ 2 ladder points, ≥ 2 block means (throws core::InputError)
Compactivity compactivity(std::span<const LadderPoint> ladder, std::span<const double> shearBlockMeans,
                          std::size_t replicas, std::uint64_t seed);

/// The ratio X_E/T_eff with the first-order error of a ratio of independent estimates.
struct Ratio {
    double value;         ///< X_E/T_eff [1]
    double standardError; ///< value·√((σ_X/X)² + (σ_T/T)²) [1]
};
Ratio compactivityOverEffectiveTemperature(double compactivity, double compactivityError,
                                           double effectiveTemperature, double effectiveTemperatureError);

/// Consistent when |ratio − 1| ≤ z·σ_ratio with z the two-sided normal quantile of
/// `confidence`; undetermined when the ratio or its error is not finite.
struct Verdict {
    std::string outcome; ///< "consistent", "inconsistent" or "undetermined"
    double confidence;   ///< e.g. 0.95
    double zCritical;    ///< two-sided normal quantile of confidence
    double zScore;       ///< (ratio − 1)/σ_ratio
};
Verdict ergodicityVerdict(const Ratio& ratio, double confidence);

} // namespace compare
