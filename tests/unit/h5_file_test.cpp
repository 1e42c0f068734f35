// SPDX-License-Identifier: MIT
/// H5File and Series: atomic creation, attribute/dataset round trips, units on every dataset,
/// extendable series (flush survives a killed writer, truncate, resume) and corrupt input.
#include "core/io/h5_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using core::Index;
using core::InputError;
using core::io::H5File;
using core::io::Series;
using core::io::SeriesType;
using core::io::Shape;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

/// A fresh path in the test temporary directory; leftovers of an earlier run are removed.
std::string tempPath(const std::string& name)
{
    const fs::path path = fs::path(::testing::TempDir()) / ("grantherm_h5_" + name);
    fs::remove(path);
    fs::remove(path.string() + ".tmp");
    return path.string();
}

/// Datasets of a file (walked with the raw HDF5 C API, H5Ovisit) and those without "unit".
struct UnitWalk {
    std::vector<std::string> datasets;
    std::vector<std::string> withoutUnit;
};

UnitWalk walkUnits(const std::string& path)
{
    UnitWalk walk;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(file, 0) << path;
    if (file < 0) return walk;
    auto visit = [](hid_t object, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        auto* w = static_cast<UnitWalk*>(data);
        if (info->type == H5O_TYPE_DATASET) {
            w->datasets.emplace_back(name);
            if (H5Aexists_by_name(object, name, "unit", H5P_DEFAULT) <= 0) {
                w->withoutUnit.emplace_back(name);
            }
        }
        return 0;
    };
    EXPECT_GE(H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_INC, visit, &walk, H5O_INFO_BASIC), 0);
    H5Fclose(file);
    return walk;
}

/// HDF5 address of the object at `name` (equal addresses = hard links to one object).
haddr_t objectAddress(hid_t file, const char* name)
{
    H5O_info_t info{};
    EXPECT_GE(H5Oget_info_by_name2(file, name, &info, H5O_INFO_BASIC, H5P_DEFAULT), 0) << name;
    return info.addr;
}

bool isFile(const std::string& path) { return fs::is_regular_file(path); }

} // namespace

TEST(H5File, DestroyedWithoutCommitLeavesNeitherFinalNorTemporaryFile)
{
    const std::string path = tempPath("uncommitted.h5");
    {
        H5File file = H5File::create(path);
        file.setAttribute("/", "program", "test");
        EXPECT_TRUE(isFile(path + ".tmp")) << "create() writes to the temporary file";
        EXPECT_FALSE(isFile(path)) << "nothing may appear at the final path before commit()";
    }
    EXPECT_FALSE(isFile(path));
    EXPECT_FALSE(isFile(path + ".tmp"));
}

TEST(H5File, CommitRenamesTheTemporaryFileToTheFinalPath)
{
    const std::string path = tempPath("committed.h5");
    H5File file = H5File::create(path);
    file.setAttribute("/", "program", "test");
    file.commit();
    EXPECT_TRUE(isFile(path));
    EXPECT_FALSE(isFile(path + ".tmp"));
    const H5File reread = H5File::openReadOnly(path);
    EXPECT_EQ(reread.stringAttribute("/", "program"), "test");
    EXPECT_FALSE(reread.isWritable());
}

TEST(H5File, MovedFileIsCommittedOnceByItsNewOwner)
{
    const std::string path = tempPath("moved.h5");
    H5File first = H5File::create(path);
    H5File second = std::move(first);
    second.setAttribute("/", "n", 3);
    second.commit();
    EXPECT_EQ(H5File::openReadOnly(path).intAttribute("/", "n"), 3);
}

TEST(H5File, CreateInAMissingDirectoryThrowsNamingThePath)
{
    const std::string path = tempPath("no_such_directory") + "/sub/run.h5";
    try {
        H5File::create(path);
        FAIL() << "create() in a missing directory must throw";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(path));
        EXPECT_THAT(e.what(), HasSubstr("cannot create"));
    }
}

