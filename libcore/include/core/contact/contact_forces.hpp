// SPDX-License-Identifier: MIT
/// accumulateContactForces<Law>: the one pair loop that applies a contact law to all pairs.
#pragma once

#include "core/box.hpp"
#include "core/contact/contact_law.hpp"
#include "core/contact/contact_store.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/particle_system.hpp"

#include <cmath>
#include <vector>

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

/// Per-thread scratch of the parallel pair loop: force and torque buffers, partial summaries and
/// contact lists, kept between steps so that the loop allocates nothing.
struct ThreadBuffers {
    std::vector<Eigen::Matrix3Xd> force;
    std::vector<Eigen::Matrix3Xd> torque;
    std::vector<std::vector<neighbor::Pair>> contacts;
};

/// Applies the law to one pair slot; adds to `force`/`torque` (a thread's buffer or the particles').
template <bool kObserve, class Law>
[[gnu::always_inline]] inline void contactOfSlot(const Law& law, const ParticleSystem& particles, const Box& box,
                                                 const neighbor::NeighborList& neighbors,
                                                 ContactStoreFor<Law>& store, double shearRate, double dt,
                                                 std::size_t slot, Eigen::Matrix3Xd& force,
                                                 Eigen::Matrix3Xd& torque, ContactSummary& summary,
                                                 std::size_t& worstSlot,
                                                 std::vector<neighbor::Pair>* contactPairs)
{
    const neighbor::Pair pair = neighbors.pairs()[slot];
    const Index i = pair.i;
    const Index j = pair.j;
    const neighbor::PairConstants& pc = neighbors.constants()[slot];
    const PairImage image = box.separation(particles.position.col(i), particles.position.col(j));
    const double distanceSquared = image.dr.squaredNorm();
    if (distanceSquared >= pc.contactDistance * pc.contactDistance) {
        if constexpr (Law::hasHistory) store[slot] = typename Law::History{};
        return;
    }
    const double distance = std::sqrt(distanceSquared);
    const double overlap = pc.contactDistance - distance;

    ContactGeometry g;
    g.normal = image.dr * (1.0 / distance);
    g.overlap = overlap;
    g.effectiveRadius = pc.effectiveRadius;
    g.effectiveMass = pc.effectiveMass;
    g.armI = particles.radius[i] - 0.5 * overlap;
    g.armJ = particles.radius[j] - 0.5 * overlap;
    g.relativeVelocity =
        box.relativeVelocity(particles.velocity.col(i), particles.velocity.col(j), image, shearRate);
    if constexpr (Law::needsRotation) {
        g.relativeVelocity += g.normal.cross(g.armI * particles.angularVelocity.col(i) +
                                             g.armJ * particles.angularVelocity.col(j));
    }
    completeGeometry(g);

    typename Law::History scratch{};
    typename Law::History* history = &scratch;
    if constexpr (Law::hasHistory) history = &store[slot];
    const ContactForce cf = law.evaluate(g, *history, dt);

    force.col(i) += cf.force;
    force.col(j) -= cf.force;
    if constexpr (Law::needsRotation) {
        torque.col(i) += cf.torqueI;
        torque.col(j) += cf.torqueJ;
    } else {
        (void)torque;
    }

    // Monitor extremes, kept without divisions: overlap relative to the contact distance and
    // k_n/m*, both from the per-pair constants.
    const double relativeOverlap = overlap * pc.inverseContactDistance;
    if (relativeOverlap > summary.maxRelativeOverlap) {
        summary.maxRelativeOverlap = relativeOverlap;
        worstSlot = slot;
    }
    summary.maxStiffnessPerMass = std::max(summary.maxStiffnessPerMass, cf.normalStiffness * pc.inverseEffectiveMass);
    if constexpr (kObserve) {
        summary.elasticEnergy += law.energy(g);
        summary.virial.noalias() += image.dr * cf.force.transpose();
        ++summary.contacts;
        if (contactPairs) contactPairs->push_back(pair);
    } else {
        (void)contactPairs;
    }
}

/// Applies the law to the slots [begin, end). `flatten` inlines everything below it (the image
/// separation, the law, Eigen's small-vector operations): without it GCC's growth limits for a
/// function this large left Box::separation and two Eigen assignments as calls, and their results
/// came back through the stack by loads wider than the stores (store-forwarding stalls: 20% of a
/// frictional step under perf).
template <bool kObserve, class Law>
[[gnu::flatten]] void contactsOfSlots(const Law& law, const ParticleSystem& particles, const Box& box,
                                      const neighbor::NeighborList& neighbors, ContactStoreFor<Law>& store,
                                      double shearRate, double dt, std::size_t begin, std::size_t end,
                                      Eigen::Matrix3Xd& force, Eigen::Matrix3Xd& torque, ContactSummary& summary,
                                      std::size_t& worstSlot, std::vector<neighbor::Pair>* contactPairs)
{
    for (std::size_t slot = begin; slot < end; ++slot)
        contactOfSlot<kObserve>(law, particles, box, neighbors, store, shearRate, dt, slot, force, torque, summary,
                                worstSlot, contactPairs);
}

