// SPDX-License-Identifier: MIT
#include "stationarity.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace study {

std::string stationarity(const std::vector<DriftCheck>& checks)
{
    bool checked = false;
    std::ostringstream why;
    why << std::setprecision(2);
    for (const DriftCheck& c : checks) {
        const double d = c.firstBlockDeviation.value, err = c.firstBlockDeviation.error;
        if (!std::isfinite(d) || !std::isfinite(err)) continue;
        checked = true;
        const double fraction = d / std::abs(c.mean.value);
        if (std::abs(d) > kDriftSigmas * err && std::abs(fraction) > kDriftFraction)
            why << (why.tellp() > 0 ? "; " : "") << c.name << ": first block − the others = " << 100.0 * fraction << "% of the mean, "
                << d / err << " σ";
    }
    if (!checked) return "not checked";
    return why.tellp() > 0 ? "not stationary (" + why.str() + ")" : "stationary";
}

} // namespace study
