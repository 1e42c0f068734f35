// SPDX-License-Identifier: MIT
/// H5StateArchive: matrices and simulation states in an HDF5 group.
#include "core/io/h5_state_archive.hpp"

#include "core/io/checkpoint.hpp"

#include <string>

namespace core::io {

void H5StateArchive::put(const std::string& name, const Eigen::MatrixXd& value)
{
    if (!file_) throw std::logic_error("H5StateArchive: opened for reading");
    const std::string path = group_ + "/" + name;
    if (value.size() > 0) {
        file_->writeMatrix(path, value, "1", "checkpointed measurement state");
    } else {
        file_->createGroup(path); // HDF5 datasets cannot be 0 × n portably: an empty group
    }
    file_->setAttribute(path, "rows", static_cast<std::int64_t>(value.rows()));
    file_->setAttribute(path, "cols", static_cast<std::int64_t>(value.cols()));
}

Eigen::MatrixXd H5StateArchive::get(const std::string& name) const
{
    const std::string path = group_ + "/" + name;
    if (!readOnly_->hasObject(path)) throw InputError("checkpoint '" + readOnly_->path() + "' lacks " + path);
    const auto rows = static_cast<Index>(readOnly_->intAttribute(path, "rows"));
    const auto cols = static_cast<Index>(readOnly_->intAttribute(path, "cols"));
    if (rows < 0 || cols < 0)
        throw InputError("checkpoint '" + readOnly_->path() + "': " + path + " has a negative shape (" +
                         std::to_string(rows) + " x " + std::to_string(cols) + ")");
    if (rows * cols == 0) return Eigen::MatrixXd(rows, cols);
    Eigen::MatrixXd value = readOnly_->readMatrix(path);
    if (value.rows() != rows || value.cols() != cols)
        throw InputError("checkpoint '" + readOnly_->path() + "': " + path + " has a damaged shape");
    return value;
}

void H5StateArchive::putState(const std::string& name, const SimulationState& state)
{
    if (!file_) throw std::logic_error("H5StateArchive: opened for reading");
    writeState(*file_, group_ + "/" + name, state);
}

SimulationState H5StateArchive::getState(const std::string& name) const
{
    return readState(*readOnly_, group_ + "/" + name);
}

} // namespace core::io
