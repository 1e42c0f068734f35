// SPDX-License-Identifier: MIT
/// ProgressLine now lives in libcore (shared with edwards_anneal); this name stays for shear_md.
#pragma once

#include "core/run/progress_line.hpp"

namespace shear_md {
using core::run::ProgressLine;
} // namespace shear_md
