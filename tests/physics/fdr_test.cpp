// SPDX-License-Identifier: MIT
/// Equilibrium Einstein relation for free Langevin particles: MSD and AD in closed form, T_eff = T.
#include "core/observe/einstein.hpp"
#include "core/observe/linear_fit.hpp"
#include "core/observe/self_scattering.hpp"
#include "core/observe/thermo.hpp"
#include "core/observe/time_correlator.hpp"
#include "core/probe_force.hpp"
#include "core/simulation.hpp"
#include "core/switch_on_response.hpp"

#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using core::Index;
using core::Simulation;
using core::contact::FrictionlessHertz;

namespace {

constexpr Index kParticles = 1000;
constexpr double kTemperature = 1e-14;   // J: thermal speed ≈ 1 m/s for these masses
constexpr double kFriction = 1e4;         // γ [1/s]
constexpr double kTimeStep = 1e-6;        // γΔt = 0.01
constexpr Index kSteps = 30000;           // 300/γ
constexpr Index kStride = 10;             // samples every 10 steps
constexpr Index kMaxLag = 300;            // 30/γ
constexpr int kGroups = 4;                // independent particle groups for the error estimate

/// Spheres of radius 0.1 µm in a 1 cm box, of a material a million times softer than glass:
/// they practically never touch, and if two do the contact is too soft to matter, so they are
/// free Langevin particles.
Simulation<FrictionlessHertz> freeParticles(std::uint64_t seed)
{
    core::ParticleSystem ps(kParticles);
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    const double length = 1e-2;
    for (Index p = 0; p < kParticles; ++p)
        for (int a = 0; a < 3; ++a) ps.position(a, p) = rng.uniform() * length;
    Eigen::VectorXi species(kParticles);
    for (Index p = 0; p < kParticles; ++p) species[p] = static_cast<int>(p % 2);
    ps.setSpheres(Eigen::VectorXd::Constant(kParticles, 1e-7), species, 2.5e6); // m ≈ 1e-14 kg
    test::thermalize(ps, kTemperature, seed + 1);
    auto soft = test::glass();
    soft.shearModulus *= 1e-6;
    Simulation<FrictionlessHertz> sim(ps, core::Box(core::Vec3::Constant(length)), test::frictionless(soft), 1e-5,
                                      kTimeStep);
    sim.setThermostat(core::integrate::Langevin{kTemperature, kFriction}, seed + 2);
    return sim;
}

/// Runs and returns the correlator of unwrapped z with one channel per particle group.
core::observe::DisplacementCorrelator measure(Simulation<FrictionlessHertz>& sim, int power,
                                              const Eigen::VectorXd& weight)
{
    std::vector<core::observe::Channel> channels;
    for (int g = 0; g < kGroups; ++g) {
        Eigen::VectorXd w = Eigen::VectorXd::Zero(kParticles);
        for (Index p = g; p < kParticles; p += kGroups) w[p] = weight[p] * kGroups / static_cast<double>(kParticles);
        channels.push_back({"group" + std::to_string(g), w, power});
    }
    core::observe::DisplacementCorrelator correlator(kParticles, kMaxLag, 10, channels);
    const double lz = sim.box().length().z();
    for (Index s = 0; s < kSteps; ++s) {
        sim.step();
        if (s % kStride == 0) {
            const auto& ps = sim.particles();
            Eigen::VectorXd z = ps.position.row(2).transpose() + lz * ps.image.row(2).transpose().cast<double>();
            correlator.add(z);
        }
    }
    return correlator;
}

} // namespace

