// SPDX-License-Identifier: MIT
/// accumulateContactForces<Law>: the one pair loop that applies a contact law to all pairs.
#pragma once

#include "core/box.hpp"
#include "core/contact/contact_law.hpp"
#include "core/contact/contact_store.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/particle_system.hpp"

#include <cmath>

namespace core::contact {

/// What one pass over the pairs found. Energy, virial and contact counts are filled only when the
/// loop is instantiated with observables (sampling steps); the stiffness and overlap extremes are
/// always tracked, because the stability monitor reads them every step.
struct ContactSummary {
    double elasticEnergy = 0.0;        ///< Σ V(δ) [J]
    Mat3 virial = Mat3::Zero();        ///< Σ_pairs r_ij ⊗ F_ij, r_ij = r_i − r_j, F_ij on i [J]
    Index contacts = 0;                ///< pairs with δ > 0
    double maxRelativeOverlap = 0.0;   ///< max δ/(R_i + R_j)
    double maxStiffnessPerMass = 0.0;  ///< max k_n/m* over contacts [s⁻²]
    Index worstI = -1;                 ///< pair with the largest relative overlap
    Index worstJ = -1;
};

/// Adds the contact forces (and torques, when the law needs rotation) of every pair in `pairs` to
/// particles.force / particles.torque, using the peculiar velocities stored in `particles` (the
/// half-step velocities in velocity Verlet). Newton III holds pair by pair.
/// @param contactPairs when observing and not null, receives every pair in contact
template <bool kObserve, class Law>
ContactSummary accumulateContactForces(const Law& law, ParticleSystem& particles, const Box& box,
                                       const neighbor::NeighborList& neighbors,
                                       ContactStoreFor<Law>& store, double shearRate, double dt,
                                       std::vector<neighbor::Pair>* contactPairs = nullptr)
{
    ContactSummary summary;
    const auto& pairs = neighbors.pairs();
    const auto& constants = neighbors.constants();
    const double* radius = particles.radius.data();
    std::size_t worstSlot = pairs.size();
    for (std::size_t slot = 0; slot < pairs.size(); ++slot) {
        const Index i = pairs[slot].i;
        const Index j = pairs[slot].j;
        const neighbor::PairConstants& pc = constants[slot];
        const PairImage image = box.separation(particles.position.col(i), particles.position.col(j));
        const double distanceSquared = image.dr.squaredNorm();
        if (distanceSquared >= pc.contactDistance * pc.contactDistance) {
            if constexpr (Law::hasHistory) store[slot] = typename Law::History{};
            continue;
        }
        const double distance = std::sqrt(distanceSquared);
        const double overlap = pc.contactDistance - distance;

        ContactGeometry g;
        g.normal = image.dr * (1.0 / distance);
        g.overlap = overlap;
        g.effectiveRadius = pc.effectiveRadius;
        g.effectiveMass = pc.effectiveMass;
        g.armI = radius[i] - 0.5 * overlap;
        g.armJ = radius[j] - 0.5 * overlap;
        g.relativeVelocity = box.relativeVelocity(particles.velocity.col(i), particles.velocity.col(j),
                                                  image, shearRate);
        if constexpr (Law::needsRotation) {
            g.relativeVelocity += g.normal.cross(g.armI * particles.angularVelocity.col(i) +
                                                 g.armJ * particles.angularVelocity.col(j));
        }

        typename Law::History scratch{};
        typename Law::History* history = &scratch;
        if constexpr (Law::hasHistory) history = &store[slot];
        const ContactForce cf = law.evaluate(g, *history, dt);

        particles.force.col(i) += cf.force;
        particles.force.col(j) -= cf.force;
        if constexpr (Law::needsRotation) {
            particles.torque.col(i) += cf.torqueI;
            particles.torque.col(j) += cf.torqueJ;
        }

        // Monitor extremes, kept without divisions: overlap relative to the contact distance and
        // k_n/m*, both from the per-pair constants.
        const double relativeOverlap = overlap * pc.inverseContactDistance;
        if (relativeOverlap > summary.maxRelativeOverlap) {
            summary.maxRelativeOverlap = relativeOverlap;
            worstSlot = slot;
        }
        summary.maxStiffnessPerMass =
            std::max(summary.maxStiffnessPerMass, cf.normalStiffness * pc.inverseEffectiveMass);
        if constexpr (kObserve) {
            summary.elasticEnergy += law.energy(g);
            summary.virial.noalias() += image.dr * cf.force.transpose();
            ++summary.contacts;
            if (contactPairs) contactPairs->push_back(pairs[slot]);
        }
    }
    if (worstSlot < pairs.size()) {
        summary.worstI = pairs[worstSlot].i;
        summary.worstJ = pairs[worstSlot].j;
    }
    return summary;
}

} // namespace core::contact
