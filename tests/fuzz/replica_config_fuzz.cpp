// SPDX-License-Identifier: MIT
/// Fuzzes edwards_anneal::parseReplica (the scene file and the command line of replica_exchange,
/// with its ladder.temperatures list): the input up to the first NUL byte is the scene file, each
/// further NUL-separated piece one more command-line word. An accepted ladder must be one the
/// sampler can run: at least two rungs, positive, finite and ascending.
#include "fuzz_support.hpp"

#include "replica_config.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const fuzz::TextAndWords input = fuzz::splitAtNul(data, size);
    const std::string scene = fuzz::writeScratchFile("scene.ini", reinterpret_cast<const std::uint8_t*>(input.text.data()),
                                                     input.text.size());
    const fuzz::CommandLine cli("replica_exchange", scene, input.words);
    try {
        const edwards_anneal::ReplicaConfig config = edwards_anneal::parseReplica(cli.argc(), cli.argv());
        if (config.help) return 0;
        const std::vector<double> ladder = edwards_anneal::ladderTemperatures(config);
        fuzz::require(ladder.size() >= 2, "a ladder has two rungs");
        for (std::size_t k = 0; k < ladder.size(); ++k) {
            fuzz::require(ladder[k] > 0.0 && std::isfinite(ladder[k]), "rungs are positive and finite");
            fuzz::require(k == 0 || ladder[k] > ladder[k - 1], "rungs ascend");
        }
        fuzz::require(!edwards_anneal::resolvedKeys(config).empty(), "an accepted configuration lists its keys");
    } catch (const core::InputError& e) {
        fuzz::requireMessage(e);
    }
    return 0;
}
