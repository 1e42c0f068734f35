// SPDX-License-Identifier: MIT
/// A hand-made contact between two equal glass beads, for testing the laws without a pair loop.
#pragma once

#include "core/contact/contact_geometry.hpp"

namespace test {

inline constexpr double kBeadRadius = 50e-6; ///< R_L of the default glass beads [m]

/// Geometry of two touching beads of radius kBeadRadius (R* = R/2, m* = 1e-9 kg) with the given
/// normal (normalised here), overlap and relative contact velocity; derived fields completed.
inline core::contact::ContactGeometry beadContact(core::Vec3 normal, double overlap, core::Vec3 relativeVelocity)
{
    core::contact::ContactGeometry g;
    g.normal = normal.normalized();
    g.overlap = overlap;
    g.effectiveRadius = 0.5 * kBeadRadius;
    g.effectiveMass = 1e-9;
    g.relativeVelocity = relativeVelocity;
    g.armI = g.armJ = kBeadRadius;
    core::contact::completeGeometry(g);
    return g;
}

} // namespace test
