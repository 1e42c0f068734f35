// SPDX-License-Identifier: MIT
/// replica_exchange: parallel tempering of a prepared packing on the canonical measure e^{−E/T}
/// (with inherent-structure quenches: the IS ensemble ⟨E_IS⟩(T)) or the Makse–Kurchan measure.
#include "replica_config.hpp"
#include "run_replica_exchange.hpp"

#include "core/version.hpp"

#include <iostream>

int main(int argc, char** argv)
{
    try {
        const edwards_anneal::ReplicaConfig config = edwards_anneal::parseReplica(argc, argv);
        if (config.version) {
            std::cout << "replica_exchange " << core::codeVersion() << "\n";
            return 0;
        }
        if (config.help) {
            std::cout << config.helpText;
            return 0;
        }
        return edwards_anneal::runReplicaExchange(config);
    } catch (const core::InputError& e) {
        std::cerr << "replica_exchange: error: " << e.what() << "\n";
        return 2;
    } catch (const core::NumericalError& e) {
        std::cerr << "replica_exchange: numerical failure, run stopped: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "replica_exchange: internal error: " << e.what() << "\n";
        return 1;
    }
}
