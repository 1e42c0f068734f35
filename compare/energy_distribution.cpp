// SPDX-License-Identifier: MIT
/// The energy histogram of the shear run with block-average bin errors.
#include "energy_distribution.hpp"

#include "core/observe/block_average.hpp"
#include "core/observe/running_stats.hpp"

#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <string>

namespace compare {

EnergyDistribution energyDistribution(std::span<const double> series, Index bins, Index blocks,
                                      double coverage)
{
    const auto n = static_cast<Index>(series.size());
    if (bins < 1) throw core::InputError("energy histogram: bins = " + std::to_string(bins) + " must be >= 1");
    if (blocks < 2 || blocks > n)
        throw core::InputError("energy histogram: blocks = " + std::to_string(blocks) + " must be in [2, " +
                               std::to_string(n) + "] (the number of samples)");
    if (!(coverage > 0.0 && coverage < 1.0))
        throw core::InputError("energy histogram: coverage = " + std::to_string(coverage) + " must be in (0, 1)");

    EnergyDistribution d;
    d.coverage = coverage;
    core::observe::RunningStats stats;
    for (double e : series) stats.add(e);
    d.width = stats.standardDeviation();
    const core::observe::Estimate m = core::observe::estimateFromBlocks(series, blocks);
    d.mean = m.mean;
    d.meanError = m.standardError;

    // Block means (the bootstrap resamples these, so they use the same split as the mean).
    const Index perBlock = n / blocks;
    const Index first = n - perBlock * blocks;
    for (Index b = 0; b < blocks; ++b) {
        double s = 0.0;
        for (Index i = first + b * perBlock; i < first + (b + 1) * perBlock; ++i) s += series[static_cast<std::size_t>(i)];
        d.blockMeans.push_back(s / static_cast<double>(perBlock));
    }

    std::vector<double> sorted(series.begin(), series.end());
    std::sort(sorted.begin(), sorted.end());
    d.lowerQuantile = gsl_stats_quantile_from_sorted_data(sorted.data(), 1, sorted.size(), 0.5 * (1.0 - coverage));
    d.upperQuantile = gsl_stats_quantile_from_sorted_data(sorted.data(), 1, sorted.size(), 0.5 * (1.0 + coverage));

    // Equal bins over the sample range; a constant series gets a bin of width 1e-12 |E| so the
    // density stays finite.
    const double lo = sorted.front();
    double hi = sorted.back();
    if (hi <= lo) hi = lo + std::max(1e-12 * std::abs(lo), 1e-300);
    const double binWidth = (hi - lo) / static_cast<double>(bins);
    for (Index k = 0; k <= bins; ++k) d.edges.push_back(lo + binWidth * static_cast<double>(k));
    const auto binOf = [&](double e) {
        return std::clamp(static_cast<Index>((e - lo) / binWidth), Index{0}, bins - 1);
    };
    // Per bin, the indicator series 1[E_t in bin k]: its block estimate is the occupation fraction
    // with a standard error that respects the time correlation of E.
    std::vector<double> indicator(series.size());
    for (Index k = 0; k < bins; ++k) {
        for (std::size_t i = 0; i < series.size(); ++i) indicator[i] = binOf(series[i]) == k ? 1.0 : 0.0;
        const core::observe::Estimate f = core::observe::estimateFromBlocks(indicator, blocks);
        d.density.push_back(f.mean / binWidth);
        d.densityError.push_back(f.standardError / binWidth);
    }
    return d;
}

bool isInside(const EnergyDistribution& distribution, double energy)
{
    return energy >= distribution.lowerQuantile && energy <= distribution.upperQuantile;
}

} // namespace compare
