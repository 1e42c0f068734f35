// SPDX-License-Identifier: MIT
/// requireSameConfiguration: a resumed run must continue the run it resumes.
#pragma once

#include "core/io/h5_file.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace core::run {

/// Every key of `resolved` must equal the value the interrupted run stored as an attribute of
/// /parameters in its partial output `partial`, except those in `free` (keys that do not change
/// the physics, e.g. the checkpoint interval).
/// @throws InputError naming the first key that differs, its two values and what to do
inline void requireSameConfiguration(const io::H5File& partial,
                                     const std::vector<std::pair<std::string, std::string>>& resolved,
                                     const std::vector<std::string>& free)
{
    for (const auto& [key, value] : resolved) {
        if (std::find(free.begin(), free.end(), key) != free.end()) continue;
        if (!partial.hasAttribute("/parameters", key)) continue;
        const std::string stored = partial.stringAttribute("/parameters", key);
        if (stored != value)
            throw InputError("--resume: " + key + " = '" + value + "', but the interrupted run used '" + stored +
                             "'; resume with the configuration it was started with");
    }
}

} // namespace core::run
