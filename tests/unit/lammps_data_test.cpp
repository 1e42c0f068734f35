// SPDX-License-Identifier: MIT
/// Unit tests of core::io LAMMPS data files against the LAMMPS anchor packings in data/packings.
#include "core/io/lammps_data.hpp"

#include "approx.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

namespace {

using core::InputError;
using core::Vec3;
using core::io::LammpsData;
using core::io::readLammpsData;
using core::io::UnitScale;
using core::io::writeLammpsData;
using ::testing::HasSubstr;

/// Closed-form double arithmetic on O(1)-conditioned values: a few ulp, with room to spare.
constexpr double kRoundoff = 1e-12;
/// 17 significant digits round-trip a double exactly; each SI ↔ reduced conversion adds ≤ 1 ulp.
constexpr double kRoundTrip = 1e-15;
/// The anchor box length is printed from L = (V_spheres/φ)^{1/3} with φ = 0.6623 (4 digits).
constexpr double kVolumeFraction = 1e-4;
/// The tilt xy = γ L_y accumulated over 50000 steps of erate·dt = 1e-6 in floating point.
constexpr double kAccumulatedStrain = 1e-9;

/// 100 µm glass beads: d_L = 1e-4 m, ρ = 2500 kg/m³, E = 63 GPa, ν = 0.23 (E* = E / (2(1 − ν²))).
constexpr double kGlassDiameter = 1e-4;
constexpr double kGlassDensity = 2500.0;
constexpr double kGlassEffectiveModulus = 63e9 / (2.0 * (1.0 - 0.23 * 0.23));
/// The anchor's shear rate, 1e-3 per reduced time unit.
constexpr double kReducedShearRate = 1e-3;

UnitScale glassUnits()
{
    return core::io::hertzReducedUnits(kGlassDiameter, kGlassDensity, kGlassEffectiveModulus);
}

double glassShearRate() { return kReducedShearRate / glassUnits().time; }

std::string packingPath(const std::string& name)
{
    return std::string(GRANTHERM_DATA_DIR) + "/packings/" + name;
}

std::string tempPath(const std::string& name)
{
    return (std::filesystem::path(::testing::TempDir()) / ("grantherm_lammps_" + name)).string();
}

/// The raw numbers of a data file, parsed independently of the library (reduced units).
struct RawFile {
    std::array<double, 3> length{};
    double tiltXy = 0.0;
    struct Atom {
        double diameter, x, y, z;
        std::array<int, 3> image;
    };
    struct Velocity {
        double vx, vy, vz, wx, wy, wz;
    };
    std::map<int, Atom> atoms;
    std::map<int, Velocity> velocities;
};

RawFile readRaw(const std::string& path)
{
    RawFile raw;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    int atomCount = 0;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        if (line.find("atoms") != std::string::npos) fields >> atomCount;
        for (int a = 0; a < 3; ++a) {
            const std::string key = std::string(1, "xyz"[a]) + "lo";
            if (line.find(key) != std::string::npos) {
                double lo = 0.0;
                double hi = 0.0;
                fields >> lo >> hi;
                raw.length[static_cast<std::size_t>(a)] = hi - lo;
            }
        }
        if (line.find("xy xz yz") != std::string::npos) fields >> raw.tiltXy;
        const bool atomsSection = line.rfind("Atoms", 0) == 0;
        const bool velocitiesSection = line.rfind("Velocities", 0) == 0;
        if (!atomsSection && !velocitiesSection) continue;
        std::getline(in, line); // blank line after the keyword
        for (int i = 0; i < atomCount; ++i) {
            std::getline(in, line);
            std::istringstream row(line);
            int id = 0;
            if (atomsSection) {
                int type = 0;
                double density = 0.0;
                RawFile::Atom atom{};
                row >> id >> type >> atom.diameter >> density >> atom.x >> atom.y >> atom.z >>
                    atom.image[0] >> atom.image[1] >> atom.image[2];
                raw.atoms[id] = atom;
            } else {
                RawFile::Velocity v{};
                row >> id >> v.vx >> v.vy >> v.vz >> v.wx >> v.wy >> v.wz;
                raw.velocities[id] = v;
            }
        }
    }
    return raw;
}

