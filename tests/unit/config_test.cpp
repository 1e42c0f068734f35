// SPDX-License-Identifier: MIT
/// shear_md configuration: scene files, command-line precedence, unknown keys, resolved keys.
#include "shear_md_config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace {

shear_md::ShearMdConfig parseArgs(std::vector<std::string> args)
{
    args.insert(args.begin(), "shear_md");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    return shear_md::parse(static_cast<int>(argv.size()), argv.data());
}

std::string writeScene(const std::string& name, const std::string& text)
{
    const std::string path = ::testing::TempDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

} // namespace

TEST(ShearMdConfig, SceneValuesAreReadAndTheCommandLineWins)
{
    const std::string scene = writeScene("scene.ini", "[packing]\nphi = 0.70\n[contact]\nfriction = 0\n[shear]\nstrain = 0.5\n");
    const auto config = parseArgs({"--scene", scene, "--shear.strain", "0.1", "--out", ::testing::TempDir() + "/x.h5"});
    EXPECT_DOUBLE_EQ(config.phi, 0.70);          // from the scene
    EXPECT_DOUBLE_EQ(config.material.friction, 0.0);
    EXPECT_DOUBLE_EQ(config.strain, 0.1);        // the command line wins
    EXPECT_EQ(config.packing.count, 1000);       // default
}

TEST(ShearMdConfig, UnknownSceneKeyIsAnErrorNamingIt)
{
    const std::string scene = writeScene("bad.ini", "[shear]\nstrian = 0.5\n");
    try {
        parseArgs({"--scene", scene, "--out", ::testing::TempDir() + "/x.h5"});
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("shear.strian"), std::string::npos) << e.what();
    }
}

// Found by fuzzing (tests/fuzz/anneal_config_fuzz.cpp): Boost's message for this unknown key
// replaced %original_token% by a text that contains it, forever (a hang, then out of memory).
TEST(ShearMdConfig, KeyThatContainsABoostPlaceholderIsAnErrorNotAHang)
{
    const std::string scene = writeScene("placeholder.ini", "[material]\ndamping-ra%original_token%tio = 0.2\n");
    try {
        parseArgs({"--scene", scene, "--out", "x.h5"});
        ADD_FAILURE() << "an unknown key was accepted";
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("material.damping-ra<%>original_token<%>tio"), std::string::npos) << e.what();
    }
}

TEST(ShearMdConfig, ResolvedKeysListEveryOptionWithAUnit)
{
    const auto config = parseArgs({"--out", ::testing::TempDir() + "/x.h5"});
    const auto keys = shear_md::resolvedKeys(config); // throws if an option is missing from the list
    const auto units = shear_md::keyUnits();
    EXPECT_EQ(keys.size(), units.size());
    for (std::size_t k = 0; k < keys.size(); ++k) EXPECT_EQ(keys[k].first, units[k].first);
}
