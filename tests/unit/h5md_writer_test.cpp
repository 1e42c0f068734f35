// SPDX-License-Identifier: MIT
/// H5mdWriter (the formats.md §5.4 layout, checked with h5dump and the raw HDF5 C API), resuming
/// a run, and extended XYZ frames parsed back independently.
#include "core/io/extxyz.hpp"
#include "core/io/h5_file.hpp"
#include "core/io/h5md_writer.hpp"

#include "approx.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <hdf5.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using core::Box;
using core::Index;
using core::InputError;
using core::ParticleSystem;
using core::Vec3;
using core::io::H5File;
using core::io::H5mdWriter;
using core::io::RunMetadata;
using core::io::Series;
using core::io::Shape;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

/// Closed-form double arithmetic (one multiply-add, one fmod) on O(1)-scaled values.
constexpr double kRoundoff = 1e-12;

constexpr Index kParticles = 10;
constexpr double kShearRate = 1000.0; // [1/s]
constexpr double kTimeStep = 1e-7;    // [s]
const Vec3 kLength(2e-3, 1e-3, 1.5e-3);
/// Cumulative strains of the three snapshots: offsets 0.4 mm (unfolded), 1.7 mm (folds to
/// −0.3 mm) and 2.6 mm (wraps to 0.6 mm), so both the fold and the [0, L_x) wrap are exercised.
constexpr std::array<double, 3> kStrains{0.4, 1.7, 2.6};

std::string tempPath(const std::string& name)
{
    const fs::path path = fs::path(::testing::TempDir()) / ("grantherm_h5md_" + name);
    fs::remove(path);
    fs::remove(path.string() + ".tmp");
    return path.string();
}

/// Ten spheres at known places inside the box, alternating species, with rotation.
ParticleSystem makeParticles()
{
    ParticleSystem ps(kParticles);
    Eigen::VectorXd radii(kParticles);
    Eigen::VectorXi species(kParticles);
    for (Index i = 0; i < kParticles; ++i) {
        const double f = static_cast<double>(i);
        species[i] = static_cast<int>(i % 2);
        radii[i] = species[i] == core::kLarge ? 7e-5 : 5e-5;
        ps.position.col(i) = Vec3((0.1 + 0.08 * f) * kLength.x(), (0.05 + 0.09 * f) * kLength.y(),
                                  (0.5 + 0.04 * f) * kLength.z());
        ps.velocity.col(i) = Vec3(0.01 * f, -0.02 * f, 0.03);
        ps.image.col(i) = core::Vec3i(static_cast<int>(i) - 5, 2, -static_cast<int>(i));
    }
    ps.setSpheres(radii, species, 2500.0);
    ps.enableRotation();
    for (Index i = 0; i < kParticles; ++i) {
        ps.angularVelocity.col(i) = Vec3(1.0, 2.0, 3.0 + static_cast<double>(i));
    }
    return ps;
}

RunMetadata makeMetadata()
{
    RunMetadata m;
    m.program = "shear_md";
    m.codeVersion = "0.1.0+test";
    m.seed = 12345678901234567890ULL;
    m.schemaVersion = 1;
    m.configuration = {{"run.steps", "300"}, {"shear.rate", "1000"}, {"contact.model", "hertz"},
                       {"shear.protocol", "steady"}};
    m.units = {{"shear.rate", "s-1"}};
    m.author = "tester";
    return m;
}

double foldedOffset(double strain)
{
    double offset = std::fmod(strain * kLength.y(), kLength.x());
    if (offset < 0.0) offset += kLength.x();
    return offset >= 0.5 * kLength.x() ? offset - kLength.x() : offset;
}

