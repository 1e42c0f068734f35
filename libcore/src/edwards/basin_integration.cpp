// SPDX-License-Identifier: MIT
/// Basin-restricted hybrid Monte Carlo and the thermodynamic integration of A_ν(T).
#include "core/edwards/basin_integration.hpp"

#include "core/edwards/jammed_energy.hpp"
#include "core/integrate/velocity_verlet.hpp"
#include "core/minimize/inherent_structure.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/observe/block_average.hpp"
#include "core/random/random_stream.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace core::edwards {

namespace {

/// E and F of the frictionless Hertz spheres, with a neighbour list kept across calls.
class EnergyOf {
public:
    EnergyOf(const contact::Hertz& hertz, const Box& box, const BasinSamplingParams& params)
        : hertz_(hertz), box_(box), allImages_(params.allImages), list_(params.skin)
    {
    }
    const Landscape& operator()(const ParticleSystem& p)
    {
        if (allImages_) {
            evaluateLandscapeAllImages(hertz_, p, box_, 0.0, landscape_);
        } else {
            if (!built_ || list_.needsRebuild(p, box_)) list_.build(p, box_), built_ = true;
            evaluateLandscape(hertz_, p, box_, list_, 0.0, landscape_);
        }
        return landscape_;
    }

private:
    const contact::Hertz& hertz_;
    const Box& box_;
    bool allImages_;
    neighbor::NeighborList list_;
    bool built_ = false;
    Landscape landscape_;
};

/// Whether the quench of `p` returns to the minimum `reference` up to a translation: every
/// backbone sphere within `tolerance` (a rattler stops wherever in its cage the quench leaves it,
/// and any place in the cage is the same packing).
bool inBasin(const contact::Hertz& hertz, ParticleSystem p, const Box& box, const Eigen::Matrix3Xd& reference, const std::vector<bool>& backbone,
             double tolerance, const BasinSamplingParams& params)
{
    p.velocity.setZero();
    const auto is = minimize::quenchToMinimum(hertz, p, box, params.skin, params.quenchTolerance, params.quenchMaxSteps, params.allImages);
    if (!is.converged) return false;
    Eigen::Matrix3Xd d = Eigen::Matrix3Xd::Zero(3, p.size());
    Vec3 shift = Vec3::Zero();
    double count = 0.0;
    for (Index i = 0; i < p.size(); ++i) {
        if (!backbone[static_cast<std::size_t>(i)]) continue;
        d.col(i) = box.separation(p.position.col(i), reference.col(i)).dr;
        shift += d.col(i);
        count += 1.0;
    }
    shift /= count;
    for (Index i = 0; i < p.size(); ++i)
        if (backbone[static_cast<std::size_t>(i)] && (d.col(i) - shift).norm() > tolerance) return false;
    return true;
}

/// A(T_0) = E_anh(T_0)/T_0 (E_anh ∝ T² below the grid), then the trapezoid rule in ln T on
/// g = E_anh/T: A_j = A_{j−1} + ½(g_{j−1} + g_j) ln(T_j/T_{j−1}). The errors of the g_j are
/// independent (separate stretches of sampling); their coefficients add up per point.
void accumulateAnharmonic(BasinIntegration& out)
{
    out.logAnharmonic.clear();
    out.logAnharmonicError.clear();
    const std::size_t m = out.temperature.size();
    std::vector<double> g(m), sg(m);
    for (std::size_t j = 0; j < m; ++j) {
        g[j] = out.anharmonicEnergy[j] / out.temperature[j];
        sg[j] = out.meanEnergyError[j] / out.temperature[j];
    }
    std::vector<double> coef(m, 0.0);
    for (std::size_t j = 0; j < m; ++j) {
        if (j == 0) {
            coef[0] = 1.0;
        } else {
            const double h = 0.5 * std::log(out.temperature[j] / out.temperature[j - 1]);
            coef[j - 1] += h;
            coef[j] += h;
        }
        double a = 0.0, v = 0.0;
        for (std::size_t i = 0; i <= j; ++i) {
            a += coef[i] * g[i];
            v += coef[i] * coef[i] * sg[i] * sg[i];
        }
        out.logAnharmonic.push_back(a);
        out.logAnharmonicError.push_back(std::sqrt(v));
    }
}

} // namespace

