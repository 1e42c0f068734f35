// SPDX-License-Identifier: MIT
/// BAOAB Langevin integrator on peculiar velocities (Leimkuhler & Matthews 2013).
#pragma once

#include "core/integrate/velocity_verlet.hpp"
#include "core/random/random_stream.hpp"

#include <cmath>

namespace core::integrate {

/// Langevin bath acting on the peculiar velocity c = v − γ̇ y x̂.
struct Langevin {
    double temperature; ///< T [J] (k_B = 1), ≥ 0
    double friction;    ///< γ [1/s], > 0
};

/// O step: c ← e^{−γΔt} c + √(T/m (1 − e^{−2γΔt})) ξ, exact for the Ornstein–Uhlenbeck part.
void ornsteinUhlenbeck(ParticleSystem& particles, const Langevin& bath, double dt,
                       random::RandomStream& noise);

/// One BAOAB step (physics.md §7.1): B ½dt, A ½dt, O dt, A ½dt, forces, B ½dt. Configurational
/// sampling is exact for a harmonic oscillator at any stable ωΔt (⟨q²⟩ = T/k); the on-step
/// kinetic temperature is low by the factor 1 − ω²Δt²/4.
template <class ForceFunction>
void baoabStep(ParticleSystem& particles, Box& box, double dt, double shearRate, const Langevin& bath,
               random::RandomStream& noise, ForceFunction&& computeForces)
{
    kick(particles, 0.5 * dt, shearRate);
    drift(particles, 0.5 * dt, shearRate);
    box.addStrain(0.5 * shearRate * dt);
    ornsteinUhlenbeck(particles, bath, dt, noise);
    drift(particles, 0.5 * dt, shearRate);
    box.addStrain(0.5 * shearRate * dt);
    wrapAll(particles, box);
    computeForces();
    kick(particles, 0.5 * dt, shearRate);
}

} // namespace core::integrate