TEST(H5File, CreateBelowARegularFileThrowsNamingThePath)
{
    // Permission bits do not stop root; a regular file as the "directory" stops everyone.
    const std::string blocker = tempPath("blocker");
    std::ofstream(blocker) << "not a directory";
    const std::string path = blocker + "/run.h5";
    try {
        H5File::create(path);
        FAIL() << "create() below a regular file must throw";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(path));
    }
}

TEST(H5File, OpeningAMissingFileThrowsNamingThePath)
{
    const std::string path = tempPath("missing.h5");
    for (auto open : {&H5File::openReadOnly, &H5File::openForAppend}) {
        try {
            open(path);
            FAIL() << "opening a missing file must throw";
        } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr(path));
            EXPECT_THAT(e.what(), HasSubstr("No such file"));
        }
    }
}

TEST(H5FileAttributes, EveryKindRoundTripsExactly)
{
    const std::string path = tempPath("attributes.h5");
    const std::vector<double> doubles{1.5, -0.0, 1e-300, std::numeric_limits<double>::max()};
    const std::vector<std::int64_t> ints{std::numeric_limits<std::int64_t>::min(), -1, 0,
                                         std::numeric_limits<std::int64_t>::max()};
    const std::vector<std::string> strings{"periodic", "", "µm ünïcode", "with spaces  "};
    const std::uint64_t seed = std::numeric_limits<std::uint64_t>::max() - 7;
    {
        H5File file = H5File::create(path);
        file.setAttribute("/", "text", std::string("hello"));
        file.setAttribute("/", "literal", "SI");
        file.setAttribute("/a/b/c", "pi", 3.141592653589793);
        file.setAttribute("/a/b/c", "big", std::int64_t{1} << 62);
        file.setAttribute("a/b", "small", -5);
        file.setAttribute("/", "seed", seed);
        file.setAttribute("/", "doubles", doubles);
        file.setAttribute("/", "ints", ints);
        file.setAttribute("/", "strings", strings);
        file.setAttribute("/", "empty_doubles", std::vector<double>{});
        file.setAttribute("/", "empty_strings", std::vector<std::string>{});
        file.setAttribute("/", "replaced", 1.0);
        file.setAttribute("/", "replaced", "now a string");
        file.writeDataset("/data/x", std::vector<double>{1.0, 2.0}, Shape{2}, "m");
        file.setAttribute("/data/x", "on_dataset", 7);
        file.commit();
    }
    const H5File file = H5File::openReadOnly(path);
    EXPECT_EQ(file.stringAttribute("/", "text"), "hello");
    EXPECT_EQ(file.stringAttribute("/", "literal"), "SI");
    EXPECT_EQ(file.doubleAttribute("/a/b/c", "pi"), 3.141592653589793);
    EXPECT_EQ(file.intAttribute("/a/b/c", "big"), std::int64_t{1} << 62);
    EXPECT_EQ(file.intAttribute("/a/b", "small"), -5);
    EXPECT_EQ(file.doubleAttribute("/a/b", "small"), -5.0) << "integers read as double";
    EXPECT_EQ(file.uintAttribute("/", "seed"), seed);
    EXPECT_EQ(file.doubleVectorAttribute("/", "doubles"), doubles);
    EXPECT_TRUE(std::signbit(file.doubleVectorAttribute("/", "doubles")[1]));
    EXPECT_EQ(file.intVectorAttribute("/", "ints"), ints);
    EXPECT_EQ(file.stringVectorAttribute("/", "strings"), strings);
    EXPECT_TRUE(file.doubleVectorAttribute("/", "empty_doubles").empty());
    EXPECT_TRUE(file.stringVectorAttribute("/", "empty_strings").empty());
    EXPECT_EQ(file.stringAttribute("/", "replaced"), "now a string");
    EXPECT_EQ(file.intAttribute("/data/x", "on_dataset"), 7);
    EXPECT_TRUE(file.hasObject("/a/b/c"));
    EXPECT_TRUE(file.hasObject("a/b"));
    EXPECT_TRUE(file.hasObject("/"));
    EXPECT_FALSE(file.hasObject("/a/x/c"));
    EXPECT_FALSE(file.hasObject("/data/x/below_a_dataset"));
    EXPECT_TRUE(file.hasAttribute("/a/b/c", "pi"));
    EXPECT_FALSE(file.hasAttribute("/a/b/c", "e"));
    EXPECT_THAT(file.childNames("/a"), ::testing::ElementsAre("b"));
}

