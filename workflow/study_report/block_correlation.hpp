// SPDX-License-Identifier: MIT
/// Whether the block means behind an error bar are independent: their lag-1 autocorrelation r1
/// (shear_md's /results/<name>_block_lag1). Positively correlated blocks make the standard error
/// of their mean too small; where r1 is significant, the error is widened by the AR(1) factor
/// sqrt((1 + r1)/(1 − r1)), the ratio of the true to the naive standard error of a mean of an
/// AR(1) series with that coefficient.
#pragma once

#include "result_file.hpp"

#include <string>

namespace study {

/// r1 is significant at 95% when it exceeds this many of its standard errors 1/sqrt(n) (one-sided:
/// only positive correlation makes an error too small).
constexpr double kBlockCorrelationZ = 1.645;

/// `m` with its error widened when `lag1` (value r1, error 1/sqrt(n)) is significantly positive;
/// `note` gets "r1 = … of n blocks, error ×…" then, and is left alone otherwise. A `lag1` that is
/// not finite (runs that predate it, or fewer than 3 blocks) changes nothing.
Measured widenForCorrelatedBlocks(const Measured& m, const Measured& lag1, std::string& note);

} // namespace study
