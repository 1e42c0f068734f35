// SPDX-License-Identifier: MIT
/// Checkpoints: a SimulationState written to and read from an HDF5 group, and atomic files.
#pragma once

#include "core/io/h5_file.hpp"
#include "core/simulation.hpp"

#include <functional>
#include <map>
#include <string>

namespace core::io {

/// Version of the checkpoint layout; readers refuse others.
inline constexpr int kCheckpointVersion = 1;

/// Writes `state` under `group` of `file` (particles, box, clocks, neighbour list, contact
/// springs, noise generator), with `counters` (the application's loop position) as attributes.
void writeState(H5File& file, const std::string& group, const SimulationState& state,
                const std::map<std::string, double>& counters = {});

/// Reads what writeState wrote. @throws InputError when the group is missing or malformed
SimulationState readState(const H5File& file, const std::string& group,
                          std::map<std::string, double>* counters = nullptr);

/// Writes a checkpoint file atomically: to `path`.tmp, then renamed over `path`, so a kill
/// during the write leaves the previous checkpoint intact. `extra` may add the application's own
/// groups (e.g. measurement state) before the file is committed.
void writeCheckpointFile(const std::string& path, const SimulationState& state,
                         const std::map<std::string, double>& counters,
                         const std::function<void(H5File&)>& extra = {});

/// Reads a checkpoint file. @throws InputError naming the path when it is missing or corrupt
SimulationState readCheckpointFile(const std::string& path, std::map<std::string, double>& counters);

} // namespace core::io
