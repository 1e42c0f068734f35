// SPDX-License-Identifier: MIT
/// EdwardsSampler: BAOAB on U = aE + E_J with the time step of the stiffest mode of U.
#include "core/edwards/edwards_sampler.hpp"

#include "core/integrate/velocity_verlet.hpp"

#include <cmath>
#include <sstream>

namespace core::edwards {

EdwardsSampler::EdwardsSampler(ParticleSystem particles, Box box, contact::Hertz hertz, SamplerParams params)
    : particles_(std::move(particles)), box_(box), hertz_(hertz), params_(params), neighbors_(params.skin)
{
    // c_J = 0 is allowed: U = aE, and with T* = T_aux the canonical measure e^{−E/T} (the
    // replica-exchange ladder of the inherent-structure ensemble). Δt then follows ω_max of aH,
    // which maxAngularFrequency computes for c_J = 0 as well.
    if (!(params_.jammedCoefficient >= 0.0) || !std::isfinite(params_.jammedCoefficient))
        throw InputError("sampler: c_J = " + std::to_string(params_.jammedCoefficient) + " m/N; it must be >= 0");
}

EdwardsSampler::EdwardsSampler(ParticleSystem particles, Box box, contact::Hertz hertz, SamplerParams params,
                               double tStar, double tAux)
    : EdwardsSampler(std::move(particles), box, hertz, params)
{
    integrate::wrapAll(particles_, box_);
    computeLandscape();
    setTemperatures(tStar, tAux);
    recheckTimeStep();
}

EdwardsSampler EdwardsSampler::fromState(const SimulationState& state, contact::Hertz hertz, SamplerParams params,
                                         double tStar, const std::optional<RecheckClock>& clock)
{
    if (!state.bath) throw InputError("sampler state without a bath (not written by EdwardsSampler)");
    EdwardsSampler s(state.particles, state.box, hertz, params);
    s.neighbors_.restore(state.neighbors, s.particles_);
    s.dt_ = state.timeStep;
    s.time_ = state.time;
    s.step_ = state.step;
    s.bath_ = *state.bath;
    s.tStar_ = tStar;
    s.noiseSeed_ = state.bathSeed;
    s.noise_.emplace(state.bathSeed, random::StreamId::Langevin);
    s.noise_->setState(state.noise);
    s.computeLandscape();
    s.assembleForce();
    const RecheckClock c = clock ? *clock : RecheckClock{s.step_, s.landscape_.maxStiffness, 0.0};
    s.lastRecheck_ = c.lastRecheck;
    s.stiffnessAtRecheck_ = c.stiffness;
    s.omegaDt_ = c.omegaDt;
    return s;
}

SimulationState EdwardsSampler::state() const
{
    SimulationState out;
    out.particles = particles_;
    out.box = box_;
    out.timeStep = dt_;
    out.time = time_;
    out.step = step_;
    out.skin = neighbors_.skin();
    out.neighbors = neighbors_.state();
    out.bath = bath_;
    out.bathSeed = noiseSeed_;
    if (noise_) out.noise = noise_->state();
    return out;
}

void EdwardsSampler::setTemperatures(double tStar, double tAux)
{
    if (!(tStar > 0.0) || !(tAux > 0.0) || !std::isfinite(tStar) || !std::isfinite(tAux)) {
        std::ostringstream msg;
        msg << "sampler: T* = " << tStar << " J, T_aux = " << tAux << " J; both must be finite and > 0";
        throw InputError(msg.str());
    }
    tStar_ = tStar;
    bath_.temperature = tAux;
    assembleForce();
}

void EdwardsSampler::setNoiseSeed(std::uint64_t seed)
{
    noiseSeed_ = seed;
    noise_.emplace(seed, random::StreamId::Langevin);
}

void EdwardsSampler::recheckTimeStep(double energyWeightAhead)
{
    const double a = std::max(energyWeight(), energyWeightAhead);
    const double omega = maxAngularFrequency(landscape_, particles_, a, params_.jammedCoefficient);
    if (omega > 0.0 && std::isfinite(omega)) {
        dt_ = params_.targetOmegaDt / omega;
        bath_.friction = params_.frictionRatio * omega;
    } else if (!(dt_ > 0.0)) {
        throw InputError("sampler: no contact to set the time step from (the packing is not jammed)");
    }
    omegaDt_ = omega * dt_;
    lastRecheck_ = step_;
    stiffnessAtRecheck_ = landscape_.maxStiffness;
    ++rechecks_;
}

void EdwardsSampler::computeLandscape()
{
    if (params_.allImages) {
        evaluateLandscapeAllImages(hertz_, particles_, box_, params_.jammedCoefficient, landscape_);
    } else {
        if (neighbors_.needsRebuild(particles_, box_)) neighbors_.build(particles_, box_);
        evaluateLandscape(hertz_, particles_, box_, neighbors_, params_.jammedCoefficient, landscape_);
    }
    if (!std::isfinite(landscape_.energy) || !std::isfinite(landscape_.jammedEnergy)) {
        std::ostringstream msg;
        msg << "step " << step_ << ": E = " << landscape_.energy << " J, E_J = " << landscape_.jammedEnergy
            << " J are not finite (dt = " << dt_ << " s, omega_max dt at the last re-check = " << omegaDt_ << ")";
        throw NumericalError(msg.str());
    }
}

void EdwardsSampler::assembleForce()
{
    particles_.force = energyWeight() * landscape_.force - landscape_.jammedGradient;
}

void EdwardsSampler::step()
{
    integrate::baoabStep(particles_, box_, dt_, 0.0, bath_, *noise_, [&] {
        computeLandscape();
        assembleForce();
    });
    ++step_;
    time_ += dt_;
}

void EdwardsSampler::stepWithoutBath()
{
    integrate::velocityVerletStep(particles_, box_, dt_, 0.0, [&] {
        computeLandscape();
        assembleForce();
    });
    ++step_;
    time_ += dt_;
}

double EdwardsSampler::configurationalNumerator() const
{
    return energyWeight() * landscape_.force.squaredNorm() - landscape_.jammedGradient.cwiseProduct(landscape_.force).sum();
}

double EdwardsSampler::kineticEnergy() const
{
    return 0.5 * (particles_.velocity.colwise().squaredNorm().transpose().cwiseProduct(particles_.mass)).sum();
}

double EdwardsSampler::kineticTemperature() const
{
    return 2.0 * kineticEnergy() / (3.0 * static_cast<double>(particles_.size()));
}

} // namespace core::edwards
