// SPDX-License-Identifier: MIT
/// The slower, tighter twin of ReplicaExchange.CanonicalOccupationOfTwoBasins (CTest label
/// `validation`, not run by CI): 20× the steps (σ ≈ 4.5× smaller), three seeds.
#include "two_basin_check.hpp"

#include <gtest/gtest.h>

#include <iostream>

TEST(ReplicaExchangeValidation, CanonicalOccupationOfTwoBasinsMatchesTheBoltzmannRatioTightly)
{
    constexpr double kSigmas = 3.0; // per seed; three seeds, so ~0.8% false alarms in all
    for (std::uint64_t seed : {101u, 102u, 103u}) {
        const test::TwoBasinResult r = test::runTwoBasins(40'000'000, seed);
        std::cout << "seed " << seed << ": exact " << r.exact << ", replica exchange " << r.exchange << " +- " << r.exchangeError
                  << " (" << r.roundTrips << " round trips), plain Langevin " << r.plain << "\n";
        ASSERT_TRUE(r.exchangePlateau);
        EXPECT_NEAR(r.exchange, r.exact, kSigmas * r.exchangeError) << "seed " << seed;
        EXPECT_LT(r.exchangeError, 0.02 * r.exact) << "power: a 6% error must fail";
        EXPECT_EQ(r.plainCrossings, 0);
    }
}