TEST(H5FileAttributes, WrongKindOrMissingAttributeThrowsNamingIt)
{
    const std::string path = tempPath("attribute_kinds.h5");
    H5File file = H5File::create(path);
    file.setAttribute("/g", "x", 1.5);
    EXPECT_THROW(file.intAttribute("/g", "x"), InputError) << "a double is not an integer";
    EXPECT_THROW(file.stringAttribute("/g", "x"), InputError);
    try {
        file.doubleAttribute("/g", "missing");
        FAIL() << "a missing attribute must throw";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("missing"));
        EXPECT_THAT(e.what(), HasSubstr("/g"));
    }
    EXPECT_THROW(file.doubleAttribute("/nowhere", "x"), InputError);
}

TEST(H5FileDatasets, EveryKindRoundTripsWithItsShapeAndUnit)
{
    const std::string path = tempPath("datasets.h5");
    // A 3×2 matrix whose row-major order differs from Eigen's column-major storage.
    Eigen::MatrixXd matrix(3, 2);
    matrix << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
    const std::vector<double> grid{0.5, 1.5, 2.5, 3.5, 4.5, 5.5};
    const std::vector<std::int64_t> ints{-3, 0, std::numeric_limits<std::int64_t>::max()};
    const std::vector<std::string> names{"small", "large", ""};
    const std::string text = "[shear]\nrate = 1000\n";
    {
        H5File file = H5File::create(path);
        file.writeDataset("/d/grid", grid, Shape{2, 3}, "m", "a 2x3 grid");
        file.writeDataset("/d/scalar", std::vector<double>{42.0}, Shape{}, "kg");
        file.writeMatrix("/d/matrix", matrix, "Pa");
        file.writeDataset("/d/ints", ints, Shape{3}, "");
        file.writeStrings("/d/names", names);
        file.writeString("/d/text", text);
        file.writeDataset("/d/replaced", std::vector<double>{1.0}, Shape{1}, "m");
        file.writeDataset("/d/replaced", std::vector<std::int64_t>{1, 2}, Shape{2}, "1");
        EXPECT_THROW(file.writeDataset("/d/bad", grid, Shape{4}, "m"), std::invalid_argument);
        file.commit();
    }
    const H5File file = H5File::openReadOnly(path);
    const auto gridBack = file.readDoubles("/d/grid");
    EXPECT_EQ(gridBack.shape, (Shape{2, 3}));
    EXPECT_EQ(gridBack.values, grid);
    EXPECT_EQ(file.stringAttribute("/d/grid", "unit"), "m");
    EXPECT_EQ(file.stringAttribute("/d/grid", "description"), "a 2x3 grid");
    const auto scalar = file.readDoubles("/d/scalar");
    EXPECT_TRUE(scalar.shape.empty());
    EXPECT_EQ(scalar.values, std::vector<double>{42.0});
    EXPECT_EQ(file.readMatrix("/d/matrix"), matrix);
    EXPECT_EQ(file.datasetShape("/d/matrix"), (Shape{3, 2}));
    EXPECT_EQ(file.readDoubles("/d/matrix").values, (std::vector<double>{1, 2, 3, 4, 5, 6}))
        << "matrices are stored row-major [rows][cols]";
    EXPECT_EQ(file.readInts("/d/ints").values, ints);
    EXPECT_EQ(file.stringAttribute("/d/ints", "unit"), "1") << "\"\" is stored as \"1\"";
    EXPECT_THROW(file.readInts("/d/grid"), InputError) << "doubles are not integers";
    EXPECT_EQ(file.readStrings("/d/names"), names);
    EXPECT_EQ(file.readString("/d/text"), text);
    EXPECT_EQ(file.readInts("/d/replaced").values, (std::vector<std::int64_t>{1, 2}));
    EXPECT_THROW(file.readDoubles("/d/missing"), InputError);
}

