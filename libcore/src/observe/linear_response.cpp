// SPDX-License-Identifier: MIT
/// Linear-range detection of a probe-force scan.
#include "core/observe/linear_response.hpp"

#include "core/types.hpp"

#include <algorithm>
#include <cmath>

namespace core::observe {

LinearRange detectLinearRange(std::vector<ResponseAtForce> scan, double sigmas, double tolerance)
{
    if (scan.size() < 2) throw InputError("the linear-response scan needs at least 2 forces");
    for (const auto& point : scan)
        if (!(point.force > 0.0) || !(point.error > 0.0) || !std::isfinite(point.response))
            throw InputError("linear-response scan: every force must be > 0 with a finite response and an error > 0");
    std::sort(scan.begin(), scan.end(), [](const auto& a, const auto& b) { return a.force < b.force; });
    LinearRange out;
    double weightSum = 0.0;
    double weighted = 0.0;
    bool closed = false;
    for (const auto& point : scan) {
        const double weight = 1.0 / (point.error * point.error);
        if (!closed && !out.accepted.empty()) {
            const double mean = weighted / weightSum;
            const double meanError = std::sqrt(1.0 / weightSum);
            const double deviation = std::abs(point.response - mean);
            const double combined = std::sqrt(point.error * point.error + meanError * meanError);
            // Non-linear only if the deviation is both significant and larger than the
            // tolerance: a noisy small force cannot be judged to 5%, and a 1% curvature that
            // is resolved is still linear response for the paper's purpose.
            if (deviation > sigmas * combined && deviation > tolerance * std::abs(mean)) closed = true;
        }
        if (closed) {
            out.rejected.push_back(point.force);
            continue;
        }
        out.accepted.push_back(point.force);
        weightSum += weight;
        weighted += weight * point.response;
    }
    out.smallestForce = out.accepted.front();
    out.largestForce = out.accepted.back();
    out.response = weighted / weightSum;
    out.responseError = std::sqrt(1.0 / weightSum);
    return out;
}

} // namespace core::observe
