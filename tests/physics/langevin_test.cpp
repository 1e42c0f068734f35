// SPDX-License-Identifier: MIT
/// Statistics of the BAOAB Langevin thermostat (physics.md §7, §10 item 11): the harmonic
/// oscillator identities, the peculiar-velocity temperature of free particles under SLLOD shear,
/// and equipartition plus the configurational temperature of a thermostatted Hertz fluid.
///
/// Every stochastic bound is kSigmas standard errors, the standard error being estimated from the
/// spread of block means over time (core::observe::BlockAverage); blocks span many correlation
/// times. Seeds are fixed, so the outcome is deterministic.
#include "core/box.hpp"
#include "core/contact/contact_law.hpp"
#include "core/contact/material.hpp"
#include "core/integrate/langevin.hpp"
#include "core/integrate/time_step.hpp"
#include "core/observe/block_average.hpp"
#include "core/observe/running_stats.hpp"
#include "core/observe/thermo.hpp"
#include "core/particle_system.hpp"
#include "core/prepare/packing.hpp"
#include "core/random/random_stream.hpp"
#include "core/simulation.hpp"

#include "approx.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace {

using core::Box;
using core::Index;
using core::ParticleSystem;
using core::Vec3;
using core::integrate::Langevin;
using core::observe::BlockAverage;
using core::observe::Estimate;
using core::random::RandomStream;
using core::random::StreamId;

// 4σ: a correct implementation fails a single check with probability ~6e-5 (Gaussian tails).
constexpr double kSigmas = 4.0;
// Fewest closed blocks behind an error bar: below this the standard error is itself too uncertain.
constexpr Index kMinBlocks = 20;

/// N particles of equal mass m (radius 1 m, density chosen for m) at rest.
ParticleSystem equalMasses(Index n, double mass)
{
    ParticleSystem ps(n);
    const double radius = 1.0;
    ps.setSpheres(Eigen::VectorXd::Constant(n, radius), Eigen::VectorXi::Zero(n),
                  mass / ((4.0 / 3.0) * std::numbers::pi * radius * radius * radius));
    return ps;
}

void expectWithinSigmas(const Estimate& e, double expected, const char* what)
{
    ASSERT_GE(e.blocks, kMinBlocks) << what;
    EXPECT_LE(std::abs(e.mean - expected), kSigmas * e.standardError)
        << what << ": measured " << e.mean << " ± " << e.standardError << " (1σ from " << e.blocks
        << " block means), expected " << expected << "; statistical bound of " << kSigmas << "σ";
}

// ---------------------------------------------------------------------------------------------
// 5. Harmonic oscillator: U = ½ k |r − r0|², ω = √(k/m) = 1 rad/s.

constexpr Index kOscillators = 1000;
constexpr double kOscillatorMass = 1.5;            // [kg]
constexpr double kOscillatorOmega = 1.0;           // [rad/s]
constexpr double kOscillatorTemperature = 0.8;     // [J]
constexpr double kOscillatorFriction = 1.0;        // γ [1/s] ≈ ω: correlation times ≈ 1 s
constexpr double kOscillatorBurnIn = 50.0;         // [s] ≫ 1/γ from a state drawn at the exact T
constexpr double kOscillatorDuration = 10000.0;    // [s] → 20000 (ωΔt = 0.5) / 6667 (1.5) steps
constexpr Index kOscillatorBlocks = 40;

struct OscillatorStatistics {
    Estimate configurational; ///< k⟨q_α²⟩/T per component
    Estimate kinetic;         ///< m⟨c_α²⟩/T per component, on-step velocities
};

OscillatorStatistics sampleOscillators(double omegaDt, std::uint64_t seed)
{
    const double k = kOscillatorMass * kOscillatorOmega * kOscillatorOmega;
    const double dt = omegaDt / kOscillatorOmega;
    const double temperature = kOscillatorTemperature;
    ParticleSystem ps = equalMasses(kOscillators, kOscillatorMass);
    Box box(Vec3::Constant(1e6)); // |q| ~ 1 m: nothing ever wraps
    const Vec3 centre = Vec3::Constant(0.5e6);
    RandomStream init(seed, StreamId::Test);
    for (Index p = 0; p < kOscillators; ++p) {
        for (int a = 0; a < 3; ++a) {
            ps.position(a, p) = centre[a] + init.gaussian(std::sqrt(temperature / k));
            ps.velocity(a, p) = init.gaussian(std::sqrt(temperature / kOscillatorMass));
        }
    }
    const auto forces = [&] {
        for (Index p = 0; p < ps.size(); ++p)
            ps.force.col(p) = -k * box.separation(ps.position.col(p), centre).dr;
    };
    forces();
    const Langevin bath{temperature, kOscillatorFriction};
    RandomStream noise(seed, StreamId::Langevin);

    const auto burnIn = static_cast<Index>(std::ceil(kOscillatorBurnIn / dt));
    for (Index s = 0; s < burnIn; ++s) core::integrate::baoabStep(ps, box, dt, 0.0, bath, noise, forces);

    const auto steps = static_cast<Index>(std::ceil(kOscillatorDuration / dt));
    BlockAverage configurational(steps / kOscillatorBlocks);
    BlockAverage kinetic(steps / kOscillatorBlocks);
    const double components = 3.0 * static_cast<double>(kOscillators);
    for (Index s = 0; s < steps; ++s) {
        core::integrate::baoabStep(ps, box, dt, 0.0, bath, noise, forces);
        double q2 = 0.0;
        for (Index p = 0; p < ps.size(); ++p) q2 += box.separation(ps.position.col(p), centre).dr.squaredNorm();
        configurational.add(k * q2 / (components * temperature));
        kinetic.add(2.0 * core::observe::kineticEnergy(ps) / (components * temperature));
    }
    return {configurational.estimate(), kinetic.estimate()};
}

