// SPDX-License-Identifier: MIT
/// The common wording of range checks.
#include "core/types.hpp"

#include <sstream>

namespace core {

void requireInRange(bool ok, const char* key, double value, const char* allowed)
{
    if (ok) return;
    std::ostringstream msg;
    msg << key << " = " << value << " is out of range; allowed: " << allowed;
    throw InputError(msg.str());
}

} // namespace core
