// SPDX-License-Identifier: MIT
/// Mindlin tangential spring, total-displacement form, with Coulomb sliding (Cundall–Strack rescale).
#pragma once

#include "core/contact/contact_geometry.hpp"

#include <cmath>

namespace core::contact {

/// Mindlin no-slip tangential force F_t = −k_t ξ with k_t = 8G*a, a = √(R*δ) (physics.md §2.1),
/// capped by Coulomb: when |F_t| > μ F_n the spring is rescaled so that |F_t| = μ F_n and the
/// contact slides (Cundall & Strack 1979); it survives while δ > 0.
///
/// ξ is the accumulated tangential displacement of i relative to j. Each step it is first rotated
/// into the current tangent plane keeping its length (the contact frame turns with the pair), then
/// incremented by v_t dt. This is LAMMPS pair granular's `mindlin` (total-displacement form), so
/// runs from the same data file can be compared. It is not conservative while a changes: a
/// sticking oblique collision without damping ends with ΔKE = ∫ ½|ξ|² dk_t ≠ 0 (+2.5e-4 of the
/// impact energy, converged in Δt; CollisionHertzMindlin.StickingObliqueCollision…). shear_md's
/// default is therefore the passive MindlinRescaled (mindlin_rescaled.hpp); this form is kept as
/// contact.tangential-spring = total-displacement.
struct Mindlin {
    struct Params {
        double effectiveShearModulus; ///< G* = G/[2(2−ν)] [Pa]
        double friction;              ///< μ ≥ 0
    };
    struct History {
        Vec3 displacement = Vec3::Zero(); ///< ξ [m], in the tangent plane, i relative to j

        /// Flat form for checkpoints: kValues doubles.
        static constexpr std::size_t kValues = 3;
        void save(double* out) const { for (int a = 0; a < 3; ++a) out[a] = displacement[a]; }
        void load(const double* in) { for (int a = 0; a < 3; ++a) displacement[a] = in[a]; }
    };
    static constexpr bool hasHistory = true;
    static constexpr bool needsRotation = true;
    Params params;

    /// Tangential stiffness 8G*√(R*δ) [N/m].
    double stiffness(double overlap, double effectiveRadius) const
    {
        return 8.0 * params.effectiveShearModulus * std::sqrt(effectiveRadius * overlap);
    }

    /// Updates ξ over dt and returns the tangential force on i [N].
    /// @param normalForce the normal force magnitude on this contact (≥ 0) [N]
    [[gnu::always_inline]] Vec3 evaluate(const ContactGeometry& g, double normalForce, History& history,
                                         double dt) const
    {
        Vec3 xi = history.displacement; // a local copy, as in MindlinRescaled::evaluate
        turnIntoTangentPlane(xi, g.normal);

        const Vec3 tangentialVelocity = g.relativeVelocity - g.normalSpeed * g.normal;
        xi += tangentialVelocity * dt;

        const double kt = 8.0 * params.effectiveShearModulus * g.contactRadius;
        Vec3 force = -kt * xi;
        const double limit = params.friction * normalForce;
        const double magnitude2 = force.squaredNorm();
        if (magnitude2 > limit * limit) {
            // Slip: the spring stretches no further than the Coulomb cone allows.
            force *= limit / std::sqrt(magnitude2);
            xi = -force / kt;
        }
        history.displacement = xi;
        return force;
    }
};

} // namespace core::contact
