// SPDX-License-Identifier: MIT
// The claims table's verdicts on made-up grids whose answer is known: T_eff flat in the rate with
// 5% errors is "reproduced", T_eff ∝ γ̇ is "refuted", T_eff with 80% errors decides nothing; equal
// species temperatures pass the zeroth law and a 2:1 split fails it, and with errors from 3 blocks
// it refutes equal species at its nominal 5%; a pressure ∝ γ̇² (Bagnold, a
// fluid) refutes shear-jamming and a rate-independent one reproduces it; a mobility whose probes
// change D_z decides nothing; T_K exponents are tested in their own regime (a power law still
// bending has not reached it), the viscosity's as a
// trend, the yield stress by the plateau of σ_xy; Holm's correction keeps a strong refutation and
// drops a marginal one; a D_z that is not a long-time slope decides nothing; the T_K rows report
// a second damping ratio's change of their exponent, and the jammed range skips a fluid state;
// the relaxation after the shear stops decides "no yield stress", by the share of packings that
// keep a residual stress where there are several; correlated block means widen
// an error by the AR(1) factor.
#include "claims.hpp"
#include "study_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
        // one probe run in linear response carrying the species' T_eff (the zeroth law's data)
        p.probes.push_back({"0.03", "1", m(1.0, 0.05, "1"), "linear", p.effectiveLarge, p.effectiveSmall, 8});
        p.linearProbes = 1;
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

/// A probe run's T_eff of one species as the mean of `blocks` block values of unit mean and
/// spread `spread`, with the standard error of those blocks (as shear_md's block errors).
study::Measured blockMean(std::mt19937& rng, int blocks, double spread)
{
    std::normal_distribution<double> block(1e-6, 1e-6 * spread);
    double sum = 0.0, sum2 = 0.0;
    for (int b = 0; b < blocks; ++b) {
        const double x = block(rng);
        sum += x;
        sum2 += x * x;
    }
    const double mean = sum / blocks, variance = (sum2 - blocks * mean * mean) / (blocks - 1);
    return {mean, std::sqrt(variance / blocks), "J", "made up"};
}