TEST(EinsteinRelation, FreeLangevinParticlesGiveClosedFormsAndTeffEqualsT)
{
    auto unperturbed = freeParticles(11);
    const double mass = unperturbed.particles().mass[0];
    const auto msd = measure(unperturbed, 2, Eigen::VectorXd::Ones(kParticles));

    auto perturbed = freeParticles(21);
    const double force = 2e-10; // the dynamics is linear: any f is in the linear regime
    core::ProbeForce probe{force, core::balancedCharges(perturbed.particles().species, 31)};
    EXPECT_NEAR(probe.charge.sum(), 0.0, 0.0); // balanced
    perturbed.setProbeForce(probe);
    const auto ad = measure(perturbed, 1, probe.charge);

    const double sampleTime = kStride * kTimeStep;
    Eigen::VectorXd lagTime(kMaxLag + 1);
    for (Index l = 0; l <= kMaxLag; ++l) lagTime[l] = static_cast<double>(l) * sampleTime;
    // Long-time window: 10/γ to 30/γ, where MSD → 2Dt + const and AD → χ f t + const.
    const double lo = 10.0 / kFriction;
    const double hi = 30.0 / kFriction;
    std::vector<double> teff;
    double dSum = 0.0, chiSum = 0.0;
    for (int g = 0; g < kGroups; ++g) {
        const auto fitMsd = core::observe::fitLine(lagTime, msd.mean(g), msd.standardError(g), lo, hi);
        const auto fitAd = core::observe::fitLine(lagTime, ad.mean(g), ad.standardError(g), lo, hi);
        const double diffusion = 0.5 * fitMsd.slope;
        const double mobility = fitAd.slope / force;
        dSum += diffusion;
        chiSum += mobility;
        teff.push_back(diffusion / mobility);
    }
    double mean = 0.0, var = 0.0;
    for (const double t : teff) mean += t / kGroups;
    for (const double t : teff) var += (t - mean) * (t - mean) / (kGroups - 1);
    const double error = std::sqrt(var / kGroups);
    std::cout << "free Langevin: D = " << dSum / kGroups << " (exact " << kTemperature / (mass * kFriction)
              << "), chi = " << chiSum / kGroups << " (exact " << 1.0 / (mass * kFriction) << "), T_eff/T = "
              << mean / kTemperature << " +- " << error / kTemperature << "\n";
    // Statistical: 3 standard errors of the mean over independent particle groups, and the 2%
    // of physics.md §10 item 6.
    EXPECT_NEAR(mean / kTemperature, 1.0, std::max(3.0 * error / kTemperature, 1e-3));
    EXPECT_NEAR(mean / kTemperature, 1.0, 0.02);
    // Closed forms at t = 2/γ (ballistic-to-diffusive crossover), within 5 standard errors.
    // MSD = (2T/mγ)[t − (1 − e^{−γt})/γ]. The force is on from the start (the paper's protocol),
    // so the window-averaged AD is the stationary drift χ f t at every t, not the switch-on
    // response (f/mγ)[t − (1 − e^{−γt})/γ] (physics.md §5.1): here they differ by 1.8×.
    const Index lag = static_cast<Index>(2.0 / kFriction / sampleTime);
    const double t = lagTime[lag];
    const double shape = t - (1.0 - std::exp(-kFriction * t)) / kFriction;
    const double msdExact = 2.0 * kTemperature / (mass * kFriction) * shape;
    const double adExact = force / (mass * kFriction) * t;
    for (int g = 0; g < kGroups; ++g) {
        EXPECT_NEAR(msd.mean(g)[lag], msdExact, 5.0 * msd.standardError(g)[lag]) << "group " << g;
        EXPECT_NEAR(ad.mean(g)[lag], adExact, 5.0 * ad.standardError(g)[lag]) << "group " << g;
    }
}

