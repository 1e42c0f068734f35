// SPDX-License-Identifier: MIT
/// Lees–Edwards + SLLOD: force-free kinematics, affine co-motion of contacts, linear flow profile.
#include "core/contact/contact_forces.hpp"
#include "core/integrate/time_step.hpp"
#include "core/observe/thermo.hpp"
#include "core/simulation.hpp"

#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using core::Box;
using core::Index;
using core::ParticleSystem;
using core::Simulation;
using core::Vec3;
using core::contact::FrictionlessHertz;
using core::contact::HertzMindlin;
using core::contact::HertzMindlinRescaled;

namespace {
constexpr double kRoundoff = 1e-12;

ParticleSystem twoSpheres(const Vec3& ri, const Vec3& rj, double radius)
{
    ParticleSystem ps(2);
    ps.position.col(0) = ri;
    ps.position.col(1) = rj;
    ps.setSpheres(Eigen::Vector2d(radius, radius), Eigen::Vector2i(1, 1), 2500.0);
    return ps;
}
} // namespace

TEST(SllodKinematics, ForceFreeParticleFollowsTheExactSolution)
{
    // Far-apart spheres exert no force: c_x(t) = c_x(0) − γ̇ t c_y(0), c_y constant, exactly;
    // the lab-frame position advances by ∫(c_x + γ̇ y) dt across the sliding boundary.
    const double radius = 50e-6;
    const double length = 2e-3;
    ParticleSystem ps = twoSpheres(Vec3(1e-3, 1.9e-3, 1e-3), Vec3(0.2e-3, 0.5e-3, 0.3e-3), radius);
    ps.velocity.col(0) = Vec3(0.01, 0.02, -0.005);
    const auto glass = test::glass();
    const double rate = 50.0;
    Simulation<FrictionlessHertz> sim(ps, Box(Vec3::Constant(length)), test::frictionless(glass), 1e-5, 1e-6);
    sim.setShearRate(rate);
    const Vec3 c0 = sim.particles().velocity.col(0);
    const Vec3 r0 = sim.particles().position.col(0);
    const Index steps = 6000; // t = 6 ms: Δy = 0.12 mm crosses the top face once
    sim.run(steps);
    const double t = sim.time();
    const Vec3 c = sim.particles().velocity.col(0);
    EXPECT_NEAR(c.x(), c0.x() - rate * t * c0.y(), kRoundoff);
    EXPECT_NEAR(c.y(), c0.y(), kRoundoff);
    EXPECT_NEAR(c.z(), c0.z(), kRoundoff);
    // Unwrapped y from the image count; x displacement of the affine flow plus the peculiar part.
    const auto image = sim.particles().image.col(0);
    const double y = sim.particles().position(1, 0) + image.y() * length;
    EXPECT_NEAR(y, r0.y() + c0.y() * t, 1e-15);
    EXPECT_EQ(image.y(), 1); // crossed the top face
    // Exact x(t) in the image frame: x0 + c0x t − ½γ̇ c0y t² + γ̇ (y0 t + ½ c0y t²) = x0 + c0x t + γ̇ y0 t.
    // Crossing the top face shifted x by −offset(t_cross) while the particle kept moving with the
    // flow of its new height; relative to the sliding image frame the position is continuous, so
    // x + offset(t) (one crossing) matches the exact x modulo L_x.
    const double exactX = r0.x() + c0.x() * t + rate * r0.y() * t;
    const double wrappedX = sim.particles().position(0, 0) + sim.box().offset();
    const double difference = std::remainder(wrappedX - exactX, length);
    EXPECT_NEAR(difference, 0.0, 1e-15);
}

TEST(SllodKinematics, PairOfTouchingSpheresCoMovingWithTheFlowKeepsZeroTangentialHistory)
{
    // Two touching spheres at the same height (separation along z, straddling the z faces) move
    // with the affine flow: their relative velocity is exactly zero, so no tangential spring grows.
    const double radius = 50e-6;
    const double length = 1e-3;
    const double overlap = 1e-7;
    ParticleSystem ps = twoSpheres(Vec3(0.5e-3, 0.999e-3, radius - 0.5 * overlap),
                                   Vec3(0.5e-3, 0.999e-3, length - radius + 0.5 * overlap), radius);
    auto glass = test::glass(0.2);
    glass.friction = 0.5;
    Simulation<HertzMindlinRescaled> sim(ps, Box(Vec3::Constant(length)), test::frictional(glass), 1e-5, 1e-9);
    sim.setShearRate(1e3);
    for (int s = 0; s < 200; ++s) {
        sim.step();
        // The normal force pushes them apart along z only: x and y peculiar velocities stay zero.
    }
    const auto& store = sim.contactStore();
    ASSERT_EQ(store.size(), 1u);
    EXPECT_EQ(store[0].force.norm(), 0.0);
    EXPECT_EQ(sim.particles().velocity(0, 0), 0.0);
}

