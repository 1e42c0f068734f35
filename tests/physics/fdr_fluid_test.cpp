// SPDX-License-Identifier: MIT
/// Equilibrium FDR in an interacting thermostatted fluid (physics.md §10 items 7 and 8): T_eff = T
/// by the mobility route and by the ISF route; and the negative controls that must break them,
/// unbalanced charges and a wavenumber not commensurate with the box.
#include "core/observe/einstein.hpp"
#include "core/observe/linear_fit.hpp"
#include "core/observe/self_scattering.hpp"
#include "core/prepare/packing.hpp"
#include "core/probe_force.hpp"
#include "core/simulation.hpp"
#include "core/switch_on_response.hpp"

#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

using core::Index;
using core::Simulation;
using core::contact::FrictionlessHertz;

namespace {

// Hard-sphere-like Hertz fluid at φ = 0.35 (below freezing at 0.494): 250 bidisperse glass spheres
// of R_L = 0.1 µm in a box of 7 d_L; T gives thermal speeds ≈ 1 m/s and overlaps of ~2% of d at
// a collision; the Langevin friction γ = 1e7/s makes 1/γ ≈ 10 contact times.
constexpr Index kParticles = 250;
constexpr double kTemperature = 1e-14;  // J
constexpr double kFriction = 1e7;       // γ [1/s]
constexpr double kTimeStep = 2e-10;     // s: ω_pair Δt ≈ 0.14 at a collision at 3 thermal speeds
constexpr Index kStride = 10;           // steps between samples
constexpr Index kLags = 1000;           // samples per realisation: 2 µs, MSD ≈ 4 d_L²
// Realisations: 40 here (the CTest budget: T_eff to ~12% by the spread over realisations);
// tools/validation/fluid_fdr.sh sets GRANTHERM_FLUID_REALISATIONS for the long study.
const Index kRealisations = [] {
    const char* env = std::getenv("GRANTHERM_FLUID_REALISATIONS");
    return env ? std::max<Index>(4, std::atol(env)) : Index{40};
}();
constexpr double kDiameter = 2e-7;      // d_L [m]
// f d/T = 0.25: the AD signal f χ t against its noise √(MSD/N) per realisation needs it (S/N ≈ 1.3
// per realisation); the non-linear correction is O((f d/T)²) and measured by the long study.
constexpr double kForce = 0.25 * kTemperature / kDiameter;

Simulation<FrictionlessHertz> thermalFluid(std::uint64_t seed)
{
    core::prepare::PackingSpec spec;
    spec.count = kParticles;
    spec.largeRadius = 0.5 * kDiameter;
    spec.insertionPhi = 0.35;
    spec.seed = seed;
    auto in = core::prepare::insertRandomly(spec, 2.5e6); // m_L ≈ 1e-14 kg
    test::thermalize(in.particles, kTemperature, seed + 1);
    // Undamped contacts: contact damping would dissipate without the matching noise and cool the
    // fluid below the bath temperature.
    Simulation<FrictionlessHertz> sim(in.particles, in.box, test::frictionless(test::glass()), 2e-8, kTimeStep);
    sim.setThermostat(core::integrate::Langevin{kTemperature, kFriction}, seed + 2);
    for (Index s = 0; s < 10000; ++s) sim.step(); // 2 µs = 20/γ: equilibrated
    return sim;
}

Eigen::VectorXd unwrappedZ(const Simulation<FrictionlessHertz>& sim)
{
    const auto& ps = sim.particles();
    return ps.position.row(2).transpose() + sim.box().length().z() * ps.image.row(2).transpose().cast<double>();
}

/// |2Tχ_k(t) − (1 − F_s(k, t))| over the lags, in units of its allowed deviation: the statistical
/// error (4σ of χ_k, and 0.01 for F_s from ~100 origins of 250 particles) plus 1% for the
/// non-linear response. ≤ 1 is the relation holding.
double isfViolation(const Eigen::VectorXd& fs, const Eigen::VectorXd& chi, const Eigen::VectorXd& chiErr)
{
    double worst = 0.0;
    for (Index lag = 10; lag < fs.size(); lag += 10) {
        const double lhs = 2.0 * kTemperature * chi[lag];
        const double rhs = 1.0 - fs[lag];
        const double allowed = 0.01 + 4.0 * 2.0 * kTemperature * chiErr[lag] + 0.01 * std::abs(rhs);
        worst = std::max(worst, std::abs(lhs - rhs) / allowed);
    }
    return worst;
}

/// One unperturbed run with the switch-on replicas of the mobility and of the ISF at `n`
/// (k = 2πn/L_z; n need not be an integer, for the negative control).
struct FluidRun {
    core::observe::EinsteinCurves msd;
    core::observe::EinsteinEstimate diffusion;
    Eigen::VectorXd ad, adErr;        // switch-on ⟨εΔz⟩
    Eigen::MatrixXd adRealisations;   // per realisation
    Eigen::MatrixXd chiRealisations;  // χ_k per realisation
    Eigen::VectorXd fs, chi, chiErr;  // F_s(k, t), χ_k(t)
    double wavenumber = 0.0;
};

FluidRun runFluid(std::uint64_t seed, double n, Index realisations, double shearRate = 0.0)
{
    auto sim = thermalFluid(seed);
    sim.setShearRate(shearRate);
    const double k = 2.0 * M_PI * n / sim.box().length().z();
    const Index spacing = kLags / 2;
    core::SwitchOnResponse<FrictionlessHertz> mobility(sim.law(), kForce, kLags, spacing, realisations, seed + 3);
    core::SwitchOnResponse<FrictionlessHertz> isf(sim.law(), kForce, kLags, spacing, realisations, seed + 4, k);
    core::observe::SelfScattering fs(k, kLags, 10);
    const Index samples = spacing * (realisations - 1) + kLags + 1;
    core::observe::EinsteinMeasurement einstein(sim.particles(), Eigen::VectorXd(), 0.0, kLags, 10, samples / 4);
    for (Index s = 1; s <= samples * kStride; ++s) {
        sim.step();
        mobility.step();
        isf.step();
        if (s % kStride != 0) continue;
        einstein.add(sim.particles(), sim.box().length().z());
        fs.add(unwrappedZ(sim));
        mobility.sample(sim);
        isf.sample(sim);
    }
    EXPECT_EQ(mobility.completed(), realisations);
    const double sampleTime = kStride * kTimeStep;
    FluidRun out;
    out.msd = einstein.curves(core::observe::kAll, sampleTime);
    out.diffusion = einstein.estimate(core::observe::kAll, sampleTime, 0.5);
    out.ad = mobility.mean(core::observe::kAll);
    out.adErr = mobility.standardError(core::observe::kAll);
    out.adRealisations = mobility.realisations(core::observe::kAll);
    out.chiRealisations = (k / kForce) * isf.realisations(core::observe::kAll);
    out.fs = fs.mean();
    out.chi = (k / kForce) * isf.mean(core::observe::kAll);
    out.chiErr = (k / kForce) * isf.standardError(core::observe::kAll);
    out.wavenumber = k;
    return out;
}

/// T_eff = D_z/χ_z with χ_z from the switch-on AD on the same window as D_z, and its error.
std::pair<double, double> mobilityTemperature(const FluidRun& run)
{
    const double hi = run.msd.lagTime[kLags];
    const auto fitAd = core::observe::slopeOverRealisations(run.msd.lagTime, run.adRealisations, 0.5 * hi, hi);
    const double chi = fitAd.slope / kForce;
    const double chiErr = fitAd.slopeError / kForce;
    const double teff = run.diffusion.diffusion / chi;
    const double teffErr = teff * std::hypot(run.diffusion.diffusionError / run.diffusion.diffusion, chiErr / chi);
    std::cout << "D_z = " << run.diffusion.diffusion << " +- " << run.diffusion.diffusionError << " m^2/s, chi_z = " << chi
              << " +- " << chiErr << " s/kg, T_eff/T = " << teff / kTemperature << " +- " << teffErr / kTemperature << "\n";
    return {teff, teffErr};
}

} // namespace

