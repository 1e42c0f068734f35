// SPDX-License-Identifier: MIT
/// A small cluster of glass spheres for the Edwards-landscape tests: contacts across periodic and
/// Lees–Edwards images, and one contact just forming.
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/material.hpp"
#include "core/integrate/velocity_verlet.hpp"
#include "core/particle_system.hpp"

#include <Eigen/Core>

namespace test {

struct EdwardsCluster {
    core::ParticleSystem particles;
    core::Box box{core::Vec3::Ones()};
    core::contact::Hertz hertz{};
    double onsetOverlap = 0.0; ///< δ of the contact just forming [m]
};

/// Seven spheres (five large, two small, glass) compressed by ~5% around the box corner, so that
/// most contacts cross a periodic face, with a Lees–Edwards offset; sphere 6 touches sphere 0 with
/// δ/(R_0 + R_6) = 1e-5 (a contact just forming, where V''' ∝ δ^{-1/2}).
inline EdwardsCluster edwardsCluster()
{
    using core::Vec3;
    EdwardsCluster c;
    const double rl = 50e-6;
    const double rs = 0.818 * rl;
    Eigen::VectorXd radii(7);
    radii << rl, rl, rs, rl, rs, rl, rl;
    Eigen::VectorXi species(7);
    species << 1, 1, 0, 1, 0, 1, 1;
    c.particles = core::ParticleSystem(7);
    c.particles.setSpheres(radii, species, 2500.0);
    const double d = 2.0 * rl;
    // Hand-placed, slightly irregular positions in units of d (overlaps of 2–8%).
    const double xyz[6][3] = {{0.0, 0.0, 0.0},       {0.94, 0.03, -0.02}, {0.44, 0.74, 0.05},
                              {0.47, 0.26, 0.77},    {-0.42, 0.70, 0.10}, {0.50, -0.55, 0.60}};
    for (int p = 0; p < 6; ++p) c.particles.position.col(p) = d * Vec3(xyz[p][0], xyz[p][1], xyz[p][2]);
    const double sigma = radii[0] + radii[6];
    c.onsetOverlap = 1e-5 * sigma;
    c.particles.position.col(6) = Vec3(0.0, 0.0, -(sigma - c.onsetOverlap));
    c.box = core::Box(Vec3(6.0 * d, 5.0 * d, 5.5 * d));
    c.box.setStrain(0.37); // Lees–Edwards offset 0.37 L_y (folded)
    // Move the cluster onto the corner: contacts now cross the x, y (sliding) and z faces.
    for (int p = 0; p < 7; ++p) c.particles.position.col(p) -= Vec3(0.3 * d, 0.2 * d, 0.25 * d);
    core::integrate::wrapAll(c.particles, c.box);
    core::contact::Material glass;
    c.hertz = core::contact::Hertz{{glass.effectiveModulus(), 0.0}};
    return c;
}

} // namespace test
