// SPDX-License-Identifier: MIT
/// FIRE quench of the frictionless Hertz energy to the minimum below a configuration.
#include "core/minimize/inherent_structure.hpp"

#include "core/edwards/jammed_energy.hpp"
#include "core/integrate/velocity_verlet.hpp"
#include "core/minimize/fire.hpp"
#include "core/neighbor/neighbor_list.hpp"

#include <cmath>

namespace core::minimize {

InherentStructure quenchToMinimum(const contact::Hertz& hertz, ParticleSystem& particles, const Box& box, double skin,
                                  double relativeTolerance, Index maxSteps, bool allImages)
{
    neighbor::NeighborList list(skin);
    if (!allImages) list.build(particles, box);
    edwards::Landscape l;
    const auto evaluate = [&](Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& f) {
        particles.position = x;
        integrate::wrapAll(particles, box);
        x = particles.position;
        if (allImages) {
            edwards::evaluateLandscapeAllImages(hertz, particles, box, 1.0, l);
        } else {
            if (list.needsRebuild(particles, box)) list.build(particles, box);
            edwards::evaluateLandscape(hertz, particles, box, list, 1.0, l);
        }
        f = l.force;
        return l.energy;
    };
    Eigen::Matrix3Xd x = particles.position;
    Eigen::Matrix3Xd f;
    InherentStructure out;
    out.startEnergy = evaluate(x, f);
    double forceSum = 0.0;
    for (const auto& c : l.contacts) forceSum += -c.firstDerivative;
    out.meanContactForce = l.contacts.empty() ? 0.0 : forceSum / static_cast<double>(l.contacts.size());
    if (l.contacts.empty()) { // nothing overlaps: already the (E = 0) minimum
        out.converged = true;
        return out;
    }
    // Δt from the stiffest mode of E alone, as for the annealing's Δt with a = 1, c_J = 0.
    double omega = edwards::maxAngularFrequency(l, particles, 1.0, 0.0);
    // Far from a minimum (random starts of the stationary-point enumeration) the power iteration
    // can lock onto a negative mode and return 0; the stiffest contact then sets the scale.
    if (!(omega > 0.0) || !std::isfinite(omega)) omega = std::sqrt(2.0 * l.maxStiffness * particles.inverseMass.maxCoeff());
    FireParams params;
    params.timeStep = 0.1 / omega;
    params.maxTimeStep = 1.0 / omega;
    params.forceTolerance = relativeTolerance * out.meanContactForce;
    params.maxSteps = maxSteps;
    const FireResult r = fireMinimize(x, particles.inverseMass, params, evaluate);
    particles.position = x;
    out.energy = r.energy;
    out.maxForce = r.maxForce;
    out.steps = r.steps;
    out.converged = r.converged;
    return out;
}

} // namespace core::minimize