TEST(H5FileDatasets, EveryDatasetInTheFileCarriesAUnit)
{
    const std::string path = tempPath("units.h5");
    {
        H5File file = H5File::create(path);
        file.writeDataset("/a", std::vector<double>{1.0}, Shape{1}, "m");
        file.writeDataset("/g/b", std::vector<std::int64_t>{1}, Shape{1}, "");
        file.writeStrings("/g/c", {"x"});
        file.writeString("/g/h/d", "text");
        Series& clock = file.series("/obs/e", {}, "J", "energy");
        file.linkedSeries("/obs/f", clock, {3}, "", "linked", SeriesType::Int32);
        file.commit();
    }
    const UnitWalk walk = walkUnits(path);
    // 4 datasets + e/{step,time,value} + f/value (f's step/time are the same objects as e's).
    EXPECT_EQ(walk.datasets.size(), 8U);
    EXPECT_THAT(walk.withoutUnit, ::testing::IsEmpty());
    const H5File file = H5File::openReadOnly(path);
    EXPECT_EQ(file.stringAttribute("/obs/e/step", "unit"), "1");
    EXPECT_EQ(file.stringAttribute("/obs/e/time", "unit"), "s");
    EXPECT_EQ(file.stringAttribute("/obs/e/value", "unit"), "J");
    EXPECT_EQ(file.stringAttribute("/obs/f/value", "unit"), "1");
}

TEST(H5Series, ThousandScalarFramesReadBackExactly)
{
    constexpr Index kFrames = 1000;
    const std::string path = tempPath("scalar_series.h5");
    auto valueOf = [](Index k) { return std::sin(0.1 * static_cast<double>(k)) * 1e-7 + 1e-3; };
    {
        H5File file = H5File::create(path);
        Series& s = file.series("/observables/energy", {}, "J", "total energy");
        for (Index k = 0; k < kFrames; ++k) {
            const double v = valueOf(k);
            s.append(10 * k, 1e-6 * static_cast<double>(k), &v);
        }
        EXPECT_EQ(s.frames(), kFrames);
        file.commit();
    }
    H5File file = H5File::openReadOnly(path);
    const Series& s = file.series("/observables/energy");
    ASSERT_EQ(s.frames(), kFrames);
    EXPECT_TRUE(s.frameShape().empty());
    const std::vector<Index> steps = s.steps();
    const std::vector<double> times = s.times();
    const std::vector<double> values = s.values();
    for (Index k = 0; k < kFrames; ++k) {
        const auto i = static_cast<std::size_t>(k);
        ASSERT_EQ(steps[i], 10 * k);
        ASSERT_EQ(times[i], 1e-6 * static_cast<double>(k));
        ASSERT_EQ(values[i], valueOf(k)) << "frame " << k;
    }
    EXPECT_EQ(file.datasetShape("/observables/energy/value"), (Shape{kFrames}));
}

TEST(H5Series, MatrixFramesAreStoredRowMajorPerFrame)
{
    constexpr Index kFrames = 10;
    const std::string path = tempPath("tensor_series.h5");
    auto element = [](Index k, int i, int j) {
        return 100.0 * static_cast<double>(k) + 10 * i + j;
    };
    {
        H5File file = H5File::create(path);
        Series& s = file.series("/observables/stress_tensor", {3, 3}, "Pa", "stress");
        for (Index k = 0; k < kFrames; ++k) {
            std::vector<double> frame;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) frame.push_back(element(k, i, j));
            s.append(k, static_cast<double>(k), std::span<const double>(frame));
        }
        EXPECT_THROW(s.append(kFrames, 0.0, std::vector<double>(8)), std::invalid_argument)
            << "a frame of the wrong size";
        const std::int32_t wrongType[9] = {};
        EXPECT_THROW(s.append(kFrames, 0.0, wrongType), std::invalid_argument);
        file.commit();
    }
    H5File file = H5File::openReadOnly(path);
    EXPECT_EQ(file.datasetShape("/observables/stress_tensor/value"), (Shape{kFrames, 3, 3}));
    const Series& s = file.series("/observables/stress_tensor");
    EXPECT_EQ(s.frameShape(), (Shape{3, 3}));
    const std::vector<double> all = file.readDoubles("/observables/stress_tensor/value").values;
    for (Index k = 0; k < kFrames; ++k) {
        const std::vector<double> frame = s.frame(k);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                const auto flat = static_cast<std::size_t>(3 * i + j);
                EXPECT_EQ(frame[flat], element(k, i, j));
                EXPECT_EQ(all[static_cast<std::size_t>(9 * k) + flat], element(k, i, j));
            }
        }
    }
}

