// SPDX-License-Identifier: MIT
/// The inherent structure of a configuration: the minimum of the frictionless Hertz energy E that
/// a FIRE quench at fixed box (and fixed Lees–Edwards strain) reaches from it.
///
/// Why both programs need it: the ergodicity test compares jammed states, i.e. mechanically stable
/// packings. A sheared configuration at a finite rate and the end of an annealing path are not
/// minima of E (the annealing freezes on a plateau of E_J ∝ |∇E|² with residual forces), so both
/// sides are mapped to the minimum below them before their energies are compared.
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/particle_system.hpp"

namespace core::minimize {

struct InherentStructure {
    double energy = 0.0;           ///< E at the minimum [J]
    double startEnergy = 0.0;      ///< E before the quench [J]
    double maxForce = 0.0;         ///< max_i |F_i| at the end [N]
    double meanContactForce = 0.0; ///< ⟨F_n⟩ over the contacts at the start [N]: the force scale
    Index steps = 0;
    bool converged = false;
};

/// Quenches E with FIRE from `particles` (positions; velocities ignored) to
/// max_i |F_i| < relativeTolerance · ⟨F_n⟩; on return `particles` holds the minimum.
/// Only the elastic Hertz part is used: no damping, no friction. With `allImages` E sums over every
/// overlapping image (edwards::evaluateLandscapeAllImages; tiny boxes, `skin` unused).
InherentStructure quenchToMinimum(const contact::Hertz& hertz, ParticleSystem& particles, const Box& box, double skin,
                                  double relativeTolerance = 1e-9, Index maxSteps = 20000, bool allImages = false);

} // namespace core::minimize
