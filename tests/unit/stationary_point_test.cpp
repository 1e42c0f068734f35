// SPDX-License-Identifier: MIT
/// The Newton search for stationary points against landscapes whose stationary points are known
/// in closed form: it must reach saddles as well as minima, report their index and det′H, stall
/// (not converge) at a minimum of |∇E|² with ∇E ≠ 0, and on Hertz spheres classify a compressed
/// crystal as a minimum and a shaken one as near it.
#include "core/edwards/end_state.hpp"
#include "core/minimize/stationary_point.hpp"

#include "crystal_fixture.hpp"
#include "core/integrate/velocity_verlet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using core::minimize::DenseLandscape;
using core::minimize::findStationaryPoint;
using core::minimize::SearchEnd;
using core::minimize::StationaryPointParams;

namespace {

/// E(x, y) = x⁴/4 − x²/2 + y²/2: minima at (±1, 0) (H = diag(2, 1)), an index-1 saddle at the
/// origin (H = diag(−1, 1)).
double doubleWell(const Eigen::VectorXd& v, Eigen::VectorXd& g, Eigen::MatrixXd& h)
{
    const double x = v(0), y = v(1);
    g.resize(2);
    g << x * x * x - x, y;
    h.setZero(2, 2);
    h(0, 0) = 3 * x * x - 1;
    h(1, 1) = 1;
    return 0.25 * x * x * x * x - 0.5 * x * x + 0.5 * y * y;
}

/// E(x, y) = x³/3 + x + y²/2: ∇E = (x² + 1, y) never vanishes; |∇E|² has its minimum at the
/// origin, where ∇E = (1, 0) lies in the null space of H = diag(2x, 1): a quasi-stationary point.
double noStationaryPoint(const Eigen::VectorXd& v, Eigen::VectorXd& g, Eigen::MatrixXd& h)
{
    const double x = v(0), y = v(1);
    g.resize(2);
    g << x * x + 1, y;
    h.setZero(2, 2);
    h(0, 0) = 2 * x;
    h(1, 1) = 1;
    return x * x * x / 3 + x + 0.5 * y * y;
}

StationaryPointParams toyParams()
{
    StationaryPointParams p;
    p.forceTolerance = 1e-12;
    p.maxDisplacement = 0.5;
    p.zeroModeTolerance = 1e-12;
    return p;
}

} // namespace

TEST(StationaryPoint, ReachesTheSaddleItStartsNear)
{
    Eigen::VectorXd x(2);
    x << 0.3, -0.2; // closer to the saddle than to either minimum, where H has one negative mode
    const auto r = findStationaryPoint(x, DenseLandscape(doubleWell), toyParams(), 2);
    ASSERT_EQ(r.end, SearchEnd::Converged);
    EXPECT_NEAR(x(0), 0.0, 1e-12);
    EXPECT_NEAR(x(1), 0.0, 1e-12);
    EXPECT_EQ(r.spectrum.negativeModes, 1);
    EXPECT_NEAR(r.spectrum.logPseudoDeterminant, 0.0, 1e-12); // |det H| = |−1·1|
    EXPECT_NEAR(r.distance, std::hypot(0.3, 0.2), 1e-12);
    EXPECT_LT(r.iterations, 10); // quadratic convergence from within the saddle's Newton basin
}

TEST(StationaryPoint, ReachesTheMinimumItStartsNear)
{
    Eigen::VectorXd x(2);
    x << 1.4, 0.5;
    const auto r = findStationaryPoint(x, DenseLandscape(doubleWell), toyParams(), 2);
    ASSERT_EQ(r.end, SearchEnd::Converged);
    EXPECT_NEAR(x(0), 1.0, 1e-12);
    EXPECT_EQ(r.spectrum.negativeModes, 0);
    EXPECT_NEAR(r.spectrum.logPseudoDeterminant, std::log(2.0), 1e-10);
    EXPECT_NEAR(r.energy, -0.25, 1e-14);
}

TEST(StationaryPoint, StallsAtAMinimumOfTheGradientNormThatIsNoStationaryPoint)
{
    Eigen::VectorXd x(2);
    x << 0.7, 0.3;
    const auto r = findStationaryPoint(x, DenseLandscape(noStationaryPoint), toyParams(), 2);
    // Every accepted step lowers |∇E|², whose only minimum is the origin with |∇E| = 1.
    EXPECT_EQ(r.end, SearchEnd::Stalled);
    EXPECT_GT(r.maxForce, 0.999);
    EXPECT_LT(r.maxForce, r.startMaxForce);
    // It ends at the quasi-stationary point itself, having taken the stiff mode's Newton steps.
    EXPECT_LT(std::abs(x(0)), 1e-6);
    EXPECT_LT(std::abs(x(1)), 1e-12);
}

TEST(EndState, CompressedCrystalIsAMinimum)
{
    const test::Crystal c = test::compressedFcc(2);
    core::edwards::EndStateParams params;
    params.skin = 10e-6;
    const auto s = core::edwards::classifyEndState(c.hertz, c.particles, c.box, params);
    EXPECT_EQ(s.kind, core::edwards::EndStateKind::Minimum);
    EXPECT_EQ(s.spectrum.zeroModes, 3); // the translations only: no rattler in a crystal
    EXPECT_EQ(s.spectrum.negativeModes, 0);
    EXPECT_TRUE(s.nearest.converged());
    EXPECT_EQ(s.nearest.iterations, 0);
    EXPECT_TRUE(s.inherentIsMinimum);
    EXPECT_NEAR(s.energy / c.latticeEnergy, 1.0, 1e-12);
}

TEST(EndState, ShakenCrystalIsNearTheMinimumAndNewtonReturnsToIt)
{
    test::Crystal c = test::compressedFcc(2);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.2e-6, 0.2e-6); // a fifth of the overlap δ₀ = 1 µm
    for (core::Index i = 0; i < c.particles.size(); ++i) c.particles.position.col(i) += core::Vec3(u(rng), u(rng), u(rng));
    core::integrate::wrapAll(c.particles, c.box);
    core::edwards::EndStateParams params;
    params.skin = 10e-6;
    const auto s = core::edwards::classifyEndState(c.hertz, c.particles, c.box, params);
    EXPECT_GT(s.energy, 1.01 * c.latticeEnergy);
    // Not force-balanced, and the force does not hide in soft modes: no quasi-stationary point.
    EXPECT_EQ(s.kind, core::edwards::EndStateKind::NearStationary);
    ASSERT_TRUE(s.nearest.converged());
    EXPECT_EQ(s.nearest.spectrum.negativeModes, 0);
    // Newton stops at max|F| < 1e-6 ⟨F_n⟩, ~1e-6 δ₀ from the minimum: E is exact to ~1e-12.
    EXPECT_NEAR(s.nearest.energy / c.latticeEnergy, 1.0, 1e-10);
    EXPECT_NEAR(s.inherent.energy / c.latticeEnergy, 1.0, 1e-9);
    EXPECT_LT(s.softForceFraction, 0.01);
    EXPECT_LT(s.jammedMinimumFraction, 0.5);
}
