// SPDX-License-Identifier: MIT
/// ContactLaw composition: empty store for frictionless grains, Newton III for forces and torques.
#include "core/contact/contact_law.hpp"
#include "core/contact/contact_store.hpp"
#include "core/contact/material.hpp"

#include <gtest/gtest.h>

#include <type_traits>

using core::Vec3;
using namespace core::contact;

// A frictionless law carries no tangential history: its store is an empty type (style.md rule 4).
static_assert(std::is_empty_v<ContactStoreFor<FrictionlessHertz>>);
static_assert(std::is_empty_v<FrictionlessHertz::History>);
static_assert(!FrictionlessHertz::needsRotation && !FrictionlessHertz::hasHistory);
static_assert(HertzMindlin::needsRotation && HertzMindlin::hasHistory);
static_assert(!std::is_empty_v<ContactStoreFor<HertzMindlin>>);

namespace {
constexpr double kRoundoff = 1e-12;
}

TEST(ContactLaw, TorquesConserveAngularMomentumOfThePair)
{
    const Material glass;
    const HertzMindlin law{{glass.effectiveModulus(), 0.2}, {glass.effectiveShearModulus(), 0.3}};
    const double ri = 50e-6;
    const double rj = 40.9e-6;
    const double overlap = 1e-6;
    ContactGeometry g;
    g.normal = Vec3(0.3, -0.5, 0.8).normalized();
    g.overlap = overlap;
    g.effectiveRadius = ri * rj / (ri + rj);
    g.effectiveMass = 1e-9;
    g.relativeVelocity = Vec3(0.01, 0.02, -0.005);
    g.armI = ri - 0.5 * overlap;
    g.armJ = rj - 0.5 * overlap;
    completeGeometry(g);
    HertzMindlin::History history;
    history.displacement = Vec3(1, 1, 0).cross(g.normal) * 1e-8;
    const ContactForce cf = law.evaluate(g, history, 1e-9);
    // About j's centre: (r_i − r_j) × F_i + τ_i + τ_j = 0, with r_i − r_j = (R_i + R_j − δ) n.
    const Vec3 arm = (ri + rj - overlap) * g.normal;
    const Vec3 total = arm.cross(cf.force) + cf.torqueI + cf.torqueJ;
    EXPECT_LT(total.norm(), kRoundoff * arm.norm() * cf.force.norm());
    EXPECT_GT(cf.torqueI.norm(), 0.0);
}

TEST(ContactStore, HistoryFollowsItsPairThroughARebuild)
{
    using core::neighbor::Pair;
    PairHistoryStore<Mindlin::History> store;
    const std::vector<Pair> first{{0, 1}, {0, 5}, {2, 3}};
    store.remap({}, first);
    store[1].displacement = Vec3(1, 2, 3);
    store[2].displacement = Vec3(4, 5, 6);
    const std::vector<Pair> second{{0, 2}, {0, 5}, {1, 4}, {2, 3}};
    store.remap(first, second);
    EXPECT_EQ(store.size(), 4u);
    EXPECT_EQ(store[0].displacement, Vec3::Zero());
    EXPECT_EQ(store[1].displacement, Vec3(1, 2, 3));
    EXPECT_EQ(store[2].displacement, Vec3::Zero());
    EXPECT_EQ(store[3].displacement, Vec3(4, 5, 6));
}
