// SPDX-License-Identifier: MIT
/// A compressed FCC crystal of equal glass spheres: a minimum of the Hertz energy known in closed
/// form (12 contacts per sphere, E = 6N·V(δ₀)), for the quench and stationary-point tests.
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/material.hpp"
#include "core/particle_system.hpp"

#include <cmath>

namespace test {

struct Crystal {
    core::ParticleSystem particles;
    core::Box box{core::Vec3::Ones()};
    core::contact::Hertz hertz{};
    double latticeEnergy = 0.0; ///< E at the perfect lattice [J]
};

/// n³ FCC cells of equal spheres (R = 50 µm) whose nearest neighbours overlap by δ₀ = 1% of 2R.
inline Crystal compressedFcc(int n, double strainOffset = 0.0)
{
    Crystal c;
    const double radius = 50e-6;
    const double overlap = 0.01 * 2.0 * radius;
    const double neighbour = 2.0 * radius - overlap;
    const double a = neighbour * std::sqrt(2.0); // cubic lattice constant
    const int count = 4 * n * n * n;
    c.particles = core::ParticleSystem(count);
    c.particles.setSpheres(Eigen::VectorXd::Constant(count, radius), Eigen::VectorXi::Zero(count), 2500.0);
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    int p = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
                for (const auto& b : basis) c.particles.position.col(p++) = a * core::Vec3(i + b[0], j + b[1], k + b[2]);
    c.box = core::Box(core::Vec3::Constant(n * a));
    // An offset of one cell along x across the y faces keeps every image on the lattice.
    c.box.setStrain(strainOffset / n);
    core::contact::Material glass;
    c.hertz = core::contact::Hertz{{glass.effectiveModulus(), 0.0}};
    c.latticeEnergy = 6.0 * count * c.hertz.energy(overlap, radius / 2.0);
    return c;
}

} // namespace test
