// SPDX-License-Identifier: MIT
/// shear.relax-after through shear_md's own run (run_shear.hpp): a frictionless packing below
/// jamming, sheared and then relaxed, loses its pressure and its shear stress (no yield stress);
/// a jammed one keeps a pressure and relaxes to a stationary state.
#include "run_shear.hpp"
#include "shear_md_config.hpp"

#include "core/contact/contact_law.hpp"
#include "core/io/h5_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace {

// Below jamming the relaxed packing has no contacts left, or overlaps so small that the stress
// is this fraction of the sheared one at most (a floor set by the unjamming criterion
// P < 1e-9 E*, with sigma_xy of the same order as P when a few contacts remain).
constexpr double kResidualStressFraction = 1e-6;

/// Prepares, shears and relaxes N = 64 frictionless spheres at `phi` (compressed straight to it:
/// expand-from = phi) and returns the output file.
std::string shearAndRelax(const std::string& name, double phi, const std::vector<std::string>& extra)
{
    const std::string out = ::testing::TempDir() + "/" + name + ".h5";
    std::filesystem::remove(out);
    std::vector<std::string> args{"shear_md", "--particles.count", "64", "--contact.friction", "0", "--packing.phi",
                                  std::to_string(phi), "--packing.expand-from", std::to_string(phi),
                                  "--prepare.compression-time", "20", "--shear.strain", "0.01", "--output.samples", "40",
                                  "--shear.relax-after", "1", "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    const shear_md::ShearMdConfig config = shear_md::parse(static_cast<int>(argv.size()), argv.data());
    const core::contact::Hertz normal{{config.material.effectiveModulus(), config.material.dampingRatio}};
    EXPECT_EQ(shear_md::runShear(config, core::contact::FrictionlessHertz{normal, {}}), 0);
    return out;
}

double result(const core::io::H5File& file, const std::string& name)
{
    return file.readDoubles("/results/" + name).values.at(0);
}

} // namespace

TEST(RelaxAfterShear, BelowJammingThePressureAndTheShearStressVanish)
{
    // Unjammed at rest, so the rate is given (the inertial number needs a pressure).
    const core::io::H5File file = core::io::H5File::openReadOnly(shearAndRelax("unjammed", 0.60, {"--shear.rate", "2000"}));
    const double sheared = result(file, "sigma_xy");
    const double relaxed = result(file, "relaxed/shear_stress");
    EXPECT_GT(std::abs(sheared), 0.0) << "the shear stage carried no shear stress to lose";
    EXPECT_EQ(result(file, "relaxed/unjammed"), 1.0);
    EXPECT_EQ(result(file, "relaxed/converged"), 1.0);
    EXPECT_TRUE(relaxed == 0.0 || std::abs(relaxed) < kResidualStressFraction * std::abs(sheared))
        << "sigma_xy sheared " << sheared << " Pa, relaxed " << relaxed << " Pa";
    EXPECT_GT(result(file, "relaxed/time"), 0.0);
    EXPECT_EQ(result(file, "relaxed/time_err"), 0.0);
    // Every sphere a rattler throughout the shear: Z = 0 in every block, so r1 has no spread to use.
    EXPECT_EQ(result(file, "coordination"), 0.0);
    EXPECT_TRUE(std::isnan(result(file, "coordination_block_lag1")));
}

TEST(RelaxAfterShear, AJammedPackingKeepsItsPressureAndBecomesStationary)
{
    const core::io::H5File file = core::io::H5File::openReadOnly(shearAndRelax("jammed", 0.70, {}));
    EXPECT_EQ(result(file, "relaxed/unjammed"), 0.0);
    EXPECT_EQ(result(file, "relaxed/converged"), 1.0);
    EXPECT_GT(result(file, "relaxed/pressure"), 0.0);
    EXPECT_GT(result(file, "relaxed/coordination"), 0.0);
    // Stationary: the preparation's criterion, kinetic energy below 1e-6 of the elastic energy.
    EXPECT_LT(result(file, "relaxed/kinetic_energy"), 1e-6 * result(file, "relaxed/elastic_energy"));
    // The block-mean diagnostics of the shear stage are there beside each block error.
    for (const char* name : {"pressure", "sigma_xy", "energy", "coordination", "all/T_K", "large/T_K", "small/T_K"}) {
        EXPECT_EQ(result(file, std::string(name) + "_blocks"), 10.0) << name;
        const double r1 = result(file, std::string(name) + "_block_lag1");
        EXPECT_TRUE(std::isfinite(r1) && std::abs(r1) <= 1.0) << name << ": " << r1;
        EXPECT_DOUBLE_EQ(result(file, std::string(name) + "_block_lag1_err"), 1.0 / std::sqrt(10.0)) << name;
    }
}