/// Writes three snapshots (steps 0, 100, 200) of the fixture; returns the particle states.
std::vector<ParticleSystem> writeThreeSnapshots(const std::string& path)
{
    H5File file = H5File::create(path);
    ParticleSystem ps = makeParticles();
    H5mdWriter writer(file, ps, makeMetadata());
    Box box(kLength);
    std::vector<ParticleSystem> states;
    for (std::size_t k = 0; k < kStrains.size(); ++k) {
        box.setStrain(kStrains[k]);
        const Index step = 100 * static_cast<Index>(k);
        writer.writeSnapshot(step, static_cast<double>(step) * kTimeStep, ps, box, kShearRate);
        states.push_back(ps);
        ps.position.row(1).array() += 0.01 * kLength.y(); // frames differ
        ps.velocity.row(0).array() += 0.5;
    }
    writer.flush();
    file.commit();
    return states;
}

/// Runs a shell command; returns its exit status and standard output.
std::pair<int, std::string> run(const std::string& command)
{
    std::string output;
    std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) return {-1, output};
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

bool haveH5dump() { return std::system("command -v h5dump > /dev/null 2>&1") == 0; }

/// Reads a whole double dataset with the raw HDF5 C API: values and dimensions.
std::pair<std::vector<double>, std::vector<hsize_t>> rawRead(hid_t file, const char* name)
{
    const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
    EXPECT_GE(dataset, 0) << name;
    if (dataset < 0) return {};
    const hid_t space = H5Dget_space(dataset);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    EXPECT_GE(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    H5Sclose(space);
    H5Dclose(dataset);
    return {values, dims};
}

haddr_t objectAddress(hid_t file, const char* name)
{
    H5O_info_t info{};
    EXPECT_GE(H5Oget_info_by_name2(file, name, &info, H5O_INFO_BASIC, H5P_DEFAULT), 0) << name;
    return info.addr;
}

std::vector<std::string> datasetsWithoutUnit(const std::string& path, std::size_t& datasets)
{
    struct Walk {
        std::size_t datasets = 0;
        std::vector<std::string> withoutUnit;
    } walk;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(file, 0);
    auto visit = [](hid_t object, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        auto* w = static_cast<Walk*>(data);
        if (info->type == H5O_TYPE_DATASET) {
            ++w->datasets;
            if (H5Aexists_by_name(object, name, "unit", H5P_DEFAULT) <= 0) {
                w->withoutUnit.emplace_back(name);
            }
        }
        return 0;
    };
    H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_INC, visit, &walk, H5O_INFO_BASIC);
    H5Fclose(file);
    datasets = walk.datasets;
    return walk.withoutUnit;
}

} // namespace

TEST(H5mdWriter, H5dumpFindsTheH5mdLayout)
{
    if (!haveH5dump()) GTEST_SKIP() << "h5dump (Debian package hdf5-tools) is not on PATH";
    const std::string path = tempPath("layout.h5");
    writeThreeSnapshots(path);

    for (const char* group : {"/h5md", "/h5md/modules/units", "/parameters", "/particles/all/box",
                              "/parameters/lees_edwards"}) {
        const auto [status, out] = run("h5dump -H -g " + std::string(group) + " " + path);
        EXPECT_EQ(status, 0) << group << "\n" << out;
        EXPECT_THAT(out, HasSubstr("GROUP \"" + std::string(group) + "\""));
    }
    const std::map<std::string, std::string> datasets{
        {"/particles/all/position/value", "( 3, 10, 3 ) / ( H5S_UNLIMITED, 10, 3 )"},
        {"/particles/all/image/value", "( 3, 10, 3 ) / ( H5S_UNLIMITED, 10, 3 )"},
        {"/particles/all/velocity/value", "( 3, 10, 3 ) / ( H5S_UNLIMITED, 10, 3 )"},
        {"/particles/all/angular_velocity/value", "( 3, 10, 3 ) / ( H5S_UNLIMITED, 10, 3 )"},
        {"/particles/all/box/edges/value", "( 3, 3, 3 ) / ( H5S_UNLIMITED, 3, 3 )"},
        {"/observables/strain/value", "( 3 ) / ( H5S_UNLIMITED )"},
        {"/particles/all/species", "( 10 ) / ( 10 )"},
    };
    for (const auto& [dataset, space] : datasets) {
        const auto [status, out] = run("h5dump -H -d " + dataset + " " + path);
        EXPECT_EQ(status, 0) << dataset << "\n" << out;
        EXPECT_THAT(out, HasSubstr("DATASET \"" + dataset + "\"")) << out;
        EXPECT_THAT(out, HasSubstr(space)) << out;
    }
    const auto [status, version] = run("h5dump -a /h5md/version " + path);
    EXPECT_EQ(status, 0) << version;
    EXPECT_THAT(version, HasSubstr("(0): 1, 1")) << version;
    // The check can fail: h5dump rejects an object that is not there.
    EXPECT_NE(run("h5dump -H -d /particles/all/no_such_element " + path).first, 0);
}