/// Column of the particle with LAMMPS id `id` (the reader sorts by id).
core::Index columnOf(const LammpsData& data, int id)
{
    for (core::Index i = 0; i < data.ids.size(); ++i) {
        if (data.ids[i] == id) return i;
    }
    ADD_FAILURE() << "atom id " << id << " not found";
    return 0;
}

/// The InputError message `action` throws; a test failure if it throws nothing or another type.
std::string inputErrorMessage(const std::function<void()>& action)
{
    try {
        action();
    } catch (const InputError& error) {
        return error.what();
    } catch (const std::exception& error) {
        ADD_FAILURE() << "expected core::InputError, got: " << error.what();
        return {};
    }
    ADD_FAILURE() << "expected core::InputError, nothing was thrown";
    return {};
}

double volumeFraction(const LammpsData& data)
{
    return data.particles.solidVolume() / data.box.volume();
}

TEST(LammpsDataUnits, HertzReducedUnitsMakeKnEqualTheReducedValue)
{
    const UnitScale units = glassUnits();
    EXPECT_EQ(units.length, kGlassDiameter);
    EXPECT_TRUE(test::approxRelative(units.mass, kGlassDensity * std::pow(kGlassDiameter, 3),
                                     kRoundoff, 0.0));
    // k_n* = (4/3)E* τ² d / m_unit, the Hertz prefactor expressed in the reduced units.
    const double reducedKn =
        4.0 / 3.0 * kGlassEffectiveModulus * units.time * units.time * units.length / units.mass;
    EXPECT_TRUE(test::approxRelative(reducedKn, 1e4, kRoundoff));
}

TEST(LammpsDataUnits, HertzReducedUnitsRejectNonPositiveArguments)
{
    const std::string message = inputErrorMessage(
        [] { core::io::hertzReducedUnits(kGlassDiameter, -1.0, kGlassEffectiveModulus); });
    EXPECT_THAT(message, HasSubstr("density"));
}

TEST(LammpsDataRead, ShearedPackingHasTheAnchorComposition)
{
    const UnitScale units = glassUnits();
    const LammpsData data =
        readLammpsData(packingPath("sheared_f0_phi0.6623.data"), units, glassShearRate());
    const core::ParticleSystem& ps = data.particles;
    ASSERT_EQ(ps.size(), 1000);
    EXPECT_EQ((ps.species.array() == core::kLarge).count(), 500);
    EXPECT_EQ((ps.species.array() == core::kSmall).count(), 500);
    for (core::Index i = 0; i < ps.size(); ++i) {
        EXPECT_EQ(data.ids[i], i + 1) << "ids are sorted and contiguous in the anchor files";
        const double diameter = ps.species[i] == core::kLarge ? 1.0 : 0.818;
        EXPECT_TRUE(
            test::approxRelative(2.0 * ps.radius[i], diameter * units.length, kRoundoff, 0.0));
        const double mass = std::numbers::pi / 6.0 * std::pow(diameter, 3) * units.mass;
        EXPECT_TRUE(test::approxRelative(ps.mass[i], mass, kRoundoff, 0.0));
        EXPECT_EQ(ps.inverseMass[i], 1.0 / ps.mass[i]);
    }

    constexpr double kLength = 8.48855035220287;
    constexpr double kTilt = 0.42442751761014286;
    for (int a = 0; a < 3; ++a) {
        EXPECT_TRUE(
            test::approxRelative(data.box.length()[a], kLength * units.length, kRoundoff, 0.0));
    }
    EXPECT_TRUE(test::approxRelative(data.box.strain(), kTilt / kLength, kRoundoff, 0.0));
    EXPECT_TRUE(test::approxRelative(data.box.strain(), 0.05, kAccumulatedStrain, 0.0));
    EXPECT_TRUE(test::approxRelative(data.box.offset(), kTilt * units.length, kRoundoff, 0.0));
    EXPECT_TRUE(test::approxRelative(volumeFraction(data), 0.6623, kVolumeFraction));

    for (core::Index i = 0; i < ps.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(ps.position(a, i), 0.0);
            EXPECT_LT(ps.position(a, i), data.box.length()[a]);
        }
    }
}

