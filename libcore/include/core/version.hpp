// SPDX-License-Identifier: MIT
/// What this build is: the code version written into every output file, and whether it can run
/// threads.
#pragma once

namespace core {

/// `git describe` of the source tree at configure time (or the project version outside git).
/// Defined in one translation unit only, so a new version recompiles one file, not the project.
const char* codeVersion();

/// True when libcore was compiled with OpenMP (run.threads > 1 is then honoured).
bool builtWithOpenMP();

} // namespace core
