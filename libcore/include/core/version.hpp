// SPDX-License-Identifier: MIT
/// The code version written into every output file.
#pragma once

namespace core {

/// `git describe` of the source tree at configure time (or the project version outside git).
/// Defined in one translation unit only, so a new version recompiles one file, not the project.
const char* codeVersion();

} // namespace core
