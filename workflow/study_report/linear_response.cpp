// SPDX-License-Identifier: MIT
#include "linear_response.hpp"

#include <cmath>

namespace study {

std::string linearResponse(const Measured& diffusionRatio)
{
    const double deviation = std::abs(diffusionRatio.value - 1.0), error = diffusionRatio.error;
    if (!(std::isfinite(deviation) && std::isfinite(error))) return "not established";
    if (deviation > kLinearTolerance + error) return "non-linear";
    return deviation <= kLinearTolerance && error <= kLinearTolerance ? "linear" : "not established";
}

} // namespace study
