// SPDX-License-Identifier: MIT
/// A replica for ReplicaExchange on a closed-form landscape: the engine's BAOAB step on a few
/// unit-mass coordinates, so the exchange loop can be checked against exact answers.
#pragma once

#include "core/box.hpp"
#include "core/integrate/langevin.hpp"
#include "core/particle_system.hpp"
#include "core/random/random_stream.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

namespace test {

/// Replica whose forces come from `Model`: `double model(ParticleSystem& p, double T)` sets
/// p.force at temperature T and returns the energy conjugate to the ladder temperature.
/// Satisfies the Replica requirements of core::edwards::ReplicaExchange.
template <class Model>
class WalkerReplica {
public:
    WalkerReplica(Model model, core::ParticleSystem particles, core::Box box, double temperature, double dt,
                  double friction, std::uint64_t seed)
        : model_(std::move(model)), particles_(std::move(particles)), box_(box), bath_{temperature, friction}, dt_(dt),
          noise_(seed, core::random::StreamId::Langevin)
    {
        energy_ = model_(particles_, temperature);
    }

    void step()
    {
        core::integrate::baoabStep(particles_, box_, dt_, 0.0, bath_, noise_,
                                   [&] { energy_ = model_(particles_, bath_.temperature); });
    }
    double exchangeEnergy() const { return energy_; }
    /// As EdwardsReplica: velocities × √(T/T_old), then the forces at the new temperature.
    void moveToTemperature(double t)
    {
        particles_.velocity *= std::sqrt(t / bath_.temperature);
        bath_.temperature = t;
        energy_ = model_(particles_, t);
    }
    double temperature() const { return bath_.temperature; }
    const core::ParticleSystem& particles() const { return particles_; }

private:
    Model model_;
    core::ParticleSystem particles_;
    core::Box box_;
    core::integrate::Langevin bath_;
    double dt_;
    core::random::RandomStream noise_;
    double energy_ = 0.0;
};

/// Unit-mass particles at rest at `x` (coordinate 0) in the middle of a large box (y, z fixed).
inline core::ParticleSystem walkers(core::Index count, double boxLength)
{
    core::ParticleSystem p(count);
    p.mass.setOnes();
    p.inverseMass.setOnes();
    p.position.setConstant(0.5 * boxLength);
    p.velocity.setZero();
    p.force.setZero();
    return p;
}

/// Two harmonic basins E = min(½k_L(x−x_L)², ΔE + ½k_R(x−x_R)²) along x of one walker, centred
/// in a box of length kBox (no image is ever reached). The closed-form canonical occupation of
/// the right basin (x > x*, the crossing of the two parabolas) is rightOccupation(T).
struct TwoBasins {
    static constexpr double kBox = 1000.0;
    double kLeft = 1.0, xLeft = -1.0;
    double kRight = 4.0, xRight = 1.0;
    double offset = 0.02; ///< ΔE, the right basin's minimum

    /// x* (between the minima) where the two parabolas cross.
    double crossing() const
    {
        // ½k_L(x−x_L)² = ΔE + ½k_R(x−x_R)²: a quadratic a x² + b x + c = 0.
        const double a = 0.5 * (kLeft - kRight);
        const double b = -kLeft * xLeft + kRight * xRight;
        const double c = 0.5 * kLeft * xLeft * xLeft - 0.5 * kRight * xRight * xRight - offset;
        const double d = std::sqrt(b * b - 4.0 * a * c);
        const double r1 = (-b + d) / (2.0 * a), r2 = (-b - d) / (2.0 * a);
        return (r1 > xLeft && r1 < xRight) ? r1 : r2;
    }
    double barrier() const { return 0.5 * kLeft * std::pow(crossing() - xLeft, 2); }
    /// Exact P(x > x*) of e^{−E/T}: Z_L = √(2πT/k_L) Φ((x*−x_L)/s_L), Z_R = e^{−ΔE/T} √(2πT/k_R)
    /// Φ((x_R−x*)/s_R), s = √(T/k), Φ(z) = ½ erfc(−z/√2).
    double rightOccupation(double t) const
    {
        const double xs = crossing();
        const auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
        const double zl = std::sqrt(2.0 * std::numbers::pi * t / kLeft) * phi((xs - xLeft) / std::sqrt(t / kLeft));
        const double zr = std::exp(-offset / t) * std::sqrt(2.0 * std::numbers::pi * t / kRight) * phi((xRight - xs) / std::sqrt(t / kRight));
        return zr / (zl + zr);
    }
    double x(const core::ParticleSystem& p) const { return p.position(0, 0) - 0.5 * kBox; }
    double operator()(core::ParticleSystem& p, double /*temperature*/) const
    {
        const double xx = x(p);
        const double el = 0.5 * kLeft * (xx - xLeft) * (xx - xLeft);
        const double er = offset + 0.5 * kRight * (xx - xRight) * (xx - xRight);
        p.force.setZero();
        p.force(0, 0) = el <= er ? -kLeft * (xx - xLeft) : -kRight * (xx - xRight);
        return std::min(el, er);
    }
};

} // namespace test
