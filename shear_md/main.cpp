// SPDX-License-Identifier: MIT
/// shear_md: prepare a bidisperse packing and shear it with Lees–Edwards boundaries.
#include "run_shear.hpp"
#include "shear_md_config.hpp"

#include "core/contact/contact_law.hpp"

#include "core/version.hpp"

#include <iostream>

int main(int argc, char** argv)
{
    using namespace core::contact;
    try {
        const shear_md::ShearMdConfig config = shear_md::parse(argc, argv);
        if (config.version) {
            std::cout << "shear_md " << core::codeVersion() << "\n";
            return 0;
        }
        if (config.help) {
            std::cout << config.helpText;
            return 0;
        }
        const Material& m = config.material;
        const Hertz normal{{m.effectiveModulus(), m.dampingRatio}};
        // The one place where the configuration chooses a compiled contact law.
        if (m.friction == 0.0) return shear_md::runShear(config, FrictionlessHertz{normal, {}});
        if (config.tangentialSpring == "total-displacement")
            return shear_md::runShear(config, HertzMindlin{normal, {m.effectiveShearModulus(), m.friction}});
        return shear_md::runShear(config, HertzMindlinRescaled{normal, {m.effectiveShearModulus(), m.friction}});
    } catch (const core::InputError& e) {
        std::cerr << "shear_md: error: " << e.what() << "\n";
        return 2;
    } catch (const core::NumericalError& e) {
        std::cerr << "shear_md: numerical failure, run stopped: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "shear_md: internal error: " << e.what() << "\n";
        return 1;
    }
}
