// SPDX-License-Identifier: MIT
/// ContactLaw<Normal, Tangential>: a normal and a tangential model composed into one pair law.
#pragma once

#include "core/contact/contact_geometry.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/mindlin.hpp"
#include "core/contact/mindlin_rescaled.hpp"
#include "core/contact/no_friction.hpp"

namespace core::contact {

/// Force and torques of one contact. `force` acts on i; j receives −force (Newton III).
struct ContactForce {
    Vec3 force;           ///< total contact force on i [N]
    Vec3 torqueI;         ///< torque on i [N m] (zero without rotation)
    Vec3 torqueJ;         ///< torque on j [N m]
    double normalStiffness; ///< dF_n/dδ [N/m], for the time-step monitor
};

/// Composes a normal model (Hertz) and a tangential model (MindlinRescaled, Mindlin or NoFriction). Everything the
/// pair loop must decide per pair is a compile-time trait of this type.
template <class Normal, class Tangential>
struct ContactLaw {
    using History = typename Tangential::History;
    static constexpr bool hasHistory = Tangential::hasHistory;
    static constexpr bool needsRotation = Tangential::needsRotation;

    Normal normal;
    Tangential tangential;

    /// Contact force on i for geometry g; updates the tangential history over dt.
    /// Always inlined into the pair loop: a call per pair costs more than the formula.
    [[gnu::always_inline]] ContactForce evaluate(const ContactGeometry& g, History& history, double dt) const
    {
        const NormalForce fn = normal.evaluate(g);
        ContactForce out{fn.magnitude * g.normal, Vec3::Zero(), Vec3::Zero(), fn.stiffness};
        if constexpr (hasHistory) {
            const Vec3 ft = tangential.evaluate(g, fn.magnitude, history, dt);
            out.force += ft;
            // The tangential force acts at the contact point: arm −a_i n from i, +a_j n from j.
            const Vec3 nCrossF = g.normal.cross(ft);
            out.torqueI = -g.armI * nCrossF;
            out.torqueJ = -g.armJ * nCrossF;
        } else {
            (void)history;
            (void)dt;
        }
        return out;
    }

    /// Elastic energy stored in the normal deformation [J] (the tangential spring energy is not
    /// included: it is path dependent).
    double energy(const ContactGeometry& g) const { return normal.energy(g.overlap, g.effectiveRadius); }
};

using FrictionlessHertz = ContactLaw<Hertz, NoFriction>;
using HertzMindlin = ContactLaw<Hertz, Mindlin>;
using HertzMindlinRescaled = ContactLaw<Hertz, MindlinRescaled>;

} // namespace core::contact