TEST(H5mdWriter, EdgesAreTheFoldedTriclinicCellReadWithTheRawCApi)
{
    const std::string path = tempPath("edges.h5");
    writeThreeSnapshots(path);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const auto [edges, dims] = rawRead(file, "/particles/all/box/edges/value");
    ASSERT_EQ(dims, (std::vector<hsize_t>{3, 3, 3}));
    for (std::size_t k = 0; k < kStrains.size(); ++k) {
        const double* m = edges.data() + 9 * k; // rows a, b, c
        const double xy = foldedOffset(kStrains[k]);
        EXPECT_GE(xy, -0.5 * kLength.x());
        EXPECT_LT(xy, 0.5 * kLength.x());
        EXPECT_EQ(m[0], kLength.x()) << "a = (Lx, 0, 0)";
        EXPECT_EQ(m[1], 0.0);
        EXPECT_EQ(m[2], 0.0);
        EXPECT_TRUE(test::approxRelative(m[3], xy, kRoundoff, kLength.x()))
            << "frame " << k << ": b_x = " << m[3] << ", folded offset " << xy;
        EXPECT_EQ(m[4], kLength.y()) << "b = (xy, Ly, 0)";
        EXPECT_EQ(m[5], 0.0);
        EXPECT_EQ(m[6], 0.0);
        EXPECT_EQ(m[7], 0.0);
        EXPECT_EQ(m[8], kLength.z()) << "c = (0, 0, Lz)";
    }
    EXPECT_LT(edges[9 + 3], 0.0) << "strain 1.7 gives an offset above Lx/2, folded to negative";

    const auto [strain, strainDims] = rawRead(file, "/observables/strain/value");
    EXPECT_EQ(strain, (std::vector<double>(kStrains.begin(), kStrains.end())))
        << "the cumulative strain is stored unfolded";

    // Every snapshot element shares position's step and time (hard links).
    const haddr_t positionStep = objectAddress(file, "/particles/all/position/step");
    for (const char* element :
         {"image", "velocity", "peculiar_velocity", "angular_velocity", "box/edges"}) {
        const std::string step = std::string("/particles/all/") + element + "/step";
        EXPECT_EQ(objectAddress(file, step.c_str()), positionStep) << element;
    }
    EXPECT_EQ(objectAddress(file, "/observables/strain/time"),
              objectAddress(file, "/particles/all/position/time"));
    H5Fclose(file);
}

