// SPDX-License-Identifier: MIT
/// Replica exchange (core/edwards/replica_exchange.hpp) against exact answers: the canonical
/// occupation of two basins that plain Langevin cannot cross, ⟨x_k²⟩ = T/λ_k on a harmonic
/// landscape with a mode 10⁴× softer than the stiffest, T_conf = T on every rung of a Hertz
/// packing, the Makse–Kurchan swap on the toy landscape of edwards_toy_test, and bit-identical
/// restarts.
#include "two_basin_check.hpp"
#include "walker_replica.hpp"

#include "core/contact/contact_law.hpp"
#include "core/edwards/replica_exchange.hpp"
#include "core/observe/block_average.hpp"
#include "core/prepare/packing.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <vector>

using core::Index;
using core::edwards::ExchangeLadder;
using core::edwards::ReplicaExchange;

namespace {

/// Stochastic bound: a measured mean is within this many of its blocking standard errors of the
/// exact value (two-sided 3σ: 0.27% false alarms per comparison for a Gaussian estimate).
constexpr double kSigmas = 3.0;

} // namespace

TEST(ExchangeLadder, RejectsBadLaddersAndAcceptsByTheMetropolisRule)
{
    EXPECT_THROW(ExchangeLadder({1.0}, 1), core::InputError);
    EXPECT_THROW(ExchangeLadder({2.0, 1.0}, 1), core::InputError);
    EXPECT_THROW(ExchangeLadder({0.0, 1.0}, 1), core::InputError);
    EXPECT_THROW(ExchangeLadder({1.0, 1.0}, 1), core::InputError);
    // A colder rung holding the higher energy always swaps; ln A = (1/T_i − 1/T_j)(E_i − E_j).
    EXPECT_DOUBLE_EQ(ExchangeLadder::logAcceptance(1.0, 2.0, 3.0, 1.0), 1.0);
    ExchangeLadder ladder({1.0, 2.0, 4.0}, 7);
    const std::array<double, 3> energy{10.0, 0.0, 0.0}; // replica 0 (at T = 1) is the hot one
    const std::vector<Index> swapped = ladder.attemptSwaps([&](Index r) { return energy[static_cast<std::size_t>(r)]; });
    ASSERT_EQ(swapped.size(), 1u); // even round: pair (0, 1) only
    EXPECT_EQ(ladder.replicaAt(0), 1);
    EXPECT_EQ(ladder.rungOf(0), 1);
    EXPECT_EQ(ladder.attempts(1), 0);
    ladder.attemptSwaps([&](Index r) { return energy[static_cast<std::size_t>(r)]; }); // odd round: pair (1, 2)
    EXPECT_EQ(ladder.attempts(1), 1);
    EXPECT_EQ(ladder.replicaAt(2), 0); // E = 10 at T = 2 against 0 at T = 4: swaps up again
}

TEST(ReplicaExchange, CanonicalOccupationOfTwoBasinsMatchesTheBoltzmannRatio)
{
    // 2·10⁶ steps of 8 one-coordinate replicas (~1 s). Barrier/T_min = 22: plain Langevin's
    // Kramers time ~ e^{22}/ω ~ 10⁹ ≫ the 2·10⁵ time units of the run.
    const test::TwoBasinResult r = test::runTwoBasins(2'000'000, 11);
    std::cout << "P(right) at T_min: exact " << r.exact << ", replica exchange " << r.exchange << " +- " << r.exchangeError
              << ", plain Langevin " << r.plain << " (" << r.plainCrossings << " crossings); round trips " << r.roundTrips
              << ", min acceptance " << r.minAcceptance << "\n";
    ASSERT_TRUE(r.exchangePlateau) << "the blocking analysis found no plateau: the run is too short for its correlation time";
    EXPECT_NEAR(r.exchange, r.exact, kSigmas * r.exchangeError) << "replica exchange at T_min (3 blocking sigma)";
    EXPECT_GT(r.roundTrips, 100);
    // Power: a test that passes anything would pass the negative control too.
    EXPECT_LT(r.exchangeError, 0.1 * r.exact);
    // Negative control: plain Langevin at T_min, from the same start, stays in its basin.
    EXPECT_EQ(r.plainCrossings, 0);
    EXPECT_GT(std::abs(r.plain - r.exact), 10.0 * r.exchangeError) << "plain Langevin must fail the occupation test";
}

