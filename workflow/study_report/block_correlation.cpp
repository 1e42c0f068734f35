// SPDX-License-Identifier: MIT
#include "block_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace study {

Measured widenForCorrelatedBlocks(const Measured& m, const Measured& lag1, std::string& note)
{
    const double r1 = lag1.value;
    if (!std::isfinite(r1) || !std::isfinite(lag1.error) || !(lag1.error > 0.0) || r1 <= kBlockCorrelationZ * lag1.error)
        return m;
    // r1 → 1 would make the factor unbounded: the blocks are then one long correlated stretch.
    const double factor = std::sqrt((1.0 + r1) / std::max(1.0 - r1, 1e-3));
    Measured out = m;
    out.error *= factor;
    std::ostringstream s;
    s.precision(2);
    s << "r1 = " << r1 << " of " << std::lround(1.0 / (lag1.error * lag1.error)) << " blocks, error x" << factor;
    note = s.str();
    return out;
}

} // namespace study