TEST(H5Series, StepsMustIncrease)
{
    const std::string path = tempPath("monotonic.h5");
    H5File file = H5File::create(path);
    Series& s = file.series("/x", {}, "", "x");
    const double v = 1.0;
    s.append(5, 0.0, &v);
    EXPECT_THROW(s.append(5, 1.0, &v), std::invalid_argument);
    EXPECT_THROW(s.append(4, 1.0, &v), std::invalid_argument);
    EXPECT_EQ(s.frames(), 1);
}

TEST(H5Series, FlushedFramesSurviveAWriterKilledBeforeClosing)
{
    // The child writes and flushes, then _exit()s without closing the file: a killed run.
    constexpr Index kFrames = 37;
    const std::string path = tempPath("killed.h5");
    const pid_t child = fork();
    ASSERT_GE(child, 0) << "fork failed";
    if (child == 0) {
        int status = 0;
        try {
            H5File file = H5File::create(path);
            Series& energy = file.series("/observables/energy", {}, "J", "energy");
            Series& position = file.series("/particles/all/position", {4, 3}, "m", "position");
            for (Index k = 0; k < kFrames; ++k) {
                const double e = static_cast<double>(k);
                energy.append(k, 0.5 * e, &e);
                std::vector<double> r(12, e);
                position.append(k, 0.5 * e, r.data());
                if (k % 10 == 0) energy.flush();
            }
            file.flush();
            _exit(0); // the file is still open: its destructor never runs
        } catch (...) {
            status = 1;
        }
        _exit(status);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 0) << "the child failed to write";
    EXPECT_FALSE(isFile(path)) << "a killed run leaves nothing at the final path";
    ASSERT_TRUE(isFile(path + ".tmp")) << "its frames are in the temporary file";

    H5File file = H5File::openReadOnly(path + ".tmp");
    const Series& energy = file.series("/observables/energy");
    const Series& position = file.series("/particles/all/position");
    ASSERT_EQ(energy.frames(), kFrames);
    ASSERT_EQ(position.frames(), kFrames);
    const std::vector<double> e = energy.values();
    const std::vector<double> r = position.values();
    for (Index k = 0; k < kFrames; ++k) {
        EXPECT_EQ(e[static_cast<std::size_t>(k)], static_cast<double>(k));
        EXPECT_EQ(r[static_cast<std::size_t>(12 * k + 11)], static_cast<double>(k));
    }
}

