// SPDX-License-Identifier: MIT
/// Reading the workflow's manifest of result files.
#include "manifest.hpp"

#include "core/types.hpp"

#include <fstream>
#include <sstream>

namespace study {

std::vector<ManifestEntry> readManifest(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw core::InputError("cannot read the manifest '" + path + "'");
    std::string line;
    std::getline(in, line);
    if (line != "kind\tfriction\tphi\trate\tforce\tseed\tpath")
        throw core::InputError("'" + path + "' is not a study manifest (header 'kind friction phi rate force seed path')");
    std::vector<ManifestEntry> entries;
    for (int number = 2; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        std::vector<std::string> fields;
        std::istringstream words(line);
        for (std::string field; std::getline(words, field, '\t');) fields.push_back(field);
        if (fields.size() != 7)
            throw core::InputError("'" + path + "' line " + std::to_string(number) + ": 7 tab-separated fields expected, got " +
                                   std::to_string(fields.size()));
        entries.push_back({fields[0], fields[1], fields[2], fields[3], fields[4], fields[5], fields[6]});
    }
    if (entries.empty()) throw core::InputError("the manifest '" + path + "' lists no result files");
    return entries;
}

} // namespace study