namespace {

/// E = ½ Σ_k λ_k x_k² over the six coordinates of two walkers.
struct Harmonic {
    static constexpr double kBox = 1e5; // the softest mode's rms at T = 4 is 200: no image is ever reached
    std::array<double, 6> stiffness{1.0, 0.3, 0.1, 1e-2, 1e-3, 1e-4};
    double operator()(core::ParticleSystem& p, double /*temperature*/) const
    {
        double e = 0.0;
        for (int k = 0; k < 6; ++k) {
            const double x = p.position(k % 3, k / 3) - 0.5 * kBox;
            p.force(k % 3, k / 3) = -stiffness[static_cast<std::size_t>(k)] * x;
            e += 0.5 * stiffness[static_cast<std::size_t>(k)] * x * x;
        }
        return e;
    }
};

} // namespace

TEST(ReplicaExchange, HarmonicModesHaveVarianceTOverLambdaOnEveryRung)
{
    using Replica = test::WalkerReplica<Harmonic>;
    const Harmonic model;
    const std::vector<double> ladder{1.0, 2.0, 4.0};
    // The sampler's choices: Δt = 0.2/ω_max, γ = 0.01 ω_max (replica_exchange's default
    // friction ratio); the softest mode (ω = 0.01 ω_max) is then near critical damping.
    const double dt = 0.2, friction = 0.01;
    std::vector<Replica> replicas;
    for (std::size_t k = 0; k < ladder.size(); ++k)
        replicas.emplace_back(model, test::walkers(2, Harmonic::kBox), core::Box(core::Vec3::Constant(Harmonic::kBox)), ladder[k], dt,
                              friction, core::edwards::replicaNoiseSeed(3, static_cast<Index>(k)));
    ReplicaExchange<Replica> exchange(std::move(replicas), ExchangeLadder(ladder, 3), 20);
    constexpr Index kWarm = 200'000, kSteps = 6'000'000, kEvery = 20;
    for (Index s = 0; s < kWarm; ++s) exchange.step();
    std::vector<std::vector<double>> squares(ladder.size() * 6);
    for (Index s = 1; s <= kSteps; ++s) {
        exchange.step();
        if (s % kEvery) continue;
        for (std::size_t k = 0; k < ladder.size(); ++k) {
            const core::ParticleSystem& p = exchange.atRung(static_cast<Index>(k)).particles();
            for (int m = 0; m < 6; ++m) squares[6 * k + static_cast<std::size_t>(m)].push_back(std::pow(p.position(m % 3, m / 3) - 0.5 * Harmonic::kBox, 2));
        }
    }
    for (std::size_t k = 0; k < ladder.size(); ++k) {
        EXPECT_GT(exchange.ladder().acceptanceRate(std::min<Index>(static_cast<Index>(k), 1)), 0.1);
        for (std::size_t m = 0; m < 6; ++m) {
            const auto e = core::observe::correlatedEstimate(squares[6 * k + m]);
            const double exact = ladder[k] / model.stiffness[m];
            std::cout << "T = " << ladder[k] << ", lambda = " << model.stiffness[m] << ": <x^2> lambda/T = " << e.estimate.mean / exact
                      << " +- " << e.estimate.standardError / exact << " (tau_int " << e.integratedTime * kEvery << " steps)\n";
            EXPECT_TRUE(e.plateau) << "rung " << k << " mode " << m;
            EXPECT_NEAR(e.estimate.mean / exact, 1.0, kSigmas * e.estimate.standardError / exact) << "rung " << k << " mode " << m;
            EXPECT_LT(e.estimate.standardError / exact, 0.05) << "power: a 15% error must fail";
        }
    }
}

namespace {

/// The periodic zigzag landscape of edwards_toy_test (E' piecewise linear, stationary points at
/// 0.5, 1.5, 3.5, 5.5 with E = 0, 0.5, −0.5, 0.5 and E'' = 2, −2, 2/3, −2) sampled on the
/// Makse–Kurchan measure: U = aE + c_J E'² at T_aux, a = T_aux/T*; the exchange energy is E_J.
struct Zigzag {
    static constexpr std::array<double, 5> kKink{0.0, 1.0, 2.0, 5.0, 6.0};
    static constexpr std::array<double, 5> kSlope{-1.0, 1.0, -1.0, 1.0, -1.0};
    static constexpr std::array<double, 4> kPoint{0.5, 1.5, 3.5, 5.5};
    static constexpr std::array<double, 4> kEnergy{0.0, 0.5, -0.5, 0.5};
    static constexpr std::array<double, 4> kCurvature{2.0, -2.0, 2.0 / 3.0, -2.0};
    double tStar = 2.0;
    double cJ = 1.0;

