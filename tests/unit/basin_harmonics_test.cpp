// SPDX-License-Identifier: MIT
/// Unit tests of the harmonic basin: the compressed FCC crystal (a minimum known in closed form)
/// against the dense Hessian, a rattler in an octahedral hole with its cage volume against brute
/// force, the stress against the pressure tensor's definition, and the enumerated 8-sphere minima
/// against the catalogue's ln det′H.
#include "core/edwards/basin_harmonics.hpp"
#include "core/edwards/jammed_energy.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/random/random_stream.hpp"

#include "crystal_fixture.hpp"
#include "small_box_study.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using core::Index;
using core::edwards::analyseBasin;
using core::edwards::BasinKind;
using core::edwards::BasinParams;

/// Σ ln λ over the modes above 1e-10 λ_max of the full dense Hessian, by an independent path.
double denseLogDet(const core::contact::Hertz& hertz, const core::ParticleSystem& p, const core::Box& box)
{
    core::neighbor::NeighborList list(5e-6);
    list.build(p, box);
    core::edwards::Landscape l;
    core::edwards::evaluateLandscape(hertz, p, box, list, 0.0, l);
    const Eigen::VectorXd lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(core::edwards::hessianOfEnergy(l, p.size()), Eigen::EigenvaluesOnly).eigenvalues();
    double s = 0.0;
    for (Index k = 0; k < lambda.size(); ++k)
        if (lambda(k) > 1e-10 * lambda.maxCoeff()) s += std::log(lambda(k));
    return s;
}

/// The FCC crystal of 2³ cells with one small sphere (radius r) added in the octahedral hole at the
/// cell centre: its six neighbours at a/2 leave it the gap a/2 − R − r.
test::Crystal crystalWithRattler(double smallRadius)
{
    test::Crystal c = test::compressedFcc(2);
    const Index n = c.particles.size();
    core::ParticleSystem p(n + 1);
    Eigen::VectorXd radius(n + 1);
    radius.head(n) = c.particles.radius;
    radius(n) = smallRadius;
    p.setSpheres(radius, Eigen::VectorXi::Zero(n + 1), 2500.0);
    p.position.leftCols(n) = c.particles.position;
    const double a = c.box.length().x() / 2.0;
    p.position.col(n) = core::Vec3::Constant(0.5 * a);
    c.particles = p;
    return c;
}

} // namespace

TEST(BasinHarmonics, CompressedCrystalIsAMinimumWithTheDenseHessiansDeterminant)
{
    const test::Crystal c = test::compressedFcc(2);
    const auto b = analyseBasin(c.hertz, c.particles, c.box, {});
    EXPECT_EQ(b.kind, BasinKind::Minimum);
    EXPECT_EQ(b.rattlers, 0);
    EXPECT_EQ(b.modes, 3 * c.particles.size() - 3);
    EXPECT_EQ(b.negativeModes, 0);
    EXPECT_NEAR(b.logPseudoDeterminant, denseLogDet(c.hertz, c.particles, c.box), 1e-9 * std::abs(b.logPseudoDeterminant));
    EXPECT_NEAR(b.energy, c.latticeEnergy, 1e-12 * c.latticeEnergy);
    EXPECT_EQ(b.logCageVolume, 0.0);
    // Cubic symmetry: P isotropic, no shear stress; P = (1/V) Σ r F over the 6N contacts.
    const double r = 2.0 * 50e-6 * 0.99, force = c.hertz.elasticForce(0.01 * 2.0 * 50e-6, 25e-6);
    const double p = 6.0 * static_cast<double>(c.particles.size()) * r * force / (3.0 * c.box.volume());
    EXPECT_NEAR(b.pressure(), p, 1e-10 * p);
    EXPECT_NEAR(b.shearStress(), 0.0, 1e-10 * p);
    // ln z grows by (d/2) ln 2 when T doubles.
    EXPECT_NEAR(core::edwards::logHarmonicBasin(b, 2e-9) - core::edwards::logHarmonicBasin(b, 1e-9), 0.5 * static_cast<double>(b.modes) * std::log(2.0),
                1e-9);
}

