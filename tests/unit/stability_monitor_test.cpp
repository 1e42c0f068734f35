// SPDX-License-Identifier: MIT
/// StabilityMonitor: a NaN or an infinity anywhere in the state stops the run naming the particle;
/// large finite values do not; overlap and ω_max Δt bounds.
#include "core/integrate/time_step.hpp"
#include "core/types.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace {

/// 13 particles (not a multiple of the monitor's eight lanes, so the tail loop is exercised too).
core::ParticleSystem finiteState()
{
    core::ParticleSystem p(13);
    for (core::Index k = 0; k < p.size(); ++k) {
        p.position.col(k) = core::Vec3(0.1 * k, 0.2, 0.3);
        p.velocity.col(k) = core::Vec3(-1.0, 2.0, 1e-3 * k);
        p.force.col(k) = core::Vec3(1e3, -1e3, 0.0);
    }
    return p;
}

/// The message of the NumericalError that check() throws, or "" when it does not throw.
std::string checkMessage(const core::ParticleSystem& p, const core::contact::ContactSummary& s = {}, double dt = 1e-9)
{
    try {
        core::integrate::StabilityMonitor{}.check(s, p, dt, 7);
    } catch (const core::NumericalError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(StabilityMonitor, FiniteStatePasses)
{
    EXPECT_EQ(checkMessage(finiteState()), "");
}

TEST(StabilityMonitor, HugeFiniteValuesPass)
{
    // Their plain sum overflows to infinity; the monitor's x*0 sum does not.
    auto p = finiteState();
    p.force.fill(std::numeric_limits<double>::max());
    EXPECT_EQ(checkMessage(p), "");
}

TEST(StabilityMonitor, NanOrInfinityInAnyArrayAndAnyComponentIsCaughtAndNamed)
{
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
    for (const double value : bad) {
        for (int array = 0; array < 3; ++array) {
            for (const core::Index particle : {core::Index{0}, core::Index{8}, core::Index{12}}) {
                for (int axis = 0; axis < 3; ++axis) {
                    auto p = finiteState();
                    Eigen::Matrix3Xd& m = array == 0 ? p.position : array == 1 ? p.velocity : p.force;
                    m(axis, particle) = value;
                    const std::string message = checkMessage(p);
                    EXPECT_NE(message.find("particle " + std::to_string(particle) + " has a non-finite state"),
                              std::string::npos)
                        << "array " << array << " axis " << axis << ": '" << message << "'";
                    EXPECT_NE(message.find("step 7"), std::string::npos) << message;
                }
            }
        }
    }
}

TEST(StabilityMonitor, OverlapBeyondTheBoundIsCaughtWithThePair)
{
    core::contact::ContactSummary s;
    s.maxRelativeOverlap = 0.3; // bound 0.25
    s.worstI = 2;
    s.worstJ = 5;
    const std::string message = checkMessage(finiteState(), s);
    EXPECT_NE(message.find("pair (2, 5)"), std::string::npos) << message;
    s.maxRelativeOverlap = 0.2;
    EXPECT_EQ(checkMessage(finiteState(), s), "");
}
