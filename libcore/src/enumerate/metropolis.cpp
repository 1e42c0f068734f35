// SPDX-License-Identifier: MIT
/// Metropolis Monte Carlo of e^{−E/T} on the all-images Hertz landscape.
#include "core/enumerate/metropolis.hpp"

#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace core::enumerate {

MetropolisSampler::MetropolisSampler(const SmallSystem& system, const ParticleSystem& start, double temperature,
                                     std::uint64_t seed)
    : system_(system), particles_(start), temperature_(temperature), rng_(seed, random::StreamId::Metropolis)
{
    requireInRange(temperature > 0.0 && std::isfinite(temperature), "metropolis.temperature", temperature, "> 0 J");
    const double maxRadius = particles_.radius.maxCoeff();
    system_.box.imageSeparations(Vec3::Zero(), Vec3::Zero(), 2.0 * maxRadius, images_);
    if (!images_.empty()) {
        std::ostringstream msg;
        msg << "metropolis: a sphere of radius " << maxRadius << " m overlaps its own image (box "
            << system_.box.length().transpose() << " m)";
        throw InputError(msg.str());
    }
    energy_ = recomputedEnergy();
    // A small first guess; equilibrate() scales it to the target acceptance.
    step_ = 1e-3 * particles_.radius.minCoeff();
}

double MetropolisSampler::sphereEnergy(Index i, const Vec3& ri) const
{
    double e = 0.0;
    for (Index j = 0; j < particles_.size(); ++j) {
        if (j == i) continue;
        const double contactDistance = particles_.radius(i) + particles_.radius(j);
        const double effectiveRadius = particles_.radius(i) * particles_.radius(j) / contactDistance;
        system_.box.imageSeparations(ri, particles_.position.col(j), contactDistance, images_);
        for (const PairImage& image : images_) e += system_.hertz.energy(contactDistance - image.dr.norm(), effectiveRadius);
    }
    return e;
}

double MetropolisSampler::recomputedEnergy() const
{
    double e = 0.0;
    for (Index i = 0; i < particles_.size(); ++i) e += sphereEnergy(i, particles_.position.col(i));
    return 0.5 * e; // every pair counted from both ends
}

void MetropolisSampler::sweep()
{
    const Index n = particles_.size();
    for (Index k = 0; k < n; ++k) {
        const Index i = std::min<Index>(static_cast<Index>(rng_.uniform() * static_cast<double>(n)), n - 1);
        const Vec3 old = particles_.position.col(i);
        Vec3 trial = old;
        for (int a = 0; a < 3; ++a) trial(a) += step_ * (2.0 * rng_.uniform() - 1.0);
        const double dE = sphereEnergy(i, trial) - sphereEnergy(i, old);
        const double u = rng_.uniform(); // drawn for every move: the stream stays aligned
        ++attempts_;
        if (dE <= 0.0 || u < std::exp(-dE / temperature_)) {
            particles_.position.col(i) = trial;
            energy_ += dE;
            ++accepts_;
        }
    }
}

void MetropolisSampler::equilibrate(Index sweeps, double target)
{
    requireInRange(target > 0.0 && target < 1.0, "metropolis.target-acceptance", target, "(0, 1)");
    constexpr Index kBlock = 20;
    for (Index done = 0; done < sweeps; done += kBlock) {
        attempts_ = accepts_ = 0;
        for (Index s = 0; s < kBlock; ++s) sweep();
        // ln(step) moves by 2(acceptance − target): at most ×e² per block, and damped near the
        // target, where acc/target would overshoot on the flat part of the acceptance curve.
        step_ *= std::exp(2.0 * (acceptance() - target));
        step_ = std::min(step_, 0.5 * system_.box.length().minCoeff());
    }
    attempts_ = accepts_ = 0;
    energy_ = recomputedEnergy();
}

} // namespace core::enumerate
