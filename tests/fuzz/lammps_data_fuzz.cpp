// SPDX-License-Identifier: MIT
/// Fuzzes core::io::readLammpsData (packing.from = x.data): the input is the data file. An
/// accepted file must give what shear_md builds its simulation from: every particle wrapped into
/// the box with finite, positive radius and mass and finite velocities, in SI units.
#include "fuzz_support.hpp"

#include "core/io/lammps_data.hpp"

#include <cmath>

namespace {

/// The glass-bead deck's scale (hertzReducedUnits(1e-4 m, 2500 kg/m³, E*)), rounded: SI values far
/// from 1, so that an overflow or underflow in the conversion shows.
constexpr core::io::UnitScale kUnits{1e-4, 2.5e-9, 6e-7};
constexpr double kShearRate = 1.7e3; // [1/s], the streaming velocity is removed from every atom

void checkAccepted(const core::io::LammpsData& d)
{
    const core::ParticleSystem& p = d.particles;
    const core::Vec3& length = d.box.length();
    fuzz::require(p.size() > 0, "no particles");
    fuzz::require(std::isfinite(d.box.offset()) && d.box.offset() >= 0.0 && d.box.offset() < length.x(),
                  "the Lees-Edwards offset lies in [0, L_x)");
    for (core::Index i = 0; i < p.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
            fuzz::require(p.position(a, i) >= 0.0 && p.position(a, i) < length[a], "positions lie in [0, L)");
            fuzz::require(std::isfinite(p.velocity(a, i)), "velocities are finite");
            fuzz::require(std::isfinite(d.angularVelocity(a, i)), "angular velocities are finite");
        }
        fuzz::require(p.radius[i] > 0.0 && std::isfinite(p.radius[i]), "radii are positive and finite");
        fuzz::require(p.mass[i] > 0.0 && std::isfinite(p.mass[i]) && std::isfinite(p.inverseMass[i]),
                      "masses are positive and finite");
        fuzz::require(p.species[i] == core::kSmall || p.species[i] == core::kLarge, "species is small or large");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = fuzz::writeScratchFile("packing.data", data, size);
    try {
        checkAccepted(core::io::readLammpsData(path, kUnits, kShearRate));
    } catch (const core::InputError& e) {
        fuzz::requireMessage(e);
    }
    return 0;
}
