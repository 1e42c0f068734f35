// SPDX-License-Identifier: MIT
/// Block averages of correlated time series: streaming blocks, fixed blocks and Flyvbjerg–Petersen.
#include "core/observe/block_average.hpp"

#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace core::observe {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Index kMinBlockingBlocks = 4; // below this the error of the error exceeds ~40 %

double sum(std::span<const double> x)
{
    double total = 0.0;
    for (const double v : x)
        total += v;
    return total;
}

/// sd(x)/sqrt(n) by two passes: as accurate as Welford, but without its serial division, which
/// dominates the cost of a blocking analysis of a long series.
double standardErrorOfMean(std::span<const double> x)
{
    const double n = static_cast<double>(x.size());
    if (x.size() < 2)
        return kNaN;
    const double mean = sum(x) / n;
    double squares = 0.0;
    for (const double v : x)
        squares += (v - mean) * (v - mean);
    return std::sqrt(squares / (n - 1.0) / n);
}

} // namespace

BlockAverage::BlockAverage(Index samplesPerBlock) : samplesPerBlock_(samplesPerBlock)
{
    if (samplesPerBlock < 1)
        throw InputError("BlockAverage: samplesPerBlock = " + std::to_string(samplesPerBlock) +
                         "; must be >= 1");
}

std::optional<double> BlockAverage::add(double x)
{
    samples_.add(x);
    partialSum_ += x;
    ++partialCount_;
    if (partialCount_ < samplesPerBlock_)
        return std::nullopt;

    const double blockMean = partialSum_ / static_cast<double>(samplesPerBlock_);
    blockMeans_.push_back(blockMean);
    blockStats_.add(blockMean);
    partialSum_ = 0.0;
    partialCount_ = 0;
    return blockMean;
}

Estimate BlockAverage::estimate() const noexcept
{
    return {blockStats_.mean(), blockStats_.naiveStandardError(), blockStats_.count()};
}

double lagOneAutocorrelation(std::span<const double> series)
{
    // GSL's estimator is the one documented in the header; only the degenerate cases are ours.
    if (series.size() < 3 || gsl_stats_variance(series.data(), 1, series.size()) == 0.0)
        return kNaN;
    return gsl_stats_lag1_autocorrelation(series.data(), 1, series.size());
}

Estimate firstBlockDeviation(std::span<const double> series)
{
    const std::size_t n = series.size();
    if (n < 4)
        return {kNaN, kNaN, static_cast<Index>(n)};
    const double* rest = series.data() + 1;
    const double spread = gsl_stats_sd(rest, 1, n - 1);
    return {series[0] - gsl_stats_mean(rest, 1, n - 1), spread * std::sqrt(1.0 + 1.0 / static_cast<double>(n - 1)),
            static_cast<Index>(n)};
}

Estimate estimateFromBlocks(std::span<const double> series, Index nBlocks)
{
    const Index n = static_cast<Index>(series.size());
    if (nBlocks < 1 || nBlocks > n)
        throw InputError("estimateFromBlocks: nBlocks = " + std::to_string(nBlocks) +
                         "; must be in [1, series length = " + std::to_string(n) + "]");

    const Index blockSize = n / nBlocks;
    const Index first = n - blockSize * nBlocks; // the remainder is dropped at the start
    RunningStats blockStats;
    for (Index b = 0; b < nBlocks; ++b) {
        double sum = 0.0;
        const Index begin = first + b * blockSize;
        for (Index i = begin; i < begin + blockSize; ++i)
            sum += series[static_cast<std::size_t>(i)];
        blockStats.add(sum / static_cast<double>(blockSize));
    }
    return {blockStats.mean(), blockStats.naiveStandardError(), nBlocks};
}

std::vector<BlockingLevel> blockingAnalysis(std::span<const double> series)
{
    if (static_cast<Index>(series.size()) < kMinBlockingBlocks)
        throw InputError("blockingAnalysis: series has " + std::to_string(series.size()) +
                         " samples; at least " + std::to_string(kMinBlockingBlocks) +
                         " are needed");

    std::vector<double> level(series.begin(), series.end());
    std::vector<BlockingLevel> levels;
    Index blockSize = 1;
    while (static_cast<Index>(level.size()) >= kMinBlockingBlocks) {
        const Index m = static_cast<Index>(level.size());
        const double se = standardErrorOfMean(level);
        levels.push_back({blockSize, m, se, se / std::sqrt(2.0 * static_cast<double>(m - 1))});

        // Pair-average in place; with an odd count the oldest element is dropped, so the blocks
        // stay aligned to the end of the series. Writes to j never overtake reads at ≥ 2j.
        const std::size_t offset = level.size() % 2;
        const std::size_t half = level.size() / 2;
        for (std::size_t j = 0; j < half; ++j)
            level[j] = 0.5 * (level[offset + 2 * j] + level[offset + 2 * j + 1]);
        level.resize(half);
        blockSize *= 2;
    }
    return levels;
}

Estimate plateauEstimate(std::span<const double> series)
{
    const std::vector<BlockingLevel> levels = blockingAnalysis(series);
    const double mean = sum(series) / static_cast<double>(series.size());

    for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
        const double growth = levels[k + 1].standardError - levels[k].standardError;
        if (growth <= levels[k].standardErrorError)
            return {mean, levels[k].standardError, levels[k].blocks};
    }
    return {mean, kNaN, 0};
}

CorrelatedEstimate correlatedEstimate(std::span<const double> series)
{
    const Estimate plateau = plateauEstimate(series);
    const double n = static_cast<double>(series.size());
    const double variance = gsl_stats_variance(series.data(), 1, series.size());
    CorrelatedEstimate out{plateau, 0.5, true};
    if (std::isnan(plateau.standardError)) {
        const std::vector<BlockingLevel> levels = blockingAnalysis(series);
        out.estimate.standardError = levels.back().standardError;
        out.estimate.blocks = levels.back().blocks;
        out.plateau = false;
    }
    if (variance > 0.0) out.integratedTime = n * out.estimate.standardError * out.estimate.standardError / (2.0 * variance);
    return out;
}

} // namespace core::observe
