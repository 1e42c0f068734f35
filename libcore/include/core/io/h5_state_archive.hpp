// SPDX-License-Identifier: MIT
/// H5StateArchive: a StateArchive in a group of an HDF5 file (checkpoints of measurements).
#pragma once

#include "core/io/h5_file.hpp"
#include "core/state_archive.hpp"

#include <string>

namespace core::io {

/// Stores each matrix as a dataset `group/name` ([rows][cols], with its shape as attributes so that
/// empty matrices survive) and each simulation state as a writeState() group.
class H5StateArchive : public StateArchive {
public:
    /// For writing into `file` (which must outlive the archive).
    H5StateArchive(H5File& file, std::string group) : file_(&file), readOnly_(&file), group_(std::move(group)) {}
    /// For reading only.
    H5StateArchive(const H5File& file, std::string group) : readOnly_(&file), group_(std::move(group)) {}

    void put(const std::string& name, const Eigen::MatrixXd& value) override;
    Eigen::MatrixXd get(const std::string& name) const override;
    void putState(const std::string& name, const SimulationState& state) override;
    SimulationState getState(const std::string& name) const override;

private:
    H5File* file_ = nullptr;
    const H5File* readOnly_;
    std::string group_;
};

} // namespace core::io
