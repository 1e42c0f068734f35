// SPDX-License-Identifier: MIT
/// enumerate_stationary's configuration and its two outputs (HDF5 catalogue, text table).
#pragma once

#include "core/enumerate/stationary_enumeration.hpp"

#include <string>
#include <vector>

namespace enumerate_stationary {

struct Config {
    std::string out;
    core::enumerate::SmallSystemSpec system;
    core::enumerate::EnumerationParams enumeration;
    std::vector<double> temperatures; ///< T [J] of the weighted-⟨E⟩ table; empty: a decade ladder around the E scale
};

/// The text table beside the catalogue: out with .h5 replaced by .txt (or .txt appended).
std::string tablePath(const std::string& out);

/// Writes out (atomically: H5File::commit) and out with .h5 replaced by .txt (written to a
/// temporary and renamed), so that a failed run leaves neither.
void writeCatalogue(const Config& config, const core::enumerate::SmallSystem& system,
                    const core::enumerate::Enumeration& result);

} // namespace enumerate_stationary
