// SPDX-License-Identifier: MIT
/// ParticleSystem: the state of N spheres as a structure of arrays.
#pragma once

#include "core/types.hpp"

#include <Eigen/Core>

namespace core {

/// Structure of arrays of N spheres. Velocities are *peculiar* velocities c = v − γ̇ y x̂
/// (the SLLOD frame, physics.md §4.2). Angular velocity, torque and inertia are sized 0 unless
/// the contact law needs rotation (`enableRotation`).
struct ParticleSystem {
    Eigen::Matrix3Xd position;        ///< wrapped into the box [m]
    Eigen::Matrix3Xd velocity;        ///< peculiar velocity [m/s]
    Eigen::Matrix3Xd force;           ///< total force [N]
    Eigen::Matrix3Xi image;           ///< periodic images crossed since the start
    Eigen::Matrix3Xd angularVelocity; ///< [rad/s]; empty without rotation
    Eigen::Matrix3Xd torque;          ///< [N m]; empty without rotation
    Eigen::VectorXd radius;           ///< [m]
    Eigen::VectorXd mass;             ///< [kg]
    Eigen::VectorXd inverseMass;      ///< [1/kg]
    Eigen::VectorXd inertia;          ///< moment of inertia (2/5) m R² [kg m²]; empty without rotation
    Eigen::VectorXi species;          ///< kSmall or kLarge

    /// Allocates N particles with zero state.
    explicit ParticleSystem(Index n = 0);

    Index size() const { return position.cols(); }
    bool hasRotation() const { return angularVelocity.cols() == size(); }

    /// Sets radius, species and mass = density·(4/3)πR³ for every particle.
    void setSpheres(const Eigen::VectorXd& radii, const Eigen::VectorXi& speciesOf, double density);
    /// Allocates angular velocity, torque and inertia (solid spheres).
    void enableRotation();

    /// Total linear momentum Σ m c [kg m/s].
    Vec3 momentum() const;
    /// Total volume of the spheres [m³].
    double solidVolume() const;
};

} // namespace core
