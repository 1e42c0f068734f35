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
            // Non-linear only if the deviation is both significant and larger than the
            // tolerance: a noisy small force cannot be judged to 5%, and a 1% curvature that
            // is resolved is still linear response for the paper's purpose. Tested against the
            // mean of the forces accepted so far and against the smallest force, so that a
            // gradual trend cannot drag the mean along with it.
            const auto departs = [&](double reference, double referenceError) {
                const double deviation = std::abs(point.response - reference);
                const double combined = std::hypot(point.error, referenceError);
                return deviation > sigmas * combined && deviation > tolerance * std::abs(reference);
            };
            if (departs(weighted / weightSum, std::sqrt(1.0 / weightSum)) || departs(scan.front().response, scan.front().error))
                closed = true;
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
