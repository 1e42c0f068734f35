// SPDX-License-Identifier: MIT
/// Read access to one result file of shear_md or flow_curves: scalars with their errors, curves,
/// the resolved configuration, and where each number came from.
#pragma once

#include "core/io/h5_file.hpp"

#include <string>
#include <vector>

namespace study {

/// A number with its standard error and unit, and the file:dataset it was read from.
struct Measured {
    double value = 0.0, error = 0.0;
    std::string unit, source;
};

/// One HDF5 result file opened read-only.
class ResultFile {
public:
    /// @throws core::InputError when the file is missing or not HDF5
    explicit ResultFile(const std::string& path);
    const std::string& path() const { return path_; }
    bool has(const std::string& dataset) const { return file_.hasObject(dataset); }
    /// A scalar dataset and its `<name>_err` sibling (NaN error when there is none).
    /// @throws core::InputError naming the file and the dataset when it is missing
    Measured scalar(const std::string& dataset) const;
    /// A 1-D (or flattened) dataset.
    std::vector<double> values(const std::string& dataset) const;
    /// A value of the resolved configuration (/parameters/configuration, INI text), e.g.
    /// ("measure", "probe-force"). @throws core::InputError when absent
    double configuration(const std::string& section, const std::string& key) const;

private:
    std::string path_;
    core::io::H5File file_;
};

} // namespace study
