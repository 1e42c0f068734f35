// SPDX-License-Identifier: MIT
/// The automatic time step and the monitor that stops a run when it becomes unsafe.
#pragma once

#include "core/contact/contact_forces.hpp"
#include "core/contact/material.hpp"
#include "core/particle_system.hpp"

namespace core::integrate {

/// Time-step rule for persistent Hertz contacts (physics.md §8).
///
/// The stiffest pair mode is ω_pair = √(k_n/m*) with k_n = 2E*√(R*δ_ref), evaluated for the
/// smallest pair (R* = R_min/2, m* = m_min/2). Collective modes of a packing reach
/// ω_max ≈ √(2Z) ω_pair; with Z = 6 that is √12 ω_pair. We take ω_max Δt = 0.2 (accuracy; the
/// Verlet stability limit is 2), i.e. Δt = 0.0577/ω_pair, about 54 steps per linearised contact
/// time π/ω_pair — the value the LAMMPS anchors use (t_c/Δt = 31–54) and which keeps the NVE energy
/// error ∝ Δt² well inside its bound.
struct TimeStepRule {
    static constexpr double kCollectiveFactor = 3.4641016151377544; ///< √(2Z), Z = 6
    static constexpr double kTargetOmegaDt = 0.2;  ///< ω_max Δt chosen
    static constexpr double kFailOmegaDt = 1.0;    ///< ω_max Δt at which a run is stopped (half the Verlet limit)
    static constexpr double kMinReferenceOverlap = 1e-3; ///< δ_ref floor, relative to the small diameter
};

/// Δt [s] from the rule above, for the given reference overlap δ_ref [m] (the largest overlap
/// expected; floored at kMinReferenceOverlap × 2 R_min).
double chooseTimeStep(const contact::Material& material, const ParticleSystem& particles,
                      double referenceOverlap);

/// ω_max Δt that the rule estimates for a pass over the contacts.
double collectiveOmegaDt(const contact::ContactSummary& summary, double dt);

/// Stops a run, with a diagnosis, before it produces garbage: a non-finite state, an overlap
/// beyond `maxRelativeOverlap` (δ/(R_i + R_j)), or ω_max Δt beyond TimeStepRule::kFailOmegaDt.
struct StabilityMonitor {
    double maxRelativeOverlap = 0.25;

    /// @throws NumericalError naming the step, the particle or pair and the numbers
    void check(const contact::ContactSummary& summary, const ParticleSystem& particles, double dt,
               Index step) const;
};

} // namespace core::integrate
