// SPDX-License-Identifier: MIT
/// Measurement checkpoints: a correlator and an F_s accumulator saved to HDF5 half-way and restored
/// into fresh objects continue exactly as if never stopped.
#include "core/io/h5_file.hpp"
#include "core/io/h5_state_archive.hpp"
#include "core/observe/self_scattering.hpp"
#include "core/observe/time_correlator.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace {
constexpr core::Index kParticles = 30;
constexpr core::Index kLags = 12;

std::vector<Eigen::VectorXd> randomWalk(int samples)
{
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11);
    std::vector<Eigen::VectorXd> out;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kParticles);
    for (int s = 0; s < samples; ++s) {
        for (core::Index p = 0; p < kParticles; ++p) x[p] += gsl_ran_gaussian(rng, 1.0);
        out.push_back(x);
    }
    gsl_rng_free(rng);
    return out;
}

core::observe::DisplacementCorrelator makeCorrelator()
{
    return core::observe::DisplacementCorrelator(
        kParticles, kLags, 3, {{"msd", Eigen::VectorXd::Constant(kParticles, 1.0 / kParticles), 2}}, 2);
}
} // namespace

TEST(StateArchive, CorrelatorAndScatteringResumeBitIdentically)
{
    const auto samples = randomWalk(200);
    const std::string path = (std::filesystem::temp_directory_path() / "grantherm_state_archive_test.h5").string();
    Eigen::VectorXi species(kParticles);
    for (core::Index p = 0; p < kParticles; ++p) species[p] = static_cast<int>(p % 2);

    auto straight = makeCorrelator();
    core::observe::SelfScattering straightFs(0.7, kLags, 2, species);
    for (const auto& x : samples) {
        straight.add(x);
        straightFs.add(x);
    }

    auto first = makeCorrelator();
    core::observe::SelfScattering firstFs(0.7, kLags, 2, species);
    for (int s = 0; s < 77; ++s) { // mid-chunk, mid-origin: an odd place to stop
        first.add(samples[static_cast<std::size_t>(s)]);
        firstFs.add(samples[static_cast<std::size_t>(s)]);
    }
    {
        auto file = core::io::H5File::create(path);
        core::io::H5StateArchive archive(file, "/state");
        first.save(archive, "c/");
        firstFs.save(archive, "fs/");
        file.commit();
    }
    auto resumed = makeCorrelator();
    core::observe::SelfScattering resumedFs(0.7, kLags, 2, species);
    {
        const auto file = core::io::H5File::openReadOnly(path);
        const core::io::H5StateArchive archive(file, "/state");
        resumed.load(archive, "c/");
        resumedFs.load(archive, "fs/");
    }
    for (std::size_t s = 77; s < samples.size(); ++s) {
        resumed.add(samples[s]);
        resumedFs.add(samples[s]);
    }
    // Exact equality (NaN where neither has data): the state is restored bit for bit.
    const auto same = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
        if (a.size() != b.size()) return false;
        for (core::Index i = 0; i < a.size(); ++i)
            if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
        return true;
    };
    EXPECT_TRUE(same(resumed.mean(0), straight.mean(0)));
    EXPECT_TRUE(same(resumed.standardError(0), straight.standardError(0)));
    EXPECT_EQ(resumed.originsPerBlock(), straight.originsPerBlock());
    for (const int s : {-1, 0, 1}) EXPECT_TRUE(same(resumedFs.mean(s), straightFs.mean(s))) << "species " << s;
    // A correlator of another shape refuses the checkpoint.
    core::observe::DisplacementCorrelator other(kParticles, kLags + 1, 3,
                                                {{"msd", Eigen::VectorXd::Constant(kParticles, 1.0 / kParticles), 2}}, 2);
    const auto file = core::io::H5File::openReadOnly(path);
    EXPECT_THROW(other.load(core::io::H5StateArchive(file, "/state"), "c/"), core::InputError);
    std::filesystem::remove(path);
}
