// SPDX-License-Identifier: MIT
/// writeResult now lives in libcore (shared with edwards_anneal); this name stays for shear_md.
#pragma once

#include "core/run/results.hpp"

namespace shear_md {
using core::run::writeResult;
} // namespace shear_md
