// SPDX-License-Identifier: MIT
/// enumerate_stationary: every stationary point of E for a few Hertz spheres in a tiny periodic
/// cube (all images), from random-start Newton searches; an HDF5 catalogue and a text table.
#include "enumeration_output.hpp"

#include "core/enumerate/stationary_enumeration.hpp"
#include "core/run/options.hpp"
#include "core/version.hpp"

#include <boost/program_options.hpp>
#include <filesystem>

#include <iostream>

namespace po = boost::program_options;

int main(int argc, char** argv)
{
    try {
        enumerate_stationary::Config c;
        po::options_description d("enumerate_stationary options");
        d.add_options()("help", "this text")("version", "print the code version (as written into every output file)")
            ("out", po::value(&c.out)->required(), "HDF5 catalogue (FILE.h5); the text table goes to FILE.txt")
            ("system.large-count", core::run::defaulted(&c.system.largeCount), "large spheres (>= 1)")
            ("system.small-count", core::run::defaulted(&c.system.smallCount), "small spheres (>= 0)")
            ("system.large-radius", core::run::defaulted(&c.system.largeRadius), "R_L [m]")
            ("system.size-ratio", core::run::defaulted(&c.system.sizeRatio), "R_S/R_L in (0, 1]")
            ("system.phi", core::run::defaulted(&c.system.phi), "volume fraction in (0, 1)")
            ("enumerate.searches", core::run::defaulted(&c.enumeration.searches), "Newton searches (>= 1)")
            ("enumerate.seed", core::run::defaulted(&c.enumeration.seed), "seed of the random starts")
            ("enumerate.raw-fraction", core::run::defaulted(&c.enumeration.rawFraction, "1/3"),
             "share of starts not relaxed by FIRE first, [0, 1]")
            ("enumerate.max-relax-steps", core::run::defaulted(&c.enumeration.maxRelaxSteps),
             "FIRE steps of a relaxed start, log-uniform in [1, this]")
            ("enumerate.zero-mode-tolerance", core::run::defaulted(&c.enumeration.zeroModeTolerance),
             "|lambda| <= this max|lambda| is a zero mode")
            ("weights.temperatures", po::value(&c.temperatures)->multitoken(), "T [J] for the table of weighted <E>");
        po::variables_map vm;
        po::store(po::parse_command_line(argc, argv, d), vm);
        if (vm.count("version")) {
            std::cout << "enumerate_stationary " << core::codeVersion() << "\n";
            return 0;
        }
        if (vm.count("help")) {
            std::cout << "usage: enumerate_stationary --out FILE.h5 [--section.key value ...]\n" << d << "\n";
            return 0;
        }
        po::notify(vm);
        core::run::requireOutput(c.out, false);
        if (std::filesystem::is_directory(enumerate_stationary::tablePath(c.out)))
            throw core::InputError("--out = '" + c.out + "': its text table '" + enumerate_stationary::tablePath(c.out) +
                                   "' is a directory; allowed: a file name");
        const core::contact::Material glass;
        const auto system = core::enumerate::makeSmallSystem(c.system, glass);
        std::cout << "enumerate_stationary: " << system.particles.size() << " spheres in a cube of "
                  << system.box.length().x() / c.system.largeRadius << " R_L, " << c.enumeration.searches << " searches\n";
        const auto result = core::enumerate::enumerateStationaryPoints(
            system, c.enumeration, [&](core::Index k, const core::enumerate::Enumeration& e) {
                if ((k + 1) % 1000 == 0)
                    std::cout << "  " << k + 1 << " searches: " << e.catalogue.records().size() << " classes\n" << std::flush;
            });
        if (result.catalogue.records().empty())
            throw core::InputError("no jammed stationary point (a sphere with >= 4 contacts) was found in " +
                                   std::to_string(c.enumeration.searches) + " searches (is the packing jammed at this phi?)");
        enumerate_stationary::writeCatalogue(c, system, result);
        std::cout << "enumerate_stationary: " << result.catalogue.records().size() << " classes written to " << c.out << "\n";
        return 0;
    } catch (const po::error& e) {
        std::cerr << "enumerate_stationary: error: " << e.what() << "\n";
        return 2;
    } catch (const core::InputError& e) {
        std::cerr << "enumerate_stationary: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "enumerate_stationary: internal error: " << e.what() << "\n";
        return 1;
    }
}
