// SPDX-License-Identifier: MIT
/// Time-step rule and stability monitor.
#include "core/integrate/time_step.hpp"

#include <cmath>
#include <sstream>

namespace core::integrate {

namespace {

/// True when every entry is finite. x·0 is ±0 for a finite x and NaN for an infinity or a NaN, so
/// the sum of x·0 is non-finite exactly when some entry is, and never overflows. Eight independent
/// lanes let the additions overlap: Eigen's sum() (not vectorised here) is one chain of dependent
/// additions, and three of them were 9% of a frictionless step.
bool allFinite(const Eigen::Matrix3Xd& m)
{
    constexpr Index kLanes = 8;
    const double* x = m.data();
    const Index n = m.size();
    double lane[kLanes] = {};
    Index i = 0;
    for (; i + kLanes <= n; i += kLanes)
        for (Index k = 0; k < kLanes; ++k) lane[k] += x[i + k] * 0.0;
    for (; i < n; ++i) lane[0] += x[i] * 0.0;
    double total = 0.0;
    for (const double l : lane) total += l;
    return total == 0.0;
}

} // namespace

double chooseTimeStep(const contact::Material& material, const ParticleSystem& particles,
                      double referenceOverlap)
{
    const double rMin = particles.radius.minCoeff();
    const double mMin = particles.mass.minCoeff();
    const double overlap =
        std::max(referenceOverlap, TimeStepRule::kMinReferenceOverlap * 2.0 * rMin);
    const double effectiveRadius = 0.5 * rMin;
    const double effectiveMass = 0.5 * mMin;
    const double stiffness = 2.0 * material.effectiveModulus() * std::sqrt(effectiveRadius * overlap);
    const double omegaPair = std::sqrt(stiffness / effectiveMass);
    return TimeStepRule::kTargetOmegaDt / (TimeStepRule::kCollectiveFactor * omegaPair);
}

double collectiveOmegaDt(const contact::ContactSummary& summary, double dt)
{
    return TimeStepRule::kCollectiveFactor * std::sqrt(summary.maxStiffnessPerMass) * dt;
}

void StabilityMonitor::check(const contact::ContactSummary& summary, const ParticleSystem& particles,
                             double dt, Index step) const
{
    // One fast pass over the state; the particle is looked up only when something is wrong.
    if (!(allFinite(particles.velocity) && allFinite(particles.position) && allFinite(particles.force))) {
        for (Index p = 0; p < particles.size(); ++p) {
            if (!particles.velocity.col(p).allFinite() || !particles.position.col(p).allFinite() ||
                !particles.force.col(p).allFinite()) {
                std::ostringstream msg;
                msg << "step " << step << ": particle " << p << " has a non-finite state (position "
                    << particles.position.col(p).transpose() << ", velocity "
                    << particles.velocity.col(p).transpose() << ", force "
                    << particles.force.col(p).transpose() << ")";
                throw NumericalError(msg.str());
            }
        }
    }
    if (summary.maxRelativeOverlap > maxRelativeOverlap) {
        std::ostringstream msg;
        msg << "step " << step << ": pair (" << summary.worstI << ", " << summary.worstJ
            << ") overlaps by " << summary.maxRelativeOverlap
            << " of its contact distance, beyond the bound " << maxRelativeOverlap
            << "; the packing is over-compressed or the time step too large";
        throw NumericalError(msg.str());
    }
    const double omegaDt = collectiveOmegaDt(summary, dt);
    if (omegaDt > TimeStepRule::kFailOmegaDt) {
        std::ostringstream msg;
        msg << "step " << step << ": time step " << dt << " s is too large for the stiffest contact: "
            << "omega_max*dt = " << omegaDt << " > " << TimeStepRule::kFailOmegaDt
            << " (the rule targets " << TimeStepRule::kTargetOmegaDt << "; largest relative overlap "
            << summary.maxRelativeOverlap << " at pair (" << summary.worstI << ", "
            << summary.worstJ << "))";
        throw NumericalError(msg.str());
    }
}

} // namespace core::integrate
