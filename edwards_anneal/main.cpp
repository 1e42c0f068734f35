// SPDX-License-Identifier: MIT
/// edwards_anneal: Langevin dynamics on U = (T_aux/T*) E + E_J along a tree of annealing paths.
#include "anneal_config.hpp"
#include "run_anneal.hpp"

#include "core/version.hpp"

#include <iostream>

int main(int argc, char** argv)
{
    try {
        const edwards_anneal::AnnealConfig config = edwards_anneal::parse(argc, argv);
        if (config.version) {
            std::cout << "edwards_anneal " << core::codeVersion() << "\n";
            return 0;
        }
        if (config.help) {
            std::cout << config.helpText;
            return 0;
        }
        return edwards_anneal::runAnneal(config);
    } catch (const core::InputError& e) {
        std::cerr << "edwards_anneal: error: " << e.what() << "\n";
        return 2;
    } catch (const core::NumericalError& e) {
        std::cerr << "edwards_anneal: numerical failure, run stopped: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "edwards_anneal: internal error: " << e.what() << "\n";
        return 1;
    }
}
