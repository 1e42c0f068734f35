// SPDX-License-Identifier: MIT
/// Reading scalars, curves and configuration values from result files.
#include "result_file.hpp"

#include "core/types.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace study {

namespace {
core::io::H5File openExisting(const std::string& path)
{
    if (!std::filesystem::is_regular_file(path)) throw core::InputError("result file '" + path + "' not found");
    return core::io::H5File::openReadOnly(path);
}
} // namespace

Summary::Summary(const std::string& path) : path_(path)
{
    std::ifstream in(path);
    if (!in) throw core::InputError("cannot read the summary '" + path + "'");
    std::string line;
    std::getline(in, line);
    if (line != "file\tdataset\tvalue\terror\tunit")
        throw core::InputError("'" + path + "' is not a study summary (workflow/scripts/summarize: header 'file dataset value error unit')");
    for (int number = 2; std::getline(in, line); ++number) {
        std::vector<std::string> f;
        std::istringstream words(line);
        for (std::string field; std::getline(words, field, '\t');) f.push_back(field);
        if (f.size() == 4) f.emplace_back(); // an empty unit at the end of the line
        if (f.size() != 5)
            throw core::InputError("'" + path + "' line " + std::to_string(number) + ": 5 tab-separated fields expected");
        entries_[{f[0], f[1]}] = {f[2], f[4], f[3] == "nan" ? NAN : std::stod(f[3])};
    }
}

const Summary::Entry* Summary::find(const std::string& file, const std::string& dataset) const
{
    // The manifest's path (results/claims/shear/...) against the summary's (shear/...): drop
    // leading directories until one matches.
    for (std::string key = file;;) {
        const auto it = entries_.find({key, dataset});
        if (it != entries_.end()) return &it->second;
        const auto slash = key.find('/');
        if (slash == std::string::npos) return nullptr;
        key = key.substr(slash + 1);
    }
}

ResultFile::ResultFile(const std::string& path) : path_(path), file_(openExisting(path)) {}

ResultFile::ResultFile(const std::string& path, const Summary& summary) : path_(path), summary_(&summary) {}

Measured ResultFile::scalar(const std::string& dataset) const
{
    if (summary_) {
        const Summary::Entry* e = summary_->find(path_, dataset);
        if (!e) throw core::InputError("the summary '" + summary_->path() + "' has no " + dataset + " of '" + path_ + "'");
        return {e->value == "nan" ? NAN : std::stod(e->value), e->error, e->unit, path_ + ":" + dataset};
    }
    if (!file_->hasObject(dataset)) throw core::InputError("'" + path_ + "' has no dataset " + dataset);
    Measured m;
    m.value = file_->readDoubles(dataset).values.at(0);
    m.error = file_->hasObject(dataset + "_err") ? file_->readDoubles(dataset + "_err").values.at(0) : NAN;
    m.unit = file_->hasAttribute(dataset, "unit") ? file_->stringAttribute(dataset, "unit") : "";
    m.source = path_ + ":" + dataset;
    return m;
}

std::vector<double> ResultFile::values(const std::string& dataset) const
{
    if (summary_) throw core::InputError("the curve " + dataset + " of '" + path_ + "' is not in a summary (only scalars are)");
    if (!file_->hasObject(dataset)) throw core::InputError("'" + path_ + "' has no dataset " + dataset);
    return file_->readDoubles(dataset).values;
}

double ResultFile::configuration(const std::string& section, const std::string& key) const
{
    if (summary_) {
        const Summary::Entry* e = summary_->find(path_, "/parameters/" + section + "." + key);
        if (!e) throw core::InputError("the summary '" + summary_->path() + "' has no " + section + "." + key + " of '" + path_ + "'");
        return std::stod(e->value);
    }
    std::istringstream ini(file_->readString("/parameters/configuration"));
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
