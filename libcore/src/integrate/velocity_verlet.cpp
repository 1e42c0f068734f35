// SPDX-License-Identifier: MIT
/// Kick, drift and wrap sub-steps; the Ornstein–Uhlenbeck step of BAOAB.
#include "core/integrate/langevin.hpp"
#include "core/integrate/velocity_verlet.hpp"

namespace core::integrate {

void kick(ParticleSystem& particles, double h, double shearRate)
{
    const Index n = particles.size();
    double* c = particles.velocity.data();
    const double* f = particles.force.data();
    const double* invMass = particles.inverseMass.data();
    for (Index p = 0; p < n; ++p) {
        const double hm = h * invMass[p];
        const Index k = 3 * p;
        c[k] += hm * f[k] - h * shearRate * c[k + 1]; // SLLOD: −γ̇ c_y on the flow component
        c[k + 1] += hm * f[k + 1];
        c[k + 2] += hm * f[k + 2];
    }
    if (particles.hasRotation()) {
        double* w = particles.angularVelocity.data();
        const double* t = particles.torque.data();
        for (Index p = 0; p < n; ++p) {
            const double hi = h / particles.inertia[p];
            for (Index a = 3 * p; a < 3 * p + 3; ++a) w[a] += hi * t[a];
        }
    }
}

void drift(ParticleSystem& particles, double dt, double shearRate)
{
    const Index n = particles.size();
    for (Index p = 0; p < n; ++p) {
        auto r = particles.position.col(p);
        const auto c = particles.velocity.col(p);
        const double midHeight = r.y() + 0.5 * dt * c.y();
        r.x() += dt * (c.x() + shearRate * midHeight);
        r.y() += dt * c.y();
        r.z() += dt * c.z();
    }
}

void wrapAll(ParticleSystem& particles, const Box& box)
{
    for (Index p = 0; p < particles.size(); ++p) {
        Vec3 r = particles.position.col(p);
        Vec3i image = particles.image.col(p);
        box.wrap(r, image);
        particles.position.col(p) = r;
        particles.image.col(p) = image;
    }
}

void ornsteinUhlenbeck(ParticleSystem& particles, const Langevin& bath, double dt,
                       random::RandomStream& noise)
{
    const double decay = std::exp(-bath.friction * dt);
    const double variance = bath.temperature * (1.0 - decay * decay);
    for (Index p = 0; p < particles.size(); ++p) {
        const double sigma = std::sqrt(variance * particles.inverseMass[p]);
        for (int a = 0; a < 3; ++a)
            particles.velocity(a, p) = decay * particles.velocity(a, p) + noise.gaussian(sigma);
    }
}

} // namespace core::integrate