TEST(SllodKinematics, TangentialHistoryAcrossTheShearBoundaryGrowsWithTheAffineVelocityOnly)
{
    // A pair straddling the y faces, normal along y: the true relative (contact) velocity is the
    // affine γ̇ r x̂, not γ̇ (r − L_y). One force evaluation must add exactly γ̇ r dt to the spring.
    const double radius = 50e-6;
    const double length = 1e-3;
    const double overlap = 2e-7;
    const double r = 2 * radius - overlap;
    ParticleSystem ps = twoSpheres(Vec3(0.5e-3, 0.5 * r, 0.5e-3), Vec3(0.5e-3, length - 0.5 * r, 0.5e-3), radius);
    ps.enableRotation();
    const auto glass = test::glass();
    Box box(Vec3::Constant(length));
    // The total-displacement spring, whose history is the slip ξ itself.
    const HertzMindlin law{{{glass.effectiveModulus(), glass.dampingRatio}}, {{glass.effectiveShearModulus(), glass.friction}}};
    core::neighbor::NeighborList list(1e-5);
    list.build(ps, box);
    core::contact::ContactStoreFor<HertzMindlin> store;
    store.remap({}, list.pairs());
    const double rate = 300.0;
    const double dt = 1e-9;
    core::contact::accumulateContactForces<false>(law, ps, box, list, store, rate, dt);
    ASSERT_EQ(store.size(), 1u);
    EXPECT_NEAR(store[0].displacement.x(), rate * r * dt, 1e-9 * rate * r * dt);
    EXPECT_NEAR(store[0].displacement.y(), 0.0, 1e-24);
}

namespace {

/// The measured flow of a sheared packing, as the shear rate's multiple.
struct ProfileSlopes {
    double velocity = 0.0;     ///< slope of the lab-frame ⟨v_x⟩(y) over 8 slabs, from the stored velocities
    double displacement = 0.0; ///< slope of Δx/Δt against ȳ over the particles, from positions alone
    int particles = 0;         ///< particles in the displacement fit (those that crossed no y face)
};

/// Shears a packing from data/packings at `rateInTau`/τ for `strain`; the first fifth of the run
/// is discarded. The velocity slope reads the peculiar velocities plus γ̇y (what the drag acts
/// on); the displacement slope reads only the unwrapped x positions over the window, so it would
/// catch a drift that failed to stream the particles with the flow.
ProfileSlopes profileSlopesOverRate(const char* file, double rateInTau, double strain, double dragInTau)
{
    const auto glass = test::glass(0.2);
    const auto units = core::io::hertzReducedUnits(1e-4, glass.density, glass.effectiveModulus());
    const double rate = rateInTau / units.time;
    auto data = test::readPacking(file, glass, rate); // peculiar velocities
    Simulation<FrictionlessHertz> probe(data.particles, data.box, test::frictionless(glass), 1e-5, 1e-12);
    const double maxOverlap = probe.summary().maxRelativeOverlap * 2.0 * data.particles.radius.maxCoeff();
    const double dt = core::integrate::chooseTimeStep(glass, data.particles, 1.5 * maxOverlap);
    Simulation<FrictionlessHertz> sim(data.particles, data.box, test::frictionless(glass), 1e-5, dt);
    sim.setShearRate(rate);
    sim.setDrag(dragInTau * units.mass / units.time);
    const auto steps = static_cast<Index>(strain / (rate * dt));
    constexpr int kBins = 8;
    std::vector<double> profile(kBins, 0.0);
    int samples = 0;
    Eigen::Matrix3Xd startPosition;
    Eigen::Matrix3Xi startImage;
    double startTime = 0.0;
    for (Index s = 1; s <= steps; ++s) {
        sim.step();
        if (s == steps / 5) {
            startPosition = sim.particles().position;
            startImage = sim.particles().image;
            startTime = sim.time();
        }
        if (s > steps / 5 && s % 50 == 0) {
            const auto now = core::observe::velocityProfile(sim.particles(), sim.box(), rate, kBins);
            for (int b = 0; b < kBins; ++b) profile[static_cast<std::size_t>(b)] += now[static_cast<std::size_t>(b)];
            ++samples;
        }
    }
    const auto slopeOf = [](const std::vector<double>& x, const std::vector<double>& y) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        const double n = static_cast<double>(x.size());
        for (std::size_t k = 0; k < x.size(); ++k) {
            sx += x[k];
            sy += y[k];
            sxx += x[k] * x[k];
            sxy += x[k] * y[k];
        }
        return (n * sxy - sx * sy) / (n * sxx - sx * sx);
    };
    ProfileSlopes out;
    const double height = sim.box().length().y();
    std::vector<double> ys, vs;
    for (int b = 0; b < kBins; ++b) {
        ys.push_back((b + 0.5) * height / kBins);
        vs.push_back(profile[static_cast<std::size_t>(b)] / samples);
    }
    out.velocity = slopeOf(ys, vs) / rate;
    // Positions alone: a particle that stayed between the y faces moved by Δx (x images unwrapped)
    // in Δt; in the flow Δx/Δt = γ̇ ȳ plus its non-affine motion.
    const auto& p = sim.particles();
    const double elapsed = sim.time() - startTime;
    ys.clear();
    vs.clear();
    for (Index i = 0; i < p.size(); ++i) {
        if (p.image(1, i) != startImage(1, i)) continue;
        const double dx = p.position(0, i) - startPosition(0, i) + (p.image(0, i) - startImage(0, i)) * sim.box().length().x();
        ys.push_back(0.5 * (p.position(1, i) + startPosition(1, i)));
        vs.push_back(dx / elapsed);
    }
    out.particles = static_cast<int>(ys.size());
    out.displacement = slopeOf(ys, vs) / rate;
    return out;
}

} // namespace

