// SPDX-License-Identifier: MIT
/// ContactGeometry: what a contact law needs to know about one overlapping pair.
#pragma once

#include "core/types.hpp"

#include <cmath>

namespace core::contact {

/// Geometry and kinematics of a pair i–j in contact. The normal points from j to i, so a
/// repulsive force on i is +F_n n. The relative velocity is that of i's contact point with respect
/// to j's (peculiar frame, Lees–Edwards corrected by Box::relativeVelocity), including the spin
/// contribution n × (a_i ω_i + a_j ω_j) when the law needs rotation.
struct ContactGeometry {
    Vec3 normal;             ///< unit vector j → i
    double overlap;          ///< δ = R_i + R_j − r > 0 [m]
    double effectiveRadius;  ///< R* = R_i R_j/(R_i + R_j) [m]
    double effectiveMass;    ///< m* = m_i m_j/(m_i + m_j) [kg]
    Vec3 relativeVelocity;   ///< v_i − v_j at the contact point [m/s]
    double normalSpeed;      ///< relativeVelocity · normal, < 0 when approaching [m/s]
    double contactRadius;    ///< a = √(R* δ), shared by the normal and tangential stiffness [m]
    double armI;             ///< distance from i's centre to the contact point, R_i − δ/2 [m]
    double armJ;             ///< distance from j's centre to the contact point, R_j − δ/2 [m]
};

/// Fills the derived fields (normal speed, contact radius) from the others: the pair loop and every
/// hand-made geometry call this, so the laws can rely on them.
inline void completeGeometry(ContactGeometry& g)
{
    g.normalSpeed = g.relativeVelocity.dot(g.normal);
    g.contactRadius = std::sqrt(g.effectiveRadius * g.overlap);
}

/// Turns a tangential history vector (a spring's stretch or force) into the tangent plane of the
/// current normal keeping its length: the pair has turned rigidly. n is a unit vector, so the
/// projected length is known without a second norm.
[[gnu::always_inline]] inline void turnIntoTangentPlane(Vec3& v, const Vec3& normal)
{
    const double lengthBefore2 = v.squaredNorm();
    if (lengthBefore2 > 0.0) {
        const double along = v.dot(normal);
        v -= along * normal;
        const double lengthAfter2 = lengthBefore2 - along * along;
        if (lengthAfter2 > 0.0) v *= std::sqrt(lengthBefore2 / lengthAfter2);
    }
}

} // namespace core::contact