TEST(H5Series, TruncateDiscardsTrailingFramesAndAppendingContinues)
{
    const std::string path = tempPath("truncate.h5");
    H5File file = H5File::create(path);
    Series& s = file.series("/x", {2}, "m", "x");
    for (Index k = 0; k < 10; ++k) {
        const double v[2] = {static_cast<double>(k), -static_cast<double>(k)};
        s.append(k, static_cast<double>(k), v);
    }
    EXPECT_EQ(s.framesUpToStep(5), 6);
    s.truncate(s.framesUpToStep(5));
    EXPECT_EQ(s.frames(), 6);
    const double again[2] = {60.0, -60.0};
    EXPECT_THROW(s.append(5, 5.0, again), std::invalid_argument) << "step 5 is still stored";
    s.append(6, 6.5, again);
    EXPECT_EQ(s.frames(), 7);
    EXPECT_EQ(s.steps(), (std::vector<Index>{0, 1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(s.times().back(), 6.5);
    EXPECT_EQ(s.frame(6), (std::vector<double>{60.0, -60.0}));
    EXPECT_EQ(s.frame(5), (std::vector<double>{5.0, -5.0}));
    EXPECT_EQ(file.datasetShape("/x/value"), (Shape{7, 2}));
    EXPECT_EQ(file.datasetShape("/x/step"), (Shape{7}));
    EXPECT_THROW(s.truncate(8), std::invalid_argument);
}

TEST(H5Series, OpenForAppendContinuesTheFrameCount)
{
    const std::string path = tempPath("resume.h5");
    {
        H5File file = H5File::create(path);
        Series& s = file.series("/obs/t", {}, "J", "temperature");
        for (Index k = 0; k < 5; ++k) {
            const double v = static_cast<double>(k);
            s.append(k, v, &v);
        }
        file.commit();
    }
    {
        H5File file = H5File::openForAppend(path);
        EXPECT_THROW(file.series("/obs/t", {2}, "J", "temperature"), InputError)
            << "another frame shape";
        Series& s = file.series("/obs/t", {}, "J", "temperature");
        EXPECT_EQ(s.frames(), 5);
        for (Index k = 5; k < 8; ++k) {
            const double v = static_cast<double>(k);
            s.append(k, v, &v);
        }
        file.commit();
        EXPECT_TRUE(isFile(path));
        EXPECT_FALSE(isFile(path + ".tmp"));
    }
    H5File file = H5File::openReadOnly(path);
    const Series& s = file.series("/obs/t");
    EXPECT_EQ(s.frames(), 8);
    EXPECT_EQ(s.values(), (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(s.steps(), (std::vector<Index>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(H5Series, ReopeningDropsAFrameLeftHalfWritten)
{
    // Simulate a run killed between extending `step` and writing `value`.
    const std::string path = tempPath("half_frame.h5");
    {
        H5File file = H5File::create(path);
        Series& s = file.series("/obs/t", {}, "J", "temperature");
        for (Index k = 0; k < 4; ++k) {
            const double v = static_cast<double>(k);
            s.append(k, v, &v);
        }
        file.commit();
    }
    {
        const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(file, 0);
        const hid_t step = H5Dopen2(file, "/obs/t/step", H5P_DEFAULT);
        const hsize_t longer[1] = {5};
        EXPECT_GE(H5Dset_extent(step, longer), 0);
        H5Dclose(step);
        H5Fclose(file);
    }
    H5File file = H5File::openForAppend(path);
    Series& s = file.series("/obs/t", {}, "J", "temperature");
    EXPECT_EQ(s.frames(), 4);
    EXPECT_EQ(file.datasetShape("/obs/t/step"), (Shape{4}));
    const double v = 4.0;
    s.append(4, 4.0, &v);
    EXPECT_EQ(s.steps(), (std::vector<Index>{0, 1, 2, 3, 4}));
}

TEST(H5Series, LinkedSeriesHardLinksStepAndTimeOfItsClock)
{
    const std::string path = tempPath("linked.h5");
    {
        H5File file = H5File::create(path);
        Series& position = file.series("/p/position", {2, 3}, "m", "position");
        Series& image =
            file.linkedSeries("/p/image", position, {2, 3}, "", "images", SeriesType::Int32);
        const std::int32_t counts[6] = {1, -2, 3, 0, 0, 7};
        EXPECT_THROW(image.append(0, 0.0, counts), std::invalid_argument)
            << "the clock has no frame 0 yet";
        const double r[6] = {};
        position.append(0, 0.25, r);
        EXPECT_THROW(image.append(1, 0.25, counts), std::invalid_argument) << "wrong step";
        image.append(0, 0.25, counts);
        EXPECT_EQ(image.frames(), 1);
        EXPECT_EQ(image.clock(), &position);
        EXPECT_THROW(file.series("/p/image", {2, 3}, "", "images", SeriesType::Int32),
                     std::invalid_argument)
            << "already open with a clock";
        file.commit();
    }
    const hid_t raw = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(raw, 0);
    EXPECT_EQ(objectAddress(raw, "/p/position/step"), objectAddress(raw, "/p/image/step"));
    EXPECT_EQ(objectAddress(raw, "/p/position/time"), objectAddress(raw, "/p/image/time"));
    EXPECT_NE(objectAddress(raw, "/p/position/value"), objectAddress(raw, "/p/image/value"));
    H5Fclose(raw);

    {
        H5File file = H5File::openForAppend(path);
        EXPECT_THROW(file.series("/p/image", {2, 3}, "", "images", SeriesType::Int32), InputError)
            << "a linked series must be reopened with its clock";
        Series& position = file.series("/p/position", {2, 3}, "m", "position");
        Series& image =
            file.linkedSeries("/p/image", position, {2, 3}, "", "images", SeriesType::Int32);
        const double r[6] = {};
        const std::int32_t counts[6] = {4, 4, 4, 4, 4, 4};
        position.append(3, 0.5, r);
        image.append(3, 0.5, counts);
        file.commit();
    }
    H5File file = H5File::openReadOnly(path);
    const Series& image = file.series("/p/image");
    EXPECT_EQ(image.type(), SeriesType::Int32);
    EXPECT_EQ(image.steps(), (std::vector<Index>{0, 3}));
    EXPECT_EQ(image.integerValues(),
              (std::vector<std::int32_t>{1, -2, 3, 0, 0, 7, 4, 4, 4, 4, 4, 4}));
}

TEST(H5FileCorrupt, RandomBytesAreRejectedOnEveryOpen)
{
    const std::string path = tempPath("random.h5");
    {
        std::mt19937_64 rng(20240917);
        std::ofstream out(path, std::ios::binary);
        for (int i = 0; i < 4096; ++i) out.put(static_cast<char>(rng() & 0xFF));
    }
    for (auto open : {&H5File::openReadOnly, &H5File::openForAppend}) {
        try {
            open(path);
            FAIL() << "random bytes must not open as HDF5";
        } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr(path));
            EXPECT_THAT(e.what(), HasSubstr("not a valid HDF5 file"));
        }
    }
}

TEST(H5FileCorrupt, TruncatedCopiesOfAValidFileAreRejected)
{
    const std::string path = tempPath("valid.h5");
    {
        H5File file = H5File::create(path);
        Series& s = file.series("/observables/energy", {100}, "J", "energy");
        // Incompressible values, so that the (deflated) file is large.
        std::vector<double> frame(100);
        for (Index k = 0; k < 200; ++k) {
            for (std::size_t j = 0; j < frame.size(); ++j) {
                frame[j] = std::sin(0.37 * static_cast<double>(k) + 1.3 * static_cast<double>(j));
            }
            s.append(k, 0.0, frame.data());
        }
        file.setAttribute("/", "program", "test");
        file.commit();
    }
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 100000U) << "a file big enough to cut in the middle of the data";
    ASSERT_NO_THROW(H5File::openReadOnly(path));
    for (const double keep : {0.5, 0.9}) {
        const std::string cut = tempPath("truncated_" + std::to_string(keep) + ".h5");
        {
            std::ofstream out(cut, std::ios::binary);
            const double size = keep * static_cast<double>(bytes.size());
            out.write(bytes.data(), static_cast<std::streamsize>(size));
        }
        for (auto open : {&H5File::openReadOnly, &H5File::openForAppend}) {
            try {
                open(cut);
                FAIL() << "a copy truncated to " << keep << " of its size must not open";
            } catch (const InputError& e) {
                EXPECT_THAT(e.what(), HasSubstr(cut));
                EXPECT_THAT(e.what(), HasSubstr("truncated file")) << "HDF5's own diagnosis";
            }
        }
    }
}

TEST(H5File, ReadOnlyFileRefusesWrites)
{
    const std::string path = tempPath("read_only.h5");
    H5File::create(path).commit();
    H5File file = H5File::openReadOnly(path);
    EXPECT_THROW(file.setAttribute("/", "x", 1.0), InputError);
    EXPECT_THROW(file.series("/new", {}, "", "new"), InputError);
}