TEST(LammpsDataRead, EveryCopiedPackingLoadsWithItsNamedVolumeFraction)
{
    struct Case {
        const char* file;
        core::Index atoms;
        double volumeFraction;
        double strain;
    };
    const std::array<Case, 5> cases{{{"jammed_f0_phi0.6623.data", 1000, 0.6623, 0.0},
                                     {"jammed_f1_phi0.7251.data", 1000, 0.7251, 0.0},
                                     {"sheared_f0_phi0.6623.data", 1000, 0.6623, 0.05},
                                     {"sheared_f1_phi0.6623.data", 1000, 0.6623, 0.05},
                                     {"sheared_drag_N200_phi0.66.data", 200, 0.66, 0.05}}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        const LammpsData data = readLammpsData(packingPath(c.file), glassUnits(), 0.0);
        EXPECT_EQ(data.particles.size(), c.atoms);
        EXPECT_EQ((data.particles.species.array() == core::kLarge).count(), c.atoms / 2);
        EXPECT_TRUE(test::approxRelative(volumeFraction(data), c.volumeFraction, kVolumeFraction));
        EXPECT_TRUE(test::approxRelative(data.box.strain(), c.strain, kAccumulatedStrain, 0.0));
    }
}

/// Positions wrapped in the triclinic cell map into the brick with the same unwrapped point.
TEST(LammpsDataRead, TriclinicPositionOutsideTheBrickWrapsWithImageFlag)
{
    const std::string path = tempPath("triclinic.data");
    {
        std::ofstream out(path);
        out << "tilted cell\n\n2 atoms\n2 atom types\n\n0 4 xlo xhi\n0 4 ylo yhi\n0 4 zlo zhi\n"
               "1 0 0 xy xz yz\n\nAtoms # sphere\n\n"
               "2 2 0.818 1 4.5 3.5 1 0 0 0\n"
               "1 1 1 1 1 1 1 0 0 0\n";
    }
    const LammpsData data = readLammpsData(path, {1.0, 1.0, 1.0}, 0.0);
    ASSERT_EQ(data.particles.size(), 2);
    EXPECT_EQ(data.ids[0], 1);
    EXPECT_EQ(data.ids[1], 2);
    EXPECT_EQ(data.particles.species[0], core::kLarge);
    EXPECT_EQ(data.particles.species[1], core::kSmall);
    // x = 4.5 lies in the triclinic row [xy·y/L_y, L_x + xy·y/L_y) = [0.875, 4.875) at y = 3.5.
    EXPECT_DOUBLE_EQ(data.particles.position(0, 1), 0.5);
    EXPECT_EQ(data.particles.image(0, 1), 1);
    EXPECT_EQ(data.box.offset(), 1.0);
}

/// A file position above y = yhi is wrapped with the Lees–Edwards x shift, and its peculiar
/// velocity uses the file's own height above ylo, so no velocity jump is needed.
TEST(LammpsDataRead, PositionAboveTheTopFaceWrapsWithOffsetAndKeepsPeculiarVelocity)
{
    const std::string path = tempPath("above_top.data");
    {
        std::ofstream out(path);
        out << "shifted origin\n\n1 atoms\n1 atom types\n\n-1 3 xlo xhi\n-2 2 ylo yhi\n"
               "0 4 zlo zhi\n1 0 0 xy xz yz\n\nAtoms # sphere\n\n1 1 1 1 1 2.5 1 0 0 0\n\n"
               "Velocities\n\n1 0.5 0 0 0 0 0\n";
    }
    constexpr double kShearRate = 0.1;
    const LammpsData data = readLammpsData(path, {1.0, 1.0, 1.0}, kShearRate);
    // Shifted to the origin: (2, 4.5, 1); one L_y down moves x by −offset = −1.
    EXPECT_DOUBLE_EQ(data.particles.position(0, 0), 1.0);
    EXPECT_DOUBLE_EQ(data.particles.position(1, 0), 0.5);
    EXPECT_EQ(Eigen::Vector3i(data.particles.image.col(0)), Eigen::Vector3i(0, 1, 0));
    // c_x = v_x − γ̇ (y − ylo) = 0.5 − 0.1 · 4.5.
    EXPECT_TRUE(test::approxRelative(data.particles.velocity(0, 0), 0.05, kRoundoff));
}