TEST(BasinHarmonics, ARattlerInAnOctahedralHoleLeavesTheBackboneAndAddsItsCage)
{
    const double a = test::compressedFcc(2).box.length().x() / 2.0;
    const double bigRadius = 50e-6, gap = 2e-6;
    const double smallRadius = 0.5 * a - bigRadius - gap;
    const test::Crystal c = crystalWithRattler(smallRadius);
    const auto b = analyseBasin(c.hertz, c.particles, c.box, {});
    EXPECT_EQ(b.kind, BasinKind::Minimum);
    EXPECT_EQ(b.rattlers, 1);
    EXPECT_EQ(b.backbone, c.particles.size() - 1);
    EXPECT_EQ(b.modes, 3 * (c.particles.size() - 1) - 3);
    // The cage by brute force: 2·10⁵ uniform points in the cube of half-width 2·gap (the free
    // region is the set within the 6 neighbours' exclusion spheres; the triangular windows to the
    // neighbouring holes are closed for this radius, 0.155 a/2 < r). Binomial error ≤ 1%.
    core::random::RandomStream rng(9, core::random::StreamId::Test);
    const double half = 2.0 * gap, reach = bigRadius + smallRadius;
    Index free = 0;
    constexpr Index kPoints = 200000;
    for (Index k = 0; k < kPoints; ++k) {
        const core::Vec3 x(half * (2.0 * rng.uniform() - 1.0), half * (2.0 * rng.uniform() - 1.0), half * (2.0 * rng.uniform() - 1.0));
        bool ok = true;
        for (int axis = 0; axis < 3 && ok; ++axis)
            for (const double sign : {-1.0, 1.0}) {
                core::Vec3 centre = core::Vec3::Zero();
                centre(axis) = sign * 0.5 * a;
                if ((x - centre).norm() < reach) ok = false;
            }
        free += ok;
    }
    const double bruteForce = static_cast<double>(free) / kPoints * std::pow(2.0 * half, 3);
    // The voxel fill's resolution error: surface × voxel/2 ~ 6·(2·gap)²·(voxel)/2 over the volume
    // ~ (2·gap)³: a few % at 32³ voxels of a cube ≥ twice the cage; 5% allowed.
    EXPECT_NEAR(std::exp(b.logCageVolume), bruteForce, 0.05 * bruteForce);
}

TEST(BasinHarmonics, SpheresThatDoNotTouchHaveNoBackbone)
{
    test::Crystal c = test::compressedFcc(1);
    c.particles.radius *= 0.5;
    EXPECT_EQ(analyseBasin(c.hertz, c.particles, c.box, {}).kind, BasinKind::Empty);
}

TEST(BasinHarmonics, EnumeratedSmallBoxMinimaMatchTheCataloguesDeterminant)
{
    // Quenched random starts of the 8-sphere box (all images) land on catalogued minima; their
    // backbone ln det′H must be the enumeration's (an independent code path: the stationary-point
    // search's full spectrum) to the tolerance the energies are converged to.
    const auto s = test::smallBox();
    const auto& cat = test::shippedCatalogue();
    BasinParams params;
    params.allImages = true;
    int matched = 0;
    for (std::uint64_t seed = 1; seed <= 12 && matched < 4; ++seed) {
        const core::ParticleSystem p = test::quenchedStart(s, seed);
        core::ParticleSystem q = p;
        core::minimize::quenchToMinimum(s.hertz, q, s.box, 1e-6, 1e-10, 50000, true);
        const auto b = analyseBasin(s.hertz, q, s.box, params);
        const int k = test::identify(cat, b.energy, 0);
        if (k < 0 || b.kind != BasinKind::Minimum) continue;
        ++matched;
        EXPECT_NEAR(b.logPseudoDeterminant, cat[static_cast<std::size_t>(k)].logPseudoDeterminant, 1e-6 * std::abs(b.logPseudoDeterminant));
        EXPECT_EQ(b.modes, 21);
    }
    EXPECT_GE(matched, 2);
}
