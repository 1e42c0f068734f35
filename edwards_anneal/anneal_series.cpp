// SPDX-License-Identifier: MIT
/// anneal_series: prints the time series of one path of an edwards_anneal output as columns
/// (for validation scripts and quick looks without h5py).
#include "core/io/h5_file.hpp"
#include "core/run/help_version.hpp"

#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    const char* usage = "anneal_series FILE.h5 PATH [EVERY]\n  columns: step T_star T_aux E E_J rms_force max_force "
                        "kinetic_temperature time_step segment";
    if (core::run::answersHelpOrVersion(argc, argv, "anneal_series", usage)) return 0;
    if (argc < 3) {
        std::cerr << "usage: " << usage << "\n";
        return 2;
    }
    try {
        const core::io::H5File file = core::io::H5File::openReadOnly(argv[1]);
        const std::string group = std::string("/paths/") + argv[2] + "/";
        const long every = argc > 3 ? std::stol(argv[3]) : 1;
        const std::vector<std::string> names{"T_star", "T_aux", "E", "E_J", "rms_force", "max_force", "kinetic_temperature",
                                             "time_step", "segment"};
        std::vector<std::vector<double>> columns;
        core::io::H5File& f = const_cast<core::io::H5File&>(file); // series() opens read-only series
        const std::vector<core::Index> steps = f.series(group + names[0]).steps();
        for (const auto& n : names) columns.push_back(f.series(group + n).values());
        std::cout << "# step";
        for (const auto& n : names) std::cout << " " << n;
        std::cout << "\n" << std::setprecision(10);
        for (std::size_t k = 0; k < steps.size(); ++k) {
            if (static_cast<long>(k) % every != 0 && k + 1 != steps.size()) continue;
            std::cout << steps[k];
            for (const auto& c : columns) std::cout << " " << c[k];
            std::cout << "\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "anneal_series: error: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