/// Minimum images from Box equal a brute-force search over the triclinic lattice of LAMMPS,
/// (x + n·lx + m·xy, y + m·ly, z + l·lz), done here directly on the file's numbers.
TEST(LammpsDataGeometry, ContactSeparationsMatchTriclinicImagesOfTheRawFile)
{
    const UnitScale units = glassUnits();
    const std::string path = packingPath("sheared_f0_phi0.6623.data");
    const LammpsData data = readLammpsData(path, units, glassShearRate());
    const RawFile raw = readRaw(path);
    ASSERT_EQ(raw.atoms.size(), 1000u);
    const auto [lx, ly, lz] = raw.length;

    int contacts = 0;
    int contactsAcrossY = 0;
    for (auto i = raw.atoms.begin(); i != raw.atoms.end(); ++i) {
        for (auto j = std::next(i); j != raw.atoms.end(); ++j) {
            const RawFile::Atom& a = i->second;
            const RawFile::Atom& b = j->second;
            const double contactDistance = 0.5 * (a.diameter + b.diameter);
            double dz = a.z - b.z;
            dz -= lz * std::round(dz / lz); // z is untilted: its image is independent
            double best = std::numeric_limits<double>::infinity();
            Vec3 bestSeparation;
            int bestM = 0;
            for (int m = -1; m <= 1; ++m) {
                for (int n = -2; n <= 2; ++n) {
                    const double dx = a.x - (b.x + n * lx + m * raw.tiltXy);
                    const double dy = a.y - (b.y + m * ly);
                    const double d2 = dx * dx + dy * dy + dz * dz;
                    if (d2 < best) {
                        best = d2;
                        bestSeparation = {dx, dy, dz};
                        bestM = m;
                    }
                }
            }
            const double distance = std::sqrt(best);
            if (distance >= contactDistance) continue;
            ++contacts;
            if (bestM != 0) ++contactsAcrossY;

            const core::Index ci = columnOf(data, i->first);
            const core::Index cj = columnOf(data, j->first);
            const core::PairImage image = data.box.separation(data.particles.position.col(ci),
                                                              data.particles.position.col(cj));
            EXPECT_TRUE(
                test::approxRelative(image.dr.norm(), distance * units.length, kRoundoff, 0.0))
                << "ids " << i->first << ", " << j->first;
            for (int c = 0; c < 3; ++c) {
                EXPECT_TRUE(test::approxRelative(image.dr[c], bestSeparation[c] * units.length,
                                                 kRoundoff, distance * units.length))
                    << "ids " << i->first << ", " << j->first << ", axis " << c;
            }
        }
    }
    // Z ≈ 7 contacts per particle in this state, and some of them cross the sheared y face.
    EXPECT_GT(contacts, 3000);
    EXPECT_GT(contactsAcrossY, 10);
}

TEST(LammpsDataVelocity, PeculiarVelocityIsLabMinusStreamingProfile)
{
    const UnitScale units = glassUnits();
    const double shearRate = glassShearRate();
    const std::string path = packingPath("sheared_f0_phi0.6623.data");
    const LammpsData data = readLammpsData(path, units, shearRate);
    const RawFile raw = readRaw(path);
    EXPECT_EQ(data.shearRate, shearRate);
    const double velocityUnit = units.length / units.time;
    // c = v − u is the difference of two numbers of size γ̇ L_y: round-off is relative to that.
    const double streamingScale = shearRate * data.box.length().y();
    for (int id : {1, 184, 390, 500, 619, 1000}) {
        const RawFile::Atom& atom = raw.atoms.at(id);
        const RawFile::Velocity& v = raw.velocities.at(id);
        const core::Index i = columnOf(data, id);
        const Vec3 c = data.particles.velocity.col(i);
        EXPECT_TRUE(test::approxRelative(c.x(),
                                         v.vx * velocityUnit - shearRate * atom.y * units.length,
                                         kRoundoff, streamingScale))
            << "id " << id;
        EXPECT_TRUE(test::approxRelative(c.y(), v.vy * velocityUnit, kRoundoff, streamingScale));
        EXPECT_TRUE(test::approxRelative(c.z(), v.vz * velocityUnit, kRoundoff, streamingScale));
    }
}

