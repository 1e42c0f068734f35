// SPDX-License-Identifier: MIT
/// Box: minimum image, Lees–Edwards images, wrapping and the precision of a huge strain.
#include "core/box.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

using core::Box;
using core::PairImage;
using core::Vec3;
using core::Vec3i;

namespace {
constexpr double kRoundoff = 1e-12; // closed-form double arithmetic on lengths of order 1
}

TEST(BoxSeparation, PlainMinimumImageWithoutShear)
{
    const Box box(Vec3(2.0, 3.0, 4.0));
    const PairImage image = box.separation(Vec3(0.1, 0.1, 0.1), Vec3(1.9, 2.9, 3.9));
    EXPECT_NEAR(image.dr.x(), 0.2, kRoundoff);
    EXPECT_NEAR(image.dr.y(), 0.2, kRoundoff);
    EXPECT_NEAR(image.dr.z(), 0.2, kRoundoff);
    EXPECT_EQ(image.yCrossings, -1);
}

TEST(BoxSeparation, PairStraddlingTheShearBoundaryIsTheSameFromBothSides)
{
    Box box(Vec3(5.0, 5.0, 5.0));
    box.setStrain(0.37); // offset 1.85
    // The image of j below the bottom face is a contact neighbour of i, which sits just above it.
    const Vec3 ri(1.0, 0.2, 2.5);
    const Vec3 rjImageBelow = ri + Vec3(0.3, -0.5, 0.1); // intended separation r_i − r_j' = (−0.3, 0.5, −0.1)
    // The primary copy of that image lies one cell up, shifted back by the offset.
    Vec3 rj = rjImageBelow + Vec3(box.offset(), 5.0, 0.0);
    Vec3i image = Vec3i::Zero();
    box.wrap(rj, image);
    const PairImage fromI = box.separation(ri, rj);
    const PairImage fromJ = box.separation(rj, ri);
    EXPECT_NEAR((fromI.dr - Vec3(-0.3, 0.5, -0.1)).norm(), 0.0, kRoundoff);
    EXPECT_NEAR((fromI.dr + fromJ.dr).norm(), 0.0, kRoundoff);
    EXPECT_EQ(fromI.yCrossings, -fromJ.yCrossings);
    EXPECT_NE(fromI.yCrossings, 0);
}

TEST(BoxRelativeVelocity, ImageAcrossTheBoundaryMovesWithTheAffineFlow)
{
    Box box(Vec3(5.0, 5.0, 5.0));
    box.setStrain(0.1);
    const double rate = 2.0;
    // Two particles at rest in the flow (zero peculiar velocity), straddling the y faces.
    const Vec3 ri(1.0, 0.1, 1.0);
    const Vec3 rj(1.0, 4.9, 1.0);
    const PairImage image = box.separation(ri, rj);
    const Vec3 dv = box.relativeVelocity(Vec3::Zero(), Vec3::Zero(), image, rate);
    // Lab velocities: v_i = γ̇ y_i, image of j at y_j − L_y moves at γ̇ (y_j − L_y).
    const double expected = rate * (0.1 - (4.9 - 5.0));
    EXPECT_NEAR(dv.x(), expected, kRoundoff);
    EXPECT_NEAR(dv.y(), 0.0, kRoundoff);
    // And the same pair seen from j gives the opposite.
    const Vec3 dvBack = box.relativeVelocity(Vec3::Zero(), Vec3::Zero(), box.separation(rj, ri), rate);
    EXPECT_NEAR(dvBack.x(), -expected, kRoundoff);
}

