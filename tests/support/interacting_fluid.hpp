// SPDX-License-Identifier: MIT
/// A thermostatted interacting Hertz fluid and its FDR measurements (physics.md §10 items 7 and 8):
/// D_z against the switch-on mobility, 2Tχ_k against 1 − F_s(k, t), each with the error from its
/// own data. Shared by the physics tests (CI size) and their validation twins.
#pragma once

#include "core/observe/einstein.hpp"
#include "core/observe/linear_fit.hpp"
#include "core/observe/self_scattering.hpp"
#include "core/prepare/packing.hpp"
#include "core/simulation.hpp"
#include "core/switch_on_response.hpp"

#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace test::fluid {

using core::Index;
using FluidSimulation = core::Simulation<core::contact::FrictionlessHertz>;

// Hard-sphere-like Hertz fluid at φ = 0.35 (below freezing at 0.494): 250 bidisperse glass spheres
// of R_L = 0.1 µm in a box of 7 d_L; T gives thermal speeds ≈ 1 m/s and overlaps of ~2% of d at
// a collision; the Langevin friction γ = 1e7/s makes 1/γ ≈ 10 contact times.
inline constexpr Index kParticles = 250;
inline constexpr double kTemperature = 1e-14; // J
inline constexpr double kFriction = 1e7;      // γ [1/s]
inline constexpr double kTimeStep = 2e-10;    // s: ω_pair Δt ≈ 0.14 at a collision at 3 thermal speeds
inline constexpr Index kStride = 10;          // steps between samples
inline constexpr Index kLags = 1000;          // samples per realisation: 2 µs, MSD ≈ 4 d_L²
inline constexpr Index kSpacing = kLags / 4;  // samples between switch-on origins: 4 replicas run at once
inline constexpr double kDiameter = 2e-7;     // d_L [m]
// f d/T = 0.25: the AD signal f χ t against its noise √(MSD/N) per realisation needs it; the
// non-linear correction is O((f d/T)²) and is what the validation twin bounds.
inline constexpr double kForce = 0.25 * kTemperature / kDiameter;
// The FDR holds for the continuous dynamics; the sampled discrete one obeys it to O((ωΔt)²), a
// relative error of order (ωΔt)²/4 ≈ 0.5% at a collision. Measured on the ratio MSD f/(2T AD) at
// the shortest lag, 1e-8 s: 1.0082 ± 0.0010 (960 realisations), so 1% of each value is allowed.
inline constexpr double kDiscretisation = 0.01;
// F_s errors from independent time blocks of 2 kLags samples (origins within each block).
inline constexpr Index kBlockSamples = 2 * kLags;

inline FluidSimulation thermalFluid(std::uint64_t seed)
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
    FluidSimulation sim(in.particles, in.box, test::frictionless(test::glass()), 2e-8, kTimeStep);
    sim.setThermostat(core::integrate::Langevin{kTemperature, kFriction}, seed + 2);
    for (Index s = 0; s < 10000; ++s) sim.step(); // 2 µs = 20/γ: equilibrated
    return sim;
}

inline Eigen::VectorXd unwrappedZ(const FluidSimulation& sim)
{
    const auto& ps = sim.particles();
    return ps.position.row(2).transpose() + sim.box().length().z() * ps.image.row(2).transpose().cast<double>();
}

/// One unperturbed run with the switch-on replicas of the mobility (when `mobility`) and of the
/// ISF at `n` (k = 2πn/L_z; n need not be an integer, for the negative control).
struct FluidRun {
    core::observe::EinsteinCurves msd;
    core::observe::EinsteinEstimate diffusion;
    Eigen::VectorXd ad, adErr;       // switch-on ⟨εΔz⟩ and its standard error
    Eigen::MatrixXd adRealisations;  // per realisation
    Eigen::MatrixXd chiRealisations; // χ_k per realisation
    Eigen::VectorXd fs, fsErr;       // F_s(k, t) and its standard error over time blocks
    Eigen::VectorXd chi, chiErr;     // χ_k(t)
    double wavenumber = 0.0;
};