TEST(H5mdWriter, LabVelocityIsPeculiarPlusTheStreamingVelocity)
{
    const std::string path = tempPath("velocity.h5");
    const std::vector<ParticleSystem> states = writeThreeSnapshots(path);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const auto [lab, labDims] = rawRead(file, "/particles/all/velocity/value");
    const auto [peculiar, peculiarDims] = rawRead(file, "/particles/all/peculiar_velocity/value");
    const auto [position, positionDims] = rawRead(file, "/particles/all/position/value");
    H5Fclose(file);
    ASSERT_EQ(labDims, (std::vector<hsize_t>{3, kParticles, 3}));
    ASSERT_EQ(peculiarDims, labDims);
    for (std::size_t k = 0; k < states.size(); ++k) {
        for (Index i = 0; i < kParticles; ++i) {
            const std::size_t row =
                3 * (static_cast<std::size_t>(kParticles) * k + static_cast<std::size_t>(i));
            const Vec3 c = states[k].velocity.col(i);
            const double y = states[k].position(1, i);
            EXPECT_EQ(position[row + 1], y);
            EXPECT_EQ(peculiar[row], c.x());
            EXPECT_TRUE(test::approxRelative(lab[row], c.x() + kShearRate * y, kRoundoff))
                << "frame " << k << ", particle " << i;
            EXPECT_TRUE(test::approxRelative(
                lab[row], peculiar[row] + kShearRate * position[row + 1], kRoundoff));
            EXPECT_EQ(lab[row + 1], c.y());
            EXPECT_EQ(lab[row + 2], c.z());
        }
    }
    EXPECT_NE(lab[3 * 9], peculiar[3 * 9]) << "the streaming velocity is not zero at y > 0";
}

TEST(H5mdWriter, MetadataAndTimeIndependentElements)
{
    const std::string path = tempPath("metadata.h5");
    const std::vector<ParticleSystem> states = writeThreeSnapshots(path);
    const H5File file = H5File::openReadOnly(path);
    EXPECT_EQ(file.intVectorAttribute("/h5md", "version"), (std::vector<std::int64_t>{1, 1}));
    EXPECT_EQ(file.stringAttribute("/h5md/author", "name"), "tester");
    EXPECT_EQ(file.stringAttribute("/h5md/creator", "name"), "grantherm");
    EXPECT_EQ(file.stringAttribute("/h5md/creator", "version"), "0.1.0+test");
    EXPECT_EQ(file.stringAttribute("/h5md/modules/units", "system"), "SI");

    EXPECT_EQ(file.intAttribute("/", "schema_version"), 1);
    EXPECT_EQ(file.stringAttribute("/", "program"), "shear_md");
    EXPECT_EQ(file.stringAttribute("/", "code_version"), "0.1.0+test");
    EXPECT_EQ(file.uintAttribute("/", "seed"), 12345678901234567890ULL);
    const std::string created = file.stringAttribute("/", "created_utc");
    EXPECT_EQ(created.size(), 20U) << created;
    EXPECT_EQ(created.back(), 'Z') << created;

    EXPECT_EQ(file.stringAttribute("/parameters", "shear.rate"), "1000");
    EXPECT_EQ(file.stringAttribute("/parameters", "contact.model"), "hertz");
    EXPECT_EQ(file.stringAttribute("/parameters/units", "shear.rate"), "s-1");
    EXPECT_EQ(file.readString("/parameters/configuration"),
              "[run]\nsteps = 300\n\n[shear]\nrate = 1000\nprotocol = steady\n\n"
              "[contact]\nmodel = hertz\n");

    const std::string le = "/parameters/lees_edwards";
    EXPECT_EQ(file.intAttribute(le, "flow_axis"), 0);
    EXPECT_EQ(file.intAttribute(le, "gradient_axis"), 1);
    EXPECT_EQ(file.intAttribute(le, "vorticity_axis"), 2);
    EXPECT_EQ(file.stringAttribute(le, "representation"), "sliding_brick");
    EXPECT_THAT(file.stringAttribute(le, "unwrap_rule"), HasSubstr("z_unwrapped = z + Lz*image_z"));
    EXPECT_THAT(file.stringAttribute(le, "unwrap_rule"), HasSubstr("x is NOT unwrappable"));
    EXPECT_EQ(file.doubleAttribute(le, "cumulative_strain_at_start"), kStrains[0]);

    EXPECT_EQ(file.intAttribute("/particles/all/box", "dimension"), 3);
    EXPECT_EQ(file.stringVectorAttribute("/particles/all/box", "boundary"),
              (std::vector<std::string>{"periodic", "periodic", "periodic"}));
    EXPECT_EQ(file.stringVectorAttribute("/particles/all/species", "names"),
              (std::vector<std::string>{"small", "large"}));
    EXPECT_EQ(file.stringAttribute("/particles/all/velocity", "frame"), "lab");
    EXPECT_EQ(file.stringAttribute("/particles/all/velocity/value", "unit"), "m s-1");
    EXPECT_EQ(file.stringAttribute("/particles/all/position/value", "unit"), "m");
    EXPECT_EQ(file.stringAttribute("/particles/all/radius", "unit"), "m");
    EXPECT_EQ(file.stringAttribute("/particles/all/mass", "unit"), "kg");
    EXPECT_EQ(file.stringAttribute("/particles/all/position/time", "unit"), "s");

    const ParticleSystem& ps = states.front();
    const auto species = file.readInts("/particles/all/species").values;
    const auto ids = file.readInts("/particles/all/id").values;
    const auto radius = file.readDoubles("/particles/all/radius").values;
    const auto mass = file.readDoubles("/particles/all/mass").values;
    for (Index i = 0; i < kParticles; ++i) {
        const auto s = static_cast<std::size_t>(i);
        EXPECT_EQ(species[s], ps.species[i]);
        EXPECT_EQ(ids[s], i);
        EXPECT_EQ(radius[s], ps.radius[i]);
        EXPECT_EQ(mass[s], ps.mass[i]);
    }
    H5File reader = H5File::openReadOnly(path);
    const Series& image = reader.series("/particles/all/image");
    const std::vector<std::int32_t> images = image.integerValues();
    EXPECT_EQ(images[3 * 7 + 0], 2) << "particle 7: image (2, 2, -7)";
    EXPECT_EQ(images[3 * 7 + 2], -7);
    EXPECT_EQ(image.steps(), (std::vector<Index>{0, 100, 200}));

    std::size_t datasets = 0;
    EXPECT_THAT(datasetsWithoutUnit(path, datasets), ::testing::IsEmpty());
    // species, id, radius, mass, configuration; position/{step,time,value}; value of image,
    // velocity, peculiar_velocity, angular_velocity, box/edges, strain, shear_rate (their
    // step/time are hard links to position's, visited once).
    EXPECT_EQ(datasets, 15U) << "the walk must have seen the whole layout";
}