TEST(LeesEdwardsFlow, EmulsionWithDragStreamsItsParticlesWithTheImposedProfile)
{
    // The N = 200 drag system of the anchors (b = 1 m_unit/τ, the mean-field drag −b(v − γ̇y x̂)),
    // at the anchor's rate 1e-3/τ for a strain of 0.1. The drag relaxes non-affine velocities in
    // m/b ≈ τ/2 ≪ the strain time 1/γ̇ = 1000 τ, so the velocity profile is the imposed one almost
    // by construction; the particles' displacements are the independent check.
    const auto slopes = profileSlopesOverRate("sheared_drag_N200_phi0.66.data", 1e-3, 0.1, 1.0);
    std::cout << "emulsion: velocity profile slope / shear rate = " << slopes.velocity << ", displacement slope = "
              << slopes.displacement << " (" << slopes.particles << " particles)\n";
    // Non-affine velocities of ~25 particles per slab averaged over ~1600 samples: a few per cent.
    constexpr double kProfileTolerance = 0.05;
    EXPECT_NEAR(slopes.velocity, 1.0, kProfileTolerance);
    // Δx over a strain of 0.08 against ȳ: the non-affine part of Δx is small against the affine
    // 0.08·y (last measured: 1.012 over 195 particles, the velocity slope 1.039); a drift without
    // the streaming term would give 0.
    constexpr double kDisplacementTolerance = 0.05;
    EXPECT_NEAR(slopes.displacement, 1.0, kDisplacementTolerance);
    EXPECT_GT(slopes.particles, 100);
}

TEST(LeesEdwardsFlow, GranularPackingWithoutDragHasALinearProfile)
{
    // The frictionless φ = 0.6623 packing, contact damping only, at 10× the anchor's rate
    // (I ≈ 5e-3) for a strain of 0.2: boundary-driven flow is transmitted through the contacts.
    const auto slopes = profileSlopesOverRate("sheared_f0_phi0.6623.data", 1e-2, 0.2, 0.0);
    std::cout << "granular: velocity profile slope / shear rate = " << slopes.velocity << ", displacement slope = "
              << slopes.displacement << " (" << slopes.particles << " particles)\n";
    // Non-affine rearrangements make the mean profile noisy on a strain of 0.2; 10% still tells a
    // linear profile from a shear band (slope 2 in half the box) or a dead boundary (slope 0).
    // Last measured: velocity 0.976, displacement 0.971 (988 particles).
    constexpr double kProfileTolerance = 0.10;
    EXPECT_NEAR(slopes.velocity, 1.0, kProfileTolerance);
    EXPECT_NEAR(slopes.displacement, 1.0, kProfileTolerance);
}