/// The basin-restricted hybrid Monte Carlo chain of one minimum, carried from temperature to
/// temperature (its configuration and step size).
class BasinChain {
public:
    /// What one temperature's sampling gives.
    struct Point {
        double meanEnergy, directError, virial, virialError, acceptance, escapes, moved;
    };

    BasinChain(const contact::Hertz& hertz, const ParticleSystem& minimum, const Box& box, const BasinHarmonics& basin,
               const BasinSamplingParams& params)
        : hertz_(hertz), box_(box), basin_(basin), params_(params), energyOf_(hertz, box, params), p_(minimum),
          reference_(minimum.position), tolerance_(params.membershipTolerance * minimum.radius.minCoeff()),
          omegaDt_(params.initialOmegaDt), rng_(params.seed, random::StreamId::BasinSampling), sqrtMass_(minimum.mass.array().sqrt())
    {
        p_.velocity.setZero();
        omegaMax_ = maxAngularFrequency(energyOf_(p_), p_, 1.0, 0.0);
    }

    Index quenches() const { return quenches_; }

    /// Equilibration trajectories (the step adapts there: params.equilibration, or a quarter of
    /// `samples` when more), then `samples` measured ones at T. The chain arrives from the lower T
    /// before: too short an equilibration leaves ⟨E⟩ low, most where the basin is narrow and the
    /// chain slow (the high-energy minima).
    Point sample(double t, Index samples)
    {
        std::vector<double> energies, virialForm;
        Index accepted = 0, escaped = 0, movedCount = 0;
        const Index equilibration = std::max(params_.equilibration, samples / 4);
        for (Index trial = 0; trial < equilibration + samples; ++trial) {
            const bool measuring = trial >= equilibration;
            const auto [metropolis, moved] = trajectory(t);
            if (!measuring) {
                // Robbins–Monro on the step, only before measuring: the share of trajectories that
                // end accepted *and* in the basin → ½. Steered on Metropolis alone, a narrow basin
                // rejects ~99% of the trajectories at high T and the chain stays where the previous
                // temperature left it (⟨E⟩ too low, A far too negative: measured −16 for a minimum
                // the sampler visits at its harmonic rate).
                omegaDt_ *= std::exp(0.05 * ((moved ? 1.0 : 0.0) - 0.5));
                omegaDt_ = std::clamp(omegaDt_, 1e-4, 1.5);
                continue;
            }
            accepted += metropolis ? 1 : 0;
            escaped += metropolis && !moved ? 1 : 0;
            movedCount += moved ? 1 : 0;
            const Landscape& now = energyOf_(p_);
            energies.push_back(now.energy);
            // The virial form: E − E_ν − ½ Δx·∇E, Δx the displacement from ν (its mean, a
            // translation, does not couple: Σ∇E = 0). Its mean is E_anh up to the basin's surface
            // term, and it vanishes identically for a harmonic basin.
            double virial = 0.0;
            for (Index i = 0; i < p_.size(); ++i) virial += box_.separation(p_.position.col(i), reference_.col(i)).dr.dot(now.force.col(i));
            virialForm.push_back(now.energy - basin_.energy + 0.5 * virial);
        }
        const auto direct = observe::correlatedEstimate(energies);
        const auto virial = observe::correlatedEstimate(virialForm);
        const auto n = static_cast<double>(samples);
        return {direct.estimate.mean,
                direct.estimate.standardError,
                virial.estimate.mean,
                virial.estimate.standardError,
                static_cast<double>(accepted) / n,
                accepted > 0 ? static_cast<double>(escaped) / static_cast<double>(accepted) : 0.0,
                static_cast<double>(movedCount) / n};
    }

private:
    /// One trajectory: {Metropolis accepted, accepted and in the basin (the move is made)}.
    std::pair<bool, bool> trajectory(double t)
    {
        const Landscape& start = energyOf_(p_);
        const double e0 = start.energy;
        Eigen::Matrix3Xd force = start.force;
        Eigen::Matrix3Xd momentum(3, p_.size());
        for (Index i = 0; i < p_.size(); ++i)
            for (int a = 0; a < 3; ++a) momentum(a, i) = rng_.gaussian(std::sqrt(t) * sqrtMass_(i));
        // No total momentum: the centre of mass stays put (Σ F = 0), so the configuration cannot
        // drift by a translation (~10 µm per trajectory in the 8-sphere box otherwise) until
        // minimum images wrap. The Gaussian projected on Σp = 0 is the momentum distribution of
        // the internal motion, whose configurational measure is the same.
        const Vec3 drift = momentum.rowwise().sum() / p_.mass.sum();
        for (Index i = 0; i < p_.size(); ++i) momentum.col(i) -= p_.mass(i) * drift;
        const auto kinetic = [&] { return 0.5 * (momentum.array().square().rowwise() * p_.inverseMass.transpose().array()).sum(); };
        const double k0 = kinetic();
        ParticleSystem q = p_;
        const double dt = omegaDt_ / omegaMax_;
        const auto steps = std::max<Index>(
            1, params_.leapfrogSteps / 2 + static_cast<Index>(rng_.uniformInt(static_cast<std::uint64_t>(params_.leapfrogSteps + 1))));
        double e1 = e0;
        for (Index s = 0; s < steps; ++s) {
            momentum += 0.5 * dt * force;
            q.position += dt * (momentum.array().rowwise() * q.inverseMass.transpose().array()).matrix();
            integrate::wrapAll(q, box_);
            const Landscape& l = energyOf_(q);
            force = l.force;
            e1 = l.energy;
            momentum += 0.5 * dt * force;
        }
        const double logA = -(e1 + kinetic() - e0 - k0) / t;
        const bool metropolis = std::isfinite(logA) && (logA >= 0.0 || rng_.uniform() < std::exp(logA));
        if (!metropolis) return {false, false};
        ++quenches_;
        if (!inBasin(hertz_, q, box_, reference_, basin_.inBackbone, tolerance_, params_)) return {true, false};
        p_.position = q.position;
        p_.image = q.image;
        return {true, true};
    }

