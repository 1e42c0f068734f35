// SPDX-License-Identifier: MIT
/// Are an estimator's errors right? Repeats of the estimate give z-scores against the known
/// answer; a correct error bar makes their spread 1. The criterion of the flat-measure validation
/// twin, here so that its own false-failure rate and power are tested (tests/unit/z_calibration_test.cpp).
#pragma once

#include <cmath>
#include <numeric>
#include <vector>

namespace test {

struct ZSpreadCriterion {
    double minSpread = 0.6; ///< sample SD of the z's below this: the errors are too large
    double maxSpread = 1.5; ///< above this: the errors are too small
    double maxBias = 1.5;   ///< |mean z| above this: a bias of more than 1.5 error bars
};

struct ZSpread {
    double mean = 0.0;
    double spread = 0.0; ///< sample standard deviation (n − 1)
};

inline ZSpread zSpread(const std::vector<double>& z)
{
    const double n = static_cast<double>(z.size());
    const double mean = std::accumulate(z.begin(), z.end(), 0.0) / n;
    double squares = 0.0;
    for (const double x : z) squares += (x - mean) * (x - mean);
    return {mean, std::sqrt(squares / (n - 1.0))};
}

inline bool passes(const ZSpread& s, const ZSpreadCriterion& c)
{
    return s.spread > c.minSpread && s.spread < c.maxSpread && std::abs(s.mean) < c.maxBias;
}

} // namespace test
