// SPDX-License-Identifier: MIT
/// Every overlapping image: Box::imageSeparations against a brute-force sum over cells, the
/// all-images landscape against the neighbour-list path on a box large enough for one image per
/// pair, and its force and Hessian against central differences in a box of 3.3 R_L.
#include "core/box.hpp"
#include "core/contact/material.hpp"
#include "core/edwards/jammed_energy.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/random/random_stream.hpp"
#include "edwards_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using core::Vec3;

namespace {

/// Rounding of sums of O(10) terms in double, relative to the largest term.
constexpr double kRoundoff = 1e-12;
/// Central difference with h = 1e-6 of the overlap scale on a Hertz law (δ^{5/2}, smooth away from
/// onset): truncation O(h²·V'''/V') ~ 1e-8 relative, rounding ε·E/h ~ 1e-9.
constexpr double kFiniteDifference = 1e-6;

/// 8 glass spheres, 4 of R_L = 50 µm and 4 of 0.818 R_L, at φ = 0.75 in a cube (L ≈ 3.3 R_L), at
/// random positions (seed 7): most pairs touch through two images.
struct TinyBox {
    core::ParticleSystem particles{8};
    core::Box box{Vec3::Ones()};
    core::contact::Hertz hertz{};
};

TinyBox tinyBox(std::uint64_t seed)
{
    TinyBox t;
    const double rl = 50e-6;
    Eigen::VectorXd radii(8);
    radii << rl, rl, rl, rl, 0.818 * rl, 0.818 * rl, 0.818 * rl, 0.818 * rl;
    Eigen::VectorXi species(8);
    species << 1, 1, 1, 1, 0, 0, 0, 0;
    t.particles.setSpheres(radii, species, 2500.0);
    double volume = 0.0;
    for (int p = 0; p < 8; ++p) volume += 4.0 / 3.0 * M_PI * std::pow(radii[p], 3);
    const double length = std::cbrt(volume / 0.75);
    t.box = core::Box(Vec3::Constant(length));
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    for (int p = 0; p < 8; ++p)
        for (int a = 0; a < 3; ++a) t.particles.position(a, p) = length * rng.uniform();
    core::contact::Material glass;
    t.hertz = core::contact::Hertz{{glass.effectiveModulus(), 0.0}};
    return t;
}

double energyAt(const TinyBox& t, const Eigen::Matrix3Xd& x)
{
    core::ParticleSystem p = t.particles;
    p.position = x;
    core::edwards::Landscape l;
    core::edwards::evaluateLandscapeAllImages(t.hertz, p, t.box, 1.0, l);
    return l.energy;
}

core::edwards::Landscape landscapeAt(const TinyBox& t, const Eigen::Matrix3Xd& x, double cJ = 1.0)
{
    core::ParticleSystem p = t.particles;
    p.position = x;
    core::edwards::Landscape l;
    core::edwards::evaluateLandscapeAllImages(t.hertz, p, t.box, cJ, l);
    return l;
}

} // namespace

TEST(BoxImageSeparations, MatchesBruteForceSumOverCellsWithLeesEdwardsOffset)
{
    core::Box box(Vec3(1.0, 0.8, 0.9));
    box.setStrain(0.61);
    core::random::RandomStream rng(3, core::random::StreamId::Test);
    std::vector<core::PairImage> images;
    for (int trial = 0; trial < 50; ++trial) {
        Vec3 ri, rj;
        for (int a = 0; a < 3; ++a) {
            ri[a] = 2.0 * rng.uniform() - 0.5; // not wrapped on purpose
            rj[a] = 2.0 * rng.uniform() - 0.5;
        }
        const double range = 0.3 + 1.2 * rng.uniform();
        box.imageSeparations(ri, rj, range, images);
        std::vector<double> found;
        for (const auto& im : images) found.push_back(im.dr.norm());
        std::vector<double> brute;
        for (int ny = -6; ny <= 6; ++ny)
            for (int nx = -8; nx <= 8; ++nx)
                for (int nz = -6; nz <= 6; ++nz) {
                    const Vec3 image = rj + Vec3(ny * box.offset() + nx * 1.0, ny * 0.8, nz * 0.9);
                    const double d = (ri - image).norm();
                    if (d < range) brute.push_back(d);
                }
        std::sort(found.begin(), found.end());
        std::sort(brute.begin(), brute.end());
        ASSERT_EQ(found.size(), brute.size()) << "trial " << trial;
        for (std::size_t k = 0; k < found.size(); ++k) EXPECT_NEAR(found[k], brute[k], kRoundoff);
        // separation()'s image (y first, then x: not always the shortest under a Lees–Edwards
        // offset) is one of the entries, with the same y-crossings.
        core::Vec3 wi = ri, wj = rj;
        core::Vec3i dummy = core::Vec3i::Zero();
        box.wrap(wi, dummy);
        box.wrap(wj, dummy);
        const core::PairImage minimum = box.separation(wi, wj);
        if (minimum.dr.norm() < range) {
            const bool present = std::any_of(images.begin(), images.end(), [&](const core::PairImage& im) {
                return (im.dr - minimum.dr).norm() < 1e-9;
            });
            EXPECT_TRUE(present) << "trial " << trial;
        }
    }
}

