// SPDX-License-Identifier: MIT
/// Error against run time: prefix block errors and their log–log slope.
#include "core/observe/error_scaling.hpp"

#include "core/observe/block_average.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <limits>

namespace core::observe {

std::vector<double> prefixBlockErrors(std::span<const double> series, std::span<const double> fractions, Index blocks)
{
    std::vector<double> out;
    out.reserve(fractions.size());
    for (const double f : fractions) {
        const auto count = static_cast<std::size_t>(std::llround(f * static_cast<double>(series.size())));
        out.push_back(count >= static_cast<std::size_t>(2 * blocks) && count <= series.size()
                          ? estimateFromBlocks(series.first(count), blocks).standardError
                          : std::numeric_limits<double>::quiet_NaN());
    }
    return out;
}

ErrorScaling errorScaling(std::span<const double> time, std::span<const double> error)
{
    std::vector<double> x, y;
    for (std::size_t k = 0; k < time.size() && k < error.size(); ++k) {
        if (!(error[k] > 0.0) || !std::isfinite(error[k]) || !(time[k] > 0.0)) continue;
        x.push_back(std::log(time[k]));
        y.push_back(std::log(error[k]));
    }
    ErrorScaling out;
    out.points = static_cast<Index>(x.size());
    if (x.size() < 3) {
        out.slope = out.slopeError = std::numeric_limits<double>::quiet_NaN();
        return out;
    }
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    out.slope = c1;
    out.slopeError = std::sqrt(cov11);
    return out;
}

} // namespace core::observe
