// SPDX-License-Identifier: MIT
/// Block averages of correlated time series: streaming blocks, fixed blocks and Flyvbjerg–Petersen.
#pragma once

#include "core/observe/running_stats.hpp"
#include "core/types.hpp"

#include <optional>
#include <span>
#include <vector>

namespace core::observe {

/// A mean with its standard error, obtained from the spread of block means.
struct Estimate {
    double mean;          ///< mean of the series [units of the samples]
    double standardError; ///< standard error of the mean [units of the samples]; NaN if unknown
    Index blocks;         ///< number of block means behind standardError
};

/// One level of a Flyvbjerg–Petersen blocking analysis.
struct BlockingLevel {
    Index blockSize;           ///< samples per block, 2^level
    Index blocks;              ///< number of blocks at this level
    double standardError;      ///< sd(block means)/sqrt(blocks) [units of the samples]
    double standardErrorError; ///< standardError/sqrt(2(blocks − 1)), its own sampling error
};

/// Streaming non-overlapping block ("window") averages of a correlated series. Samples are summed
/// in arrival order; when samplesPerBlock of them have arrived the block closes with mean
/// (Σ x)/samplesPerBlock. Error bars come from the closed block means only, so they are valid when
/// a block spans many correlation times. The samples of an unfinished block enter sampleStats()
/// but not estimate().
class BlockAverage {
public:
    /// @pre samplesPerBlock ≥ 1 (throws InputError otherwise).
    explicit BlockAverage(Index samplesPerBlock);

    /// Adds one sample; returns the block mean if this sample closed a block.
    std::optional<double> add(double x);

    /// Means of the closed blocks, oldest first.
    const std::vector<double>& blockMeans() const noexcept { return blockMeans_; }

    /// Mean of the closed block means and sd(block means)/sqrt(nBlocks). The mean is NaN with no
    /// closed block, the standard error NaN with fewer than 2.
    Estimate estimate() const noexcept;

    /// Statistics of every sample added, including the unfinished block. Its naive standard error
    /// assumes independent samples; use estimate() for correlated data.
    const RunningStats& sampleStats() const noexcept { return samples_; }

    /// Samples per block, as given to the constructor.
    Index samplesPerBlock() const noexcept { return samplesPerBlock_; }

private:
    Index samplesPerBlock_;
    Index partialCount_ = 0;
    double partialSum_ = 0.0;
    std::vector<double> blockMeans_;
    RunningStats blockStats_;
    RunningStats samples_;
};

/// Lag-1 autocorrelation coefficient of a series b_0 … b_{n−1} with mean b̄,
///     r₁ = Σ_{i=0}^{n−2} (b_i − b̄)(b_{i+1} − b̄) / Σ_{i=0}^{n−1} (b_i − b̄)²
/// (the standard estimator, Box & Jenkins, Time Series Analysis, §2.1.5). Applied to block means it
/// tests the independence that their standard error assumes: for n independent values r₁ has
/// mean ≈ −1/n and standard error ≈ 1/√n (Bartlett, J. R. Stat. Soc. Suppl. 8, 27 (1946)).
/// @return NaN for fewer than 3 values, or when all values are equal (no spread to correlate)
double lagOneAutocorrelation(std::span<const double> series);

/// The first value of a series against the rest: b₀ − mean(b₁ … b_{n−1}), with the standard error
/// s·sqrt(1 + 1/(n − 1)) of that difference for a stationary series (s the sample standard
/// deviation of b₁ … b_{n−1}; the difference over it is then Student t with n − 2 degrees of
/// freedom). Applied to block means it asks whether the start-up transient is over when the
/// measurement begins: a residue of it sits in the first block.
/// @return mean NaN for fewer than 4 values (the rest needs a spread); `blocks` = n
Estimate firstBlockDeviation(std::span<const double> series);

/// Splits series into nBlocks contiguous blocks of floor(n/nBlocks) samples and returns the mean of
/// the block means with sd(block means)/sqrt(nBlocks). The n mod nBlocks samples left over are
/// dropped at the START of the series, so the most recent data are kept (the start is where any
/// residual transient sits). Standard error is NaN for nBlocks = 1.
/// @pre 1 ≤ nBlocks ≤ series.size() (throws InputError otherwise).
Estimate estimateFromBlocks(std::span<const double> series, Index nBlocks);

/// Flyvbjerg–Petersen blocking analysis (J. Chem. Phys. 91, 461 (1989)): level 0 is the series
/// itself; each further level averages adjacent pairs of the previous one, dropping the OLDEST
/// element when their number is odd, so that level k holds the floor(n/2^k) most recent blocks of
/// 2^k samples. Levels are reported while they hold at least 4 blocks.
/// @pre series.size() ≥ 4 (throws InputError otherwise).
std::vector<BlockingLevel> blockingAnalysis(std::span<const double> series);

/// Mean of the whole series and the standard error at the plateau of blockingAnalysis(). Rule: the
/// chosen level is the first k whose successor does not grow by more than k's own error,
///     standardError[k+1] − standardError[k] ≤ standardErrorError[k].
/// For correlations that decay exponentially the growth per level roughly halves, so the
/// remaining underestimate at the chosen level is at most about 2·standardErrorError[k]. If no
/// level qualifies (the series is too short for its correlation time) the standard error is NaN
/// and blocks is 0.
/// @pre series.size() ≥ 4 (throws InputError otherwise).
Estimate plateauEstimate(std::span<const double> series);

/// A correlated series' mean with its blocking error and its integrated autocorrelation time.
struct CorrelatedEstimate {
    Estimate estimate;     ///< mean and standard error (the plateau of blockingAnalysis())
    double integratedTime; ///< τ_int [samples], var(mean) = 2 τ_int σ²/n (1/2 for independent samples)
    bool plateau;          ///< false: no blocking plateau; the error and τ_int are then the largest
                           ///< level's (a lower bound: the series is too short for its correlation time)
};

/// plateauEstimate() with τ_int = n·SE²/(2σ²), σ² the sample variance (GSL), so that the number
/// of independent samples is n/(2τ_int). Without a plateau the largest level with ≥ 4 blocks is
/// used and `plateau` is false. A constant series has τ_int = 1/2 and error 0.
/// @pre series.size() ≥ 4 (throws InputError otherwise).
CorrelatedEstimate correlatedEstimate(std::span<const double> series);

} // namespace core::observe
