// SPDX-License-Identifier: MIT
/// Read access to one result file of shear_md or flow_curves: scalars with their errors, curves,
/// the resolved configuration, and where each number came from.
#pragma once

#include "core/io/h5_file.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace study {

/// A number with its standard error and unit, and the file:dataset it was read from.
struct Measured {
    double value = 0.0, error = 0.0;
    std::string unit, source;
};

/// a/b with the first-order error of independent a and b [1].
inline Measured ratioOf(const Measured& a, const Measured& b)
{
    const double value = a.value / b.value;
    return {value, std::abs(value) * std::hypot(a.error / a.value, b.error / b.value), "1",
            "ratio of " + a.source + " over " + b.source};
}

/// The study's per-run summary (workflow/scripts/summarize, a TSV of file, dataset, value, error,
/// unit): the numbers of every result file without the file.
class Summary {
public:
    struct Entry {
        std::string value, unit;
        double error = NAN;
    };
    /// @throws core::InputError when the file is missing or not such a summary
    explicit Summary(const std::string& path);
    const std::string& path() const { return path_; }
    /// The entry of `dataset` of the result file `file` (a manifest path: matched on its part below
    /// the results directory), or nullptr.
    const Entry* find(const std::string& file, const std::string& dataset) const;

private:
    std::string path_;
    std::map<std::pair<std::string, std::string>, Entry> entries_;
};

/// One result file: an HDF5 file opened read-only, or its lines of a Summary (scalars and
/// configuration only; its curves are not in a summary).
class ResultFile {
public:
    /// @throws core::InputError when the file is missing or not HDF5
    explicit ResultFile(const std::string& path);
    /// The file's numbers from `summary` (which must outlive this object).
    ResultFile(const std::string& path, const Summary& summary);
    const std::string& path() const { return path_; }
    bool has(const std::string& dataset) const { return summary_ ? summary_->find(path_, dataset) != nullptr : file_->hasObject(dataset); }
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
    std::optional<core::io::H5File> file_;
    const Summary* summary_ = nullptr;
};

} // namespace study
