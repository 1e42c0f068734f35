// SPDX-License-Identifier: MIT
/// ProbeForce: the small constant force f ε_i ẑ of the mobility measurement.
#pragma once

#include "core/particle_system.hpp"

#include <cstdint>

namespace core {

/// Constant force f ε_i ẑ along the vorticity axis with charges ε_i = ±1 (physics.md §5.1,
/// δU = −f Σ ε_i z_i). The charges are balanced within each species (Σ ε_i = 0 per species, one
/// particle left at 0 when a species count is odd), so there is no net force and no drift of the
/// centre of mass.
struct ProbeForce {
    double amplitude = 0.0;   ///< f [N]
    Eigen::VectorXd charge;   ///< ε_i ∈ {−1, 0, +1}

    /// Adds f ε_i ẑ to every particle's force.
    void apply(ParticleSystem& particles) const { particles.force.row(2) += amplitude * charge.transpose(); }
};

/// Balanced random charges for the given species, from the Charges stream of `seed`.
Eigen::VectorXd balancedCharges(const Eigen::VectorXi& species, std::uint64_t seed);

} // namespace core