TEST(H5mdWriter, ResumingContinuesAfterTheCheckpointAndDropsLaterFrames)
{
    const std::string path = tempPath("resume.h5");
    writeThreeSnapshots(path);
    std::string created;
    {
        H5File file = H5File::openForAppend(path);
        created = file.stringAttribute("/", "created_utc");
        ParticleSystem ps = makeParticles();
        H5mdWriter writer(file, ps, makeMetadata());
        Series& temperature = writer.observable("temperature_kinetic", {}, "J", "granular T");
        for (Index step : {50, 150, 250}) {
            const double t = 1e-12 * static_cast<double>(step);
            temperature.append(step, static_cast<double>(step) * kTimeStep, &t);
        }
        file.commit();
    }
    H5File file = H5File::openForAppend(path);
    ParticleSystem ps = makeParticles();
    H5mdWriter writer(file, ps, makeMetadata());
    EXPECT_EQ(writer.snapshots(), 3);
    writer.discardFramesAfter(100); // checkpoint at step 100
    EXPECT_EQ(writer.snapshots(), 2);
    Series& temperature = writer.observable("temperature_kinetic", {}, "J", "granular T");
    EXPECT_EQ(temperature.frames(), 1) << "only the step-50 sample precedes the checkpoint";
    Box box(kLength);
    box.setStrain(2.0);
    writer.writeSnapshot(150, 150 * kTimeStep, ps, box, kShearRate);
    file.commit();

    const H5File reread = H5File::openReadOnly(path);
    EXPECT_EQ(reread.stringAttribute("/", "created_utc"), created);
    EXPECT_TRUE(reread.hasAttribute("/", "resumed_utc"));
    EXPECT_EQ(reread.readInts("/particles/all/position/step").values,
              (std::vector<std::int64_t>{0, 100, 150}));
    EXPECT_EQ(reread.readDoubles("/observables/strain/value").values,
              (std::vector<double>{kStrains[0], kStrains[1], 2.0}));
    EXPECT_EQ(reread.datasetShape("/particles/all/angular_velocity/value"),
              (Shape{3, kParticles, 3}));
    EXPECT_EQ(reread.readInts("/observables/temperature_kinetic/step").values,
              (std::vector<std::int64_t>{50}));
}

