// SPDX-License-Identifier: MIT
/// Cubic point group, alignment of periodic configurations and symmetry numbers on closed forms:
/// the 2×2×2 simple cubic lattice (σ = 48·8 with one species, 48·4 as rock salt), a generic
/// configuration (σ = 1), and the catalogue recognising a transformed copy of a class.
#include "core/enumerate/cubic_symmetry.hpp"
#include "core/enumerate/stationary_catalogue.hpp"
#include "core/random/random_stream.hpp"

#include <gtest/gtest.h>

using core::Vec3;

namespace {

/// Closed-form arithmetic on small integers and lattice sites: exact up to rounding of O(1) sums.
constexpr double kRoundoff = 1e-12;
/// Alignment tolerance: far above rounding (1e-16 m), far below the site spacing (0.5 m).
constexpr double kTolerance = 1e-9;

Eigen::Matrix3Xd simpleCubic()
{
    Eigen::Matrix3Xd x(3, 8);
    int p = 0;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k) x.col(p++) = Vec3(0.5 * i + 0.1, 0.5 * j + 0.1, 0.5 * k + 0.1);
    return x;
}

} // namespace

TEST(CubicPointGroup, HasFortyEightDistinctOrthogonalElementsClosedUnderProduct)
{
    const auto& g = core::enumerate::cubicPointGroup();
    EXPECT_LT((g[0] - core::Mat3::Identity()).norm(), kRoundoff);
    for (std::size_t a = 0; a < 48; ++a) {
        EXPECT_LT((g[a] * g[a].transpose() - core::Mat3::Identity()).norm(), kRoundoff);
        for (std::size_t b = 0; b < a; ++b) EXPECT_GT((g[a] - g[b]).norm(), 0.5);
        const core::Mat3 product = g[a] * g[(a * 7 + 3) % 48];
        bool found = false;
        for (const auto& h : g) found = found || (h - product).norm() < kRoundoff;
        EXPECT_TRUE(found);
    }
}

TEST(SymmetryNumber, SimpleCubicLatticeOfOneSpeciesIsFortyEightTimesEight)
{
    const core::Box box(Vec3::Ones());
    EXPECT_EQ(core::enumerate::symmetryNumber(simpleCubic(), Eigen::VectorXi::Zero(8), box, kTolerance), 48 * 8);
}

TEST(SymmetryNumber, RockSaltOnTheLatticeIsFortyEightTimesFour)
{
    const core::Box box(Vec3::Ones());
    Eigen::VectorXi species(8);
    const Eigen::Matrix3Xd x = simpleCubic();
    for (int p = 0; p < 8; ++p) species(p) = static_cast<int>(std::lround((x.col(p).sum() - 0.3) / 0.5)) % 2;
    EXPECT_EQ(core::enumerate::symmetryNumber(x, species, box, kTolerance), 48 * 4);
}

TEST(Alignment, FindsARotatedTranslatedPermutedCopyAndNotAPerturbedOne)
{
    const core::Box box(Vec3::Ones());
    core::random::RandomStream rng(5, core::random::StreamId::Test);
    Eigen::Matrix3Xd a(3, 8);
    for (int p = 0; p < 8; ++p)
        for (int c = 0; c < 3; ++c) a(c, p) = rng.uniform();
    Eigen::VectorXi species(8);
    species << 1, 1, 1, 1, 0, 0, 0, 0;
    EXPECT_EQ(core::enumerate::symmetryNumber(a, species, box, kTolerance), 1);
    // b = g⁻¹(a − t) with the large spheres and the small ones each reordered.
    const core::Mat3& g = core::enumerate::cubicPointGroup()[29];
    const Vec3 t(0.31, -0.77, 1.4);
    const int order[8] = {2, 0, 3, 1, 7, 5, 4, 6};
    Eigen::Matrix3Xd b(3, 8);
    for (int p = 0; p < 8; ++p) b.col(p) = g.transpose() * (a.col(order[p]) - t);
    const auto m = core::enumerate::align(a, b, species, box, kTolerance);
    ASSERT_TRUE(m.has_value());
    EXPECT_LT(m->maxDeviation, kTolerance);
    for (int p = 0; p < 8; ++p) EXPECT_EQ(order[m->permutation(p)], p);
    Eigen::Matrix3Xd perturbed = b;
    perturbed(0, 5) += 1e-6;
    EXPECT_FALSE(core::enumerate::align(a, perturbed, species, box, kTolerance).has_value());
}

TEST(StationaryCatalogue, CountsATransformedCopyAsTheSameClass)
{
    const core::Box box(Vec3::Ones());
    Eigen::VectorXi species(8);
    species << 1, 1, 1, 1, 0, 0, 0, 0;
    core::random::RandomStream rng(9, core::random::StreamId::Test);
    core::enumerate::StationaryRecord r;
    r.position.resize(3, 8);
    for (int p = 0; p < 8; ++p)
        for (int c = 0; c < 3; ++c) r.position(c, p) = rng.uniform();
    r.energy = 1.0;
    r.eigenvalues = Eigen::VectorXd::LinSpaced(24, 0.0, 23.0);
    core::enumerate::CatalogueParams params;
    params.alignmentTolerance = kTolerance;
    core::enumerate::StationaryCatalogue catalogue(box, species, params);
    EXPECT_TRUE(catalogue.insert(r, 0).second);
    core::enumerate::StationaryRecord copy = r;
    const core::Mat3& g = core::enumerate::cubicPointGroup()[17];
    // Large spheres reversed among themselves, small ones likewise (species stay in place).
    for (int p = 0; p < 4; ++p) copy.position.col(p) = g * r.position.col(3 - p) + Vec3(0.2, 0.4, 0.6);
    for (int p = 4; p < 8; ++p) copy.position.col(p) = g * r.position.col(11 - p) + Vec3(0.2, 0.4, 0.6);
    const auto [k, isNew] = catalogue.insert(copy, 1);
    EXPECT_FALSE(isNew);
    EXPECT_EQ(k, 0);
    EXPECT_EQ(catalogue.records()[0].timesFound, 2);
    core::enumerate::StationaryRecord other = r;
    other.position(1, 2) += 0.01; // same fingerprint, different point
    EXPECT_TRUE(catalogue.insert(other, 2).second);
    EXPECT_EQ(catalogue.fingerprintCollisions(), 1);
}
