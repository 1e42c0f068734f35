// SPDX-License-Identifier: MIT
/// Pure observables of a particle state: stresses, kinetic temperatures, coordination, profiles.
#pragma once

#include "core/box.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/particle_system.hpp"

#include <vector>

namespace core::observe {

/// Selects all particles (kAll) or one species (kSmall, kLarge).
inline constexpr int kAll = -1;

/// Pressure tensor P_αβ = (1/V)[Σ m c_α c_β + Σ_pairs r_ij,α F_ij,β] split into its parts
/// (physics.md §4.3; peculiar velocities, so the streaming flow is not counted).
struct PressureTensor {
    Mat3 contact;  ///< virial part [Pa]
    Mat3 kinetic;  ///< peculiar kinetic part [Pa]
    Mat3 total() const { return contact + kinetic; }
    /// p = tr P/3 of the contact part, > 0 for repulsive contacts [Pa]
    double contactPressure() const { return contact.trace() / 3.0; }
    /// σ_xy = −P_xy of the contact part, > 0 for γ̇ > 0 (the paper's shear stress) [Pa]
    double contactShearStress() const { return -contact(0, 1); }
};

/// Builds the pressure tensor from a contact virial Σ r_ij ⊗ F_ij [J] and the velocities.
PressureTensor pressureTensor(const ParticleSystem& particles, const Box& box, const Mat3& virial);

/// ½ Σ m c² over the selected particles (peculiar translational) [J].
double kineticEnergy(const ParticleSystem& particles, int species = kAll);
/// ½ Σ I ω² [J]; 0 without rotation.
double rotationalEnergy(const ParticleSystem& particles);
/// The paper's granular temperature T_K = (1/N_s) Σ m c_z² over the selected particles [J].
double kineticTemperature(const ParticleSystem& particles, int species = kAll);
/// Number of particles of a species (or all).
Index countOf(const ParticleSystem& particles, int species);

/// Coordination after removing rattlers.
struct Coordination {
    double meanContacts;  ///< Z = 2 N_c/N_nr over the non-rattlers (0 when all rattle)
    Index rattlers;       ///< particles removed
    Index contacts;       ///< contacts between non-rattlers
};

/// Z with rattlers excluded: particles with fewer than `minContacts` contacts are removed
/// repeatedly (their contacts no longer count for their neighbours) until none is left.
/// `minContacts` = 4 = d + 1 for frictionless spheres (the fewest that can balance forces in 3D),
/// 2 for frictional spheres.
Coordination coordination(const std::vector<neighbor::Pair>& contactPairs, Index n, int minContacts);

/// Mean lab-frame flow velocity ⟨v_x⟩ = ⟨c_x⟩ + γ̇ y in `bins` equal slabs of y [m/s].
std::vector<double> velocityProfile(const ParticleSystem& particles, const Box& box, double shearRate,
                                    int bins);

/// Solid volume fraction φ = Σ (4/3)πR³ / V.
double volumeFraction(const ParticleSystem& particles, const Box& box);

} // namespace core::observe
