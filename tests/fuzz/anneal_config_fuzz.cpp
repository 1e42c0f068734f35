// SPDX-License-Identifier: MIT
/// Fuzzes edwards_anneal::parse (the scene file and the command line of edwards_anneal): the input
/// up to the first NUL byte is the scene file, each further NUL-separated piece one more
/// command-line word. The schedule file itself is schedule_fuzz's.
#include "fuzz_support.hpp"

#include "anneal_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const fuzz::TextAndWords input = fuzz::splitAtNul(data, size);
    const std::string scene = fuzz::writeScratchFile("scene.ini", reinterpret_cast<const std::uint8_t*>(input.text.data()),
                                                     input.text.size());
    const fuzz::CommandLine cli("edwards_anneal", scene, input.words);
    try {
        const edwards_anneal::AnnealConfig config = edwards_anneal::parse(cli.argc(), cli.argv());
        if (config.help) return 0;
        fuzz::require(!edwards_anneal::resolvedKeys(config).empty(), "an accepted configuration lists its keys");
    } catch (const core::InputError& e) {
        fuzz::requireMessage(e);
    }
    return 0;
}
