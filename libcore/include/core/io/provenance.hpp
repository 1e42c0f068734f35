// SPDX-License-Identifier: MIT
#pragma once
/// What every output file records at its root, so that a result can be traced to the program
/// and version that wrote it (the H5MD writer adds the seed and the configuration).
#include "core/io/h5_file.hpp"

#include <string>

namespace core::io {

/// The current time as ISO 8601 UTC, "2026-12-25T12:00:00Z".
std::string utcNow();

/// The root attributes schema_version, program, code_version (core::codeVersion()) and
/// created_utc of a file that is not an H5MD trajectory (fits, enumerations).
void writeProvenance(H5File& file, const std::string& program, int schemaVersion);

} // namespace core::io