TEST(H5mdWriter, ResumingDropsASnapshotLeftIncomplete)
{
    // A run killed after position but before the other elements of its last snapshot.
    const std::string path = tempPath("incomplete.h5");
    writeThreeSnapshots(path);
    {
        H5File file = H5File::openForAppend(path);
        Series& position = file.series("/particles/all/position", {kParticles, 3}, "m", "position");
        const ParticleSystem ps = makeParticles();
        position.append(300, 300 * kTimeStep, ps.position.data());
        file.commit();
    }
    H5File file = H5File::openForAppend(path);
    const ParticleSystem ps = makeParticles();
    H5mdWriter writer(file, ps, makeMetadata());
    EXPECT_EQ(writer.snapshots(), 3);
    EXPECT_EQ(file.datasetShape("/particles/all/position/value"), (Shape{3, kParticles, 3}));
    EXPECT_EQ(file.datasetShape("/particles/all/image/step"), (Shape{3}));
}

TEST(H5mdWriter, ResumingWithAnotherParticleCountThrows)
{
    const std::string path = tempPath("wrong_n.h5");
    writeThreeSnapshots(path);
    H5File file = H5File::openForAppend(path);
    ParticleSystem fewer(kParticles - 1);
    try {
        H5mdWriter writer(file, fewer, makeMetadata());
        FAIL() << "a resumed file of 10 particles must reject 9";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(path));
        EXPECT_THAT(e.what(), HasSubstr("10 particles"));
    }
}