inline FluidRun runFluid(std::uint64_t seed, double n, Index realisations, bool mobility = true, double shearRate = 0.0)
{
    using core::contact::FrictionlessHertz;
    auto sim = thermalFluid(seed);
    sim.setShearRate(shearRate);
    const double k = 2.0 * M_PI * n / sim.box().length().z();
    core::SwitchOnResponse<FrictionlessHertz> drift(sim.law(), kForce, kLags, kSpacing, mobility ? realisations : 0, seed + 3);
    core::SwitchOnResponse<FrictionlessHertz> isf(sim.law(), kForce, kLags, kSpacing, realisations, seed + 4, k);
    core::observe::SelfScattering fs(k, kLags, 10);
    const Index samples = kSpacing * (realisations - 1) + kLags + 1;
    std::vector<core::observe::SelfScattering> fsBlocks(static_cast<std::size_t>(samples / kBlockSamples),
                                                        core::observe::SelfScattering(k, kLags, 10));
    core::observe::EinsteinMeasurement einstein(sim.particles(), Eigen::VectorXd(), 0.0, kLags, 10, kBlockSamples);
    for (Index s = 1; s <= samples * kStride; ++s) {
        sim.step();
        drift.step();
        isf.step();
        if (s % kStride != 0) continue;
        einstein.add(sim.particles(), sim.box().length().z());
        const Eigen::VectorXd z = unwrappedZ(sim);
        fs.add(z);
        const auto block = static_cast<std::size_t>((s / kStride - 1) / kBlockSamples);
        if (block < fsBlocks.size()) fsBlocks[block].add(z);
        drift.sample(sim);
        isf.sample(sim);
    }
    EXPECT_EQ(isf.completed(), realisations);
    const double sampleTime = kStride * kTimeStep;
    FluidRun out;
    out.msd = einstein.curves(core::observe::kAll, sampleTime);
    out.diffusion = einstein.estimate(core::observe::kAll, sampleTime, 0.5);
    if (mobility) {
        out.ad = drift.mean(core::observe::kAll);
        out.adErr = drift.standardError(core::observe::kAll);
        out.adRealisations = drift.realisations(core::observe::kAll);
    }
    out.chiRealisations = (k / kForce) * isf.realisations(core::observe::kAll);
    out.fs = fs.mean();
    Eigen::MatrixXd blockMeans(static_cast<Index>(fsBlocks.size()), kLags + 1);
    for (std::size_t b = 0; b < fsBlocks.size(); ++b) blockMeans.row(static_cast<Index>(b)) = fsBlocks[b].mean().transpose();
    const Eigen::RowVectorXd blockMean = blockMeans.colwise().mean();
    const double blocks = static_cast<double>(fsBlocks.size());
    out.fsErr = ((blockMeans.rowwise() - blockMean).colwise().squaredNorm() / (blocks * (blocks - 1.0))).cwiseSqrt().transpose();
    out.chi = (k / kForce) * isf.mean(core::observe::kAll);
    out.chiErr = (k / kForce) * isf.standardError(core::observe::kAll);
    out.wavenumber = k;
    return out;
}

/// A ratio or difference that the FDR sets, with its standard error.
struct Measured {
    double value;
    double error;
};

/// T_eff = D_z/χ_z with χ_z from the switch-on AD on the same window as D_z, and its error.
inline Measured mobilityTemperature(const FluidRun& run)
{
    const double hi = run.msd.lagTime[kLags];
    const auto fitAd = core::observe::slopeOverRealisations(run.msd.lagTime, run.adRealisations, 0.5 * hi, hi);
    const double chi = fitAd.slope / kForce;
    const double chiErr = fitAd.slopeError / kForce;
    const double teff = run.diffusion.diffusion / chi;
    const double teffErr = teff * std::hypot(run.diffusion.diffusionError / run.diffusion.diffusion, chiErr / chi);
    std::cout << "D_z = " << run.diffusion.diffusion << " +- " << run.diffusion.diffusionError << " m^2/s, chi_z = " << chi
              << " +- " << chiErr << " s/kg, T_eff/T = " << teff / kTemperature << " +- " << teffErr / kTemperature << "\n";
    return {teff / kTemperature, teffErr / kTemperature};
}

/// T_eff from the parametric slope dχ_k/dF_s = −1/(2T) over the whole curve (one temperature
/// covers all times in equilibrium), in units of T, with the error from the realisations' spread.
inline Measured isfTemperature(const FluidRun& run)
{
    const auto fit = core::observe::slopeOverRealisations(run.fs, run.chiRealisations, -1.0, 2.0);
    const double teff = -0.5 / fit.slope;
    const double teffErr = teff * fit.slopeError / std::abs(fit.slope);
    std::cout << "  T_eff(ISF)/T = " << teff / kTemperature << " +- " << teffErr / kTemperature << "\n";
    return {teff / kTemperature, teffErr / kTemperature};
}

/// MSD f/(2T AD) at `lag`, which the FDR sets to 1 at every time, ballistic ones included.
inline Measured parametricRatio(const FluidRun& run, Index lag)
{
    const double ratio = run.msd.msd[lag] * kForce / (2.0 * kTemperature * run.ad[lag]);
    const double error = ratio * std::hypot(run.msd.msdError[lag] / run.msd.msd[lag], run.adErr[lag] / run.ad[lag]);
    std::cout << "  t = " << static_cast<double>(lag * kStride) * kTimeStep << " s: MSD f/(2T AD) = " << ratio << " +- " << error << "\n";
    return {ratio, error};
}

/// max over lags of |2Tχ_k(t) − (1 − F_s(k, t))| in units of its allowed deviation, `sigmas`
/// standard errors (χ_k from the realisations, F_s from time blocks) plus the discretisation
/// error of the value. ≤ 1 is the relation holding.
inline double isfViolation(const FluidRun& run, double sigmas)
{
    double worst = 0.0;
    for (Index lag = 10; lag < run.fs.size(); lag += 10) {
        const double lhs = 2.0 * kTemperature * run.chi[lag];
        const double rhs = 1.0 - run.fs[lag];
        const double allowed = sigmas * std::hypot(2.0 * kTemperature * run.chiErr[lag], run.fsErr[lag]) + kDiscretisation * std::abs(rhs);
        worst = std::max(worst, std::abs(lhs - rhs) / allowed);
    }
    return worst;
}

} // namespace test::fluid
