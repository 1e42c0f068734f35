// SPDX-License-Identifier: MIT
/// The Edwards sampler as dynamics: NVE energy conservation on U with drift ∝ Δt², T_conf and the
/// kinetic temperature equal to T_aux, restarts bit-identical, extreme schedules finite.
#include "core/contact/contact_law.hpp"
#include "core/edwards/edwards_sampler.hpp"
#include "core/edwards/schedule.hpp"
#include "core/io/checkpoint.hpp"
#include "core/prepare/packing.hpp"
#include "core/random/random_stream.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <filesystem>
#include <vector>

using core::Index;
using core::edwards::EdwardsSampler;

namespace {

/// A jammed frictionless packing of 64 glass spheres at φ = 0.68 from the engine's protocol
/// (prepared once per test binary: about a second).
struct Packing {
    core::ParticleSystem particles;
    core::Box box{core::Vec3::Ones()};
    core::contact::Hertz hertz{};
    double energyScale = 0.0; ///< E/N of the packing [J]
    double cJ = 0.0;          ///< 1/⟨k_n⟩ [m/N]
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
        Packing out;
        out.particles = sim.particles();
        out.particles.velocity.setZero();
        out.box = sim.box();
        out.hertz = core::contact::Hertz{{glass.effectiveModulus(), 0.0}};
        out.energyScale = state.elasticEnergy / 64.0;
        core::neighbor::NeighborList list(5e-6);
        list.build(out.particles, out.box);
        core::edwards::Landscape l;
        core::edwards::evaluateLandscape(out.hertz, out.particles, out.box, list, 1.0, l);
        double k = 0.0;
        for (const auto& c : l.contacts) k += c.secondDerivative;
        out.cJ = static_cast<double>(l.contacts.size()) / k;
        return out;
    }();
    return p;
}

core::edwards::SamplerParams params(double omegaDt = 0.2)
{
    core::edwards::SamplerParams s;
    s.jammedCoefficient = packing().cJ;
    s.skin = 5e-6;
    s.targetOmegaDt = omegaDt;
    return s;
}

/// Maxwell velocities at temperature T [J].
void thermalize(core::ParticleSystem& p, double temperature, std::uint64_t seed)
{
    core::random::RandomStream rng(seed, core::random::StreamId::Test);
    for (Index i = 0; i < p.size(); ++i)
        for (int a = 0; a < 3; ++a) p.velocity(a, i) = rng.gaussian(std::sqrt(temperature / p.mass[i]));
}

/// Max |H(t) − H(0)| / KE(0) of NVE on U over a fixed simulated time.
double nveError(double omegaDt, double duration)
{
    const Packing& pk = packing();
    core::ParticleSystem particles = pk.particles;
    const double tAux = 1e-3 * pk.energyScale, tStar = 1e-1 * pk.energyScale;
    thermalize(particles, tAux, 11);
    EdwardsSampler s(particles, pk.box, pk.hertz, params(omegaDt), tStar, tAux);
    const double ke0 = s.kineticEnergy();
    const double h0 = ke0 + s.potential();
    double worst = 0.0;
    const auto steps = static_cast<Index>(std::ceil(duration / s.timeStep()));
    for (Index k = 0; k < steps; ++k) {
        s.stepWithoutBath();
        worst = std::max(worst, std::abs(s.kineticEnergy() + s.potential() - h0));
    }
    EXPECT_LE(s.particles().force.rowwise().sum().norm(), 1e-9 * s.particles().force.cwiseAbs().maxCoeff()); // Newton III
    return worst / ke0;
}

} // namespace

TEST(EdwardsSampler, NveConservesTheEnergyOfUWithErrorScalingAsDtSquared)
{
    // Same simulated time, Δt halved: the Verlet energy error must drop by 4 (2nd order).
    EdwardsSampler probe(packing().particles, packing().box, packing().hertz, params(0.2), 1e-1 * packing().energyScale,
                         1e-3 * packing().energyScale);
    const double duration = 4000 * probe.timeStep();
    const double coarse = nveError(0.2, duration);
    const double fine = nveError(0.1, duration);
    std::cout << "NVE on U: max |dH|/KE0 = " << coarse << " (omega dt 0.2), " << fine << " (0.1), ratio " << coarse / fine << "\n";
    EXPECT_LT(coarse, 2e-2) << "energy error relative to the initial kinetic energy";
    EXPECT_GT(coarse / fine, 3.0);
    EXPECT_LT(coarse / fine, 5.5);
}

