// SPDX-License-Identifier: MIT
/// EnergyDistribution: the histogram of a correlated energy time series, with bin errors from block averages.
#pragma once

#include "core/types.hpp"

#include <span>
#include <vector>

namespace compare {

using core::Index;

/// Probability density of a time series on equal bins, its moments and central quantiles.
/// The error of each bin is the standard error of the bin's occupation fraction over contiguous
/// blocks (core::observe::estimateFromBlocks on the indicator series), so it is valid for a
/// correlated MD series when a block spans many correlation times.
struct EnergyDistribution {
    std::vector<double> edges;        ///< bins + 1 bin edges [J], increasing
    std::vector<double> density;      ///< p_k = fraction in bin k / bin width [J⁻¹]
    std::vector<double> densityError; ///< standard error of p_k from block fractions [J⁻¹]
    double mean = 0.0;                ///< ⟨E⟩ [J]
    double meanError = 0.0;           ///< standard error of ⟨E⟩ from the same blocks [J]
    double width = 0.0;               ///< standard deviation of the samples (not of the mean) [J]
    double lowerQuantile = 0.0;       ///< quantile (1 − coverage)/2 [J]
    double upperQuantile = 0.0;       ///< quantile (1 + coverage)/2 [J]
    double coverage = 0.0;            ///< probability between the two quantiles, e.g. 0.95
    std::vector<double> blockMeans;   ///< means of the blocks used for the errors [J]
};

/// Histogram of `series` on `bins` equal bins spanning [min, max] of the samples, errors from
/// `blocks` contiguous blocks (the n mod blocks oldest samples are dropped, as in
/// estimateFromBlocks), central interval of probability `coverage`.
/// @pre bins ≥ 1, 2 ≤ blocks ≤ series.size(), 0 < coverage < 1 (throws core::InputError)
EnergyDistribution energyDistribution(std::span<const double> series, Index bins, Index blocks,
                                      double coverage = 0.95);

/// True when `energy` lies inside the central interval [lowerQuantile, upperQuantile].
bool isInside(const EnergyDistribution& distribution, double energy);

} // namespace compare