TEST(BoxWrap, CrossingTheTopFaceShiftsXByTheOffset)
{
    Box box(Vec3(4.0, 4.0, 4.0));
    box.setStrain(0.25); // offset 1.0
    Vec3 r(0.5, 4.1, 2.0);
    Vec3i image = Vec3i::Zero();
    box.wrap(r, image);
    EXPECT_NEAR(r.y(), 0.1, kRoundoff);
    EXPECT_NEAR(r.x(), 3.5, kRoundoff); // 0.5 − 1.0 wrapped into [0, 4)
    EXPECT_EQ(image.y(), 1);
    EXPECT_EQ(image.x(), -1);
    // The wrapped particle is the same physical point: its distance to a fixed neighbour is unchanged.
    const Vec3 neighbour(0.6, 3.9, 2.0);
    EXPECT_NEAR(box.separation(r, neighbour).dr.norm(), (Vec3(0.5, 4.1, 2.0) - neighbour).norm(), kRoundoff);
}

TEST(BoxWrap, VorticityImagesGiveTheUnwrappedZ)
{
    const Box box(Vec3(3.0, 3.0, 3.0));
    Vec3 r(1.0, 1.0, -7.25);
    Vec3i image = Vec3i::Zero();
    box.wrap(r, image);
    EXPECT_NEAR(r.z() + image.z() * 3.0, -7.25, kRoundoff);
    EXPECT_GE(r.z(), 0.0);
    EXPECT_LT(r.z(), 3.0);
}

TEST(BoxStrain, OffsetStaysExactAfterAStrainOfTenMillion)
{
    // L_x = L_y = 1 and a strain increment d = 0.7 (not a binary fraction). The exact offset after
    // n increments is frac(n·d), computed here in 128-bit integer arithmetic from d = M·2^-53.
    // An offset derived from the accumulated strain would be wrong by ~n·ulp(1e7) ≈ 1e-2; folding
    // the increment every step keeps a random-walk round-off of ~√n·1e-16 ≈ 1e-12.
    constexpr double kFoldedOffsetTol = 1e-10; // ≫ √n·ε, ≪ the error of an unfolded offset
    Box box(Vec3(1.0, 1.0, 1.0));
    const double increment = 0.7;
    const long steps = 14'285'715; // strain ≈ 1e7
    for (long s = 0; s < steps; ++s) box.addStrain(increment);
    // n·M mod 2^53 without overflow: M < 2^53 and n < 2^24, split M into 2^26-sized halves.
    const auto mantissa = static_cast<std::uint64_t>(std::ldexp(increment, 53));
    const std::uint64_t modulus = std::uint64_t{1} << 53;
    const std::uint64_t high = (mantissa >> 26) * static_cast<std::uint64_t>(steps) % (modulus >> 26);
    const std::uint64_t low = (mantissa & ((std::uint64_t{1} << 26) - 1)) * static_cast<std::uint64_t>(steps);
    const std::uint64_t residue = ((high << 26) + low) % modulus;
    const double exactOffset = std::ldexp(static_cast<double>(residue), -53);
    EXPECT_NEAR(box.offset(), exactOffset, kFoldedOffsetTol);
    // A pair touching across the sliding boundary keeps its separation to round-off of L.
    const Vec3 ri(0.5, 0.05, 0.5);
    const Vec3 rj(std::fmod(0.52 + box.offset(), 1.0), 0.95, 0.5); // its image below is at x_j − offset
    const PairImage image = box.separation(ri, rj);
    EXPECT_NEAR(image.dr.y(), 0.1, kRoundoff);
    EXPECT_NEAR(image.dr.x(), -0.02, kRoundoff);
}

TEST(BoxStrain, NegativeAndFractionalStrainFoldIntoTheBox)
{
    Box box(Vec3(2.0, 2.0, 2.0));
    box.addStrain(-0.3);
    EXPECT_NEAR(box.offset(), 2.0 - 0.6, kRoundoff);
    EXPECT_NEAR(box.strain(), -0.3, kRoundoff);
}

TEST(BoxConstruction, RejectsNonPositiveLengths)
{
    EXPECT_THROW(Box(Vec3(1.0, 0.0, 1.0)), core::InputError);
    EXPECT_THROW(Box(Vec3(1.0, 1.0, std::nan(""))), core::InputError);
}
