// SPDX-License-Identifier: MIT
/// NeighborList against brute force on random sheared configurations, and the skin test.
#include "core/neighbor/neighbor_list.hpp"

#include <gtest/gtest.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <set>

using core::Box;
using core::Index;
using core::ParticleSystem;
using core::Vec3;
using core::neighbor::NeighborList;
using core::neighbor::Pair;

namespace {

ParticleSystem randomSpheres(Index n, const Box& box, gsl_rng* rng)
{
    ParticleSystem ps(n);
    Eigen::VectorXd radius(n);
    Eigen::VectorXi species(n);
    for (Index p = 0; p < n; ++p) {
        species[p] = static_cast<int>(p % 2);
        radius[p] = species[p] == 1 ? 0.5 : 0.409;
        for (int a = 0; a < 3; ++a) ps.position(a, p) = gsl_rng_uniform(rng) * box.length()[a];
    }
    ps.setSpheres(radius, species, 1.0);
    return ps;
}

std::vector<Pair> bruteForce(const ParticleSystem& ps, const Box& box, double skin)
{
    std::vector<Pair> pairs;
    for (Index i = 0; i < ps.size(); ++i)
        for (Index j = i + 1; j < ps.size(); ++j) {
            const double reach = ps.radius[i] + ps.radius[j] + skin;
            if (box.separation(ps.position.col(i), ps.position.col(j)).dr.norm() < reach)
                pairs.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)});
        }
    return pairs;
}

} // namespace

TEST(NeighborList, EqualsBruteForceForRandomShearOffsets)
{
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    const double skin = 0.1;
    for (int trial = 0; trial < 20; ++trial) {
        Box box(Vec3(6.0 + trial % 3, 5.5 + 0.5 * (trial % 4), 7.0));
        box.setStrain(gsl_rng_uniform(rng) * 10.0 - 5.0);
        const ParticleSystem ps = randomSpheres(400, box, rng);
        NeighborList list(skin);
        list.build(ps, box);
        EXPECT_EQ(list.pairs(), bruteForce(ps, box, skin)) << "trial " << trial << " offset " << box.offset();
    }
    gsl_rng_free(rng);
}

TEST(NeighborList, SmallBoxFallsBackToAllPairsWithTheSameResult)
{
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11);
    Box box(Vec3(2.5, 2.5, 2.5)); // fewer than three cells per axis
    box.setStrain(0.3);
    const ParticleSystem ps = randomSpheres(30, box, rng);
    NeighborList list(0.1);
    list.build(ps, box);
    EXPECT_EQ(list.pairs(), bruteForce(ps, box, 0.1));
    gsl_rng_free(rng);
}

TEST(NeighborList, NeverMissesAContactBetweenRebuildsUnderShear)
{
    // Particles move with the affine flow plus a random non-affine walk; the strain grows fast.
    // Whenever the list says it is still valid, every pair in contact must be in it.
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 3);
    Box box(Vec3(7.0, 7.0, 7.0));
    ParticleSystem ps = randomSpheres(500, box, rng);
    NeighborList list(0.1);
    list.build(ps, box);
    const double strainStep = 2e-3;
    int rebuilds = 0;
    for (int step = 0; step < 600; ++step) {
        for (Index p = 0; p < ps.size(); ++p) {
            Vec3 r = ps.position.col(p);
            r.x() += strainStep * r.y();
            for (int a = 0; a < 3; ++a) r[a] += 0.004 * (gsl_rng_uniform(rng) - 0.5);
            core::Vec3i image = ps.image.col(p);
            box.wrap(r, image); // uses the offset before this step's strain, as in drift-then-advance
            ps.position.col(p) = r;
        }
        box.addStrain(strainStep);
        for (Index p = 0; p < ps.size(); ++p) {
            Vec3 r = ps.position.col(p);
            core::Vec3i image = ps.image.col(p);
            box.wrap(r, image);
            ps.position.col(p) = r;
        }
        if (list.needsRebuild(ps, box)) {
            list.build(ps, box);
            ++rebuilds;
        }
        const std::set<Pair> listed(list.pairs().begin(), list.pairs().end());
        for (const Pair& pair : bruteForce(ps, box, 0.0))
            ASSERT_TRUE(listed.count(pair)) << "step " << step << " missed pair " << pair.i << "," << pair.j;
    }
    EXPECT_GT(rebuilds, 3);   // the test exercised rebuilds
    EXPECT_LT(rebuilds, 300); // and the skin test is not trivially "always rebuild"
    gsl_rng_free(rng);
}

TEST(NeighborList, RejectsABoxSmallerThanTwiceTheRange)
{
    Box box(Vec3(1.5, 5.0, 5.0));
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    const ParticleSystem ps = randomSpheres(5, box, rng);
    NeighborList list(0.1);
    EXPECT_THROW(list.build(ps, box), core::InputError);
    gsl_rng_free(rng);
}