    static std::pair<double, double> slope(double x)
    {
        std::size_t m = 0;
        while (m < 3 && x >= kKink[m + 1]) ++m;
        const double s = (kSlope[m + 1] - kSlope[m]) / (kKink[m + 1] - kKink[m]);
        return {kSlope[m] + s * (x - kKink[m]), s};
    }
    static double energy(double x)
    {
        double e = 0.25;
        for (std::size_t m = 0; m < 4; ++m) {
            const double s = (kSlope[m + 1] - kSlope[m]) / (kKink[m + 1] - kKink[m]);
            const double h = std::min(x, kKink[m + 1]) - kKink[m];
            if (h <= 0.0) break;
            e += kSlope[m] * h + 0.5 * s * h * h;
        }
        return e;
    }
    static std::size_t nearest(double x)
    {
        std::size_t best = 0;
        for (std::size_t k = 1; k < 4; ++k)
            if (std::abs(x - kPoint[k]) < std::abs(x - kPoint[best])) best = k;
        return best;
    }
    double operator()(core::ParticleSystem& p, double tAux) const
    {
        const auto [g, c] = slope(p.position(0, 0));
        p.force.setZero();
        p.force(0, 0) = -(tAux / tStar * g + 2.0 * cJ * g * c);
        return cJ * g * g;
    }
};

} // namespace

TEST(ReplicaExchange, MakseKurchanSwapsPreserveTheMeasureOnTheToyLandscape)
{
    using Replica = test::WalkerReplica<Zigzag>;
    const Zigzag model;
    // T_aux from 2e-3 (E_J barrier c_J max E'² = 1 is 500 T_aux: frozen) to 2 (free), 12 rungs.
    constexpr int kRungs = 12;
    std::vector<double> ladder;
    for (int k = 0; k < kRungs; ++k) ladder.push_back(2e-3 * std::pow(1e3, k / (kRungs - 1.0)));
    core::ParticleSystem start = test::walkers(1, 6.0);
    start.position(0, 0) = Zigzag::kPoint[0];
    const core::Box box(core::Vec3(6.0, 100.0, 100.0));
    std::vector<Replica> replicas;
    for (int k = 0; k < kRungs; ++k)
        replicas.emplace_back(model, start, box, ladder[static_cast<std::size_t>(k)], 0.05, 1.0,
                              core::edwards::replicaNoiseSeed(5, k));
    ReplicaExchange<Replica> exchange(std::move(replicas), ExchangeLadder(ladder, 5), 10);
    Replica plain(model, start, box, ladder[0], 0.05, 1.0, core::edwards::replicaNoiseSeed(5, 99));
    constexpr Index kSteps = 3'000'000;
    std::array<std::vector<double>, 4> at;
    std::size_t plainLeft = 0;
    for (Index s = 1; s <= kSteps; ++s) {
        exchange.step();
        plain.step();
        if (s % 10) continue;
        const std::size_t nu = Zigzag::nearest(exchange.atRung(0).particles().position(0, 0));
        for (std::size_t k = 0; k < 4; ++k) at[k].push_back(nu == k ? 1.0 : 0.0);
        if (Zigzag::nearest(plain.particles().position(0, 0)) != 0) ++plainLeft;
    }
    // Exact occupations of the measure e^{−E/T* − c_J E'²/T_aux} at the lowest rung by quadrature
    // (midpoint rule, 6·10⁵ cells: the integrand is smooth on the scale 1e-5), and the T_aux → 0
    // Edwards weights e^{−E_ν/T*}/|E''_ν|; at T_aux = 2e-3 they differ by ≲ 1e-3 relative.
    std::array<double, 4> exact{}, edwards{};
    double z = 0.0, ze = 0.0;
    constexpr int kCells = 600'000;
    for (int c = 0; c < kCells; ++c) {
        const double x = 6.0 * (c + 0.5) / kCells;
        const double g = Zigzag::slope(x).first;
        const double w = std::exp(-Zigzag::energy(x) / model.tStar - model.cJ * g * g / ladder[0]);
        exact[Zigzag::nearest(x)] += w;
        z += w;
    }
    for (std::size_t k = 0; k < 4; ++k) {
        edwards[k] = std::exp(-Zigzag::kEnergy[k] / model.tStar) / std::abs(Zigzag::kCurvature[k]);
        ze += edwards[k];
    }
    std::cout << "Makse-Kurchan ladder: round trips " << exchange.ladder().roundTrips() << ", acceptance";
    for (int k = 0; k + 1 < kRungs; ++k) std::cout << " " << exchange.ladder().acceptanceRate(k);
    std::cout << "\n";
    for (std::size_t k = 0; k < 4; ++k) {
        exact[k] /= z;
        edwards[k] /= ze;
        const auto e = core::observe::correlatedEstimate(at[k]);
        std::cout << "stationary point " << k << ": occupation " << e.estimate.mean << " +- " << e.estimate.standardError
                  << ", exact " << exact[k] << ", Edwards " << edwards[k] << "\n";
        EXPECT_TRUE(e.plateau);
        EXPECT_NEAR(e.estimate.mean, exact[k], kSigmas * e.estimate.standardError) << "stationary point " << k;
        EXPECT_NEAR(exact[k], edwards[k], 0.3 * e.estimate.standardError) << "the rung is not yet in the T_aux -> 0 limit";
        EXPECT_LT(e.estimate.standardError, 0.1 * exact[k]) << "power";
    }
    // Negative control: plain dynamics at the lowest T_aux never leaves the start (occupation 1 vs 0.31).
    EXPECT_EQ(plainLeft, 0u);
}

