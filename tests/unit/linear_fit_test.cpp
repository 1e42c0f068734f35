// SPDX-License-Identifier: MIT
/// Slopes over realisations: the mean slope and an error that matches the true scatter.
#include "core/observe/linear_fit.hpp"

#include <gtest/gtest.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>

TEST(SlopeOverRealisations, ErrorMatchesTheScatterOfRepeatedEstimates)
{
    // Each realisation is a random walk (correlated across x, like a displacement curve) on top of
    // a line of slope 2: its fitted slope scatters far more than one fit's error suggests. The
    // standard error over 10 realisations must match the scatter of the mean over 400 repeats.
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 3);
    constexpr int kRepeats = 400, kRows = 10, kPoints = 50;
    Eigen::VectorXd x(kPoints);
    for (int i = 0; i < kPoints; ++i) x[i] = i;
    double sumSlope = 0.0, sumSquares = 0.0, sumReported = 0.0;
    for (int r = 0; r < kRepeats; ++r) {
        Eigen::MatrixXd rows(kRows, kPoints);
        for (int k = 0; k < kRows; ++k) {
            double walk = 0.0;
            for (int i = 0; i < kPoints; ++i) rows(k, i) = 2.0 * x[i] + (walk += gsl_ran_gaussian(rng, 1.0));
        }
        const auto e = core::observe::slopeOverRealisations(x, rows, 10.0, 49.0);
        EXPECT_EQ(e.realisations, kRows);
        sumSlope += e.slope;
        sumSquares += e.slope * e.slope;
        sumReported += e.slopeError;
    }
    const double mean = sumSlope / kRepeats;
    const double scatter = std::sqrt(sumSquares / kRepeats - mean * mean);
    const double reported = sumReported / kRepeats;
    // The mean of the reported errors is biased low by ~2.5% for 10 rows (c4); its spread over
    // 400 repeats is ~1%; 10% covers both.
    EXPECT_NEAR(reported / scatter, 1.0, 0.10);
    EXPECT_NEAR(mean, 2.0, 4.0 * scatter / std::sqrt(kRepeats));
    EXPECT_THROW(core::observe::slopeOverRealisations(x, Eigen::MatrixXd::Zero(1, kPoints), 0.0, 49.0), core::InputError);
    gsl_rng_free(rng);
}
