// SPDX-License-Identifier: MIT
/// Reading scalars, curves and configuration values from result files.
#include "result_file.hpp"

#include "core/types.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace study {

namespace {
core::io::H5File openExisting(const std::string& path)
{
    if (!std::filesystem::is_regular_file(path)) throw core::InputError("result file '" + path + "' not found");
    return core::io::H5File::openReadOnly(path);
}
} // namespace

ResultFile::ResultFile(const std::string& path) : path_(path), file_(openExisting(path)) {}

Measured ResultFile::scalar(const std::string& dataset) const
{
    if (!file_.hasObject(dataset)) throw core::InputError("'" + path_ + "' has no dataset " + dataset);
    Measured m;
    m.value = file_.readDoubles(dataset).values.at(0);
    m.error = file_.hasObject(dataset + "_err") ? file_.readDoubles(dataset + "_err").values.at(0) : NAN;
    m.unit = file_.hasAttribute(dataset, "unit") ? file_.stringAttribute(dataset, "unit") : "";
    m.source = path_ + ":" + dataset;
    return m;
}

std::vector<double> ResultFile::values(const std::string& dataset) const
{
    if (!file_.hasObject(dataset)) throw core::InputError("'" + path_ + "' has no dataset " + dataset);
    return file_.readDoubles(dataset).values;
}

double ResultFile::configuration(const std::string& section, const std::string& key) const
{
    std::istringstream ini(file_.readString("/parameters/configuration"));
    std::string line, current;
    while (std::getline(ini, line)) {
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos) continue;
        line = line.substr(first);
        if (line.front() == '[') {
            current = line.substr(1, line.find(']') - 1);
            continue;
        }
        const auto eq = line.find('=');
        if (current != section || eq == std::string::npos) continue;
        std::string name = line.substr(0, eq);
        name.erase(name.find_last_not_of(" \t") + 1);
        if (name == key) return std::stod(line.substr(eq + 1));
    }
    throw core::InputError("'" + path_ + "' has no configuration key " + section + "." + key);
}

} // namespace study