TEST(LammpsDataVelocity, ZeroShearRateKeepsLabFrameVelocities)
{
    const UnitScale units = glassUnits();
    const std::string path = packingPath("sheared_f0_phi0.6623.data");
    const LammpsData data = readLammpsData(path, units, 0.0);
    const RawFile raw = readRaw(path);
    const double velocityUnit = units.length / units.time;
    for (int id : {1, 184, 390, 619, 1000}) {
        const RawFile::Velocity& v = raw.velocities.at(id);
        const Vec3 c = data.particles.velocity.col(columnOf(data, id));
        const Vec3 expected{v.vx * velocityUnit, v.vy * velocityUnit, v.vz * velocityUnit};
        for (int a = 0; a < 3; ++a) {
            EXPECT_TRUE(test::approxRelative(c[a], expected[a], kRoundoff, 0.0)) << "id " << id;
        }
    }
}

TEST(LammpsDataVelocity, AngularVelocityIsConvertedToRadiansPerSecond)
{
    const UnitScale units = glassUnits();
    const std::string path = packingPath("sheared_f1_phi0.6623.data");
    const LammpsData data = readLammpsData(path, units, glassShearRate());
    const RawFile raw = readRaw(path);
    ASSERT_EQ(data.angularVelocity.cols(), 1000);
    for (int id : {2, 77, 640}) {
        const RawFile::Velocity& v = raw.velocities.at(id);
        const Vec3 w = data.angularVelocity.col(columnOf(data, id));
        const Vec3 expected = Vec3{v.wx, v.wy, v.wz} / units.time;
        EXPECT_GT(expected.norm(), 0.0) << "the frictional state rotates";
        for (int a = 0; a < 3; ++a) {
            EXPECT_TRUE(test::approxRelative(w[a], expected[a], kRoundoff, 0.0)) << "id " << id;
        }
    }
}

void expectSameState(const LammpsData& before, const LammpsData& after, double tolerance)
{
    const core::ParticleSystem& a = before.particles;
    const core::ParticleSystem& b = after.particles;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_TRUE(test::approxRelative(after.box.strain(), before.box.strain(), tolerance, 0.0));
    EXPECT_TRUE(test::approxRelative(after.box.offset(), before.box.offset(), tolerance,
                                     before.box.length().x()));
    const double streamingScale = before.shearRate * before.box.length().y();
    for (core::Index i = 0; i < a.size(); ++i) {
        const double velocityScale = std::max(streamingScale, a.velocity.col(i).norm());
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(test::approxRelative(b.position(c, i), a.position(c, i), tolerance, 0.0))
                << "particle " << i << ", axis " << c;
            EXPECT_TRUE(
                test::approxRelative(b.velocity(c, i), a.velocity(c, i), tolerance, velocityScale))
                << "particle " << i << ", axis " << c;
            EXPECT_TRUE(test::approxRelative(after.angularVelocity(c, i),
                                             before.angularVelocity(c, i), tolerance, 0.0));
        }
        EXPECT_TRUE(test::approxRelative(b.radius[i], a.radius[i], tolerance, 0.0));
        EXPECT_TRUE(test::approxRelative(b.mass[i], a.mass[i], tolerance, 0.0));
        EXPECT_EQ(b.species[i], a.species[i]);
        EXPECT_EQ(Eigen::Vector3i(b.image.col(i)), Eigen::Vector3i(a.image.col(i)));
    }
}

TEST(LammpsDataRoundTrip, WriteThenReadReproducesTheStateInSi)
{
    const UnitScale units = glassUnits();
    const double shearRate = glassShearRate();
    const LammpsData original =
        readLammpsData(packingPath("sheared_f1_phi0.6623.data"), units, shearRate);
    const std::string path = tempPath("round_trip_si.data");
    writeLammpsData(path, original.box, original.particles, units, shearRate,
                    &original.angularVelocity);
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    const LammpsData reread = readLammpsData(path, units, shearRate);
    expectSameState(original, reread, kRoundTrip);
}