    const contact::Hertz& hertz_;
    const Box& box_;
    const BasinHarmonics& basin_;
    const BasinSamplingParams& params_;
    EnergyOf energyOf_;
    ParticleSystem p_;
    Eigen::Matrix3Xd reference_;
    double tolerance_;
    double omegaDt_;
    double omegaMax_ = 0.0;
    random::RandomStream rng_;
    Eigen::ArrayXd sqrtMass_;
    Index quenches_ = 0;
};

BasinIntegration integrateBasin(const contact::Hertz& hertz, const ParticleSystem& minimum, const Box& box, const BasinHarmonics& basin,
                                const BasinSamplingParams& params)
{
    const auto& grid = params.temperatures;
    if (grid.empty() || !std::is_sorted(grid.begin(), grid.end()) || !(grid.front() > 0.0) ||
        std::adjacent_find(grid.begin(), grid.end()) != grid.end())
        throw InputError("basin integration: the temperatures must be > 0 and strictly increasing");
    if (basin.kind != BasinKind::Minimum) throw InputError("basin integration: the point is a " + toString(basin.kind) + ", not a minimum");
    if (params.samples < 4 || params.leapfrogSteps < 1 || params.directSamplesFactor < 1)
        throw InputError("basin integration: samples >= 4, leapfrog steps >= 1 and direct-samples factor >= 1 needed");

    // Which estimate of E_anh at each T. The virial form is free of the harmonic fluctuations
    // (√(d/2)·T per sample) but carries the basin's surface term, ½T∮(Δx·n)e^{−E/T}/Z_ν ≥ 0, which
    // biases it upward once the Boltzmann weight reaches the basin's boundary, before any escape is
    // seen in a finite sample (measured on the 8-sphere box: 0.35 ± 0.02 T against 0.19 T direct at
    // the last escape-free T of a minimum). The surface term falls as e^{−ΔE_b/T}, so the virial
    // form is used only a factor kVirialMargin below the first T with an escape, and the direct one,
    // with directSamplesFactor × the samples for its noise, from there up: the points already
    // sampled in that band are sampled again.
    constexpr double kVirialMargin = 8.0;
    BasinChain chain(hertz, minimum, box, basin, params);
    std::vector<BasinChain::Point> points;
    std::vector<bool> direct;
    bool escapedYet = false;
    for (std::size_t j = 0; j < grid.size(); ++j) {
        points.push_back(chain.sample(grid[j], escapedYet ? params.directSamplesFactor * params.samples : params.samples));
        direct.push_back(escapedYet);
        if (escapedYet || points.back().escapes == 0.0) continue;
        escapedYet = true;
        for (std::size_t i = 0; i <= j; ++i) {
            if (grid[i] * kVirialMargin <= grid[j]) continue;
            direct[i] = true;
            if (params.directSamplesFactor > 1) points[i] = chain.sample(grid[i], params.directSamplesFactor * params.samples);
        }
    }
    BasinIntegration out;
    out.minimumEnergy = basin.energy;
    out.modes = basin.modes;
    for (std::size_t j = 0; j < grid.size(); ++j) {
        const BasinChain::Point& pt = points[j];
        const double t = grid[j];
        out.temperature.push_back(t);
        out.meanEnergy.push_back(pt.meanEnergy);
        out.directAnharmonicEnergy.push_back(pt.meanEnergy - basin.energy - 0.5 * static_cast<double>(basin.modes) * t);
        out.directError.push_back(pt.directError);
        out.virialAnharmonicEnergy.push_back(pt.virial);
        out.virialError.push_back(pt.virialError);
        out.acceptance.push_back(pt.acceptance);
        out.escapes.push_back(pt.escapes);
        out.moved.push_back(pt.moved);
        out.usesVirial.push_back(!direct[j]);
        out.anharmonicEnergy.push_back(direct[j] ? out.directAnharmonicEnergy[j] : pt.virial);
        out.meanEnergyError.push_back(direct[j] ? pt.directError : pt.virialError);
    }
    out.quenches = chain.quenches();
    accumulateAnharmonic(out);
    return out;
}