TEST(EdwardsSampler, ConfigurationalAndKineticTemperaturesEqualTAux)
{
    const Packing& pk = packing();
    const double tAux = 1e-6 * pk.energyScale, tStar = 1e-2 * pk.energyScale;
    core::edwards::SamplerParams p = params(0.2);
    p.frictionRatio = 0.05;
    EdwardsSampler s(pk.particles, pk.box, pk.hertz, p, tStar, tAux);
    s.setNoiseSeed(5);
    for (int k = 0; k < 10000; ++k) s.step();
    // 20 blocks of 2000 steps; each block's ratio of sums, then mean and standard error.
    constexpr int kBlocks = 20, kPerBlock = 2000, kEvery = 5;
    std::vector<double> conf, kin;
    for (int b = 0; b < kBlocks; ++b) {
        double num = 0.0, den = 0.0, tk = 0.0;
        for (int k = 1; k <= kPerBlock; ++k) {
            s.step();
            if (k % kEvery) continue;
            num += s.configurationalNumerator();
            den += s.landscape().laplacian;
            tk += s.kineticTemperature();
        }
        conf.push_back(num / den / tAux);
        kin.push_back(tk / (kPerBlock / kEvery) / tAux);
    }
    const auto meanErr = [](const std::vector<double>& v) {
        double m = 0.0, q = 0.0;
        for (double x : v) m += x / static_cast<double>(v.size());
        for (double x : v) q += (x - m) * (x - m);
        return std::pair{m, std::sqrt(q / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()))};
    };
    const auto [tc, tcErr] = meanErr(conf);
    const auto [tk, tkErr] = meanErr(kin);
    std::cout << "T_conf/T_aux = " << tc << " +- " << tcErr << ", T_kin/T_aux = " << tk << " +- " << tkErr << "\n";
    // Statistical bounds: 4 standard errors (block errors), and the test must have the power to
    // see a 5% error. BAOAB samples configurations without Δt bias (harmonic modes exactly); the
    // on-step kinetic temperature is low by ≤ (ω_max Δt)²/4 = 1% (physics.md §7.1).
    EXPECT_LT(tcErr, 0.0125);
    EXPECT_NEAR(tc, 1.0, 4.0 * tcErr) << "T_conf/T_aux = " << tc << " +- " << tcErr;
    EXPECT_LT(tkErr, 0.0125);
    EXPECT_NEAR(tk, 1.0, 4.0 * tkErr + 0.01) << "T_kin/T_aux = " << tk << " +- " << tkErr;
    // Equipartition in the jammed limit: <E_J> ≈ (n_eff/2) T_aux, n_eff ≤ 3N − 3 (physics.md §6.3 (v)).
    EXPECT_LT(s.landscape().jammedEnergy, 3.0 * 64 * tAux);
}

TEST(EdwardsSampler, ContinuationFromAStoredStateIsBitIdentical)
{
    const Packing& pk = packing();
    const double u = pk.energyScale;
    const std::string file = (std::filesystem::temp_directory_path() / "edwards_branch_test.h5").string();
    // Parent path, then a child with its own seed and temperatures: straight through...
    EdwardsSampler straight(pk.particles, pk.box, pk.hertz, params(), 3.4e-2 * u, 3e-6 * u);
    straight.setNoiseSeed(1);
    for (int k = 0; k < 1500; ++k) straight.step();
    const core::SimulationState branchPoint = straight.state();
    const auto child = [&](EdwardsSampler& s) {
        // As the program starts a path: its own noise, its temperatures, a re-check of Δt.
        s.setNoiseSeed(2);
        s.setTemperatures(3.4e-2 * u, 3e-6 * u);
        s.recheckTimeStep();
        for (int k = 1; k <= 1500; ++k) {
            s.setTemperatures(3.4e-2 * u * std::pow(1e-2, k / 1500.0), 3e-6 * u);
            if (s.recheckDue()) s.recheckTimeStep();
            s.step();
        }
    };
    child(straight);
    // ... and from the branch point written to a file and read back (as the program does).
    {
        auto h5 = core::io::H5File::create(file);
        core::io::writeState(h5, "/state", branchPoint);
        h5.commit();
    }
    const auto h5 = core::io::H5File::openReadOnly(file);
    EdwardsSampler fromFile = EdwardsSampler::fromState(core::io::readState(h5, "/state"), pk.hertz, params(), 3.4e-2 * u);
    child(fromFile);
    std::filesystem::remove(file);
    EXPECT_TRUE(fromFile.particles().position == straight.particles().position);
    EXPECT_TRUE(fromFile.particles().velocity == straight.particles().velocity);
    EXPECT_EQ(fromFile.timeStep(), straight.timeStep());
    EXPECT_EQ(fromFile.stepCount(), 3000);
}