TEST(AllImagesLandscape, MatchesNeighbourListOnLargeBox)
{
    const auto c = test::edwardsCluster(); // contacts across x, y (Lees–Edwards) and z faces
    core::neighbor::NeighborList list(5e-6);
    list.build(c.particles, c.box);
    core::edwards::Landscape viaList, viaImages;
    core::edwards::evaluateLandscape(c.hertz, c.particles, c.box, list, 0.7, viaList);
    core::edwards::evaluateLandscapeAllImages(c.hertz, c.particles, c.box, 0.7, viaImages);
    ASSERT_GT(viaList.contacts.size(), 5u);
    EXPECT_EQ(viaList.contacts.size(), viaImages.contacts.size());
    EXPECT_NEAR(viaImages.energy, viaList.energy, kRoundoff * viaList.energy);
    EXPECT_NEAR(viaImages.jammedEnergy, viaList.jammedEnergy, kRoundoff * viaList.jammedEnergy);
    EXPECT_NEAR(viaImages.laplacian, viaList.laplacian, kRoundoff * std::abs(viaList.laplacian));
    EXPECT_LT((viaImages.force - viaList.force).norm(), kRoundoff * viaList.force.norm());
    EXPECT_LT((viaImages.jammedGradient - viaList.jammedGradient).norm(), kRoundoff * viaList.jammedGradient.norm());
    const Eigen::MatrixXd hList = core::edwards::hessianOfEnergy(viaList, 7);
    const Eigen::MatrixXd hImages = core::edwards::hessianOfEnergy(viaImages, 7);
    EXPECT_LT((hImages - hList).norm(), kRoundoff * hList.norm());
}

TEST(AllImagesLandscape, TinyBoxHasPairsTouchingThroughTwoImages)
{
    const TinyBox t = tinyBox(7);
    const auto l = landscapeAt(t, t.particles.position);
    std::vector<std::pair<int, int>> pairs;
    for (const auto& c : l.contacts) pairs.emplace_back(c.i, c.j);
    std::sort(pairs.begin(), pairs.end());
    const auto repeated = std::adjacent_find(pairs.begin(), pairs.end());
    EXPECT_NE(repeated, pairs.end()) << "no pair touches through two images in a box of "
                                     << t.box.length().x() / 50e-6 << " R_L";
    EXPECT_LT(t.box.length().x(), 2.0 * 2.0 * 50e-6); // below twice the contact range: the point of the test
}

TEST(AllImagesLandscape, ForceIsMinusGradientOnTinyBox)
{
    const TinyBox t = tinyBox(7);
    const auto l = landscapeAt(t, t.particles.position);
    const double h = 1e-6 * 50e-6 * 0.05; // 1e-6 of a typical overlap (5% of R_L)
    const double scale = l.force.cwiseAbs().maxCoeff();
    for (int p = 0; p < 8; ++p)
        for (int a = 0; a < 3; ++a) {
            Eigen::Matrix3Xd plus = t.particles.position, minus = t.particles.position;
            plus(a, p) += h;
            minus(a, p) -= h;
            const double numeric = -(energyAt(t, plus) - energyAt(t, minus)) / (2.0 * h);
            EXPECT_NEAR(l.force(a, p), numeric, kFiniteDifference * scale) << "particle " << p << " axis " << a;
        }
}

TEST(AllImagesLandscape, HessianAndJammedGradientMatchCentralDifferencesOnTinyBox)
{
    const TinyBox t = tinyBox(7);
    const double cJ = 0.3;
    const auto l = landscapeAt(t, t.particles.position, cJ);
    const Eigen::MatrixXd hessian = core::edwards::hessianOfEnergy(l, 8);
    const double h = 1e-6 * 50e-6 * 0.05;
    const double hScale = hessian.cwiseAbs().maxCoeff();
    const double gScale = l.jammedGradient.cwiseAbs().maxCoeff();
    for (int p = 0; p < 8; ++p)
        for (int a = 0; a < 3; ++a) {
            Eigen::Matrix3Xd plus = t.particles.position, minus = t.particles.position;
            plus(a, p) += h;
            minus(a, p) -= h;
            const auto lp = landscapeAt(t, plus, cJ), lm = landscapeAt(t, minus, cJ);
            const Eigen::Matrix3Xd column = -(lp.force - lm.force) / (2.0 * h);
            for (int q = 0; q < 8; ++q)
                for (int b = 0; b < 3; ++b)
                    EXPECT_NEAR(hessian(3 * q + b, 3 * p + a), column(b, q), kFiniteDifference * hScale);
            const double numericJ = (lp.jammedEnergy - lm.jammedEnergy) / (2.0 * h);
            EXPECT_NEAR(l.jammedGradient(a, p), numericJ, kFiniteDifference * gScale);
        }
}

TEST(AllImagesLandscape, RejectsABoxWhereASphereOverlapsItsOwnImage)
{
    TinyBox t = tinyBox(7);
    t.box = core::Box(Vec3::Constant(90e-6)); // < 2 R_L
    core::edwards::Landscape l;
    EXPECT_THROW(core::edwards::evaluateLandscapeAllImages(t.hertz, t.particles, t.box, 1.0, l), core::InputError);
}