/// Adds the contact forces (and torques, when the law needs rotation) of every pair in the list to
/// particles.force / particles.torque, using the peculiar velocities stored in `particles` (the
/// half-step velocities in velocity Verlet). Newton III holds pair by pair.
///
/// With `threads` > 1 (OpenMP), the pairs are split into `threads` fixed contiguous chunks, each
/// chunk adds into its own buffer, and the buffers are summed in chunk order: the result depends
/// on the requested thread count but not on how many threads the runtime grants, and is
/// reproducible for a given count (restarts stay bit-identical).
/// @param contactPairs when observing and not null, receives every pair in contact, in list order
template <bool kObserve, class Law>
ContactSummary accumulateContactForces(const Law& law, ParticleSystem& particles, const Box& box,
                                       const neighbor::NeighborList& neighbors,
                                       ContactStoreFor<Law>& store, double shearRate, double dt,
                                       std::vector<neighbor::Pair>* contactPairs = nullptr,
                                       int threads = 1, ThreadBuffers* buffers = nullptr)
{
    const std::size_t slots = neighbors.pairs().size();
    ContactSummary summary;
    std::size_t worstSlot = slots;
    if (threads <= 1 || buffers == nullptr) {
        contactsOfSlots<kObserve>(law, particles, box, neighbors, store, shearRate, dt, 0, slots, particles.force,
                                  particles.torque, summary, worstSlot, contactPairs);
    } else {
        const auto n = particles.size();
        buffers->force.resize(static_cast<std::size_t>(threads));
        buffers->torque.resize(static_cast<std::size_t>(threads));
        buffers->contacts.resize(static_cast<std::size_t>(threads));
        std::vector<ContactSummary> partial(static_cast<std::size_t>(threads));
        std::vector<std::size_t> worst(static_cast<std::size_t>(threads), slots);
        // One chunk per requested thread, handed out by the loop: every chunk is done whatever
        // number of threads the runtime grants (OMP_THREAD_LIMIT, a cluster's CPU set), and the
        // sum depends on the requested count alone.
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static, 1)
#endif
        for (int chunk = 0; chunk < threads; ++chunk) {
            const auto k = static_cast<std::size_t>(chunk);
            Eigen::Matrix3Xd& force = buffers->force[k];
            Eigen::Matrix3Xd& torque = buffers->torque[k];
            force.setZero(3, n);
            if constexpr (Law::needsRotation) torque.setZero(3, n);
            auto* contacts = contactPairs ? &buffers->contacts[k] : nullptr;
            if (contacts) contacts->clear();
            const std::size_t begin = slots * k / static_cast<std::size_t>(threads);
            const std::size_t end = slots * (k + 1) / static_cast<std::size_t>(threads);
            // Accumulate into locals: the partial summaries share cache lines, and updating them
            // per contact made two threads slower than one (false sharing).
            ContactSummary local;
            std::size_t localWorst = slots;
            contactsOfSlots<kObserve>(law, particles, box, neighbors, store, shearRate, dt, begin, end, force, torque,
                                      local, localWorst, contacts);
            partial[k] = local;
            worst[k] = localWorst;
        }
        for (std::size_t k = 0; k < static_cast<std::size_t>(threads); ++k) {
            particles.force += buffers->force[k];
            if constexpr (Law::needsRotation) particles.torque += buffers->torque[k];
            const ContactSummary& p = partial[k];
            if (p.maxRelativeOverlap > summary.maxRelativeOverlap) {
                summary.maxRelativeOverlap = p.maxRelativeOverlap;
                worstSlot = worst[k];
            }
            summary.maxStiffnessPerMass = std::max(summary.maxStiffnessPerMass, p.maxStiffnessPerMass);
            summary.elasticEnergy += p.elasticEnergy;
            summary.virial += p.virial;
            summary.contacts += p.contacts;
            if (contactPairs)
                contactPairs->insert(contactPairs->end(), buffers->contacts[k].begin(), buffers->contacts[k].end());
        }
    }
    if (worstSlot < slots) {
        summary.worstI = neighbors.pairs()[worstSlot].i;
        summary.worstJ = neighbors.pairs()[worstSlot].j;
    }
    return summary;
}

} // namespace core::contact