TEST(InteractingFluid, MobilityAndIsfRoutesGiveTeffEqualsT)
{
    const FluidRun run = runFluid(101, 1.0, kRealisations);
    const double sampleTime = kStride * kTimeStep;
    // The fluid must interact: free particles would have D = T/(m γ) per species; the mean over
    // the two species' masses bounds D from above.
    ASSERT_GT(run.msd.msd[kLags], 2.0 * kDiameter * kDiameter) << "not diffusive over the window";

    const auto [teff, teffErr] = mobilityTemperature(run);
    // 4σ of the propagated error (D from 4 time blocks, χ from the realisations) plus the O(f²)
    // non-linearity, (f d/T)² ≈ 6%.
    EXPECT_NEAR(teff / kTemperature, 1.0, 4.0 * teffErr / kTemperature + 0.06);
    EXPECT_LT(teffErr / kTemperature, 0.15) << "too noisy to test anything";

    // The parametric plot: MSD f/(2T AD) = 1 at every time, ballistic ones included.
    for (const Index lag : {Index{5}, Index{50}, Index{200}, kLags}) {
        const double ratio = run.msd.msd[lag] * kForce / (2.0 * kTemperature * run.ad[lag]);
        const double ratioErr = ratio * std::hypot(run.msd.msdError[lag] / run.msd.msd[lag], run.adErr[lag] / run.ad[lag]);
        std::cout << "  t = " << lag * sampleTime << " s: MSD f/(2T AD) = " << ratio << " +- " << ratioErr << "\n";
        EXPECT_NEAR(ratio, 1.0, 4.0 * ratioErr + 0.06) << "lag " << lag;
    }

    // ISF route at k = 2π/L_z: 2Tχ_k = 1 − F_s at all lags, and the parametric slope −1/(2T).
    const double violation = isfViolation(run.fs, run.chi, run.chiErr);
    std::cout << "  ISF: k d_L = " << run.wavenumber * kDiameter << ", F_s(t_max) = " << run.fs[kLags]
              << ", violation of 2T chi_k = 1 - F_s: " << violation << " allowed deviations\n";
    EXPECT_LE(violation, 1.0);
    EXPECT_LT(run.fs[kLags], 0.5) << "F_s must decay for the test to mean anything";
    // In equilibrium one temperature covers all times: the slope is fitted on the whole curve.
    const auto fit = core::observe::slopeOverRealisations(run.fs, run.chiRealisations, -1.0, 2.0);
    const double teffIsf = -0.5 / fit.slope;
    const double teffIsfErr = teffIsf * fit.slopeError / std::abs(fit.slope);
    std::cout << "  T_eff(ISF)/T = " << teffIsf / kTemperature << " +- " << teffIsfErr / kTemperature << "\n";
    // 4σ of the spread over realisations, plus the O(h²) non-linearity with h/T ≈ 0.26.
    EXPECT_NEAR(teffIsf / kTemperature, 1.0, 4.0 * teffIsfErr / kTemperature + 0.07);
    EXPECT_LT(teffIsfErr / kTemperature, 0.3) << "too noisy to test anything";
}

