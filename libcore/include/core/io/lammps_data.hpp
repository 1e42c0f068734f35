// SPDX-License-Identifier: MIT
/// Reading and writing LAMMPS `atom_style sphere` data files (formats.md §5.2) in SI units.
#pragma once

#include "core/box.hpp"
#include "core/particle_system.hpp"
#include "core/types.hpp"

#include <Eigen/Core>

#include <string>

namespace core::io {

/// SI value of one LAMMPS length, mass and time unit. A LAMMPS quantity q in the file is
/// q_SI = q · (length^a mass^b time^c) for its dimension; e.g. velocity × length/time.
struct UnitScale {
    double length; ///< [m] per LAMMPS length unit
    double mass;   ///< [kg] per LAMMPS mass unit
    double time;   ///< [s] per LAMMPS time unit
};

/// Unit scale of a reduced-unit Hertz deck (the LAMMPS anchor: d_L = 1, rho = 1, k_n = 1e4).
///
/// Length unit d = `largeDiameter`, mass unit ρ d³. The Hertz force F = k_n √R* δ^{3/2} has
/// k_n = (4/3)E* with dimension force/length² = mass/(length·time²), so in reduced units
/// k_n* = (4/3)E* τ² d / (ρ d³) = (4/3)E* τ² / (ρ d²). Setting k_n* = `reducedKn` gives
/// τ = d √(reducedKn · ρ / ((4/3)E*)).
/// @param largeDiameter d_L [m] > 0
/// @param density ρ [kg/m³] > 0
/// @param effectiveModulus E* = E / (2(1 − ν²)) for equal materials [Pa] > 0
/// @param reducedKn k_n in the file's reduced units (dimensionless) > 0
/// @throws InputError if any argument is not positive and finite
UnitScale hertzReducedUnits(double largeDiameter, double density, double effectiveModulus,
                            double reducedKn = 1e4);

/// Contents of a LAMMPS data file, converted to SI and to grantherm's conventions.
struct LammpsData {
    /// Sliding-brick box [0, L)³; strain = xy/L_y (the cumulative strain is not in the file).
    Box box{Vec3::Ones()};
    /// Sorted by atom id; positions wrapped into [0, L)³, velocities peculiar, mass per particle.
    ParticleSystem particles;
    /// LAMMPS atom id of each particle (ascending).
    Eigen::VectorXi ids;
    /// Shear rate γ̇ [1/s] used to remove the streaming velocity u = γ̇ y x̂.
    double shearRate = 0.0;
    /// Angular velocity of each particle [rad/s]; zero without a Velocities section.
    Eigen::Matrix3Xd angularVelocity;
};

/// Reads a LAMMPS data file written for `atom_style sphere`.
///
/// Header: `N atoms`, `N atom types`, `xlo xhi`, `ylo yhi`, `zlo zhi` (all required) and an
/// optional `xy xz yz` tilt line (xz = yz = 0 required). Sections: `Atoms` (required;
/// `id type diameter density x y z [ix iy iz]`) and `Velocities` (optional;
/// `id vx vy vz wx wy wz`, lab frame). The origin is moved to (xlo, ylo, zlo); the tilt becomes
/// the Lees–Edwards strain xy/L_y, and positions (wrapped in the triclinic cell by LAMMPS) are
/// wrapped into [0, L)³ (the triclinic lattice and the sliding-brick lattice coincide), with the
/// x image flag adjusted so the unwrapped position is the same point. Velocities become peculiar:
/// c = v − γ̇ (y − ylo) x̂ (the LAMMPS compute temp/deform convention). Species come from the
/// diameter (the larger of at most two distinct diameters is kLarge; one diameter → all kLarge);
/// mass = density · (π/6) d³ per particle, so per-particle densities are kept.
/// @param units SI value of the file's units
/// @param shearRate γ̇ [1/s] of the flow the file's lab-frame velocities include (0: none)
/// @throws InputError naming the file, the line and the offending value for anything malformed
LammpsData readLammpsData(const std::string& path, const UnitScale& units, double shearRate);

/// Writes a LAMMPS `atom_style sphere` data file that read_data accepts.
///
/// Atom ids are 1..N in column order; type 1 = kLarge, type 2 = kSmall; density = m / ((π/6) d³).
/// The tilt is the Lees–Edwards offset folded into [−L_x/2, L_x/2) (LAMMPS's skew limit);
/// positions are written as stored ([0, L)³, which read_data remaps into its triclinic cell) with
/// image flags chosen so that x + ix L_x + iy xy is our unwrapped position. Velocities are written
/// in the lab frame v = c + γ̇ y x̂. Numbers carry 17 significant digits (exact round trip).
/// The file is written to `path + ".tmp"` and renamed, so `path` is either complete or untouched.
/// @param angularVelocity [rad/s] per particle; when null, the particles' own angular velocity
///        is used if rotation is enabled, zero otherwise
/// @throws InputError if the file cannot be written, or if an array has the wrong size
void writeLammpsData(const std::string& path, const Box& box, const ParticleSystem& particles,
                     const UnitScale& units, double shearRate,
                     const Eigen::Matrix3Xd* angularVelocity = nullptr);

} // namespace core::io
