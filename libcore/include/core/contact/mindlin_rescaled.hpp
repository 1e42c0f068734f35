// SPDX-License-Identifier: MIT
/// Mindlin tangential spring in force form, rescaled on unloading: it never creates energy.
#pragma once

#include "core/contact/contact_geometry.hpp"
#include "core/contact/mindlin.hpp"

#include <algorithm>
#include <cmath>

namespace core::contact {

/// Mindlin no-slip tangential spring with stiffness k_t = 8G*a, a = √(R*δ) (physics.md §2.1),
/// stored as the tangential force F_t itself and capped by Coulomb (Cundall–Strack sliding). This
/// is LAMMPS pair granular's `mindlin_rescale/force`.
///
/// Why this form: the spring holds the energy W = |F_t|²/(2k_t). Each step
/// - the turn into the new tangent plane keeps |F_t|, so W is unchanged;
/// - the increment ΔF_t = −k_t v_t dt exchanges exactly −F_t·v_t dt with the kinetic energy;
/// - on loading (a grows) F_t is kept, so W = |F_t|²/(2k_t) falls;
/// - on unloading (a shrinks) F_t is scaled by a/a_prev: the stick zone shrinks with the contact,
///   and W falls by the same factor;
/// - the Coulomb cap only shortens F_t.
/// No step raises W except by work of the grains, so a sticking collision cannot gain energy. The
/// total-displacement form (mindlin.hpp, LAMMPS `mindlin`) gains ∫ ½|ξ|² dk_t instead: +2.5e-4 of
/// the impact energy in a sticking oblique collision.
struct MindlinRescaled {
    using Params = Mindlin::Params; ///< G* and μ, as for the total-displacement spring
    struct History {
        Vec3 force = Vec3::Zero();  ///< F_t on i [N], in the tangent plane
        double contactRadius = 0.0; ///< a at the previous evaluation [m]; 0 for a new contact

        /// Flat form for checkpoints: kValues doubles.
        static constexpr std::size_t kValues = 4;
        void save(double* out) const
        {
            for (int a = 0; a < 3; ++a) out[a] = force[a];
            out[3] = contactRadius;
        }
        void load(const double* in)
        {
            for (int a = 0; a < 3; ++a) force[a] = in[a];
            contactRadius = in[3];
        }
    };
    static constexpr bool hasHistory = true;
    static constexpr bool needsRotation = true;
    Params params;

    /// Tangential stiffness 8G*√(R*δ) [N/m], the same as the total-displacement spring's.
    double stiffness(double overlap, double effectiveRadius) const { return Mindlin{params}.stiffness(overlap, effectiveRadius); }

    /// Updates F_t over dt and returns it (the tangential force on i) [N].
    /// @param normalForce the normal force magnitude on this contact (≥ 0) [N]
    [[gnu::always_inline]] Vec3 evaluate(const ContactGeometry& g, double normalForce, History& history,
                                         double dt) const
    {
        // On a local copy, stored back once: through a reference into the history the compiler
        // must assume that the writes to the particles' forces may alias it, and spilled F_t to
        // the stack, whose wider reload missed store forwarding (perf: 12% of a frictional step).
        Vec3 force = history.force;
        turnIntoTangentPlane(force, g.normal);
        // a/a_prev when unloading, exactly 1 otherwise (and for a new contact, a_prev = 0), without
        // a branch: in a sheared packing about half the contacts unload at each step, and the
        // branch was mispredicted ~0.5 times per contact (callgrind's branch simulation).
        const double a = g.contactRadius;
        force *= a / std::max(history.contactRadius, a);
        history.contactRadius = a;

        const Vec3 tangentialVelocity = g.relativeVelocity - g.normalSpeed * g.normal;
        force -= (8.0 * params.effectiveShearModulus * a * dt) * tangentialVelocity;

        const double limit = params.friction * normalForce;
        const double magnitude2 = force.squaredNorm();
        if (magnitude2 > limit * limit) force *= limit / std::sqrt(magnitude2); // slip on the cone
        history.force = force;
        return force;
    }
};

} // namespace core::contact
