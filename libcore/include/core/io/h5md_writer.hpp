// SPDX-License-Identifier: MIT
/// H5mdWriter: the grantherm H5MD 1.1 layout (formats.md §5.4) of a sheared packing on an H5File.
#pragma once

#include "core/box.hpp"
#include "core/io/h5_file.hpp"
#include "core/particle_system.hpp"
#include "core/types.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace core::io {

/// What a run records about itself (style §3.9): written once to the root, /h5md and /parameters.
struct RunMetadata {
    std::string program;     ///< executable name, e.g. "shear_md"
    std::string codeVersion; ///< semver+git; "" → core::codeVersion()
    std::uint64_t seed = 0;  ///< run seed of every RandomStream
    int schemaVersion = 0;   ///< version of this layout; readers refuse versions they don't know
    /// Fully resolved options as key = value text, e.g. {"shear.rate", "1000"}.
    std::vector<std::pair<std::string, std::string>> configuration;
    /// Unit of each option that has one, e.g. {"shear.rate", "s-1"}.
    std::vector<std::pair<std::string, std::string>> units;
    /// H5MD author name (mandatory in H5MD); "" → $USER, or "unknown".
    std::string author;
};

/// The 3×3 cell matrix whose rows are the edge vectors a = (L_x, 0, 0), b = (xy, L_y, 0),
/// c = (0, 0, L_z) [m], with the tilt xy = the Lees–Edwards offset folded into [−L_x/2, L_x/2).
/// It spans the same lattice as the sliding brick (offset and xy differ by a multiple of a).
Mat3 cellEdges(const Box& box);

/// Lab-frame velocities v = c + γ̇ y x̂ [m/s] from the peculiar ones, y being the wrapped height
/// above the bottom face (the convention of Box::streamingVelocity).
/// @param shearRate γ̇ [1/s]
Eigen::Matrix3Xd labVelocity(const ParticleSystem& particles, double shearRate);

/// INI text of resolved options: keys without a '.' first, then one "[section]" per leading key
/// component in order of first appearance, each line "rest = value" (so "shear.rate" = "1000"
/// becomes "[shear]\nrate = 1000"); readable back by the apps' --config.
std::string configurationText(const std::vector<std::pair<std::string, std::string>>& options);

/// Writes one run in H5MD 1.1 with grantherm's namespaced extensions (formats.md §5.4):
///
/// - `/h5md` (version [1,1], author, creator "grantherm"), `/h5md/modules/units` (system "SI");
/// - root attributes schema_version, program, code_version, created_utc, seed;
/// - `/parameters`: one string attribute per option, the INI text as dataset `configuration`,
///   `/parameters/units` (one attribute per option), `/parameters/lees_edwards`;
/// - `/particles/all`: time-independent species, radius, mass, id; box (3×3 edges per frame);
///   time-dependent position, image, velocity (lab frame), peculiar_velocity and, with rotation,
///   angular_velocity;
/// - `/observables/strain` (cumulative γ) and `/observables/shear_rate`.
/// Every snapshot element hard-links `step`/`time` to `position` (H5MD requires it for image and
/// box). Units are SI strings ("m", "m s-1", "rad s-1", "kg", "s", "1").
///
/// On a file opened with H5File::openForAppend that already holds a run, the writer continues it:
/// created_utc is kept, resumed_utc set, the metadata rewritten, and every snapshot element cut to
/// the frames all of them hold (a run killed mid-snapshot loses that snapshot only).
class H5mdWriter {
public:
    /// Writes the metadata and the time-independent particle data and creates the series.
    /// @pre `file` is writable and outlives the writer; N = particles.size() > 0
    /// @throws InputError if a resumed file holds another particle count or rotation state
    H5mdWriter(H5File& file, const ParticleSystem& particles, const RunMetadata& metadata);

    H5mdWriter(const H5mdWriter&) = delete;
    H5mdWriter& operator=(const H5mdWriter&) = delete;

    /// Appends one frame of every snapshot element and of /observables/{strain, shear_rate}.
    /// Not flushed (call flush() at a window boundary).
    /// @param step MD step, > the previous snapshot's; @param time [s]; @param shearRate γ̇ [1/s]
    /// @pre the same N and rotation state as at construction
    void writeSnapshot(Index step, double time, const ParticleSystem& particles, const Box& box,
                       double shearRate);

    /// Creates (or reopens) the series /observables/<name> with its own step/time.
    /// @param name snake_case, no '/'; @param frameShape {} for a scalar, e.g. {3, 3} for a tensor
    Series& observable(const std::string& name, const std::vector<Index>& frameShape,
                       const std::string& unit, const std::string& description);

    /// Number of snapshots stored.
    Index snapshots() const;
    /// Discards every frame with step > `step`, in the snapshot elements and in every series under
    /// /observables (resuming from a checkpoint written at `step`).
    void discardFramesAfter(Index step);
    /// Flushes the file so that a killed run keeps every frame written so far.
    void flush();

private:
    /// The snapshot series: position (the clock) first, then those linked to it.
    std::vector<Series*> snapshotSeries() const;

    H5File& file_;
    Index particleCount_;
    bool rotation_;
    Series* position_ = nullptr;
    Series* image_ = nullptr;
    Series* velocity_ = nullptr;
    Series* peculiarVelocity_ = nullptr;
    Series* angularVelocity_ = nullptr;
    Series* edges_ = nullptr;
    Series* strain_ = nullptr;
    Series* shearRate_ = nullptr;
};

} // namespace core::io
