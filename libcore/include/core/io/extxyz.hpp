// SPDX-License-Identifier: MIT
/// Extended XYZ snapshots (formats.md §5.3) for OVITO and ASE.
#pragma once

#include "core/box.hpp"
#include "core/particle_system.hpp"
#include "core/types.hpp"

#include <string>

namespace core::io {

/// Writes one extended-XYZ frame: the particle count, a comment line
/// `Lattice="ax ay az bx by bz cx cy cz" Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3
/// [:omega:R:3]:size_class:S:1 pbc="T T T" time=… step=… strain=… shear_rate=…`, then one row
/// per particle.
///
/// The lattice rows are the cell edges a, b, c of cellEdges() (h5md_writer.hpp), with the
/// Lees–Edwards offset as the folded xy tilt; positions are the wrapped brick positions [m],
/// species "X" (ASE and OVITO read `species` as a chemical symbol; X is the dummy element, so
/// ase.io.read takes the file) with the grain's class in `size_class`, "small"/"large"; velocities in the lab frame v = c + γ̇ y x̂ [m/s], omega [rad/s] when
/// rotation is enabled; strain is cumulative. Numbers are printed with %.17g (exact round trip).
/// SI units throughout (OVITO and ASE assume Å and Å/fs; scale when visualizing).
/// @param shearRate γ̇ [1/s]; @param time [s]
/// @param append false: write `path + ".tmp"` and rename it to `path` (atomic replace);
///               true: append the frame to `path` (created if missing), not atomic
/// @throws InputError naming the path if the file cannot be written
void writeExtendedXyz(const std::string& path, const ParticleSystem& particles, const Box& box,
                      double shearRate, Index step, double time, bool append);

} // namespace core::io