constexpr double kOmegaDts[] = {0.5, 1.5};

// ---------------------------------------------------------------------------------------------
// 6. Free particles under SLLOD shear with the bath on the peculiar velocities.

constexpr Index kFreeParticles = 1000;
constexpr double kFreeMass = 2.0;          // [kg]
constexpr double kFreeTemperature = 0.5;   // [J]
constexpr double kFreeFriction = 1.0;      // γ [1/s]
constexpr double kFreeShearRate = 1.0;     // γ̇ [1/s]: γ̇/γ = 1, a 50% flow-axis excess
constexpr double kFreeDt = 0.1;            // [s], γΔt = 0.1
constexpr Index kFreeBurnIn = 200;         // 20/γ
constexpr Index kFreeSteps = 40000;        // 4000/γ
constexpr Index kFreeBlocks = 40;

} // namespace

TEST(BaoabHarmonicOscillator, ConfigurationalVarianceIsExactAtAnyStableStep)
{
    for (const double omegaDt : kOmegaDts) {
        const OscillatorStatistics s = sampleOscillators(omegaDt, 11);
        // k⟨q²⟩/T = 1 exactly for BAOAB; ABOBA (the wrong splitting) gives 1/(1 − ω²Δt²/4).
        expectWithinSigmas(s.configurational, 1.0, omegaDt == 0.5 ? "k<q^2>/T at omega dt = 0.5"
                                                                   : "k<q^2>/T at omega dt = 1.5");
    }
}

TEST(BaoabHarmonicOscillator, OnStepKineticTemperatureIsLowByOmegaDtSquaredOverFour)
{
    for (const double omegaDt : kOmegaDts) {
        const OscillatorStatistics s = sampleOscillators(omegaDt, 12);
        const double expected = 1.0 - 0.25 * omegaDt * omegaDt;
        expectWithinSigmas(s.kinetic, expected, omegaDt == 0.5 ? "m<c^2>/T at omega dt = 0.5"
                                                               : "m<c^2>/T at omega dt = 1.5");
        if (omegaDt == 1.5) {
            // The bias is resolved: the measured value is many σ away from the unbiased T.
            EXPECT_GT(std::abs(s.kinetic.mean - 1.0), 10.0 * kSigmas * s.kinetic.standardError)
                << "kinetic temperature " << s.kinetic.mean << " not distinguishable from T";
        }
    }
}

namespace {

/// Exact stationary covariance of the on-step peculiar velocities of force-free BAOAB with SLLOD:
/// per step c_y' = a c_y + s ξ_y and c_x' = a c_x − a hγ̇ c_y + s ξ_x − (hγ̇/2) s ξ_y (a = e^{−γh},
/// s² = (T/m)(1 − a²)), whose fixed point Σ = AΣAᵀ + Q is, in units of T/m,
///   Σ_yy = Σ_zz = 1,  Σ_xy = −hγ̇ (1 + a²)/(2(1 − a²)),  Σ_xx = 1 + (hγ̇)²/4 + 2a²(hγ̇)²/(1 − a²)².
/// As h → 0: Σ_xx → 1 + γ̇²/(2γ²) and Σ_xy → −γ̇/(2γ), the inertial Brownian particle in shear flow.
struct ShearedFreeCovariance {
    double xx;
    double xy;
};

ShearedFreeCovariance shearedFreeCovariance(double friction, double shearRate, double dt)
{
    const double a2 = std::exp(-2.0 * friction * dt);
    const double hg = dt * shearRate;
    return {1.0 + 0.25 * hg * hg + 2.0 * a2 * hg * hg / ((1.0 - a2) * (1.0 - a2)),
            -hg * (1.0 + a2) / (2.0 * (1.0 - a2))};
}

} // namespace