BasinIntegration perturbIntegration(const BasinIntegration& integration, random::RandomStream& rng)
{
    BasinIntegration out = integration;
    for (std::size_t j = 0; j < out.anharmonicEnergy.size(); ++j) out.anharmonicEnergy[j] += rng.gaussian(out.meanEnergyError[j]);
    accumulateAnharmonic(out);
    return out;
}

std::pair<double, double> anharmonicAt(const BasinIntegration& b, double temperature)
{
    const auto& t = b.temperature;
    if (t.empty()) throw InputError("anharmonicAt: an empty integration");
    if (temperature <= t.front()) return {b.logAnharmonic.front() * temperature / t.front(), b.logAnharmonicError.front() * temperature / t.front()};
    if (temperature > t.back() * (1.0 + 1e-12)) {
        std::ostringstream msg;
        msg << "anharmonicAt: T = " << temperature << " J lies above the integration grid (up to " << t.back() << " J)";
        throw InputError(msg.str());
    }
    const auto hi = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), temperature) - t.begin());
    if (hi == 0) return {b.logAnharmonic[0], b.logAnharmonicError[0]};
    const double u = std::log(temperature / t[hi - 1]) / std::log(t[hi] / t[hi - 1]);
    return {(1.0 - u) * b.logAnharmonic[hi - 1] + u * b.logAnharmonic[hi],
            (1.0 - u) * b.logAnharmonicError[hi - 1] + u * b.logAnharmonicError[hi]};
}

} // namespace core::edwards
