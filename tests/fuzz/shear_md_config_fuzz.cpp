// SPDX-License-Identifier: MIT
/// Fuzzes shear_md::parse (the scene file and the command line of shear_md): the input up to the
/// first NUL byte is the scene file, each further NUL-separated piece one more command-line word.
/// An accepted configuration must describe itself (resolvedKeys, written to every output) and
/// give the forces of its scans.
#include "fuzz_support.hpp"

#include "shear_md_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const fuzz::TextAndWords input = fuzz::splitAtNul(data, size);
    const std::string scene = fuzz::writeScratchFile("scene.ini", reinterpret_cast<const std::uint8_t*>(input.text.data()),
                                                     input.text.size());
    const fuzz::CommandLine cli("shear_md", scene, input.words);
    try {
        const shear_md::ShearMdConfig config = shear_md::parse(cli.argc(), cli.argv());
        if (config.help) return 0;
        fuzz::require(!shear_md::resolvedKeys(config).empty(), "an accepted configuration lists its keys");
        if (!config.scanForces.empty()) (void)shear_md::forceList("measure.scan-forces", config.scanForces);
        if (!config.isfScanForces.empty()) (void)shear_md::forceList("measure.isf-scan-forces", config.isfScanForces);
    } catch (const core::InputError& e) {
        fuzz::requireMessage(e);
    }
    return 0;
}