TEST(LangevinShear, ThermostatActsOnPeculiarVelocitiesOfFreeParticles)
{
    // What is checked: with zero force and γ̇ > 0, m⟨c_y²⟩ = m⟨c_z²⟩ = T (SLLOD does not heat the
    // gradient and vorticity components), and m⟨c_x²⟩, m⟨c_x c_y⟩ equal the exact discrete values
    // above: the flow component carries the physical excess T γ̇²/(2γ²) of an inertial particle
    // dragged towards the streaming flow, which is absent (⟨c_x²⟩ = T) if the SLLOD term is
    // missing, and which becomes ∝ (γ̇ L_y)² if the bath acted on lab-frame velocities.
    ParticleSystem ps = equalMasses(kFreeParticles, kFreeMass);
    Box box(Vec3::Constant(20.0)); // crossings of the sliding y faces happen all the time
    RandomStream init(21, StreamId::Test);
    for (Index p = 0; p < ps.size(); ++p)
        for (int a = 0; a < 3; ++a) {
            ps.position(a, p) = init.uniform() * box.length()[a];
            ps.velocity(a, p) = init.gaussian(std::sqrt(kFreeTemperature / kFreeMass));
        }
    const Langevin bath{kFreeTemperature, kFreeFriction};
    RandomStream noise(21, StreamId::Langevin);
    const auto noForce = [] {};
    for (Index s = 0; s < kFreeBurnIn; ++s)
        core::integrate::baoabStep(ps, box, kFreeDt, kFreeShearRate, bath, noise, noForce);

    const Index perBlock = kFreeSteps / kFreeBlocks;
    BlockAverage xx(perBlock), yy(perBlock), zz(perBlock), xy(perBlock);
    const double scale = kFreeMass / (static_cast<double>(kFreeParticles) * kFreeTemperature);
    for (Index s = 0; s < kFreeSteps; ++s) {
        core::integrate::baoabStep(ps, box, kFreeDt, kFreeShearRate, bath, noise, noForce);
        const auto& c = ps.velocity;
        xx.add(scale * c.row(0).squaredNorm());
        yy.add(scale * c.row(1).squaredNorm());
        zz.add(scale * c.row(2).squaredNorm());
        xy.add(scale * c.row(0).dot(c.row(1)));
    }
    EXPECT_GT(box.strain(), 1000.0); // the shear really ran
    const ShearedFreeCovariance exact = shearedFreeCovariance(kFreeFriction, kFreeShearRate, kFreeDt);
    expectWithinSigmas(yy.estimate(), 1.0, "m<c_y^2>/T");
    expectWithinSigmas(zz.estimate(), 1.0, "m<c_z^2>/T");
    expectWithinSigmas(xx.estimate(), exact.xx, "m<c_x^2>/T");
    expectWithinSigmas(xy.estimate(), exact.xy, "m<c_x c_y>/T");
    // The flow-axis excess is resolved, so a missing SLLOD term (m⟨c_x²⟩ = T) would fail.
    EXPECT_GT(xx.estimate().mean - 1.0, 10.0 * kSigmas * xx.estimate().standardError);
}