TEST(EdwardsSampler, MidPathRestartWithItsRecheckClockIsBitIdentical)
{
    const Packing& pk = packing();
    const double u = pk.energyScale;
    core::edwards::SamplerParams p = params();
    p.recheckEvery = 200;
    const auto run = [&](EdwardsSampler& s, int from, int to) {
        for (int k = from + 1; k <= to; ++k) {
            s.setTemperatures(1e-2 * u, 1e-5 * u * std::pow(1e-6, k / 3000.0));
            if (s.recheckDue()) s.recheckTimeStep();
            s.step();
        }
    };
    EdwardsSampler straight(pk.particles, pk.box, pk.hertz, p, 1e-2 * u, 1e-5 * u);
    straight.setNoiseSeed(9);
    EdwardsSampler first(pk.particles, pk.box, pk.hertz, p, 1e-2 * u, 1e-5 * u);
    first.setNoiseSeed(9);
    run(straight, 0, 3000);
    run(first, 0, 1234);
    EdwardsSampler second = EdwardsSampler::fromState(first.state(), pk.hertz, p, 1e-2 * u, first.recheckClock());
    run(second, 1234, 3000);
    EXPECT_TRUE(second.particles().position == straight.particles().position);
    EXPECT_TRUE(second.particles().velocity == straight.particles().velocity);
    EXPECT_GT(straight.rechecks(), 10);
}

TEST(EdwardsSampler, ExtremeSchedulesStayFiniteWithTheRecheckedTimeStep)
{
    const Packing& pk = packing();
    const double u = pk.energyScale;
    const auto schedule = core::edwards::parseSchedule(
        "[path extreme]\n"
        "segment = steps=3000 T_star=1e-2 T_aux=1e-4\n"
        "segment = steps=3000 T_star=->1e-7\n"          // a = T_aux/T* grows by 1e5
        "segment = steps=4000 T_aux=->1e-18\n",         // T_aux to 1e-14 of its start
        "test");
    const auto& path = schedule.paths.front();
    EdwardsSampler s(pk.particles, pk.box, pk.hertz, params(), u * path.segments[0].tStarAt(0), u * path.segments[0].tAuxAt(0));
    s.setNoiseSeed(3);
    double worstOmegaDt = 0.0;
    for (const auto& seg : path.segments) {
        for (Index k = 1; k <= seg.steps; ++k) {
            s.setTemperatures(u * seg.tStarAt(k), u * seg.tAuxAt(k));
            if (s.recheckDue()) s.recheckTimeStep(seg.tAuxAt(std::min(k + 500, seg.steps)) / seg.tStarAt(std::min(k + 500, seg.steps)));
            s.step();
            if (k % 250 == 0) {
                // Independent check of the time step actually used: 200 power iterations.
                const double omega = core::edwards::maxAngularFrequency(s.landscape(), s.particles(), s.energyWeight(),
                                                                        s.jammedCoefficient(), 200);
                worstOmegaDt = std::max(worstOmegaDt, omega * s.timeStep());
            }
        }
    }
    EXPECT_TRUE(s.particles().position.allFinite());
    EXPECT_TRUE(s.particles().velocity.allFinite());
    EXPECT_TRUE(std::isfinite(s.landscape().energy) && std::isfinite(s.landscape().jammedEnergy));
    EXPECT_DOUBLE_EQ(s.tAux(), 1e-18 * u);
    // The re-checked Δt keeps ω_max Δt near its target 0.2, far from the Verlet limit 2.
    EXPECT_LT(worstOmegaDt, 0.3);
    EXPECT_GE(s.rechecks(), 20);
}
