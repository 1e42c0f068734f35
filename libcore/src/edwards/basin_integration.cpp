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

/// Whether the quench of `p` returns to the minimum `reference` up to a translation.
bool inBasin(const contact::Hertz& hertz, ParticleSystem p, const Box& box, const Eigen::Matrix3Xd& reference, double tolerance,
             const BasinSamplingParams& params)
{
    p.velocity.setZero();
    const auto is = minimize::quenchToMinimum(hertz, p, box, params.skin, params.quenchTolerance, params.quenchMaxSteps, params.allImages);
    if (!is.converged) return false;
    Eigen::Matrix3Xd d(3, p.size());
    for (Index i = 0; i < p.size(); ++i) d.col(i) = box.separation(p.position.col(i), reference.col(i)).dr;
    const Vec3 shift = d.rowwise().mean();
    for (Index i = 0; i < p.size(); ++i)
        if ((d.col(i) - shift).norm() > tolerance) return false;
    return true;
}

} // namespace

BasinIntegration integrateBasin(const contact::Hertz& hertz, const ParticleSystem& minimum, const Box& box, const BasinHarmonics& basin,
                                const BasinSamplingParams& params)
{
    const auto& grid = params.temperatures;
    if (grid.empty() || !std::is_sorted(grid.begin(), grid.end()) || !(grid.front() > 0.0) ||
        std::adjacent_find(grid.begin(), grid.end()) != grid.end())
        throw InputError("basin integration: the temperatures must be > 0 and strictly increasing");
    if (basin.kind != BasinKind::Minimum) throw InputError("basin integration: the point is a " + toString(basin.kind) + ", not a minimum");
    if (params.samples < 4 || params.leapfrogSteps < 1) throw InputError("basin integration: samples >= 4 and leapfrog steps >= 1 needed");

    BasinIntegration out;
    out.minimumEnergy = basin.energy;
    out.modes = basin.modes;
    const double tolerance = params.membershipTolerance * minimum.radius.minCoeff();
    EnergyOf energyOf(hertz, box, params);
    ParticleSystem p = minimum;
    p.velocity.setZero();
    const Eigen::Matrix3Xd reference = p.position;
    const double omegaMax = maxAngularFrequency(energyOf(p), p, 1.0, 0.0);
    double omegaDt = params.initialOmegaDt;
    random::RandomStream rng(params.seed, random::StreamId::BasinSampling);
    const Eigen::ArrayXd sqrtMass = p.mass.array().sqrt();

    for (const double t : grid) {
        std::vector<double> energies;
        Index accepted = 0, escaped = 0;
        for (Index trial = 0; trial < params.equilibration + params.samples; ++trial) {
            const bool measuring = trial >= params.equilibration;
            const Landscape& start = energyOf(p);
            const double e0 = start.energy;
            Eigen::Matrix3Xd force = start.force;
            Eigen::Matrix3Xd momentum(3, p.size());
            for (Index i = 0; i < p.size(); ++i)
                for (int a = 0; a < 3; ++a) momentum(a, i) = rng.gaussian(std::sqrt(t) * sqrtMass(i));
            const double k0 = 0.5 * (momentum.array().square().rowwise() * p.inverseMass.transpose().array()).sum();
            ParticleSystem q = p;
            const double dt = omegaDt / omegaMax;
            const auto steps = std::max<Index>(1, params.leapfrogSteps / 2 + static_cast<Index>(rng.uniformInt(static_cast<std::uint64_t>(params.leapfrogSteps + 1))));
            double e1 = e0;
            for (Index s = 0; s < steps; ++s) {
                momentum += 0.5 * dt * force;
                q.position += dt * (momentum.array().rowwise() * q.inverseMass.transpose().array()).matrix();
                integrate::wrapAll(q, box);
                const Landscape& l = energyOf(q);
                force = l.force;
                e1 = l.energy;
                momentum += 0.5 * dt * force;
            }
            const double k1 = 0.5 * (momentum.array().square().rowwise() * p.inverseMass.transpose().array()).sum();
            const double logA = -(e1 + k1 - e0 - k0) / t;
            const bool metropolis = std::isfinite(logA) && (logA >= 0.0 || rng.uniform() < std::exp(logA));
            bool moved = false;
            if (metropolis) {
                ++out.quenches;
                moved = inBasin(hertz, q, box, reference, tolerance, params);
                if (moved) p.position = q.position, p.image = q.image;
                else if (measuring) ++escaped;
            }
            if (!measuring) {
                // Robbins–Monro on the step only before measuring: acceptance → 0.7.
                omegaDt *= std::exp(0.05 * ((metropolis ? 1.0 : 0.0) - 0.7));
                omegaDt = std::clamp(omegaDt, 1e-3, 1.5);
                continue;
            }
            accepted += metropolis ? 1 : 0;
            energies.push_back(moved ? e1 : e0);
        }
        const auto estimate = observe::correlatedEstimate(energies);
        out.temperature.push_back(t);
        out.meanEnergy.push_back(estimate.estimate.mean);
        out.meanEnergyError.push_back(estimate.estimate.standardError);
        out.anharmonicEnergy.push_back(estimate.estimate.mean - basin.energy - 0.5 * static_cast<double>(basin.modes) * t);
        out.acceptance.push_back(static_cast<double>(accepted) / static_cast<double>(params.samples));
        out.escapes.push_back(accepted > 0 ? static_cast<double>(escaped) / static_cast<double>(accepted) : 0.0);
    }
    // A(T_0) = E_anh(T_0)/T_0 (E_anh ∝ T² below the grid), then the trapezoid rule in ln T on
    // g = E_anh/T: A_j = A_{j−1} + ½(g_{j−1} + g_j) ln(T_j/T_{j−1}). The errors of the g_j are
    // independent (separate stretches of sampling); their coefficients add up per point.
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