TEST(InteractingFluid, IsfRelationFailsVisiblyForANonCommensurateWavenumber)
{
    // k = 2π·0.375/L_z: cos kz is discontinuous across the box, ⟨cos k(z(t) + z(0))⟩ no longer
    // vanishes and a particle crossing the boundary changes cos kz by O(1): the relation must
    // break by many allowed deviations, where the commensurate k of the test above keeps it.
    // The same 4σ criterion that the commensurate k passes must reject it.
    const FluidRun run = runFluid(102, 0.375, kRealisations);
    const double violation = isfViolation(run.fs, run.chi, run.chiErr);
    std::cout << "non-commensurate k: violation of 2T chi_k = 1 - F_s: " << violation << " allowed deviations\n";
    EXPECT_GT(violation, 1.0);
}

TEST(InteractingFluid, UnbalancedChargesBreakTheEinsteinRelation)
{
    // All charges +1: the force pushes the centre of mass, and what responds is the collective
    // drift, whose mobility is that of a free particle, 1/(mγ), untouched by the collisions
    // that slow the self-diffusion. D/χ then falls well below T; balanced charges (the test
    // above) give T.
    auto sim = thermalFluid(103);
    const Eigen::VectorXd charge = Eigen::VectorXd::Ones(kParticles);
    sim.setProbeForce(core::ProbeForce{kForce, charge});
    constexpr Index kSamples = 8 * kLags;
    core::observe::EinsteinMeasurement einstein(sim.particles(), charge, kForce, kLags, 10, kSamples / 4);
    for (Index s = 1; s <= kSamples * kStride; ++s) {
        sim.step();
        if (s % kStride == 0) einstein.add(sim.particles(), sim.box().length().z());
    }
    const auto e = einstein.estimate(core::observe::kAll, kStride * kTimeStep, 0.5);
    const double meanMass = sim.particles().mass.mean();
    std::cout << "unbalanced charges: T_eff/T = " << e.temperature / kTemperature << " +- " << e.temperatureError / kTemperature
              << ", chi_z m gamma = " << e.mobility * meanMass * kFriction << "\n";
    EXPECT_LT(e.temperature / kTemperature, 1.0 - 5.0 * e.temperatureError / kTemperature);
    EXPECT_LT(e.temperature / kTemperature, 0.9);
}

TEST(InteractingFluid, GentleShearKeepsTeffEqualsT)
{
    // The Berthier–Barrat limit (physics.md §10 item 10): Lees–Edwards shear at γ̇ τ_α ≈ 0.05
    // (τ_α ≈ d_L²/D ≈ 1.7 µs), the bath acting on the peculiar velocities: T_eff → T by the
    // mobility route and 2Tχ_k = 1 − F_s, with the same bounds as at rest.
    const FluidRun run = runFluid(104, 1.0, kRealisations, 3e4);
    const auto [teff, teffErr] = mobilityTemperature(run);
    EXPECT_NEAR(teff / kTemperature, 1.0, 4.0 * teffErr / kTemperature + 0.06);
    EXPECT_LT(teffErr / kTemperature, 0.15) << "too noisy to test anything";
    EXPECT_LE(isfViolation(run.fs, run.chi, run.chiErr), 1.0);
}
