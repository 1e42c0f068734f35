// SPDX-License-Identifier: MIT
#include "diffusive_regime.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace study {

std::string diffusiveRegime(const Measured& msdAtFitStart, double largeDiameter, const Measured& diffusion,
                            const Measured& wideWindowDiffusion)
{
    if (!std::isfinite(msdAtFitStart.value) || !std::isfinite(wideWindowDiffusion.value)) return "not checked";
    std::ostringstream why;
    why << std::setprecision(2);
    const double reached = msdAtFitStart.value / (largeDiameter * largeDiameter);
    const double change = wideWindowDiffusion.value / diffusion.value - 1.0;
    if (!(reached >= kDiffusiveMsd)) why << "MSD_z at the window's start " << reached << " d_L^2, below " << kDiffusiveMsd;
    if (!(std::abs(change) <= kWindowTolerance))
        why << (why.tellp() > 0 ? "; " : "") << "D_z changes by " << 100.0 * change << "% with the longer window";
    return why.tellp() > 0 ? "sub-diffusive (" + why.str() + ")" : "diffusive";
}

} // namespace study
