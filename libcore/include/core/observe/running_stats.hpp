// SPDX-License-Identifier: MIT
/// RunningStats: single-pass (Welford) mean, variance and range of a stream of samples.
#pragma once

#include "core/types.hpp"

#include <span>

#include <algorithm>
#include <cmath>
#include <limits>

namespace core::observe {

/// Streaming count, mean, unbiased variance, minimum and maximum of a sequence of samples, in the
/// units of the samples. Updated with Welford's recurrence (Welford, Technometrics 4, 419 (1962));
/// partial accumulators combine with Chan's pairwise formula (Chan, Golub & LeVeque, Am. Stat. 37,
/// 242 (1983)), so the result does not depend on how the stream was split.
///
/// naiveStandardError() = standardDeviation()/sqrt(count()) assumes INDEPENDENT samples. A time
/// series from MD is correlated, and this underestimates the error of the mean by
/// sqrt(2 tau_int); correlated series must go through block averages (BlockAverage,
/// estimateFromBlocks, plateauEstimate in core/observe/block_average.hpp).
class RunningStats {
public:
    /// Adds one sample. @pre x is finite.
    void add(double x) noexcept
    {
        ++count_;
        const double delta = x - mean_;
        mean_ += delta / static_cast<double>(count_);
        m2_ += delta * (x - mean_);
        min_ = std::min(min_, x);
        max_ = std::max(max_, x);
    }

    /// Folds in the samples of another accumulator, as if they had been added to this one
    /// (Chan et al. 1983, eq. 2.1b); the result equals single-stream accumulation up to roundoff.
    void merge(const RunningStats& other) noexcept
    {
        if (other.count_ == 0)
            return;
        if (count_ == 0) {
            *this = other;
            return;
        }
        const double na = static_cast<double>(count_);
        const double nb = static_cast<double>(other.count_);
        const double n = na + nb;
        const double delta = other.mean_ - mean_;
        mean_ += delta * (nb / n);
        m2_ += other.m2_ + delta * delta * (na * nb / n);
        count_ += other.count_;
        min_ = std::min(min_, other.min_);
        max_ = std::max(max_, other.max_);
    }

    /// Number of samples added.
    Index count() const noexcept { return count_; }

    /// Sample mean; NaN when empty.
    double mean() const noexcept { return count_ > 0 ? mean_ : kNaN; }

    /// Unbiased sample variance Σ(x − mean)²/(n − 1) [units²]; NaN with fewer than 2 samples.
    double variance() const noexcept
    {
        return count_ > 1 ? m2_ / static_cast<double>(count_ - 1) : kNaN;
    }

    /// sqrt(variance()); NaN with fewer than 2 samples.
    double standardDeviation() const noexcept { return std::sqrt(variance()); }

    /// standardDeviation()/sqrt(count()): the error of the mean ONLY for independent samples (see
    /// the class comment); NaN with fewer than 2 samples.
    double naiveStandardError() const noexcept
    {
        return std::sqrt(variance() / static_cast<double>(count_));
    }

    /// Smallest sample; NaN when empty.
    double min() const noexcept { return count_ > 0 ? min_ : kNaN; }

    /// Largest sample; NaN when empty.
    double max() const noexcept { return count_ > 0 ? max_ : kNaN; }

private:
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    Index count_ = 0;
    double mean_ = 0.0;
    double m2_ = 0.0; // Σ (x − mean)² over the samples so far
    double min_ = std::numeric_limits<double>::infinity();
    double max_ = -std::numeric_limits<double>::infinity();
};

/// The sample standard deviation of the finite entries of `values` (bootstrap replicas, some of
/// which may have failed as NaN); NaN with fewer than two.
inline double finiteStandardDeviation(std::span<const double> values)
{
    RunningStats s;
    for (const double v : values)
        if (std::isfinite(v)) s.add(v);
    return s.count() >= 2 ? s.standardDeviation() : std::numeric_limits<double>::quiet_NaN();
}

} // namespace core::observe
