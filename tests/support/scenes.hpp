// SPDX-License-Identifier: MIT
/// Small fixtures for physics tests: packings read from data/packings in glass-bead SI units.
#pragma once

#include "core/contact/contact_law.hpp"
#include "core/contact/material.hpp"
#include "core/io/lammps_data.hpp"
#include "core/random/random_stream.hpp"

#include <string>

namespace test {

/// Glass beads of 100 µm (physics.md §2.2), the material every fixture is read as.
inline core::contact::Material glass(double dampingRatio = 0.0)
{
    core::contact::Material m;
    m.dampingRatio = dampingRatio;
    return m;
}

/// Reads data/packings/<name> with d_L = 100 µm, ρ = 2500 kg/m³ and the LAMMPS time unit for
/// the given material (so the anchor's k_n = 10⁴ maps onto (4/3)E*).
inline core::io::LammpsData readPacking(const std::string& name, const core::contact::Material& material,
                                        double shearRate = 0.0)
{
    const auto units = core::io::hertzReducedUnits(1e-4, material.density, material.effectiveModulus());
    return core::io::readLammpsData(std::string(GRANTHERM_DATA_DIR) + "/packings/" + name, units, shearRate);
}

inline core::contact::FrictionlessHertz frictionless(const core::contact::Material& m)
{
    return {{{m.effectiveModulus(), m.dampingRatio}}, {}};
}

/// The default frictional law of shear_md (contact.tangential-spring = rescaled).
inline core::contact::HertzMindlinRescaled frictional(const core::contact::Material& m)
{
    return {{{m.effectiveModulus(), m.dampingRatio}}, {{m.effectiveShearModulus(), m.friction}}};
}

/// Gaussian peculiar velocities of temperature T (k_B = 1), total momentum removed.
inline void thermalize(core::ParticleSystem& ps, double temperature, std::uint64_t seed)
{
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    for (core::Index p = 0; p < ps.size(); ++p)
        for (int a = 0; a < 3; ++a) ps.velocity(a, p) = rng.gaussian(std::sqrt(temperature / ps.mass[p]));
    const core::Vec3 drift = ps.momentum() / ps.mass.sum();
    ps.velocity.colwise() -= drift;
}

} // namespace test
