// SPDX-License-Identifier: MIT
// The claims table's verdicts on made-up grids whose answer is known: T_eff flat in the rate with
// 5% errors is "reproduced", T_eff ∝ γ̇ is "refuted", T_eff with 80% errors decides nothing; equal
// species temperatures pass the zeroth law and a 2:1 split fails it; a pressure ∝ γ̇² (Bagnold, a
// fluid) refutes shear-jamming and a rate-independent one reproduces it.
#include "claims.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

study::Measured m(double value, double relativeError, const char* unit = "J")
{
    return {value, std::abs(value) * relativeError, unit, "made up"};
}

/// Four rates of one (friction, phi) with T_eff = c γ̇^slope and P = p γ̇^pressureSlope; the
/// values scatter by ±0.5 σ so that the fit has scatter but no bias.
study::StudyData grid(const std::string& friction, const std::string& phi, double slope, double relativeError,
                      double pressureSlope = 0.0, double smallOverLarge = 1.0)
{
    study::StudyData s;
    const double rates[] = {3e1, 1e2, 1e3, 1e4};
    const char* names[] = {"3e-5", "1e-4", "1e-3", "1e-2"};
    for (int k = 0; k < 4; ++k) {
        study::GridPoint p;
        p.friction = friction;
        p.phi = phi;
        p.rate = names[k];
        p.shearRate = {rates[k], 0.0, "1/s", ""};
        const double wiggle = 1.0 + 0.5 * relativeError * (k % 2 ? 1.0 : -1.0);
        const double t = 1e-6 * std::pow(rates[k] / 1e3, slope) * wiggle;
        p.effective = m(t, relativeError);
        p.effectiveLarge = m(t, relativeError);
        p.effectiveSmall = m(t * smallOverLarge, relativeError);
        p.pressure = m(1e7 * std::pow(rates[k] / 1e3, pressureSlope) * wiggle, 0.02, "Pa");
        p.diffusionLarge = m(1e-9, 0.05, "m^2/s");
        p.diffusionSmall = m(1.23e-9, 0.05, "m^2/s");
        p.largeDiameter = 1e-4;
        s.grid.push_back(p);
    }
    return s;
}

std::vector<study::Claim> rowsOf(const std::vector<study::Claim>& all, const std::string& start)
{
    std::vector<study::Claim> out;
    for (const auto& c : all)
        if (c.claim.rfind(start, 0) == 0) out.push_back(c);
    return out;
}

const char* kRate = "\"T_eff is independent";

TEST(Claims, FlatTeffWithSmallErrorsIsReproduced)
{
    const auto rows = rowsOf(study::evaluateClaims(grid("frictionless", "0.7251", 0.0, 0.05)), kRate);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].verdict, "reproduced") << rows[0].statistic;
}

TEST(Claims, TeffProportionalToTheRateIsRefuted)
{
    const auto rows = rowsOf(study::evaluateClaims(grid("frictional", "0.6623", 1.0, 0.05)), kRate);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].verdict, "refuted") << rows[0].statistic;
}

TEST(Claims, NoisyTeffDecidesNothing)
{
    const auto rows = rowsOf(study::evaluateClaims(grid("frictionless", "0.7251", 0.0, 0.8)), kRate);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].verdict, "inconclusive") << rows[0].statistic;
}

TEST(Claims, StatesOutsideTheClaimedRangeGetNoRateRow)
{
    // frictionless 0.6623 < 0.68: the claim says nothing there, so only the "no jammed state" row
    const auto rows = rowsOf(study::evaluateClaims(grid("frictionless", "0.6623", 1.0, 0.05)), kRate);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].verdict, "inconclusive");
    EXPECT_EQ(rows[0].statistic, "not in this study");
}

TEST(Claims, ZerothLawPassesForEqualSpeciesAndFailsForATwoToOneSplit)
{
    const char* law = "\"the zeroth law\"";
    EXPECT_EQ(rowsOf(study::evaluateClaims(grid("frictional", "0.6623", 0.0, 0.05, 0.0, 1.0)), law).at(0).verdict, "reproduced");
    EXPECT_EQ(rowsOf(study::evaluateClaims(grid("frictional", "0.6623", 0.0, 0.05, 0.0, 2.0)), law).at(0).verdict, "refuted");
}

TEST(Claims, BagnoldPressureRefutesShearJammingAndAFlatOneReproducesIt)
{
    const char* jam = "frictional φ = 0.6318 \"shear-jams\"";
    EXPECT_EQ(rowsOf(study::evaluateClaims(grid("frictional", "0.6318", 0.0, 0.05, 2.0)), jam).at(0).verdict, "refuted");
    EXPECT_EQ(rowsOf(study::evaluateClaims(grid("frictional", "0.6318", 0.0, 0.05, 0.0)), jam).at(0).verdict, "reproduced");
}

TEST(Claims, SpeciesDiffusionRatioAgainstThePaper)
{
    // D_s/D_l = 1.23 ± 6%: within 2σ of 1.233
    const auto rows = rowsOf(study::evaluateClaims(grid("frictional", "0.7251", 0.0, 0.05)), "D_s/D_l");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].verdict, "reproduced") << rows[0].statistic;
}

TEST(Claims, EveryRowHasAVerdictAndANumberOrAReason)
{
    for (const auto& c : study::evaluateClaims(grid("frictional", "0.6623", 0.0, 0.05))) {
        EXPECT_FALSE(c.verdict.empty()) << c.claim;
        EXPECT_FALSE(c.ours.empty()) << c.claim;
        EXPECT_FALSE(c.statistic.empty()) << c.claim;
    }
}

} // namespace
