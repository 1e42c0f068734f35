// SPDX-License-Identifier: MIT
/// Whether D_z is a long-time slope: the MSD must have left the cage inside the fit window, and the
/// slope must not change when the window reaches back further. A window short of that measures
/// the sub-diffusive plateau: D_z then depends on the window and moves with the rate (the first
/// claims study's slowest runs fitted MSDs of 10⁻⁴–10⁻² d_L²).
#pragma once

#include "result_file.hpp"

#include <string>

namespace study {

/// The MSD_z at the start of the fit window must reach this fraction of d_L² ((0.1 d_L)², a
/// tenth of a diameter: beyond the cage of a jammed packing).
constexpr double kDiffusiveMsd = 0.01;
/// D_z from the window reaching back to half its start must agree with D_z to this fraction.
constexpr double kWindowTolerance = 0.2;

/// "diffusive", "sub-diffusive (…)" naming the failed condition, or "not checked" when the run
/// predates the check (no msd_z_fit_start).
std::string diffusiveRegime(const Measured& msdAtFitStart, double largeDiameter, const Measured& diffusion,
                            const Measured& wideWindowDiffusion);

} // namespace study
