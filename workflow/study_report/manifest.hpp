// SPDX-License-Identifier: MIT
/// The workflow's list of result files: what each file is (kind and sweep point) and its path.
#pragma once

#include <string>
#include <vector>

namespace study {

/// One line of the manifest the report rule writes: kind (shear, scan, isf, flow, emulsion,
/// compare, damping, relax), the sweep point (friction, phi, paper rate r, probe force in P d_L^2
/// — for a damping run its damping ratio ζ —, seed; "-" where it does not apply) and the path of
/// the HDF5 file or compare directory.
struct ManifestEntry {
    std::string kind, friction, phi, rate, force, seed, path;
};

/// Reads a tab-separated manifest with the header line
/// kind friction phi rate force seed path. @throws core::InputError naming the file and line
std::vector<ManifestEntry> readManifest(const std::string& path);

} // namespace study