namespace {

/// A jammed frictionless packing of 64 glass spheres at φ = 0.68 (as in edwards_sampler_test).
struct Packing {
    core::SimulationState state;
    core::contact::Hertz hertz{};
    double energyScale = 0.0; ///< E/N [J]
};

const Packing& packing()
{
    static const Packing p = [] {
        core::prepare::PackingSpec spec{64, 50e-6, 0.818, 0.5, 0.25, 3};
        core::contact::Material glass;
        glass.friction = 0.0;
        const auto in = core::prepare::insertRandomly(spec, glass.density);
        using Law = core::contact::FrictionlessHertz;
        const Law law{core::contact::Hertz{{glass.effectiveModulus(), glass.dampingRatio}}, {}};
        core::Simulation<Law> sim(in.particles, in.box, law, 5e-6, core::integrate::chooseTimeStep(glass, in.particles, 0.0));
        const double tau = core::prepare::preparationTimeUnit(spec, glass);
        sim.setDrag(sim.particles().mass.maxCoeff() / tau);
        core::prepare::Protocol protocol;
        protocol.compressionTime = 30.0;
        const auto state = core::prepare::compress(sim, glass, tau, 0.68, protocol);
        sim.particles().velocity.setZero();
        Packing out;
        out.state = sim.state();
        out.hertz = core::contact::Hertz{{glass.effectiveModulus(), 0.0}};
        out.energyScale = state.elasticEnergy / 64.0;
        return out;
    }();
    return p;
}

core::edwards::SamplerParams canonicalParams()
{
    core::edwards::SamplerParams s;
    s.jammedCoefficient = 0.0;
    s.skin = 5e-6;
    s.frictionRatio = 0.05;
    return s;
}

ReplicaExchange<core::edwards::EdwardsReplica> hertzLadder(const std::vector<double>& temperatures, std::uint64_t seed, Index swapEvery)
{
    auto replicas = core::edwards::makeEdwardsReplicas(packing().state, packing().hertz, canonicalParams(),
                                                       core::edwards::ExchangeMode::Canonical, 0.0, temperatures, seed);
    return {std::move(replicas), ExchangeLadder(temperatures, seed), swapEvery};
}

} // namespace

