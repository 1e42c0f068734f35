// SPDX-License-Identifier: MIT
/// The two-protocol convergence test on synthetic ladders whose temperatures are correlated
/// within a trunk (a trunk-level offset plus per-T noise): detection of a shift at one T and of a
/// uniform drift, the false-alarm rate without a shift, and the old Stouffer statistic's excess.
#include "convergence.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

namespace {

using compare::ProtocolTest;
using compare::ProtocolTestSettings;
using compare::TrunkTable;

constexpr double kRoundoff = 1e-12; // closed-form means and errors of a few numbers
constexpr int kTemperatures = 7;    // the shipped cooling ladders' rungs
// Repetitions for the rates; a rate p has the binomial error √(p(1−p)/n), and the bounds below
// are 3 of those (a correct statistic fails one of them with probability ~0.3%; the seeds are fixed).
constexpr int kRepetitions = 500;
constexpr double kBinomialSigmas = 3.0;
constexpr std::size_t kReplicas = 199; // p resolution 1/200, 10× finer than α; a Monte Carlo p is valid at any count

using Rng = std::unique_ptr<gsl_rng, void (*)(gsl_rng*)>;

Rng makeRng(unsigned long seed)
{
    Rng r(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(r.get(), seed);
    return r;
}

/// Trunks with value μ_j + shift_j + a_k + e_kj: a_k ~ N(0, offset²) per trunk (the correlation
/// between its temperatures: ρ = offset²/(offset² + noise²)), e_kj ~ N(0, noise²).
TrunkTable trunks(gsl_rng* rng, int count, double offset, double noise, const std::vector<double>& shift)
{
    TrunkTable t;
    for (int k = 0; k < count; ++k) {
        const double a = gsl_ran_gaussian(rng, offset);
        std::vector<double> row;
        for (int j = 0; j < kTemperatures; ++j) row.push_back(1.0 + 0.1 * j + shift[j] + a + gsl_ran_gaussian(rng, noise));
        t.values.push_back(std::move(row));
    }
    return t;
}

std::vector<double> grid()
{
    std::vector<double> t;
    for (int j = 0; j < kTemperatures; ++j) t.push_back(std::pow(10.0, 0.5 * j - 1.0));
    return t;
}

/// The rates of one synthetic scenario over kRepetitions.
struct Rates {
    double global = 0.0;          ///< global p ≤ α
    double rule = 0.0;            ///< the per-T rule fails somewhere
    double ruleAt = 0.0;          ///< the per-T rule fails at `watch`
    double stouffer = 0.0;        ///< |Σz/√n| > 1.96 (the old check)
    double globalOnly = 0.0;      ///< global p ≤ α while every |z| ≤ 2
    double predictedRule = 0.0;   ///< mean of the resampled ruleFalseAlarm at all 7 T
    std::vector<double> predictedRuleByCount; ///< mean ruleFalseAlarm[m−1]
    std::vector<double> predictedIndependent; ///< mean ruleFalseAlarmIfIndependent[m−1]
};

struct Scenario {
    int trunksA = 10, trunksB = 10;
    double offset = 1.0, noise = 0.5; // ρ = 0.8
    double spreadB = 1.0;             // protocol b's offset and noise scaled by this
    std::vector<double> shiftInSigma = std::vector<double>(kTemperatures, 0.0); ///< in units of the true SE of d
    int watch = 0;
    compare::Resampling resampling = compare::Resampling::Permutation;
    unsigned long seed = 1;
};

Rates run(const Scenario& s)
{
    Rng rng = makeRng(s.seed);
    const double sdA2 = s.offset * s.offset + s.noise * s.noise;
    const double sdB2 = sdA2 * s.spreadB * s.spreadB;
    const double trueError = std::sqrt(sdA2 / s.trunksA + sdB2 / s.trunksB);
    std::vector<double> shift, none(kTemperatures, 0.0);
    for (double x : s.shiftInSigma) shift.push_back(x * trueError);
    Rates r;
    r.predictedRuleByCount.assign(kTemperatures, 0.0);
    r.predictedIndependent.assign(kTemperatures, 0.0);
    ProtocolTestSettings settings;
    settings.replicas = kReplicas;
    settings.resampling = s.resampling;
    for (int i = 0; i < kRepetitions; ++i) {
        const TrunkTable a = trunks(rng.get(), s.trunksA, s.offset, s.noise, shift);
        const TrunkTable b = trunks(rng.get(), s.trunksB, s.offset * s.spreadB, s.noise * s.spreadB, none);
        settings.seed = 1000 + static_cast<std::uint64_t>(i);
        const ProtocolTest t = compare::testProtocols(grid(), a, b, settings);
        const bool global = !t.globalPass;
        r.global += global ? 1 : 0;
        r.rule += t.allWithin ? 0 : 1;
        r.ruleAt += t.shifts[static_cast<std::size_t>(s.watch)].within ? 0 : 1;
        r.stouffer += std::abs(t.stoufferZ) > 1.959964 ? 1 : 0;
        r.globalOnly += global && t.allWithin ? 1 : 0;
        for (int m = 0; m < kTemperatures; ++m) {
            r.predictedRuleByCount[m] += t.ruleFalseAlarm[m] / kRepetitions;
            r.predictedIndependent[m] += t.ruleFalseAlarmIfIndependent[m] / kRepetitions;
        }
    }
    for (double* x : {&r.global, &r.rule, &r.ruleAt, &r.stouffer, &r.globalOnly}) *x /= kRepetitions;
    r.predictedRule = r.predictedRuleByCount.back();
    return r;
}

double binomialBound(double p) { return kBinomialSigmas * std::sqrt(p * (1.0 - p) / kRepetitions); }

void print(const char* name, const Rates& r)
{
    std::cout << name << ": global " << r.global << ", rule " << r.rule << " (at the watched T " << r.ruleAt << "), Stouffer "
              << r.stouffer << ", global only " << r.globalOnly << "; rule's resampled false alarm by number of T:";
    for (std::size_t m = 0; m < r.predictedRuleByCount.size(); ++m)
        std::cout << " " << r.predictedRuleByCount[m] << " (indep. " << r.predictedIndependent[m] << ")";
    std::cout << "\n";
}

} // namespace

TEST(ConvergenceTest, PerTemperatureDifferenceAndErrorFromTheTrunkScatter)
{
    const double nan = std::nan("");
    // a: three trunks, the third misses T 1; b: two trunks.
    const TrunkTable a{{{1.0, 2.0}, {3.0, 6.0}, {5.0, nan}}};
    const TrunkTable b{{{0.0, 1.0}, {2.0, 1.0}}};
    const ProtocolTest t = compare::testProtocols(std::vector<double>{1.0, 2.0}, a, b, ProtocolTestSettings{});
    ASSERT_EQ(t.shifts.size(), 2u);
    // T 0: a = {1,3,5}: mean 3, SE 2/√3; b = {0,2}: mean 1, SE 1; z = 2/√(4/3 + 1).
    EXPECT_NEAR(t.shifts[0].difference, 2.0, kRoundoff);
    EXPECT_NEAR(t.shifts[0].standardError, std::sqrt(4.0 / 3.0 + 1.0), kRoundoff);
    EXPECT_NEAR(t.shifts[0].z, 2.0 / std::sqrt(7.0 / 3.0), kRoundoff);
    EXPECT_EQ(t.shifts[0].trunksA, 3);
    // T 1: a = {2,6}: mean 4, SE 2; b = {1,1}: SE 0; z = 3/2 → within 2σ.
    EXPECT_EQ(t.shifts[1].trunksA, 2);
    EXPECT_NEAR(t.shifts[1].z, 1.5, kRoundoff);
    EXPECT_TRUE(t.shifts[1].within);
    EXPECT_TRUE(t.complete);
    EXPECT_NEAR(t.sumZ, 2.0 / std::sqrt(7.0 / 3.0) + 1.5, kRoundoff);
    EXPECT_NEAR(t.stoufferZ, t.sumZ / std::sqrt(2.0), kRoundoff);
    EXPECT_EQ(t.ruleFalseAlarm.size(), 2u);
    EXPECT_LE(t.ruleFalseAlarm[0], t.ruleFalseAlarm[1]); // more T: more chances to exceed 2σ
}

TEST(ConvergenceTest, TemperatureWithOneTrunkIsUntestedAndRowsMustMatchTheGrid)
{
    const double nan = std::nan("");
    const TrunkTable a{{{1.0, 2.0}, {3.0, nan}}};
    const TrunkTable b{{{0.0, 1.0}, {2.0, 1.5}}};
    const ProtocolTest t = compare::testProtocols(std::vector<double>{1.0, 2.0}, a, b, ProtocolTestSettings{});
    EXPECT_FALSE(t.shifts[1].testable);
    EXPECT_FALSE(t.complete);
    EXPECT_FALSE(t.allWithin); // "within 2σ at every T" cannot hold where there is no σ
    EXPECT_EQ(t.testable, 1);
    const TrunkTable shortRow{{{1.0}}};
    EXPECT_THROW(compare::testProtocols(std::vector<double>{1.0, 2.0}, shortRow, b, ProtocolTestSettings{}), core::InputError);
}

TEST(ConvergenceTest, IdenticalProtocolsAgreeWithPValueOne)
{
    Rng rng = makeRng(3);
    const TrunkTable a = trunks(rng.get(), 4, 1.0, 0.5, std::vector<double>(kTemperatures, 0.0));
    const ProtocolTest t = compare::testProtocols(grid(), a, a, ProtocolTestSettings{});
    EXPECT_TRUE(t.allWithin);
    EXPECT_EQ(t.maxAbsZ, 0.0);
    EXPECT_EQ(t.pValue, 1.0);
}

// (a) A 3σ shift at one T: z there is ≈ N(3, 1), so the per-T rule flags that T with probability
// P(|z| > 2) ≈ 0.84 (less with the estimated SE's heavier tails); ≥ 0.70 is 3.5 binomial σ below.
TEST(ConvergenceTest, ThreeSigmaShiftAtOneTemperatureIsDetected)
{
    Scenario s;
    s.shiftInSigma[3] = 3.0;
    s.watch = 3;
    s.seed = 11;
    const Rates r = run(s);
    print("3 sigma at one T", r);
    EXPECT_GE(r.ruleAt, 0.70) << "the per-T rule flags the shifted T";
    // The global statistic pays for looking at 7 T and for the sum; it still detects it in most
    // repetitions, far above its 5% false-alarm rate.
    EXPECT_GE(r.global, 0.40);
}

// (b) A drift of 1.2 σ at every T (ρ = 0.2): no single T resolves it (each z ≈ N(1.2, 1)), but
// Σz = 8.4 against its sd √(7 + 42·0.2) = 3.9 does: ≈ 2.1σ, detected in about half of the
// repetitions (≥ 0.35 is 3σ below 0.5), 7× its false-alarm rate. (The per-T rule fails here
// too, 78% of the time, but it also fails 33% of the time with no drift: 2.3×.)
TEST(ConvergenceTest, UniformSmallShiftIsDetectedByTheGlobalStatistic)
{
    Scenario s;
    s.offset = 0.5;
    s.noise = 1.0;
    s.shiftInSigma.assign(kTemperatures, 1.2);
    s.seed = 12;
    const Rates r = run(s);
    print("uniform 1.2 sigma", r);
    EXPECT_GE(r.global, 0.35);
    EXPECT_GE(r.global, 5.0 * 0.05) << "well above the global false-alarm rate";
}

// (c) No shift, 10 trunks per protocol, ρ = 0.8: the global statistic rejects at α = 5% within
// binomial error, and the per-T rule fails as often as its resampled false-alarm rate predicts.
TEST(ConvergenceTest, NoShiftIsDetectedAtTheNominalRate)
{
    Scenario s;
    s.seed = 13;
    const Rates r = run(s);
    print("no shift, 10+10 trunks", r);
    EXPECT_NEAR(r.global, 0.05, binomialBound(0.05));
    EXPECT_NEAR(r.rule, r.predictedRule, binomialBound(r.predictedRule));
    // The rule's false-alarm rate grows with the number of T, slower than for independent T.
    for (int m = 1; m < kTemperatures; ++m) EXPECT_GE(r.predictedRuleByCount[m], r.predictedRuleByCount[m - 1]);
    EXPECT_LT(r.predictedRuleByCount.back(), r.predictedIndependent.back());
}

// (c) with the shipped ladders' 4 trunks per protocol: the permutation has C(8,4)/2 = 35 distinct
// splits (a split and its mirror give the same |statistics|), so the attained rate of "p ≤ 5%"
// is 1/35 = 2.9%, never more than α.
TEST(ConvergenceTest, NoShiftWithFourTrunksIsDetectedAtMostAtTheNominalRate)
{
    Scenario s;
    s.trunksA = s.trunksB = 4;
    s.seed = 14;
    const Rates r = run(s);
    print("no shift, 4+4 trunks", r);
    EXPECT_NEAR(r.global, 1.0 / 35.0, binomialBound(1.0 / 35.0));
    EXPECT_NEAR(r.rule, r.predictedRule, binomialBound(r.predictedRule));
}

// (d) The old Σz/√n assumes independent T: with ρ = 0.8 its variance is 1 + 6·0.8 = 5.8, so
// |Σz/√n| > 1.96 happens P(|N(0,1)| > 1.96/√5.8) ≈ 42% of the time instead of 5%; the new
// statistic on the same data stays at 5%.
TEST(ConvergenceTest, StoufferOverRejectsCorrelatedTemperaturesWhereTheNewStatisticDoesNot)
{
    Scenario s;
    s.seed = 15;
    const Rates r = run(s);
    print("Stouffer against the new statistic, no shift, 10+10 trunks", r);
    EXPECT_GT(r.stouffer, 0.05 + 10.0 * binomialBound(0.05) / kBinomialSigmas) << "more than 10 binomial σ above 5%";
    EXPECT_GT(r.stouffer, 0.30);
    EXPECT_NEAR(r.global, 0.05, binomialBound(0.05));
}

// Why the permutation is the default: the bootstrap over each protocol's own centred trunks
// (inflated by √(n/(n−1)), so its variance of the mean is the unbiased one) draws its studentised
// z from only 4 distinct trunks per protocol; replicas that repeat a trunk have a tiny SE and a
// huge z, so its null tail is too heavy and it rejects less often than α: measured 0.018 ± 0.006
// at 4 + 4 trunks (the permutation: 1/35 = 0.029, the most the splits allow). Asserted below 5%.
TEST(ConvergenceTest, BootstrapIsConservativeWithFourTrunksPerProtocol)
{
    Scenario s;
    s.trunksA = s.trunksB = 4;
    s.resampling = compare::Resampling::Bootstrap;
    s.seed = 16;
    const Rates r = run(s);
    print("bootstrap, no shift, 4+4 trunks", r);
    EXPECT_LT(r.global, 0.05);
}

// With unequal spreads (protocol b's trunks scattered 2× wider, as a shorter anneal might be) the
// trunks are no longer exchangeable; the studentised statistics keep the permutation near α
// (Janssen 1997): measured 0.064 (10 + 10 trunks), asserted within 3 binomial σ of 5%.
TEST(ConvergenceTest, PermutationStaysNearTheNominalRateWithUnequalSpreads)
{
    Scenario s;
    s.spreadB = 2.0;
    s.seed = 17;
    const Rates r = run(s);
    print("permutation, no shift, spread 2x in b, 10+10 trunks", r);
    EXPECT_NEAR(r.global, 0.05, binomialBound(0.05));
}

TEST(ConvergenceVerdict, TheIssuesRule)
{
    Rng rng = makeRng(5);
    const TrunkTable a = trunks(rng.get(), 6, 1.0, 0.5, std::vector<double>(kTemperatures, 0.0));
    const ProtocolTest same = compare::testProtocols(grid(), a, a, ProtocolTestSettings{});
    TrunkTable shifted = a; // the same trunks, moved by 50 noise sd at T 2 only
    for (auto& row : shifted.values) row[2] += 50.0 * std::sqrt(1.25);
    const ProtocolTest differs = compare::testProtocols(grid(), shifted, a, ProtocolTestSettings{});
    ASSERT_TRUE(same.allWithin && same.globalPass);
    ASSERT_FALSE(differs.allWithin);
    using compare::ConvergenceOutcome;
    EXPECT_EQ(compare::convergenceVerdict(&same, 4.0, &same).outcome, ConvergenceOutcome::Converged);
    const compare::ConvergenceVerdict noHeating = compare::convergenceVerdict(&same, 4.0, nullptr);
    EXPECT_EQ(noHeating.outcome, ConvergenceOutcome::NotEstablished);
    EXPECT_NE(noHeating.reason.find("hysteresis not tested"), std::string::npos) << noHeating.reason;
    const compare::ConvergenceVerdict cheap = compare::convergenceVerdict(&same, 3.79, &same);
    EXPECT_EQ(cheap.outcome, ConvergenceOutcome::NotEstablished);
    EXPECT_NE(cheap.reason.find("≥ 4×"), std::string::npos) << cheap.reason;
    EXPECT_EQ(compare::convergenceVerdict(&same, 4.0, &differs).outcome, ConvergenceOutcome::NotConverged);
    // A difference found is non-convergence even when other parts were not tested.
    const compare::ConvergenceVerdict found = compare::convergenceVerdict(&differs, 1.0, nullptr);
    EXPECT_EQ(found.outcome, ConvergenceOutcome::NotConverged);
    EXPECT_NE(found.reason.find("beyond 2σ at T* = 1 J (z = "), std::string::npos) << found.reason;
    // 3 + 3 trunks: 10 distinct splits, p ≥ 0.1: the global statistic cannot reject at 5%.
    const TrunkTable three{{a.values[0], a.values[1], a.values[2]}};
    const ProtocolTest few = compare::testProtocols(grid(), three, three, ProtocolTestSettings{});
    EXPECT_EQ(few.distinctSplits, 10.0);
    EXPECT_EQ(compare::convergenceVerdict(&few, 4.0, &few).outcome, ConvergenceOutcome::NotEstablished);
}

TEST(TrunkTable, LeavesOfOneRootShareARowAndAMissingRungIsNaN)
{
    compare::AnnealInput in;
    in.path = "ladder.h5";
    in.leaves = {{"T1_s1", 1.0, 10.0, false, "quasi-stationary"}, {"T2_s1", 2.0, 20.0, false, "quasi-stationary"}, {"T1_s2", 1.0, 11.0, false, "quasi-stationary"}};
    in.leafTrunk = {"ladder.h5:hot_s1", "ladder.h5:hot_s1", "ladder.h5:hot_s2"};
    const std::vector<double> t{1.0, 2.0};
    const TrunkTable table = compare::trunkTable(std::span<const compare::AnnealInput>(&in, 1), t);
    ASSERT_EQ(table.values.size(), 2u);
    EXPECT_EQ(table.values[0], (std::vector<double>{10.0, 20.0}));
    EXPECT_EQ(table.values[1][0], 11.0);
    EXPECT_TRUE(std::isnan(table.values[1][1]));
    in.leafTrunk[2] = "ladder.h5:hot_s1"; // two leaves of one trunk at T* = 1
    EXPECT_THROW(compare::trunkTable(std::span<const compare::AnnealInput>(&in, 1), t), core::InputError);
}
