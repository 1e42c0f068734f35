// SPDX-License-Identifier: MIT
/// Velocity Verlet for the SLLOD equations of motion, as separate kick, drift and wrap sub-steps.
#pragma once

#include "core/box.hpp"
#include "core/particle_system.hpp"

namespace core::integrate {

/// Kick: c += h (F/m − γ̇ c_y x̂) and, with rotation, ω += h τ/I (SLLOD, physics.md §4.2, with
/// peculiar velocities c). The SLLOD term uses c_y before its own update, so a force-free
/// particle follows c_x(t) = c_x(0) − γ̇ t c_y(0) exactly.
void kick(ParticleSystem& particles, double h, double shearRate);

/// Drift: r += dt (c + γ̇ ȳ x̂) with ȳ = y + c_y dt/2, the mid-step height (exact for the affine
/// advection of a particle moving uniformly in y).
void drift(ParticleSystem& particles, double dt, double shearRate);

/// Wraps every particle into the box (Box::wrap), counting images.
void wrapAll(ParticleSystem& particles, const Box& box);

/// One velocity-Verlet step: kick ½dt, drift dt, advance the shear, wrap, forces, kick ½dt.
/// Velocity-dependent forces (damping, drag) see the half-step velocities, as in LAMMPS.
/// @param computeForces callable that fills particles.force (and torque) for the current state
template <class ForceFunction>
void velocityVerletStep(ParticleSystem& particles, Box& box, double dt, double shearRate,
                        ForceFunction&& computeForces)
{
    kick(particles, 0.5 * dt, shearRate);
    drift(particles, dt, shearRate);
    box.addStrain(shearRate * dt);
    wrapAll(particles, box);
    computeForces();
    kick(particles, 0.5 * dt, shearRate);
}

} // namespace core::integrate