TEST(EinsteinRelation, OnePerturbedRunGivesTeffEqualsTForEachSpecies)
{
    // The paper's protocol in one run: the force is on from the start, the MSD is the variance of
    // Δz within each charge group (drift removed), AD = ⟨εΔz⟩; species large and small must give
    // the same T_eff (the zeroth law holds trivially here: both are at the bath temperature).
    auto sim = freeParticles(41);
    const double mass = sim.particles().mass[0];
    const double force = 2e-10;
    const core::ProbeForce probe{force, core::balancedCharges(sim.particles().species, 43)};
    sim.setProbeForce(probe);
    constexpr Index kBlockSamples = 600; // 5 independent blocks of 2 maxLag
    core::observe::EinsteinMeasurement measurement(sim.particles(), probe.charge, force, kMaxLag, 10, kBlockSamples);
    for (Index s = 0; s < kSteps; ++s) {
        sim.step();
        if (s % kStride == 0) measurement.add(sim.particles(), sim.box().length().z());
    }
    const double sampleTime = kStride * kTimeStep;
    const double fitFrom = 1.0 / 3.0; // 10/γ to 30/γ
    for (const int species : {core::observe::kAll, core::kLarge, core::kSmall}) {
        const auto e = measurement.estimate(species, sampleTime, fitFrom);
        std::cout << "species " << species << ": D = " << e.diffusion << " +- " << e.diffusionError
                  << ", chi = " << e.mobility << " +- " << e.mobilityError << ", T_eff/T = " << e.temperature / kTemperature
                  << " +- " << e.temperatureError / kTemperature << "\n";
        // The first test measured a spread of 1% per 250 particles; 4% holds a 500-particle
        // species at > 4σ and still fails for a wrong estimator (e.g. an MSD with the drift left
        // in it: (χ f t)² is 60× the MSD at 30/γ for this force).
        constexpr double kTeffTolerance = 0.04;
        EXPECT_NEAR(e.temperature / kTemperature, 1.0, kTeffTolerance) << "species " << species;
        EXPECT_NEAR(e.mobility * mass * kFriction, 1.0, kTeffTolerance) << "species " << species;
        // The block error must cover the deviation (statistical bound, 4σ) and be of the size the
        // first test measured (1% per 250 particles, so 0.5–3% here): neither 0 nor absurd.
        EXPECT_EQ(e.blocks, 5);
        EXPECT_LT(std::abs(e.temperature - kTemperature), 4.0 * e.temperatureError) << "species " << species;
        EXPECT_GT(e.temperatureError / kTemperature, 0.003);
        EXPECT_LT(e.temperatureError / kTemperature, 0.05);
        // The second estimate, the slope of the parametric MSD–AD curve, under the same bounds.
        const auto [parametric, parametricErr] = measurement.parametricTemperature(species, sampleTime, fitFrom);
        std::cout << "  parametric T_eff/T = " << parametric / kTemperature << " +- " << parametricErr / kTemperature << "\n";
        EXPECT_NEAR(parametric / kTemperature, 1.0, kTeffTolerance) << "species " << species;
        EXPECT_LT(std::abs(parametric - kTemperature), 4.0 * parametricErr) << "species " << species;
        EXPECT_GT(parametricErr / kTemperature, 0.003);
    }
}

TEST(EinsteinRelation, SwitchOnResponseFollowsTheClosedFormAndTheParametricSlopeAtAllTimes)
{
    // Switch-on protocol on free Langevin particles: the main run is unperturbed; replicas branched
    // from it feel f ε ẑ from the branch on. Replica and main share the noise, so the subtracted
    // response is the deterministic (f/mγ)[t − (1 − e^{−γt})/γ], and MSD/AD = 2T/f at every t
    // (physics.md §5.1), ballistic times included.
    auto sim = freeParticles(51);
    const double mass = sim.particles().mass[0];
    const double force = 2e-10;
    constexpr Index kLags = 100; // 10/γ
    core::SwitchOnResponse<FrictionlessHertz> response(sim.law(), force, kLags, kLags, 4, 53);
    core::observe::EinsteinMeasurement msd(sim.particles(), Eigen::VectorXd(), 0.0, kLags, 5);
    for (Index s = 0; s < 5 * kLags * kStride; ++s) {
        sim.step();
        response.step();
        if (s % kStride == 0) {
            msd.add(sim.particles(), sim.box().length().z());
            response.sample(sim);
        }
    }
    ASSERT_EQ(response.completed(), 4);
    const double sampleTime = kStride * kTimeStep;
    const auto curves = msd.curves(core::observe::kAll, sampleTime);
    const Eigen::VectorXd ad = response.mean(core::observe::kAll);
    // With common noise the subtracted response is deterministic: only the O(Δt²) integration
    // error of the drift remains (measured ≤ 7e-5 at γΔt = 0.01).
    constexpr double kDiscretisation = 1e-3;
    for (const double gammaT : {0.2, 1.0, 2.0, 5.0, 10.0}) {
        const auto lag = static_cast<Index>(std::llround(gammaT / kFriction / sampleTime));
        const double t = static_cast<double>(lag) * sampleTime;
        const double shape = t - (1.0 - std::exp(-kFriction * t)) / kFriction;
        const double exact = force / (mass * kFriction) * shape;
        EXPECT_NEAR(ad[lag] / exact, 1.0, kDiscretisation) << "gamma t = " << gammaT;
        // Parametric slope: MSD/AD = 2T/f, statistical through the MSD (±5 of its errors).
        const double ratio = curves.msd[lag] / ad[lag] * force / (2.0 * kTemperature);
        const double ratioError = curves.msdError[lag] / curves.msd[lag];
        EXPECT_NEAR(ratio, 1.0, 5.0 * ratioError) << "gamma t = " << gammaT;
        std::cout << "gamma t = " << gammaT << ": AD/exact = " << ad[lag] / exact << ", MSD f/(2 T AD) = " << ratio
                  << " +- " << ratioError << "\n";
    }
}