TEST(LammpsDataRoundTrip, ReducedUnitsRoundTripPositionsBitForBit)
{
    const UnitScale reduced{1.0, 1.0, 1.0};
    const LammpsData original =
        readLammpsData(packingPath("sheared_f0_phi0.6623.data"), reduced, kReducedShearRate);
    const std::string path = tempPath("round_trip_reduced.data");
    writeLammpsData(path, original.box, original.particles, reduced, kReducedShearRate);
    const LammpsData reread = readLammpsData(path, reduced, kReducedShearRate);
    EXPECT_EQ(reread.box.offset(), original.box.offset());
    EXPECT_EQ(reread.box.length(), original.box.length());
    EXPECT_EQ(reread.particles.position, original.particles.position);
    EXPECT_EQ(reread.particles.radius, original.particles.radius);
    EXPECT_EQ(reread.particles.species, original.particles.species);
    EXPECT_EQ(reread.particles.image, original.particles.image);
    // Velocities pass through v = c + u and c = v − u, which is not exact in floating point.
    expectSameState(original, reread, kRoundTrip);
}

/// An offset beyond L_x/2 is written as a negative tilt; the image flags keep the same point.
TEST(LammpsDataRoundTrip, LargeOffsetIsFoldedIntoLammpsTiltRange)
{
    const UnitScale reduced{1.0, 1.0, 1.0};
    LammpsData original =
        readLammpsData(packingPath("sheared_f0_phi0.6623.data"), reduced, kReducedShearRate);
    original.box.setStrain(0.8);
    const double lx = original.box.length().x();
    ASSERT_GT(original.box.offset(), 0.5 * lx);
    const std::string path = tempPath("folded_tilt.data");
    writeLammpsData(path, original.box, original.particles, reduced, kReducedShearRate);

    const RawFile raw = readRaw(path);
    EXPECT_GE(raw.tiltXy, -0.5 * lx);
    EXPECT_LT(raw.tiltXy, 0.5 * lx);
    EXPECT_TRUE(test::approxRelative(raw.tiltXy, original.box.offset() - lx, kRoundoff, lx));
    // Unwrapped x: LAMMPS x + ix·lx + iy·xy equals ours x + ix·L_x + iy·offset.
    for (core::Index i = 0; i < original.particles.size(); ++i) {
        const RawFile::Atom& atom = raw.atoms.at(static_cast<int>(i) + 1);
        const double lammpsX = atom.x + atom.image[0] * lx + atom.image[1] * raw.tiltXy;
        const double ourX = original.particles.position(0, i) +
                            original.particles.image(0, i) * lx +
                            original.particles.image(1, i) * original.box.offset();
        EXPECT_TRUE(test::approxRelative(lammpsX, ourX, kRoundoff, lx));
    }

    const LammpsData reread = readLammpsData(path, reduced, kReducedShearRate);
    EXPECT_TRUE(test::approxRelative(reread.box.offset(), original.box.offset(), kRoundTrip, lx));
    EXPECT_EQ(reread.particles.position, original.particles.position);
    EXPECT_EQ(reread.particles.image, original.particles.image);
}

