// SPDX-License-Identifier: MIT
/// series_statistics FILE SERIES [DISCARD]: for every column of an HDF5 series (e.g.
/// /paths/A/E/value of edwards_anneal, /ladder/E/value of replica_exchange), the mean, the
/// blocking standard error and the integrated autocorrelation time in samples and in steps,
/// after dropping the first DISCARD fraction (default 0.2) of the frames.
#include "core/io/h5_file.hpp"
#include "core/observe/block_average.hpp"
#include "core/run/help_version.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
    const char* usage = "series_statistics FILE SERIES_GROUP [DISCARD]   (SERIES_GROUP holds value and step)";
    if (core::run::answersHelpOrVersion(argc, argv, "series_statistics", usage)) return 0;
    if (argc < 3) {
        std::cerr << "usage: " << usage << "\n";
        return 2;
    }
    try {
        const auto file = core::io::H5File::openReadOnly(argv[1]);
        const std::string group = argv[2];
        const double discard = argc > 3 ? std::stod(argv[3]) : 0.2;
        const core::io::Array<double> values = file.readDoubles(group + "/value");
        const core::io::Array<double> steps = file.readDoubles(group + "/step");
        const core::Index frames = values.shape.empty() ? 0 : values.shape[0];
        const core::Index columns = frames > 0 ? static_cast<core::Index>(values.values.size()) / frames : 0;
        const auto first = static_cast<core::Index>(std::floor(discard * static_cast<double>(frames)));
        const double every = frames > 1 ? steps.values[1] - steps.values[0] : 1.0;
        std::cout << "column  samples  mean                 error        tau_int[samples]  tau_int[steps]  plateau\n";
        for (core::Index c = 0; c < columns; ++c) {
            std::vector<double> x;
            for (core::Index f = first; f < frames; ++f) x.push_back(values.values[static_cast<std::size_t>(f * columns + c)]);
            if (x.size() < 4) continue;
            const auto e = core::observe::correlatedEstimate(x);
            std::cout << std::left << std::setw(8) << c << std::setw(9) << x.size() << std::setw(21) << std::setprecision(12)
                      << e.estimate.mean << std::setw(13) << std::setprecision(3) << e.estimate.standardError << std::setw(18)
                      << e.integratedTime << std::setw(16) << e.integratedTime * every << (e.plateau ? "yes" : "no") << "\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "series_statistics: error: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
