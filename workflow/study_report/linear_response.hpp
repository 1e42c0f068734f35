// SPDX-License-Identifier: MIT
/// Whether a probe run measured a linear response: the probe must leave the unperturbed dynamics
/// alone, so D_z under it must stay close to D_z without it. A mobility from a probe that speeds
/// the particles up (a ratio of 16 at f = 12 P d_L² in the first claims study) is not χ_z.
#pragma once

#include "result_file.hpp"

#include <string>

namespace study {

/// A probe run counts only when D_z(f)/D_z(0) is within this fraction of 1 (the same seed) and
/// that ratio is known to better than the same fraction.
constexpr double kLinearTolerance = 0.2;

/// "linear" within kLinearTolerance of 1 with an error below it; "non-linear" when it departs from
/// 1 by more than kLinearTolerance plus its error; "not established" otherwise (or not finite).
std::string linearResponse(const Measured& diffusionRatio);

} // namespace study
