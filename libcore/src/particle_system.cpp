// SPDX-License-Identifier: MIT
/// ParticleSystem: allocation and simple invariants.
#include "core/particle_system.hpp"

#include <numbers>

namespace core {

ParticleSystem::ParticleSystem(Index n)
    : position(Eigen::Matrix3Xd::Zero(3, n)), velocity(Eigen::Matrix3Xd::Zero(3, n)),
      force(Eigen::Matrix3Xd::Zero(3, n)), image(Eigen::Matrix3Xi::Zero(3, n)),
      radius(Eigen::VectorXd::Zero(n)), mass(Eigen::VectorXd::Zero(n)),
      inverseMass(Eigen::VectorXd::Zero(n)), species(Eigen::VectorXi::Zero(n))
{
}

void ParticleSystem::setSpheres(const Eigen::VectorXd& radii, const Eigen::VectorXi& speciesOf,
                                double density)
{
    radius = radii;
    species = speciesOf;
    mass = (4.0 / 3.0) * std::numbers::pi * density * radii.array().cube();
    inverseMass = mass.cwiseInverse();
    if (hasRotation()) inertia = 0.4 * mass.array() * radius.array().square();
}

void ParticleSystem::enableRotation()
{
    angularVelocity = Eigen::Matrix3Xd::Zero(3, size());
    torque = Eigen::Matrix3Xd::Zero(3, size());
    inertia = 0.4 * mass.array() * radius.array().square();
}

Vec3 ParticleSystem::momentum() const { return velocity * mass; }

double ParticleSystem::solidVolume() const
{
    return (4.0 / 3.0) * std::numbers::pi * radius.array().cube().sum();
}

} // namespace core
