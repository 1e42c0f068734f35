// SPDX-License-Identifier: MIT
/// StateArchive: named matrices (and simulation states) in and out, to checkpoint measurements.
#pragma once

#include "core/simulation.hpp"

#include <Eigen/Core>

#include <string>

namespace core {

/// Where a measurement saves its running state for a checkpoint and restores it on --resume:
/// named double matrices (integers below 2⁵³ are exact), and whole simulation states for the
/// replicas. io::H5StateArchive stores them in a group of an HDF5 file.
class StateArchive {
public:
    virtual ~StateArchive() = default;
    virtual void put(const std::string& name, const Eigen::MatrixXd& value) = 0;
    virtual Eigen::MatrixXd get(const std::string& name) const = 0;
    virtual void putState(const std::string& name, const SimulationState& state) = 0;
    virtual SimulationState getState(const std::string& name) const = 0;

    void putScalar(const std::string& name, double value) { put(name, Eigen::MatrixXd::Constant(1, 1, value)); }
    double getScalar(const std::string& name) const { return get(name)(0, 0); }
    Index getIndex(const std::string& name) const { return static_cast<Index>(getScalar(name)); }
};

} // namespace core
