// SPDX-License-Identifier: MIT
/// writeResult: one scalar of a program's /results contract, with its unit and standard error.
#pragma once

#include "core/io/h5_file.hpp"

#include <span>
#include <string>

namespace core::run {

/// Writes a scalar result with its unit and standard error (results contract: docs/results-format.md).
inline void writeResult(core::io::H5File& file, const std::string& name, double value, double error,
                        const std::string& unit, const std::string& description)
{
    file.writeDataset("/results/" + name, std::span<const double>(&value, 1), {}, unit, description);
    file.writeDataset("/results/" + name + "_err", std::span<const double>(&error, 1), {}, unit,
                      "standard error of " + name + " from block averages");
}

} // namespace core::run