namespace {

// ---------------------------------------------------------------------------------------------
// 7. Thermostatted frictionless Hertz fluid of glass beads.

constexpr Index kFluidCount = 150;
constexpr double kFluidPhi = 0.35;            // highest φ random sequential insertion accepts
constexpr double kFluidOverlap = 1e-3;        // typical δ/d_L: T = V(δ = 1e-3 d_L) for an L–L pair
constexpr double kFluidReferenceOverlap = 5e-3; // δ_ref/d_L for Δt: V(5e-3 d) ≈ 56 T is never reached
constexpr double kFluidFrictionSteps = 500.0; // 1/γ in time steps: KE decorrelates in ~250 steps
constexpr Index kFluidBurnIn = 20000;
constexpr Index kFluidSteps = 800000;
constexpr Index kFluidSampleEvery = 10;
constexpr Index kFluidBlocks = 40;

struct FluidStatistics {
    Estimate kinetic;                 ///< ⟨½ m c²⟩ per particle / T
    double configurational = 0.0;     ///< ⟨|∇E|²⟩/⟨∇²E⟩ / T
    double configurationalError = 0.0;
    Index blocks = 0;
    double contactsPerSample = 0.0;   ///< mean number of overlapping pairs
    double meanMaxOverlap = 0.0;      ///< mean over samples of max δ/d_L
};

FluidStatistics sampleHertzFluid()
{
    using core::contact::FrictionlessHertz;
    using core::contact::Hertz;
    const core::contact::Material glass;
    core::prepare::PackingSpec spec;
    spec.count = kFluidCount;
    spec.insertionPhi = kFluidPhi;
    spec.seed = 31;
    auto [particles, box] = core::prepare::insertRandomly(spec, glass.density);

    const double estar = glass.effectiveModulus();
    const double largeDiameter = 2.0 * spec.largeRadius;
    const double hertzCoefficient = (8.0 / 15.0) * estar * std::sqrt(0.5 * spec.largeRadius); // c of V = c δ^{5/2}
    const double temperature = hertzCoefficient * std::pow(kFluidOverlap * largeDiameter, 2.5);

    RandomStream init(31, StreamId::Test);
    for (Index p = 0; p < particles.size(); ++p)
        for (int a = 0; a < 3; ++a)
            particles.velocity(a, p) = init.gaussian(std::sqrt(temperature / particles.mass[p]));

    const double dt = core::integrate::chooseTimeStep(glass, particles, kFluidReferenceOverlap * largeDiameter);
    const FrictionlessHertz law{Hertz{{estar, 0.0}}, {}}; // ζ = 0: the forces are −∇E exactly
    core::Simulation<FrictionlessHertz> sim(std::move(particles), box, law, 0.2 * spec.largeRadius, dt);
    sim.setThermostat(Langevin{temperature, 1.0 / (kFluidFrictionSteps * dt)}, 31);
    sim.run(kFluidBurnIn);

    const Index samples = kFluidSteps / kFluidSampleEvery;
    const Index perBlock = samples / kFluidBlocks;
    BlockAverage kinetic(perBlock), forceSquared(perBlock), laplacian(perBlock);
    core::observe::RunningStats contacts, maxOverlap;
    const auto& ps = sim.particles();
    for (Index s = 0; s < samples; ++s) {
        sim.run(kFluidSampleEvery);
        kinetic.add(core::observe::kineticEnergy(ps) / (static_cast<double>(ps.size()) * temperature));
        // ∇E = −F (the forces of the last evaluation, at these positions); ∇²E = Σ_pairs
        // 2[V'' + 2V'/r] with V = c δ^{5/2}, δ = σ − r: V'' = (15/4)c δ^{1/2}, V' = −(5/2)c δ^{3/2}.
        double lap = 0.0;
        double largest = 0.0;
        Index touching = 0;
        for (const auto& pair : sim.neighbors().pairs()) {
            const double ri = ps.radius[pair.i];
            const double rj = ps.radius[pair.j];
            const double r = sim.box().separation(ps.position.col(pair.i), ps.position.col(pair.j)).dr.norm();
            const double overlap = ri + rj - r;
            if (overlap <= 0.0) continue;
            const double c = (8.0 / 15.0) * estar * std::sqrt(ri * rj / (ri + rj));
            lap += 2.0 * ((15.0 / 4.0) * c * std::sqrt(overlap) - 5.0 * c * overlap * std::sqrt(overlap) / r);
            largest = std::max(largest, overlap / largeDiameter);
            ++touching;
        }
        forceSquared.add(ps.force.squaredNorm() / temperature);
        laplacian.add(lap);
        contacts.add(static_cast<double>(touching));
        maxOverlap.add(largest);
    }

    FluidStatistics out;
    out.kinetic = kinetic.estimate();
    // Ratio of means with a delta-method error from the block means: z_b = A_b − R B_b.
    const auto& a = forceSquared.blockMeans();
    const auto& b = laplacian.blockMeans();
    double sumA = 0.0;
    double sumB = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        sumA += a[k];
        sumB += b[k];
    }
    const double ratio = sumA / sumB;
    core::observe::RunningStats z;
    for (std::size_t k = 0; k < a.size(); ++k) z.add(a[k] - ratio * b[k]);
    out.configurational = ratio;
    out.configurationalError = z.naiveStandardError() / (sumB / static_cast<double>(b.size()));
    out.blocks = static_cast<Index>(a.size());
    out.contactsPerSample = contacts.mean();
    out.meanMaxOverlap = maxOverlap.mean();
    return out;
}

} // namespace

TEST(LangevinHertzFluid, KineticAndConfigurationalTemperaturesEqualTheBath)
{
    const FluidStatistics s = sampleHertzFluid();
    // The fluid must really interact, at the intended overlaps, for the check to mean anything.
    EXPECT_GT(s.contactsPerSample, 1.0);
    EXPECT_GT(s.meanMaxOverlap, 0.3 * kFluidOverlap);
    EXPECT_LT(s.meanMaxOverlap, 10.0 * kFluidOverlap);
    expectWithinSigmas(s.kinetic, 1.5, "<(1/2) m c^2>/T per particle");
    ASSERT_GE(s.blocks, kMinBlocks);
    EXPECT_LE(std::abs(s.configurational - 1.0), kSigmas * s.configurationalError)
        << "T_conf/T = <|grad E|^2>/(T <lap E>) = " << s.configurational << " ± " << s.configurationalError
        << " (1σ, delta method over " << s.blocks << " block means); statistical bound of " << kSigmas << "σ";
}