namespace {

/// key=value pairs of an extended-XYZ comment line; values may be double-quoted.
std::map<std::string, std::string> parseComment(const std::string& line)
{
    std::map<std::string, std::string> pairs;
    std::size_t pos = 0;
    while (pos < line.size()) {
        while (pos < line.size() && line[pos] == ' ') ++pos;
        const std::size_t equals = line.find('=', pos);
        if (equals == std::string::npos) break;
        const std::string key = line.substr(pos, equals - pos);
        std::size_t end = 0;
        std::string value;
        if (line[equals + 1] == '"') {
            end = line.find('"', equals + 2);
            value = line.substr(equals + 2, end - equals - 2);
            ++end;
        } else {
            end = std::min(line.find(' ', equals + 1), line.size());
            value = line.substr(equals + 1, end - equals - 1);
        }
        pairs[key] = value;
        pos = end;
    }
    return pairs;
}

std::vector<double> numbers(const std::string& text)
{
    std::istringstream in(text);
    std::vector<double> out;
    for (double x; in >> x;) out.push_back(x);
    return out;
}

std::vector<std::string> readLines(const std::string& path)
{
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

} // namespace

TEST(Extxyz, FrameParsesBackWithLatticeAndLabVelocities)
{
    const std::string path = tempPath("frame.xyz");
    const ParticleSystem ps = makeParticles();
    Box box(kLength);
    box.setStrain(kStrains[1]);
    core::io::writeExtendedXyz(path, ps, box, kShearRate, 100, 100 * kTimeStep, false);
    EXPECT_FALSE(fs::exists(path + ".tmp"));

    const std::vector<std::string> lines = readLines(path);
    ASSERT_EQ(lines.size(), static_cast<std::size_t>(kParticles + 2));
    EXPECT_EQ(lines[0], "10");
    const auto comment = parseComment(lines[1]);
    const std::vector<double> lattice = numbers(comment.at("Lattice"));
    const double xy = foldedOffset(kStrains[1]);
    ASSERT_EQ(lattice.size(), 9U);
    EXPECT_EQ(lattice[0], kLength.x());
    EXPECT_EQ(lattice[1], 0.0);
    EXPECT_EQ(lattice[2], 0.0);
    EXPECT_TRUE(test::approxRelative(lattice[3], xy, kRoundoff, kLength.x())) << lattice[3];
    EXPECT_EQ(lattice[4], kLength.y());
    EXPECT_EQ(lattice[8], kLength.z());
    EXPECT_EQ(comment.at("Properties"), "species:S:1:pos:R:3:radius:R:1:velo:R:3:omega:R:3:size_class:S:1");
    EXPECT_EQ(comment.at("pbc"), "T T T");
    EXPECT_EQ(comment.at("step"), "100");
    EXPECT_EQ(std::stod(comment.at("time")), 100 * kTimeStep);
    EXPECT_EQ(std::stod(comment.at("strain")), kStrains[1]);
    EXPECT_EQ(std::stod(comment.at("shear_rate")), kShearRate);

    for (Index i = 0; i < kParticles; ++i) {
        std::istringstream row(lines[static_cast<std::size_t>(i) + 2]);
        std::string species;
        row >> species;
        EXPECT_EQ(species, "X") << "a chemical symbol (the dummy element), which ASE accepts";
        const std::string rest = row.str().substr(species.size());
        const std::size_t last = rest.find_last_of(' ');
        EXPECT_EQ(rest.substr(last + 1), ps.species[i] == core::kLarge ? "large" : "small");
        const std::vector<double> fields = numbers(rest.substr(0, last));
        ASSERT_EQ(fields.size(), 10U);
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(fields[static_cast<std::size_t>(a)], ps.position(a, i)) << "%.17g round trip";
        }
        EXPECT_EQ(fields[3], ps.radius[i]);
        const double labX = ps.velocity(0, i) + kShearRate * ps.position(1, i);
        EXPECT_TRUE(test::approxRelative(fields[4], labX, kRoundoff));
        EXPECT_EQ(fields[5], ps.velocity(1, i));
        EXPECT_EQ(fields[6], ps.velocity(2, i));
        EXPECT_EQ(fields[9], ps.angularVelocity(2, i));
    }
}

TEST(Extxyz, AppendAddsFramesAndNoRotationDropsOmega)
{
    const std::string path = tempPath("trajectory.xyz");
    ParticleSystem ps(3);
    ps.setSpheres(Eigen::VectorXd::Constant(3, 1e-4), Eigen::VectorXi::Zero(3), 2500.0);
    const Box box(kLength);
    core::io::writeExtendedXyz(path, ps, box, 0.0, 0, 0.0, false);
    core::io::writeExtendedXyz(path, ps, box, 0.0, 1, 1e-7, true);
    const std::vector<std::string> lines = readLines(path);
    ASSERT_EQ(lines.size(), 10U);
    EXPECT_EQ(lines[5], "3");
    EXPECT_EQ(parseComment(lines[6]).at("step"), "1");
    EXPECT_EQ(parseComment(lines[1]).at("Properties"), "species:S:1:pos:R:3:radius:R:1:velo:R:3:size_class:S:1");
    core::io::writeExtendedXyz(path, ps, box, 0.0, 2, 2e-7, false);
    EXPECT_EQ(readLines(path).size(), 5U) << "append = false replaces the file";
}

TEST(Extxyz, UnwritablePathThrowsNamingIt)
{
    const std::string path = tempPath("no_such_dir") + "/frame.xyz";
    const ParticleSystem ps = makeParticles();
    try {
        core::io::writeExtendedXyz(path, ps, Box(kLength), 0.0, 0, 0.0, false);
        FAIL() << "writing into a missing directory must throw";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(path));
    }
}
