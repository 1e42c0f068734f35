// SPDX-License-Identifier: MIT
/// Linear-response detector: accepts a linear synthetic response, rejects a quadratic one.
#include "core/observe/linear_response.hpp"
#include "core/types.hpp"

#include <gtest/gtest.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <vector>

using core::observe::ResponseAtForce;

namespace {
// The paper's scan (Fig. lin-reg-mob): 13 forces from 0.003 to 0.06 N.
const std::vector<double> kForces{0.003, 0.004, 0.005, 0.006, 0.007, 0.008, 0.009, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06};
constexpr double kMobility = 2.0e-6;     // χ_z [s/kg], the order of Fig. x2b
constexpr double kRelativeError = 0.01;  // 1% errors on each R/f

std::vector<ResponseAtForce> scan(gsl_rng* rng, double quadratic)
{
    // R(f) = χ f (1 + q f): R/f = χ (1 + q f); q = 0 is exactly linear.
    std::vector<ResponseAtForce> out;
    for (const double f : kForces) {
        const double exact = kMobility * (1.0 + quadratic * f);
        const double error = kRelativeError * kMobility;
        out.push_back({f, exact + gsl_ran_gaussian(rng, error), error});
    }
    return out;
}
} // namespace

TEST(LinearResponse, AcceptsEveryForceOfALinearResponse)
{
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 5);
    int allAccepted = 0;
    constexpr int kTrials = 50;
    for (int t = 0; t < kTrials; ++t) {
        const auto range = core::observe::detectLinearRange(scan(rng, 0.0));
        allAccepted += range.rejected.empty() ? 1 : 0;
        EXPECT_NEAR(range.response, kMobility, 4 * range.responseError);
    }
    // A 3σ test on 12 successive forces rejects a linear scan by chance in a few per cent of cases.
    EXPECT_GE(allAccepted, static_cast<int>(0.85 * kTrials));
    gsl_rng_free(rng);
}

TEST(LinearResponse, RejectsTheLargeForcesOfAQuadraticResponse)
{
    // q = 5 /N: R/f is 1.5% high at 0.003 N and 30% high at 0.06 N; with 1% errors the range
    // must close before 0.02 N, where the deviation from the small-force limit exceeds 5%.
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 9);
    const auto range = core::observe::detectLinearRange(scan(rng, 5.0));
    EXPECT_LE(range.largestForce, 0.02);
    EXPECT_FALSE(range.rejected.empty());
    EXPECT_EQ(range.rejected.back(), 0.06); // every force above the first failure is flagged
    EXPECT_NEAR(range.response, kMobility, 0.06 * kMobility); // the f → 0 limit is kept
    gsl_rng_free(rng);
}

TEST(LinearResponse, RejectsADegenerateScan)
{
    EXPECT_THROW(core::observe::detectLinearRange({{0.01, 1.0, 0.1}}), core::InputError);
    EXPECT_THROW(core::observe::detectLinearRange({{0.01, 1.0, 0.1}, {-0.02, 1.0, 0.1}}), core::InputError);
}

TEST(LinearResponse, ADriftTheRunningMeanWouldFollowIsCaught)
{
    // The scan of the frictional phi = 0.6623 packing (tools/validation/teff_dense_states.sh,
    // realisations of 0.19 strain): R/f falls by half from f/(P d^2) = 0.003 to 0.1 while the
    // errors shrink as 1/f. Each step is < 3 combined errors from the running mean, so only the
    // comparison with the smallest force closes the range, at 0.1, where the fall is 3.2 sigma.
    const std::vector<ResponseAtForce> scan{{0.0076, 1.830e-5, 3.0e-6}, {0.025, 1.169e-5, 1.4e-6},
                                            {0.076, 9.314e-6, 8.1e-7}, {0.25, 8.532e-6, 4.8e-7},
                                            {0.76, 1.049e-5, 8.3e-7}};
    const auto range = core::observe::detectLinearRange(scan);
    EXPECT_EQ(range.largestForce, 0.076);
    EXPECT_EQ(range.rejected.size(), 2u);
}
