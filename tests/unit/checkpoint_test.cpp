// SPDX-License-Identifier: MIT
/// core::io::readState, the reader of packing.from = prep.h5 and of every --resume: a state group
/// written by writeState reads back, and a damaged one is refused with an InputError that names
/// the file, the group and what is wrong (cases found by tests/fuzz/prepared_state_fuzz.cpp).
#include "core/io/checkpoint.hpp"
#include "core/io/h5_state_archive.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using core::InputError;
using core::io::H5File;
using ::testing::HasSubstr;

std::string tempPath(const std::string& name)
{
    return (std::filesystem::path(::testing::TempDir()) / ("grantherm_checkpoint_" + name)).string();
}

/// Three spheres in a 1 mm cube, two of them in contact through one neighbour pair.
core::SimulationState threeSpheres()
{
    core::SimulationState s;
    s.particles = core::ParticleSystem(3);
    s.particles.setSpheres(Eigen::Vector3d(1e-4, 8e-5, 1e-4), Eigen::Vector3i(core::kLarge, core::kSmall, core::kLarge), 2500.0);
    s.particles.position.col(0) = core::Vec3(1e-4, 1e-4, 1e-4);
    s.particles.position.col(1) = core::Vec3(2.7e-4, 1e-4, 1e-4);
    s.particles.position.col(2) = core::Vec3(6e-4, 6e-4, 6e-4);
    s.box = core::Box(core::Vec3(1e-3, 1e-3, 1e-3));
    s.box.setStrain(0.01);
    s.timeStep = 1e-8;
    s.skin = 5e-6;
    s.neighbors.pairs = {{0, 1}};
    s.neighbors.referencePosition = s.particles.position;
    return s;
}

/// Writes threeSpheres() to /prepared of a new file, lets `damage` change it, and returns the path.
std::string preparedFile(const std::string& name, const std::function<void(H5File&)>& damage)
{
    const std::string path = tempPath(name);
    H5File file = H5File::create(path);
    core::io::writeState(file, "/prepared", threeSpheres());
    damage(file);
    file.commit();
    return path;
}

/// The InputError message of reading /prepared of `path` ("" if it reads).
std::string readError(const std::string& path)
{
    try {
        core::io::readState(H5File::openReadOnly(path), "/prepared");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string damagedError(const std::string& name, const std::function<void(H5File&)>& damage)
{
    return readError(preparedFile(name, damage));
}

} // namespace

TEST(CheckpointRead, WrittenStateReadsBack)
{
    const core::SimulationState s =
        core::io::readState(H5File::openReadOnly(preparedFile("intact.h5", [](H5File&) {})), "/prepared");
    ASSERT_EQ(s.particles.size(), 3);
    EXPECT_EQ(s.particles.position, threeSpheres().particles.position);
    EXPECT_EQ(s.particles.species, threeSpheres().particles.species);
    EXPECT_EQ(s.box.offset(), threeSpheres().box.offset());
    ASSERT_EQ(s.neighbors.pairs.size(), 1u);
    EXPECT_EQ(s.neighbors.pairs[0].j, 1);
}

// Found by fuzzing: particles = -1 reached ParticleSystem(-1) (an Eigen assertion in Debug, a
// negative allocation otherwise); a huge count allocated before any size was checked.
TEST(CheckpointRead, ParticleCountOutOfRangeIsRejectedBeforeAllocating)
{
    for (const std::int64_t n : {std::int64_t{-1}, std::int64_t{0}, std::numeric_limits<std::int64_t>::max()}) {
        const std::string message =
            damagedError("count.h5", [&](H5File& f) { f.setAttribute("/prepared", "particles", n); });
        EXPECT_THAT(message, HasSubstr("particles = " + std::to_string(n) + "; allowed: 1 to 2^31 - 1"));
        EXPECT_THAT(message, HasSubstr(tempPath("count.h5")));
    }
    EXPECT_THAT(damagedError("count4.h5", [](H5File& f) { f.setAttribute("/prepared", "particles", std::int64_t{4}); }),
                HasSubstr("position holds 9 numbers; expected 12"));
}

// A pair index beyond N was later read out of bounds by Simulation::fromState.
TEST(CheckpointRead, NeighbourPairOutsideTheParticlesIsRejected)
{
    const std::vector<std::int64_t> pairs{0, 3};
    const std::string message = damagedError("pairs.h5", [&](H5File& f) {
        f.writeDataset("/prepared/neighbor_pairs", std::span<const std::int64_t>(pairs), {1, 2}, "1");
    });
    EXPECT_THAT(message, HasSubstr("neighbor_pairs [1] = 3; allowed: a particle index in [0, N)"));
}

TEST(CheckpointRead, UnphysicalParticlesAreRejected)
{
    const std::vector<double> radius{1e-4, 0.0, 1e-4};
    EXPECT_THAT(damagedError("radius.h5", [&](H5File& f) { f.writeDataset("/prepared/radius", std::span<const double>(radius), {3}, "m"); }),
                HasSubstr("radius [1] = 0; allowed: > 0, finite"));
    const std::vector<std::int64_t> species{1, 2, 1};
    EXPECT_THAT(damagedError("species.h5", [&](H5File& f) { f.writeDataset("/prepared/species", std::span<const std::int64_t>(species), {3}, "1"); }),
                HasSubstr("species [1] = 2; allowed: 0 (small) or 1 (large)"));
    std::vector<double> position(9, 1e-4);
    position[4] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THAT(damagedError("nan.h5", [&](H5File& f) { f.writeDataset("/prepared/position", std::span<const double>(position), {3, 3}, "m"); }),
                HasSubstr("position holds a number that is not finite"));
    position[4] = 1e300; // far outside: its wrap would overflow the image count
    EXPECT_THAT(damagedError("outside.h5", [&](H5File& f) { f.writeDataset("/prepared/position", std::span<const double>(position), {3, 3}, "m"); }),
                HasSubstr("position of particle 1 lies outside the box"));
}

TEST(CheckpointRead, BoxAndClocksOutOfRangeAreRejected)
{
    EXPECT_THAT(damagedError("offset.h5", [](H5File& f) { f.setAttribute("/prepared", "box_offset", 2e-3); }),
                HasSubstr("box_offset = 0.002; allowed: in [0, L_x)"));
    EXPECT_THAT(damagedError("dt.h5", [](H5File& f) { f.setAttribute("/prepared", "time_step", -1.0); }),
                HasSubstr("time_step = -1; allowed: >= 0, finite"));
    const std::vector<double> box{1e-3, 0.0, 1e-3};
    EXPECT_THAT(damagedError("box.h5", [&](H5File& f) { f.writeDataset("/prepared/box_length", std::span<const double>(box), {3}, "m"); }),
                HasSubstr("box_length must be > 0 and finite"));
}

TEST(CheckpointRead, ArchivedMatrixWithANegativeShapeIsRejected)
{
    // A damaged rows attribute must be an InputError, not an Eigen assertion on a negative size.
    const std::string path = tempPath("negative_shape.h5");
    {
        H5File file = H5File::create(path);
        core::io::H5StateArchive archive(file, "/measurements");
        archive.put("sum", Eigen::MatrixXd::Ones(2, 3));
        file.setAttribute("/measurements/sum", "rows", static_cast<std::int64_t>(-2));
        file.commit();
    }
    const H5File file = H5File::openReadOnly(path);
    const core::io::H5StateArchive archive(file, "/measurements");
    try {
        archive.get("sum");
        FAIL() << "a negative shape was accepted";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("negative shape"));
    }
}
