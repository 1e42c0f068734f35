// SPDX-License-Identifier: MIT
/// The code version (GRANTHERM_CODE_VERSION is defined for this file alone, see libcore/CMakeLists.txt).
#include "core/version.hpp"

namespace core {

const char* codeVersion() { return GRANTHERM_CODE_VERSION; }

bool builtWithOpenMP()
{
#ifdef _OPENMP
    return true;
#else
    return false;
#endif
}

} // namespace core