TEST(ReplicaExchange, ConfigurationalTemperatureEqualsTOnEveryRungOfAHertzPacking)
{
    const double u = packing().energyScale;
    // Spacing 1.1: for 3N = 192 harmonic modes, ⟨ln A⟩ ≈ −(3N/2)(r − 1)²/r ≈ −0.9 at ratio r.
    const std::vector<double> ladder{1e-3 * u, 1.1e-3 * u, 1.21e-3 * u};
    auto exchange = hertzLadder(ladder, 17, 50);
    for (int k = 0; k < 10000; ++k) exchange.step();
    // Per rung: T_conf = ⟨|∇E|²⟩/⟨∇²E⟩ (B = ∇U = ∇E, physics.md §7.2) over 20 blocks of 2000 steps.
    constexpr int kBlocks = 20, kPerBlock = 2000, kEvery = 5;
    std::vector<std::vector<double>> ratio(ladder.size());
    for (int b = 0; b < kBlocks; ++b) {
        std::vector<double> num(ladder.size()), den(ladder.size());
        for (int s = 1; s <= kPerBlock; ++s) {
            exchange.step();
            if (s % kEvery) continue;
            for (std::size_t k = 0; k < ladder.size(); ++k) {
                const auto& sampler = exchange.atRung(static_cast<Index>(k)).sampler();
                num[k] += sampler.configurationalNumerator();
                den[k] += sampler.landscape().laplacian;
            }
        }
        for (std::size_t k = 0; k < ladder.size(); ++k) ratio[k].push_back(num[k] / den[k] / ladder[k]);
    }
    for (std::size_t k = 0; k < ladder.size(); ++k) {
        const core::observe::Estimate e = core::observe::estimateFromBlocks(ratio[k], kBlocks);
        std::cout << "rung " << k << ": T_conf/T = " << e.mean << " +- " << e.standardError << ", acceptance "
                  << exchange.ladder().acceptanceRate(std::min<Index>(static_cast<Index>(k), 1)) << "\n";
        // As EdwardsSampler's test: 4 block errors (three rungs), with the power to see 5%.
        EXPECT_LT(e.standardError, 0.0125);
        EXPECT_NEAR(e.mean, 1.0, 4.0 * e.standardError) << "rung " << k;
        EXPECT_DOUBLE_EQ(exchange.atRung(static_cast<Index>(k)).sampler().tStar(), ladder[k]);
        EXPECT_DOUBLE_EQ(exchange.atRung(static_cast<Index>(k)).sampler().tAux(), ladder[k]);
    }
    EXPECT_GT(exchange.ladder().accepts(0) + exchange.ladder().accepts(1), 0) << "no swap was ever accepted";
}

TEST(ReplicaExchange, RestartFromTheReplicaStatesAndTheLadderStateIsBitIdentical)
{
    const double u = packing().energyScale;
    const std::vector<double> ladder{1e-3 * u, 1.1e-3 * u, 1.21e-3 * u};
    auto straight = hertzLadder(ladder, 23, 7);
    auto first = hertzLadder(ladder, 23, 7);
    for (int k = 0; k < 3000; ++k) straight.step();
    for (int k = 0; k < 1234; ++k) first.step();
    // Restart: every replica from its state and re-check clock, the ladder from its state.
    std::vector<core::edwards::EdwardsReplica> replicas;
    for (Index r = 0; r < 3; ++r) {
        const auto& s = first.replica(r).sampler();
        core::edwards::SamplerParams p = canonicalParams();
        replicas.emplace_back(core::edwards::EdwardsSampler::fromState(s.state(), packing().hertz, p, s.tStar(), s.recheckClock()),
                              core::edwards::ExchangeMode::Canonical);
        replicas.back().sampler().setTemperatures(s.tStar(), s.tAux());
    }
    ExchangeLadder restored(ladder, 999); // a different seed: the state must override it
    restored.restore(first.ladder().state());
    ReplicaExchange<core::edwards::EdwardsReplica> second(std::move(replicas), std::move(restored), 7);
    second.setStepCount(first.stepCount());
    for (int k = 1234; k < 3000; ++k) second.step();
    Index accepted = 0;
    for (Index r = 0; r < 3; ++r) {
        EXPECT_TRUE(second.replica(r).sampler().particles().position == straight.replica(r).sampler().particles().position);
        EXPECT_TRUE(second.replica(r).sampler().particles().velocity == straight.replica(r).sampler().particles().velocity);
        EXPECT_EQ(second.ladder().rungOf(r), straight.ladder().rungOf(r));
    }
    for (Index k = 0; k < 2; ++k) {
        EXPECT_EQ(second.ladder().accepts(k), straight.ladder().accepts(k));
        accepted += straight.ladder().accepts(k);
    }
    EXPECT_GT(accepted, 0) << "no swap happened: the test would not see a wrong swap restart";
}