TEST(Claims, ZerothLawRefutesEqualSpeciesAtTheTestsLevelWithErrorsFromThreeBlocks)
{
    // Equal species, each run's errors from 3 blocks (the frictional runs of the claims study),
    // six runs at each of four points: the test must refute about 5% of such studies, not more.
    // Pooling each point's runs by an inverse-variance mean first (the weights as noisy as the
    // errors) refuted far more often.
    std::mt19937 rng(2026);
    const int studies = 400;
    int refuted = 0;
    for (int k = 0; k < studies; ++k) {
        study::StudyData s = grid("frictional", "0.6623", 0.0, 0.05);
        for (auto& p : s.grid) {
            p.probes.clear();
            for (int run = 0; run < 6; ++run)
                p.probes.push_back({"0.03", std::to_string(run), m(1.0, 0.05, "1"), "linear", blockMean(rng, 3, 0.2),
                                    blockMean(rng, 3, 0.2), 3});
        }
        refuted += rowsOf(study::evaluateClaims(s), "\"the zeroth law\"").at(0).verdict == "refuted";
    }
    // binomial: 5% of 400 = 20 ± 4.4; at most 20 + 3σ. Welch's dof errs on the safe side (9 of 400
    // when written), but a test that never refutes tests nothing (blocks − 1 dof alone: 0 of 400).
    EXPECT_LE(refuted, 33) << refuted << " of " << studies;
    EXPECT_GE(refuted, 4) << refuted << " of " << studies;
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

/// Frictional states at three φ whose T_K ∝ γ̇^low over the three slowest rates and ∝ γ̇^high
/// from the third to the fourth, with T_K/(γ̇ d)² at the fastest rate `spread`-fold apart across φ.
study::StudyData kineticGrid(double low, double high, double spread)
{
    study::StudyData s;
    const double rates[] = {3e1, 1e2, 1e3, 1e4};
    const char* names[] = {"3e-5", "1e-4", "1e-3", "1e-2"};
    const char* phis[] = {"0.6428", "0.6623", "0.7251"};
    for (int f = 0; f < 3; ++f) {
        const double atTop = 1e-10 * std::pow(spread, f / 2.0);
        for (int k = 0; k < 4; ++k) {
            study::GridPoint p;
            p.friction = "frictional";
            p.phi = phis[f];
            p.rate = names[k];
            p.shearRate = {rates[k], 0.0, "1/s", ""};
            p.largeDiameter = 1e-4;
            const double tk = k == 3 ? atTop : atTop * std::pow(rates[3] / rates[2], -high) * std::pow(rates[k] / rates[2], low);
            p.kineticAll = m(tk, 0.02);
            p.stress = m(1e6, 0.02, "Pa");
            s.grid.push_back(p);
        }
    }
    return s;
}

TEST(Claims, KineticExponentsAreTestedInTheirOwnRegimeAndOnlyWithFriction)
{
    // 0.8 at the slow end and 1.26 at the top, T_K at the top the same for every φ: both reproduced
    const auto both = study::evaluateClaims(kineticGrid(0.8, 1.26, 1.0));
    const auto high = rowsOf(both, "T_K ∝ γ̇^1.26"), jammed = rowsOf(both, "T_K exponent 0.61-1.01");
    ASSERT_EQ(high.size(), 3u);
    ASSERT_EQ(jammed.size(), 3u);
    for (const auto& c : high) EXPECT_EQ(c.verdict, "reproduced") << c.ours << " " << c.statistic;
    for (const auto& c : jammed) EXPECT_EQ(c.verdict, "reproduced") << c.ours << " " << c.statistic;
    // 1.9 at the slow end: outside the range, refuted
    for (const auto& c : rowsOf(study::evaluateClaims(kineticGrid(1.9, 1.26, 1.0)), "T_K exponent 0.61-1.01"))
        EXPECT_EQ(c.verdict, "refuted") << c.ours;
    // T_K at the top still 20x apart across φ: the high-rate regime is not reached
    for (const auto& c : rowsOf(study::evaluateClaims(kineticGrid(0.8, 1.26, 20.0)), "T_K ∝ γ̇^1.26")) {
        EXPECT_EQ(c.verdict, "inconclusive");
        EXPECT_NE(c.statistic.find("high-rate regime"), std::string::npos) << c.statistic;
    }
    // 1.9 at the slow end, but 1.4 between the two slowest rates (the third claims run's shape):
    // still bending, so not yet the low-rate regime
    study::StudyData bending = kineticGrid(1.9, 1.26, 1.0);
    for (auto& p : bending.grid)
        if (p.rate == std::string("3e-5")) p.kineticAll = m(p.kineticAll.value * std::pow(1e2 / 3e1, 0.5), 0.02);
    for (const auto& c : rowsOf(study::evaluateClaims(bending), "T_K exponent 0.61-1.01")) {
        EXPECT_EQ(c.verdict, "inconclusive") << c.statistic;
        EXPECT_NE(c.statistic.find("low-rate regime is not reached"), std::string::npos) << c.statistic;
    }
    // frictionless states get no row of the frictional claims
    EXPECT_TRUE(rowsOf(study::evaluateClaims(grid("frictionless", "0.7251", 0.0, 0.05)), "T_K exponent 0.61-1.01").empty());
}

study::StudyData viscosityFlows(const std::vector<double>& exponents)
{
    study::StudyData s;
    const char* phis[] = {"0.6318", "0.6428", "0.6623", "0.7251"};
    for (std::size_t k = 0; k < exponents.size(); ++k) {
        study::FlowFit f;
        f.friction = "frictionless";
        f.phi = phis[k];
        f.viscosityExponent = {exponents[k], 0.05, "1", ""};
        s.flows.push_back(f);
    }
    return s;
}

TEST(Claims, TheViscosityClaimIsATrendAcrossPhi)
{
    // the measured sequence: falls monotonically, past -1 at the densest; the trend is the claim
    const char* claim = "the exponent of η/T_K^½";
    const auto falls = rowsOf(study::evaluateClaims(viscosityFlows({-0.59, -1.01, -1.17, -1.26})), claim);
    ASSERT_EQ(falls.size(), 1u);
    EXPECT_EQ(falls[0].verdict, "reproduced") << falls[0].statistic;
    EXPECT_EQ(rowsOf(study::evaluateClaims(viscosityFlows({-1.26, -1.17, -1.01, -0.59})), claim).at(0).verdict, "refuted");
    EXPECT_EQ(rowsOf(study::evaluateClaims(viscosityFlows({-1.0, -1.02, -0.98, -1.0})), claim).at(0).verdict, "inconclusive");
}

/// One (friction, φ) with σ_xy ∝ γ̇^slope over four rates and a Herschel–Bulkley fit that failed.
study::StudyData stressGrid(const std::string& friction, const std::string& phi, double slope)
{
    study::StudyData s = grid(friction, phi, 0.0, 0.05);
    for (auto& p : s.grid) p.stress = m(5e7 * std::pow(p.shearRate.value / 1e3, slope), 0.05, "Pa");
    study::FlowFit f;
    f.friction = friction;
    f.phi = phi;
    f.yieldStress = {NAN, NAN, "Pa", ""};
    s.flows.push_back(f);
    return s;
}

TEST(Claims, TheYieldStressIsReadFromThePlateauWhereTheFitFails)
{
    const char* hb = "Herschel-Bulkley";
    EXPECT_EQ(rowsOf(study::evaluateClaims(stressGrid("frictional", "0.6623", 0.02)), hb).at(0).verdict, "reproduced");
    EXPECT_EQ(rowsOf(study::evaluateClaims(stressGrid("frictional", "0.6623", 1.0)), hb).at(0).verdict, "refuted");
    // a fit that "converged" to a degenerate exponent is read by the plateau too
    study::StudyData degenerate = stressGrid("frictional", "0.6623", 1.0);
    degenerate.flows[0].yieldStress = {6.66e7, 2e6, "Pa", ""};
    degenerate.flows[0].exponent = {14.0, 6.1e13, "1", ""};
    const auto row = rowsOf(study::evaluateClaims(degenerate), hb).at(0);
    EXPECT_EQ(row.verdict, "refuted") << row.statistic; // σ ∝ γ̇: no plateau, whatever σ_0 the degenerate fit gives
    EXPECT_NE(row.statistic.find("degenerate"), std::string::npos) << row.statistic;
    // at frictionless 0.6428 the claim is the absence of a plateau
    const char* none = "frictionless φ = 0.6428";
    EXPECT_EQ(rowsOf(study::evaluateClaims(stressGrid("frictionless", "0.6428", 1.0)), none).at(0).verdict, "reproduced");
    EXPECT_EQ(rowsOf(study::evaluateClaims(stressGrid("frictionless", "0.6428", 0.02)), none).at(0).verdict, "refuted");
}

TEST(Claims, AMobilityWithoutALinearProbeDecidesNothing)
{
    study::StudyData s = grid("frictionless", "0.6318", 0.0, 0.05);
    for (auto& p : s.grid) {
        p.mobilitySmall = m(1.64, 0.05, "s/kg"); // 1.64 against 1.27: refuted, were the probes linear
        p.mobilityLarge = m(1.0, 0.05, "s/kg");
        p.probes = {{"0.01", "1", {16.0, 2.0, "1", ""}, "non-linear"}, {"0.03", "1", {114.0, 20.0, "1", ""}, "non-linear"}};
        p.linearProbes = 0;
    }
    const auto row = rowsOf(study::evaluateClaims(s), "χ_s/χ_l").at(0);
    EXPECT_EQ(row.verdict, "inconclusive");
    EXPECT_NE(row.statistic.find("linear response"), std::string::npos) << row.statistic;
    s.grid.front().linearProbes = 2;
    for (auto& p : s.grid) p.linearProbes = 2;
    EXPECT_EQ(rowsOf(study::evaluateClaims(s), "χ_s/χ_l").at(0).verdict, "refuted");
}

TEST(Claims, LinearResponseNeedsTheDiffusionUnchangedAndKnown)
{
    EXPECT_EQ(study::linearResponse({1.05, 0.05, "1", ""}), "linear");
    EXPECT_EQ(study::linearResponse({0.85, 0.1, "1", ""}), "linear");
    EXPECT_EQ(study::linearResponse({16.0, 2.0, "1", ""}), "non-linear");
    EXPECT_EQ(study::linearResponse({1.3, 0.05, "1", ""}), "non-linear");
    EXPECT_EQ(study::linearResponse({1.1, 0.5, "1", ""}), "not established");
    EXPECT_EQ(study::linearResponse({NAN, NAN, "1", ""}), "not established");
}

TEST(Claims, TheDiffusiveRegimeNeedsTheCageLeftAndAStableSlope)
{
    const double d = 1e-4; // d_L [m]
    const study::Measured D{1e-9, 1e-10, "m2 s-1", ""};
    // MSD 0.05 d² at the window's start, the slope the same from a longer window: diffusive
    EXPECT_EQ(study::diffusiveRegime({0.05 * d * d, 0.0, "m2", ""}, d, D, {1.05e-9, 1e-10, "m2 s-1", ""}), "diffusive");
    // MSD 10⁻⁴ d² (the first study's slowest runs): sub-diffusive, and it says why
    const std::string cage = study::diffusiveRegime({1e-4 * d * d, 0.0, "m2", ""}, d, D, {1.05e-9, 1e-10, "m2 s-1", ""});
    EXPECT_EQ(cage.rfind("sub-diffusive", 0), 0u) << cage;
    EXPECT_NE(cage.find("d_L^2"), std::string::npos) << cage;
    // the cage left but the slope 40% higher from the longer window: still bending
    const std::string bend = study::diffusiveRegime({0.05 * d * d, 0.0, "m2", ""}, d, D, {1.4e-9, 1e-10, "m2 s-1", ""});
    EXPECT_NE(bend.find("longer window"), std::string::npos) << bend;
    // a run without the datasets (before the check existed)
    EXPECT_EQ(study::diffusiveRegime({NAN, NAN, "", ""}, d, D, {NAN, NAN, "", ""}), "not checked");
}

TEST(Claims, ASubDiffusivePointDecidesNothing)
{
    study::StudyData s = grid("frictional", "0.7251", 0.0, 0.05);
    EXPECT_EQ(rowsOf(study::evaluateClaims(s), "D_s/D_l").at(0).verdict, "reproduced");
    for (auto& p : s.grid) p.regime = "sub-diffusive (MSD_z at the window's start 0.0001 d_L^2, below 0.01)";
    const auto row = rowsOf(study::evaluateClaims(s), "D_s/D_l").at(0);
    EXPECT_EQ(row.verdict, "inconclusive");
    EXPECT_NE(row.statistic.find("long-time slope"), std::string::npos) << row.statistic;
    EXPECT_EQ(rowsOf(study::evaluateClaims(s), "\"the zeroth law\"").at(0).verdict, "inconclusive");
}

TEST(Claims, TheDegreesOfFreedomComeFromTheRowsOwnRuns)
{
    // D_s/D_l = 1.233 + 2.6σ: beyond t(7 dof) = 2.36, within t(3 dof) = 3.18
    study::StudyData s = grid("frictional", "0.7251", 0.0, 0.05);
    for (auto& p : s.grid) {
        p.diffusionLarge = m(1e-9, 0.01, "m^2/s");
        p.diffusionSmall = {1.233e-9 * 1.1, 0.0, "m^2/s", ""};
        const double ratio = 1.233 * 1.1, error = (ratio - 1.233) / 2.6;
        p.diffusionSmall.error = std::sqrt(std::pow(error / ratio, 2) - 1e-4) * p.diffusionSmall.value;
    }
    EXPECT_EQ(rowsOf(study::evaluateClaims(s), "D_s/D_l").at(0).verdict, "refuted");
    // 4 blocks at the row's point (the fastest rate): t with 3 dof
    s.grid.back().errorBlocks = 4;
    const auto row = rowsOf(study::evaluateClaims(s), "D_s/D_l").at(0);
    EXPECT_EQ(row.verdict, "reproduced") << row.statistic;
    EXPECT_NE(row.statistic.find("3 dof"), std::string::npos) << row.statistic;
    // fewer blocks at another point do not change this row's test
    s.grid.front().errorBlocks = 2;
    EXPECT_NE(rowsOf(study::evaluateClaims(s), "D_s/D_l").at(0).statistic.find("3 dof"), std::string::npos);
}

TEST(Claims, TheKineticRowsCarryTheDampingsChangeOfTheirExponent)
{
    // the second damping ratio's T_K: 0.3 steeper in both regimes at φ = 0.6623 (all four rates)
    study::StudyData s = kineticGrid(0.8, 1.26, 1.0);
    const study::StudyData steeper = kineticGrid(1.1, 1.56, 1.0);
    for (const auto& p : steeper.grid)
        if (p.phi == "0.6623") s.damping.push_back({p.friction, p.phi, p.rate, "0.05", p.shearRate, p.kineticAll});
    const auto rows = study::evaluateClaims(s);
    for (const auto& c : rowsOf(rows, "T_K ∝ γ̇^1.26")) {
        const bool here = c.runs.find("0.6623") != std::string::npos;
        EXPECT_NE(c.statistic.find(here ? "at ζ = 0.05: 1.56" : "not run at this φ; at φ = 0.6623 at ζ = 0.05: 1.56"), std::string::npos)
            << c.statistic;
        EXPECT_NE(c.statistic.find("a change of 0.3"), std::string::npos) << c.statistic;
    }
    for (const auto& c : rowsOf(rows, "T_K exponent 0.61-1.01")) EXPECT_NE(c.statistic.find("a change of 0.3"), std::string::npos) << c.statistic;
    // without damping runs the rows say it was not measured
    for (const auto& c : rowsOf(study::evaluateClaims(kineticGrid(0.8, 1.26, 1.0)), "T_K"))
        EXPECT_NE(c.statistic.find("not measured"), std::string::npos) << c.statistic;
}

TEST(Claims, TheJammedRangeOfTKIsNotAppliedToAFluidState)
{
    // P ∝ γ̇² (Bagnold): a fluid under shear, so the jammed states' range does not apply
    study::StudyData s = kineticGrid(0.8, 1.26, 1.0);
    for (auto& p : s.grid) p.pressure = m(1e7 * std::pow(p.shearRate.value / 1e3, p.phi == "0.6428" ? 2.0 : 0.0), 0.02, "Pa");
    for (const auto& c : rowsOf(study::evaluateClaims(s), "T_K exponent 0.61-1.01")) {
        const bool fluid = c.runs.find("0.6428") != std::string::npos;
        EXPECT_EQ(c.verdict, fluid ? "not applicable" : "reproduced") << c.runs << " " << c.statistic;
        EXPECT_TRUE(std::isnan(c.pValue) || !fluid);
    }
}

TEST(Claims, TheRelaxationAfterTheShearStopsDecidesNoYieldStress)
{
    const char* claim = "frictionless φ = 0.6428: σ_xy relaxes to 0";
    const auto with = [&](double relaxedStress, bool unjammed, bool converged) {
        study::StudyData s = stressGrid("frictionless", "0.6428", 1.0);
        study::Relaxation x{"frictionless", "0.6428", "1e-4", m(2e5, 0.05, "Pa"), m(2e6, 0.05, "Pa"),
                            {relaxedStress, 0.0, "Pa", ""}, {unjammed ? 0.0 : 1e5, 0.0, "Pa", ""}, unjammed, converged, 1e-3};
        s.relaxations.push_back(x);
        s.relaxations.push_back({"frictionless", "0.6623", "1e-4", m(2e6, 0.05, "Pa"), m(3e7, 0.05, "Pa"), {3e5, 0.0, "Pa", ""},
                                 {2e7, 0.0, "Pa", ""}, false, true, 1e-3});
        return rowsOf(study::evaluateClaims(s), claim);
    };
    const auto unjammed = with(0.0, true, true);
    ASSERT_EQ(unjammed.size(), 1u);
    EXPECT_EQ(unjammed[0].verdict, "reproduced") << unjammed[0].statistic;
    EXPECT_NE(unjammed[0].statistic.find("control, frictionless φ = 0.6623"), std::string::npos) << unjammed[0].statistic;
    EXPECT_TRUE(std::isnan(unjammed[0].pValue)); // one packing: no test to count
    EXPECT_EQ(with(1e3, false, true).at(0).verdict, "reproduced");   // 0.5% of the sheared stress is left
    EXPECT_EQ(with(3e4, false, true).at(0).verdict, "refuted");      // 15% left, stationary: a residual stress
    EXPECT_EQ(with(3e4, false, false).at(0).verdict, "inconclusive"); // not stationary
    // no relaxation run: the row says so
    const auto none = rowsOf(study::evaluateClaims(stressGrid("frictionless", "0.6428", 1.0)), claim);
    ASSERT_EQ(none.size(), 1u);
    EXPECT_EQ(none[0].verdict, "inconclusive");
}

TEST(Claims, TheShareOfPackingsThatKeepAResidualStressIsTheStatistic)
{
    // five packings at 0.6428: k of them keep 15% of the sheared σ_xy, the rest relax to 0.5%
    const char* claim = "frictionless φ = 0.6428: σ_xy relaxes to 0";
    const auto with = [&](int kept) {
        study::StudyData s = stressGrid("frictionless", "0.6428", 1.0);
        for (int k = 0; k < 5; ++k)
            s.relaxations.push_back({"frictionless", "0.6428", "1e-4", m(2e5, 0.05, "Pa"), m(2e6, 0.05, "Pa"),
                                     {k < kept ? 3e4 : 1e3, 0.0, "Pa", ""}, {1e5, 0.0, "Pa", ""}, false, true, 1e-3,
                                     std::to_string(k + 1)});
        return rowsOf(study::evaluateClaims(s), claim).at(0);
    };
    const auto all = with(5);
    EXPECT_EQ(all.verdict, "refuted") << all.statistic;
    EXPECT_NEAR(all.pValue, 1.0 / 32.0, 1e-12); // 5 of 5 with probability 2^-5 if half kept one
    EXPECT_NE(all.ours.find("0 of 5 packings relaxed"), std::string::npos) << all.ours;
    EXPECT_EQ(with(0).verdict, "reproduced") << with(0).statistic;
    EXPECT_NEAR(with(0).pValue, 1.0, 1e-12);
    EXPECT_EQ(with(4).verdict, "inconclusive") << with(4).statistic; // P(4 or more of 5) = 6/32
    EXPECT_EQ(with(1).verdict, "inconclusive") << with(1).statistic;
}

TEST(Claims, CorrelatedBlockMeansWidenTheErrorByTheAr1Factor)
{
    const study::Measured x{1.0, 0.1, "J", ""};
    std::string note;
    // r1 = 0.8 of 9 blocks (standard error 1/3): significant, error x sqrt(1.8/0.2) = 3
    EXPECT_NEAR(study::widenForCorrelatedBlocks(x, {0.8, 1.0 / 3.0, "1", ""}, note).error, 0.3, 1e-12);
    EXPECT_NE(note.find("of 9 blocks"), std::string::npos) << note;
    // r1 = 0.3 of 9 blocks: within 1.645/3 = 0.55 of 0, the error stands; so does a negative r1
    note.clear();
    EXPECT_EQ(study::widenForCorrelatedBlocks(x, {0.3, 1.0 / 3.0, "1", ""}, note).error, 0.1);
    EXPECT_EQ(study::widenForCorrelatedBlocks(x, {-0.8, 1.0 / 3.0, "1", ""}, note).error, 0.1);
    EXPECT_EQ(study::widenForCorrelatedBlocks(x, {NAN, NAN, "1", ""}, note).error, 0.1);
    EXPECT_TRUE(note.empty());
}

TEST(Claims, AStartUpNotOverIsFlaggedOnlyWhenBothSignificantAndLarge)
{
    const auto check = [](double deviation, double error) {
        return study::stationarity({{"sigma_xy", {1e6, 2e4, "Pa", ""}, {deviation, error, "Pa", ""}}});
    };
    EXPECT_EQ(check(2e5, 2e4), "not stationary (sigma_xy: first block − the others = 20% of the mean, 10 σ)");
    EXPECT_EQ(check(2e5, 1e5), "stationary");  // 2 σ: within the noise of 8 blocks
    EXPECT_EQ(check(3e4, 5e3), "stationary");  // 6 σ but 3% of the mean: moves no verdict
    EXPECT_EQ(check(NAN, NAN), "not checked"); // runs that predate the check
}

TEST(Claims, HolmKeepsAStrongRefutationAndDropsAMarginalOne)
{
    // three tests (p = 0.001, 0.03, 0.2) and an untested row: 0.001 <= 0.05/3 stays refuted,
    // 0.03 > 0.05/2 does not survive, the rest keep their verdicts
    std::vector<study::Claim> rows(4);
    rows[0].verdict = "refuted", rows[0].pValue = 0.03;
    rows[1].verdict = "refuted", rows[1].pValue = 0.001;
    rows[2].verdict = "reproduced", rows[2].pValue = 0.2;
    rows[3].verdict = "inconclusive";
    study::adjustForMultipleTests(rows);
    EXPECT_EQ(rows[0].adjusted, "not refuted after Holm");
    EXPECT_EQ(rows[1].adjusted, "refuted");
    EXPECT_EQ(rows[2].adjusted, "reproduced");
    EXPECT_EQ(rows[3].adjusted, "inconclusive");
}

} // namespace