TEST(IsfRelation, FreeLangevinParticlesGiveTwoTChiEqualsOneMinusFs)
{
    // ISF route (physics.md §5.2): δU = −(f/k) Σ ε cos(kz), k = 2πn/L_z commensurate. In
    // equilibrium 2T χ_k(t) = 1 − F_s(k, t) at every t, and for free particles F_s is the
    // Gaussian exp(−k² MSD/2).
    auto sim = freeParticles(61);
    const double lz = sim.box().length().z();
    const int n = 5; // k²·MSD/2 ≈ 1 at the longest lag
    const double k = core::observe::commensurateWavenumber(n, lz);
    const double force = 1e-2 * k * kTemperature; // h = f/k = 0.01 T: linear
    constexpr Index kLags = 100;
    core::SwitchOnResponse<FrictionlessHertz> response(sim.law(), force, kLags, kLags, 4, 63, k);
    core::observe::SelfScattering fs(k, kLags, 5, sim.particles().species);
    core::observe::EinsteinMeasurement msd(sim.particles(), Eigen::VectorXd(), 0.0, kLags, 5);
    for (Index s = 0; s < 5 * kLags * kStride; ++s) {
        sim.step();
        response.step();
        if (s % kStride == 0) {
            const auto& ps = sim.particles();
            fs.add(ps.position.row(2).transpose() + lz * ps.image.row(2).transpose().cast<double>());
            msd.add(ps, lz);
            response.sample(sim);
        }
    }
    ASSERT_EQ(response.completed(), 4);
    const Eigen::VectorXd fsMean = fs.mean();
    const Eigen::VectorXd chi = (k / force) * response.mean(core::observe::kAll);
    const Eigen::VectorXd chiErr = (k / force) * response.standardError(core::observe::kAll);
    const auto curves = msd.curves(core::observe::kAll, kStride * kTimeStep);
    for (const Index lag : {Index{5}, Index{20}, Index{50}, Index{100}}) {
        const double gaussian = std::exp(-0.5 * k * k * curves.msd[lag]);
        const double lhs = 2.0 * kTemperature * chi[lag];
        std::cout << "lag " << lag << ": F_s = " << fsMean[lag] << " (Gaussian " << gaussian << "), 2T chi_k = " << lhs
                  << " +- " << 2.0 * kTemperature * chiErr[lag] << ", 1 - F_s = " << 1.0 - fsMean[lag] << "\n";
        // F_s from ~200 origins of 1000 particles: statistical to ~1e-2; the Gaussian form is exact.
        constexpr double kFsTolerance = 0.02;
        EXPECT_NEAR(fsMean[lag], gaussian, kFsTolerance) << "lag " << lag;
        // 2Tχ_k = 1 − F_s: χ_k from 4 common-noise realisations (small spread) against F_s of the
        // main run; the tolerance is the F_s statistics plus 4 errors of χ_k and the O(h) = 1% of
        // the non-linear response.
        EXPECT_NEAR(lhs, 1.0 - fsMean[lag], kFsTolerance + 4.0 * 2.0 * kTemperature * chiErr[lag] + 0.01 * (1.0 - fsMean[lag]))
            << "lag " << lag;
    }
    // The decay must be substantial for the test to mean anything.
    EXPECT_LT(fsMean[kLags], 0.6);
    // Per species (equal masses here, so both follow the same Gaussian), and they average to all.
    for (const int species : {core::kSmall, core::kLarge}) {
        const Eigen::VectorXd fsSpecies = fs.mean(species);
        const auto c = msd.curves(species, kStride * kTimeStep);
        EXPECT_NEAR(fsSpecies[kLags], std::exp(-0.5 * k * k * c.msd[kLags]), 0.03) << "species " << species;
    }
    EXPECT_NEAR(0.5 * (fs.mean(core::kSmall)[kLags] + fs.mean(core::kLarge)[kLags]), fsMean[kLags], 1e-12);
}
