// SPDX-License-Identifier: MIT
/// ProbeForce: the small constant force f ε_i ẑ of the mobility measurement.
#pragma once

#include "core/particle_system.hpp"

#include <cmath>
#include <cstdint>

namespace core {

/// Constant force f ε_i ẑ along the vorticity axis with charges ε_i = ±1 (physics.md §5.1,
/// δU = −f Σ ε_i z_i). The charges are balanced within each species (Σ ε_i = 0 per species, one
/// particle left at 0 when a species count is odd), so there is no net force and no drift of the
/// centre of mass.
///
/// With a wavenumber k > 0 it is instead the ISF perturbation F_i = −f ε_i sin(k z_i) ẑ of
/// δU = −(f/k) Σ ε_i cos(k z_i) (physics.md §5.2, f a force amplitude [N]); k must be
/// commensurate with L_z (observe::commensurateWavenumber).
struct ProbeForce {
    double amplitude = 0.0;   ///< f [N]
    Eigen::VectorXd charge;   ///< ε_i ∈ {−1, 0, +1}
    double wavenumber = 0.0;  ///< k [1/m]; 0 for the constant force

    /// Adds the probe force to every particle's force.
    void apply(ParticleSystem& particles) const
    {
        if (wavenumber == 0.0) {
            particles.force.row(2) += amplitude * charge.transpose();
            return;
        }
        for (Index p = 0; p < particles.size(); ++p)
            particles.force(2, p) -= amplitude * charge[p] * std::sin(wavenumber * particles.position(2, p));
    }
};

/// Balanced random charges for the given species, from the Charges stream of `seed`.
Eigen::VectorXd balancedCharges(const Eigen::VectorXi& species, std::uint64_t seed);

} // namespace core
