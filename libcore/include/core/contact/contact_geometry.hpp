// SPDX-License-Identifier: MIT
/// ContactGeometry: what a contact law needs to know about one overlapping pair.
#pragma once

#include "core/types.hpp"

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
    double armI;             ///< distance from i's centre to the contact point, R_i − δ/2 [m]
    double armJ;             ///< distance from j's centre to the contact point, R_j − δ/2 [m]
};

} // namespace core::contact