TEST(LammpsDataWrite, UnwritablePathThrowsAndLeavesNoFile)
{
    const LammpsData data =
        readLammpsData(packingPath("sheared_drag_N200_phi0.66.data"), glassUnits(), 0.0);
    const std::string path = "/nonexistent-dir/x.data";
    const std::string message = inputErrorMessage(
        [&] { writeLammpsData(path, data.box, data.particles, glassUnits(), 0.0); });
    EXPECT_THAT(message, HasSubstr(path));
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

/// A valid four-atom file; the error tests each break one thing in it. Atoms rows are lines
/// 13–16, Velocities rows 20–23.
std::string smallFile()
{
    return "small test file\n"
           "\n"
           "4 atoms\n"
           "2 atom types\n"
           "\n"
           "0 4 xlo xhi\n"
           "0 4 ylo yhi\n"
           "0 4 zlo zhi\n"
           "0.2 0 0 xy xz yz\n"
           "\n"
           "Atoms # sphere\n"
           "\n"
           "3 1 1 1 0.5 0.5 0.5 0 0 0\n"
           "1 2 0.818 1 1.5 0.5 0.5 0 0 0\n"
           "4 1 1 1 2.5 2.5 2.5 0 0 0\n"
           "2 2 0.818 1 3.5 3.5 3.5 0 0 0\n"
           "\n"
           "Velocities\n"
           "\n"
           "1 0.1 0 0 0 0 0\n"
           "2 0.2 0 0 0 0 0\n"
           "3 0.3 0 0 0 0 0\n"
           "4 0.4 0 0 0 0 0\n";
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "fixture has no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

/// Writes `contents` to a temporary file and returns the InputError message of reading it.
std::string readErrorFor(const std::string& name, const std::string& contents)
{
    const std::string path = tempPath(name);
    {
        std::ofstream out(path);
        out << contents;
    }
    return inputErrorMessage([&] { readLammpsData(path, {1.0, 1.0, 1.0}, 0.0); });
}

TEST(LammpsDataErrors, SmallFixtureIsValid)
{
    const std::string path = tempPath("small.data");
    {
        std::ofstream out(path);
        out << smallFile();
    }
    const LammpsData data = readLammpsData(path, {1.0, 1.0, 1.0}, 0.0);
    ASSERT_EQ(data.particles.size(), 4);
    EXPECT_EQ(data.ids, Eigen::Vector4i(1, 2, 3, 4));
    EXPECT_EQ(data.particles.velocity(0, 2), 0.3);
}

TEST(LammpsDataErrors, MissingFile)
{
    const std::string path = tempPath("does_not_exist.data");
    const std::string message = inputErrorMessage([&] {
        readLammpsData(path, {1.0, 1.0, 1.0}, 0.0);
    });
    EXPECT_THAT(message, HasSubstr("cannot open"));
    EXPECT_THAT(message, HasSubstr(path));
}

TEST(LammpsDataErrors, MissingAtomsSection)
{
    const std::string text = smallFile();
    const std::string withoutAtoms =
        text.substr(0, text.find("Atoms")) + text.substr(text.find("Velocities"));
    EXPECT_THAT(readErrorFor("no_atoms.data", withoutAtoms), HasSubstr("no Atoms section"));
}

TEST(LammpsDataErrors, FewerAtomsLinesThanTheHeaderDeclares)
{
    const std::string message =
        readErrorFor("few_atoms.data", replaced(smallFile(), "4 atoms", "5 atoms"));
    EXPECT_THAT(message, HasSubstr("Atoms section ends after 4 lines"));
    EXPECT_THAT(message, HasSubstr("declares 5 atoms"));
    EXPECT_THAT(message, HasSubstr("line 18"));
}

TEST(LammpsDataErrors, XzTiltIsRejected)
{
    const std::string message = readErrorFor(
        "xz_tilt.data", replaced(smallFile(), "0.2 0 0 xy xz yz", "0.2 0.1 0 xy xz yz"));
    EXPECT_THAT(message, HasSubstr("xz = 0.1"));
    EXPECT_THAT(message, HasSubstr("only an xy tilt"));
}

TEST(LammpsDataErrors, NonNumericField)
{
    const std::string message = readErrorFor(
        "non_numeric.data", replaced(smallFile(), "4 1 1 1 2.5 2.5 2.5", "4 1 1 1 2.5 abc 2.5"));
    EXPECT_THAT(message, HasSubstr("'abc') is not a number"));
    EXPECT_THAT(message, HasSubstr("line 15"));
}

TEST(LammpsDataErrors, NonFiniteNumber)
{
    const std::string message =
        readErrorFor("non_finite.data", replaced(smallFile(), "3 0.3 0 0", "3 nan 0 0"));
    EXPECT_THAT(message, HasSubstr("not finite"));
}

TEST(LammpsDataErrors, ThreeDistinctDiameters)
{
    const std::string message = readErrorFor(
        "three_diameters.data", replaced(smallFile(), "2 2 0.818 1 3.5", "2 2 0.7 1 3.5"));
    EXPECT_THAT(message, HasSubstr("3 distinct diameters (0.7, 0.818, 1)"));
}

TEST(LammpsDataErrors, DuplicatedId)
{
    const std::string message =
        readErrorFor("duplicate_id.data", replaced(smallFile(), "4 1 1 1 2.5", "3 1 1 1 2.5"));
    EXPECT_THAT(message, HasSubstr("duplicated atom id 3"));
    EXPECT_THAT(message, HasSubstr("line 15"));
}

TEST(LammpsDataErrors, NegativeDiameter)
{
    const std::string message =
        readErrorFor("negative_diameter.data", replaced(smallFile(), "4 1 1 1", "4 1 -1 1"));
    EXPECT_THAT(message, HasSubstr("negative diameter"));
}

TEST(LammpsDataErrors, ZeroSizedBox)
{
    const std::string message =
        readErrorFor("zero_box.data", replaced(smallFile(), "0 4 zlo zhi", "0 0 zlo zhi"));
    EXPECT_THAT(message, HasSubstr("zero-sized box"));
}

TEST(LammpsDataErrors, UnknownSection)
{
    const std::string message =
        readErrorFor("unknown_section.data", smallFile() + "\nBonds\n\n1 1 1 2\n");
    EXPECT_THAT(message, HasSubstr("unknown section 'Bonds'"));
}

TEST(LammpsDataErrors, MessageNamesTheFile)
{
    const std::string message =
        readErrorFor("named.data", replaced(smallFile(), "4 atoms", "5 atoms"));
    EXPECT_THAT(message, HasSubstr(tempPath("named.data")));
}

// Found by fuzzing (tests/fuzz/lammps_data_fuzz.cpp): y = 0.51e300 reached Box::wrap, whose image
// count static_cast<int>(1e299) is undefined behaviour.
TEST(LammpsDataErrors, PositionFarOutsideTheBoxIsRejectedBeforeTheWrap)
{
    const std::string message = readErrorFor(
        "far_outside.data", replaced(smallFile(), "4 1 1 1 2.5 2.5 2.5", "4 1 1 1 2.5 0.51e300 2.5"));
    EXPECT_THAT(message, HasSubstr("atom 4: y = 5.1e+299 lies more than one box length outside the box"));
    EXPECT_THAT(message, HasSubstr("line 15"));
}

// The same wrap, one box length out: still accepted (read_data remaps periodic coordinates).
TEST(LammpsDataRead, PositionOneBoxLengthBelowTheBoxIsWrapped)
{
    const std::string path = tempPath("one_length_below.data");
    {
        std::ofstream out(path);
        out << replaced(smallFile(), "4 1 1 1 2.5 2.5 2.5", "4 1 1 1 2.5 2.5 -3.5");
    }
    const LammpsData data = readLammpsData(path, {1.0, 1.0, 1.0}, 0.0);
    EXPECT_EQ(data.particles.position(2, 3), 0.5);
    EXPECT_EQ(data.particles.image(2, 3), -1);
}

// Like the position: a tilt of 1e300 made the int offset shift undefined.
TEST(LammpsDataErrors, TiltBeyondTheBoxLengthIsRejected)
{
    const std::string message =
        readErrorFor("huge_tilt.data", replaced(smallFile(), "0.2 0 0 xy xz yz", "1e300 0 0 xy xz yz"));
    EXPECT_THAT(message, HasSubstr("tilt xy = 1e+300"));
    EXPECT_THAT(message, HasSubstr("allowed: |xy| <= L_x"));
}

// Finite in the file, infinite in SI units: the fuzzer's invariant (finite velocities) with a
// velocity unit of 10 m/s.
TEST(LammpsDataErrors, VelocityThatOverflowsInSiUnitsIsRejected)
{
    const std::string path = tempPath("velocity_overflow.data");
    {
        std::ofstream out(path);
        out << replaced(smallFile(), "3 0.3 0 0", "3 1e308 0 0");
    }
    const std::string message = inputErrorMessage([&] { readLammpsData(path, {1e-4, 1e-9, 1e-5}, 0.0); });
    EXPECT_THAT(message, HasSubstr("atom 3 in SI units"));
    EXPECT_THAT(message, HasSubstr("velocities not finite"));
}

TEST(LammpsDataErrors, DiameterThatUnderflowsInSiUnitsIsRejected)
{
    const std::string path = tempPath("diameter_underflow.data");
    {
        std::ofstream out(path);
        out << replaced(replaced(smallFile(), "1 2 0.818 1 1.5", "1 2 1e-320 1 1.5"), "2 2 0.818 1 3.5", "2 2 1e-320 1 3.5");
    }
    const std::string message = inputErrorMessage([&] { readLammpsData(path, {1e-4, 1e-9, 1e-5}, 0.0); });
    EXPECT_THAT(message, HasSubstr("atom 1 in SI units: radius 0 m"));
}

} // namespace
