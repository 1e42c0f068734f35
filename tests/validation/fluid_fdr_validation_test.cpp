// SPDX-License-Identifier: MIT
/// The slower, tighter twin of tests/physics/fdr_fluid_test.cpp (CTest label validation; CI does
/// not run it): enough realisations for σ(T_eff)/T ≤ 3% on both routes, a 3σ bound with nothing
/// added, so a non-linear or discretisation bias of T_eff above ~9% fails. The numbers it prints
/// are the ones docs/validation.md quotes. Last measured (2 shared cores, 41 min): at rest T_eff/T =
/// 1.005 ± 0.024 (mobility) and 0.984 ± 0.025 (ISF), 2Tχ_k = 1 − F_s within 0.73 allowed
/// deviations, MSD f/(2T AD) = 1.0082 ± 0.0010 at 1e-8 s (which set the 1% time-step allowance);
/// sheared T_eff/T = 1.013 ± 0.028, within 0.92 allowed deviations; at 1000 sheared realisations
/// (2026-12-25, 549 s) 1.027 ± 0.023, within 0.67.
#include "interacting_fluid.hpp"

#include <gtest/gtest.h>

using namespace test::fluid;

namespace {

constexpr double kSigmas = 3.0;   ///< two-sided Gaussian bound
constexpr double kMaxError = 0.03;
// Sized so that the expected error is at most 0.8 of kMaxError (issue 27): a run whose error sits
// at its target fails the target by chance about half the time. σ ∝ 1/√R from the last measured
// errors: at rest 0.025 (ISF, the larger) at 960 realisations → 0.024 needs 1040; sheared 0.028 and
// 0.0301 at 640 (two runs) → 0.024 needs 1000.
constexpr Index kRealisationsAtRest = 1040;
constexpr Index kRealisationsSheared = 1000;

} // namespace

TEST(InteractingFluidValidation, MobilityAndIsfRoutesGiveTeffEqualsTWithinThreePercent)
{
    const FluidRun run = runFluid(201, 1.0, kRealisationsAtRest);
    const Measured teff = mobilityTemperature(run);
    EXPECT_NEAR(teff.value, 1.0, kSigmas * teff.error);
    EXPECT_LE(teff.error, kMaxError);
    for (const Index lag : {Index{5}, Index{50}, Index{200}, kLags}) {
        const Measured ratio = parametricRatio(run, lag);
        EXPECT_NEAR(ratio.value, 1.0, kSigmas * ratio.error + kDiscretisation) << "lag " << lag;
    }
    const double violation = isfViolation(run, kSigmas);
    std::cout << "  violation of 2T chi_k = 1 - F_s: " << violation << " allowed deviations (3 sigma)\n";
    EXPECT_LE(violation, 1.0);
    const Measured teffIsf = isfTemperature(run);
    EXPECT_NEAR(teffIsf.value, 1.0, kSigmas * teffIsf.error);
    EXPECT_LE(teffIsf.error, kMaxError);
}

TEST(InteractingFluidValidation, GentleShearKeepsTeffEqualsTWithinThreePercent)
{
    const FluidRun run = runFluid(204, 1.0, kRealisationsSheared, true, 3e4);
    const Measured teff = mobilityTemperature(run);
    EXPECT_NEAR(teff.value, 1.0, kSigmas * teff.error);
    EXPECT_LE(teff.error, kMaxError);
    const double violation = isfViolation(run, kSigmas);
    std::cout << "  violation of 2T chi_k = 1 - F_s: " << violation << " allowed deviations (3 sigma)\n";
    EXPECT_LE(violation, 1.0);
}
