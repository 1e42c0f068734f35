// SPDX-License-Identifier: MIT
/// Relative comparison with a floor (OpenMM AssertionUtilities): |a − b| ≤ tol·max(|b|, floor).
#pragma once

#include <algorithm>
#include <cmath>

namespace test {

inline bool approxRelative(double actual, double expected, double tolerance, double floor = 1.0)
{
    return std::abs(actual - expected) <= tolerance * std::max(std::abs(expected), floor);
}

} // namespace test
