// SPDX-License-Identifier: MIT
#include "core/io/provenance.hpp"

#include "core/version.hpp"

#include <array>
#include <cstdint>
#include <ctime>

namespace core::io {

std::string utcNow()
{
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    std::array<char, 32> text{};
    std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text.data();
}

void writeProvenance(H5File& file, const std::string& program, int schemaVersion)
{
    file.setAttribute("/", "schema_version", static_cast<std::int64_t>(schemaVersion));
    file.setAttribute("/", "program", program);
    file.setAttribute("/", "code_version", std::string(codeVersion()));
    file.setAttribute("/", "created_utc", utcNow());
}

} // namespace core::io
