// SPDX-License-Identifier: MIT
/// The flat measure at N = 200: the estimate with the Hessians' basins, the ln det′H trend, the
/// stress comparison and the stress-conditioned X_IS.
#include "flat_measure_analysis.hpp"

#include "compactivity.hpp"

#include "core/edwards/basin_harmonics.hpp"
#include "core/observe/running_stats.hpp"
#include "core/random/random_stream.hpp"

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <numeric>

namespace compare {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A quench with the block it belongs to across all files (file × blocks + block).
struct Sample {
    const EnsembleQuench* q;
    Index block;
};

double sd(const std::vector<double>& v) { return core::observe::finiteStandardDeviation(v); }

double quantile(std::vector<double> v, double p)
{
    if (v.empty()) return kNaN;
    std::sort(v.begin(), v.end());
    const double r = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(r));
    const std::size_t hi = std::min(v.size() - 1, lo + 1);
    return v[lo] + (r - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// OLS of L on E within one group (or within several groups, each demeaned): slope, residual
/// variance, and the slope of the squared residuals on E.
struct Fit {
    Index n = 0;
    double meanE = 0.0, spreadE = 0.0, meanL = 0.0, slope = kNaN, variance = kNaN, varianceSlope = kNaN;
};

Fit fitWithin(const std::vector<std::vector<const EnsembleQuench*>>& groups)
{
    Fit f;
    double sxx = 0.0, sxy = 0.0, se = 0.0, sl = 0.0;
    std::vector<std::pair<double, double>> centred; // (E − ⟨E⟩_g, L − ⟨L⟩_g)
    for (const auto& g : groups) {
        if (g.size() < 3) continue;
        double me = 0.0, ml = 0.0;
        for (const auto* q : g) me += q->energy, ml += q->logDetHessian;
        me /= static_cast<double>(g.size());
        ml /= static_cast<double>(g.size());
        se += me * static_cast<double>(g.size());
        sl += ml * static_cast<double>(g.size());
        for (const auto* q : g) {
            centred.emplace_back(q->energy - me, q->logDetHessian - ml);
            sxx += (q->energy - me) * (q->energy - me);
            sxy += (q->energy - me) * (q->logDetHessian - ml);
        }
    }
    f.n = static_cast<Index>(centred.size());
    if (f.n < 4 || !(sxx > 0.0)) return f;
    f.meanE = se / static_cast<double>(f.n);
    f.meanL = sl / static_cast<double>(f.n);
    f.spreadE = std::sqrt(sxx / static_cast<double>(f.n - 1));
    f.slope = sxy / sxx;
    // Residuals r = L − ⟨L⟩ − slope (E − ⟨E⟩); σ²_L = ⟨r²⟩, and ∂_E σ²_L the slope of r² on E.
    double r2 = 0.0, sxr = 0.0;
    for (const auto& [e, l] : centred) r2 += (l - f.slope * e) * (l - f.slope * e);
    f.variance = r2 / static_cast<double>(f.n - 2);
    for (const auto& [e, l] : centred) sxr += e * ((l - f.slope * e) * (l - f.slope * e) - f.variance);
    f.varianceSlope = sxr / sxx;
    return f;
}

StressSummary summarise(const std::vector<double>& pressure, const std::vector<double>& shear)
{
    StressSummary s;
    s.samples = static_cast<Index>(pressure.size());
    if (pressure.empty()) return s;
    s.meanPressure = std::accumulate(pressure.begin(), pressure.end(), 0.0) / static_cast<double>(pressure.size());
    s.meanShearStress = std::accumulate(shear.begin(), shear.end(), 0.0) / static_cast<double>(shear.size());
    s.sdPressure = sd(pressure);
    s.sdShearStress = sd(shear);
    s.lowPressure = quantile(pressure, 0.025);
    s.highPressure = quantile(pressure, 0.975);
    s.lowShearStress = quantile(shear, 0.025);
    s.highShearStress = quantile(shear, 0.975);
    return s;
}

/// X_IS of the quenches `keep` accepts: the crossing of their ⟨E_IS⟩(T) with the target, over the
/// rungs that keep ≥ 2 of them; NaN without a crossing or with fewer than 2 such rungs.
double crossing(const std::vector<Sample>& samples, const std::vector<double>& temperatures, double target,
                const std::function<bool(const EnsembleQuench&)>& keep)
{
    std::vector<double> sum(temperatures.size(), 0.0), count(temperatures.size(), 0.0);
    for (const Sample& s : samples) {
        if (s.q->kind != 0 || !keep(*s.q)) continue;
        sum[static_cast<std::size_t>(s.q->rung)] += s.q->energy;
        count[static_cast<std::size_t>(s.q->rung)] += 1.0;
    }
    std::vector<double> t, e;
    for (std::size_t k = 0; k < temperatures.size(); ++k) {
        if (count[k] < 2.0) continue; // a rung whose minima all lie outside the window: not on the curve
        t.push_back(temperatures[k]);
        e.push_back(sum[k] / count[k]);
    }
    if (t.size() < 2) return kNaN;
    const auto x = EnergyCurve(t, e).inverse(target);
    return x ? *x : kNaN;
}

} // namespace

FlatMeasureAnalysis analyseFlatMeasure(const std::vector<EnsembleQuenches>& files, const Comparison& inherent, Index bootstrap,
                                       std::uint64_t seed)
{
    if (files.empty()) throw core::InputError("flat measure: no ensemble file");
    const std::vector<double>& temperatures = files.front().temperatures;
    for (const EnsembleQuenches& f : files) {
        if (f.temperatures.size() != temperatures.size())
            throw core::InputError(f.path + ": its ladder has " + std::to_string(f.temperatures.size()) + " rungs, " + files.front().path +
                                   "'s " + std::to_string(temperatures.size()) + "; the flat measure pools runs of one ladder");
        for (std::size_t k = 0; k < temperatures.size(); ++k)
            if (std::abs(f.temperatures[k] - temperatures[k]) > 1e-9 * temperatures[k])
                throw core::InputError(f.path + ": rung " + std::to_string(k) + " differs from " + files.front().path + "'s");
    }
    FlatMeasureAnalysis out;
    std::vector<Sample> all;
    Index blocksPerFile = 0;
    for (const EnsembleQuenches& f : files)
        for (const EnsembleQuench& q : f.quenches) blocksPerFile = std::max(blocksPerFile, q.block + 1);
    for (std::size_t i = 0; i < files.size(); ++i)
        for (const EnsembleQuench& q : files[i].quenches) {
            all.push_back({&q, static_cast<Index>(i) * blocksPerFile + q.block});
            switch (q.kind) {
            case 0: ++out.minima; break;
            case 1: ++out.saddles; break;
            case 2: ++out.floppy; break;
            default: ++out.empty; break;
            }
        }
    const double target = inherent.distribution.mean;

    // The estimate: the harmonic basin of every minimum at every rung's T.
    std::vector<core::edwards::FlatSample> samples;
    std::vector<const EnsembleQuench*> used;
    for (const Sample& s : all)
        if (s.q->kind == 0) samples.push_back({s.q->rung, s.block, s.q->energy}), used.push_back(s.q);
    Eigen::MatrixXd logBasin(static_cast<Index>(samples.size()), static_cast<Index>(temperatures.size()));
    for (std::size_t n = 0; n < used.size(); ++n) {
        core::edwards::BasinHarmonics b;
        b.kind = core::edwards::BasinKind::Minimum;
        b.modes = used[n]->modes;
        b.logPseudoDeterminant = used[n]->logDetHessian;
        b.logCageVolume = used[n]->logCageVolume;
        for (std::size_t k = 0; k < temperatures.size(); ++k)
            logBasin(static_cast<Index>(n), static_cast<Index>(k)) = core::edwards::logHarmonicBasin(b, temperatures[k]);
    }
    core::edwards::FlatMeasureSettings settings;
    settings.temperatures = temperatures;
    settings.targetEnergy = target;
    settings.bootstrap = bootstrap;
    settings.seed = seed;
    out.estimate = core::edwards::estimateFlatMeasure(samples, logBasin, settings);

    // ln det′H against E, per rung and pooled within rungs; errors by a bootstrap over blocks.
    const Index blocks = blocksPerFile * static_cast<Index>(files.size());
    std::vector<std::vector<const Sample*>> byBlock(static_cast<std::size_t>(blocks));
    for (const Sample& s : all) byBlock[static_cast<std::size_t>(s.block)].push_back(&s);
    const auto groupsOf = [&](const std::vector<Index>& pick, Index onlyRung) {
        std::vector<std::vector<const EnsembleQuench*>> g(temperatures.size());
        for (const Index b : pick)
            for (const Sample* s : byBlock[static_cast<std::size_t>(b)])
                if (s->q->kind == 0 && (onlyRung < 0 || s->q->rung == onlyRung)) g[static_cast<std::size_t>(s->q->rung)].push_back(s->q);
        return g;
    };
    std::vector<Index> everyBlock(static_cast<std::size_t>(blocks));
    std::iota(everyBlock.begin(), everyBlock.end(), Index{0});
    core::random::RandomStream rng(seed, core::random::StreamId::Bootstrap);
    std::vector<std::vector<Index>> picks;
    for (Index r = 0; r < bootstrap; ++r) {
        std::vector<Index> pick;
        for (Index b = 0; b < blocks; ++b) pick.push_back(static_cast<Index>(rng.uniformInt(static_cast<std::uint64_t>(blocks))));
        picks.push_back(pick);
    }
    const auto trendOf = [&](Index rung) {
        const Fit f = fitWithin(groupsOf(everyBlock, rung));
        std::vector<double> slopes, varianceSlopes;
        for (const auto& pick : picks) {
            const Fit b = fitWithin(groupsOf(pick, rung));
            slopes.push_back(b.slope);
            varianceSlopes.push_back(b.varianceSlope);
        }
        HessianTrend t;
        t.temperature = rung < 0 ? kNaN : temperatures[static_cast<std::size_t>(rung)];
        t.samples = f.n;
        t.meanEnergy = f.meanE;
        t.energySpread = f.spreadE;
        t.meanLogDet = f.meanL;
        t.slope = f.slope;
        t.slopeError = sd(slopes);
        t.variance = f.variance;
        t.varianceSlope = f.varianceSlope;
        t.varianceSlopeError = sd(varianceSlopes);
        return t;
    };
    for (Index k = 0; k < static_cast<Index>(temperatures.size()); ++k) out.trends.push_back(trendOf(k));
    // The trend that moves X: at the crossing, so pooled over the rungs within a factor
    // kNearCrossing of X_IS (the slope falls with T over the ladder: at the shear's energy only the
    // rungs that sample it count); over every rung when there is no X_IS.
    constexpr double kNearCrossing = 1.5;
    const double xIs = inherent.compactivity.value;
    const auto near = [&](Index k) {
        return !std::isfinite(xIs) || std::abs(std::log(temperatures[static_cast<std::size_t>(k)] / xIs)) <= std::log(kNearCrossing);
    };
    const auto pooledNear = [&](const std::vector<Index>& pick) {
        auto g = groupsOf(pick, -1);
        for (std::size_t k = 0; k < g.size(); ++k)
            if (!near(static_cast<Index>(k))) g[k].clear();
        return fitWithin(g);
    };
    {
        const Fit f = pooledNear(everyBlock);
        std::vector<double> slopes, varianceSlopes, shifts;
        for (const auto& pick : picks) {
            const Fit b = pooledNear(pick);
            slopes.push_back(b.slope);
            varianceSlopes.push_back(b.varianceSlope);
            shifts.push_back(0.5 * b.slope + 0.125 * b.varianceSlope);
        }
        out.pooled = {kNaN, f.n, f.meanE, f.spreadE, f.meanL, f.slope, sd(slopes), f.variance, f.varianceSlope, sd(varianceSlopes)};
        for (Index k = 0; k < static_cast<Index>(temperatures.size()); ++k)
            if (near(k)) out.pooledRungs.push_back(k);
        out.inverseShift = 0.5 * f.slope + 0.125 * f.varianceSlope;
        out.inverseShiftError = sd(shifts);
    }
    if (std::isfinite(xIs)) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < temperatures.size(); ++k)
            if (std::abs(std::log(temperatures[k] / xIs)) < best) best = std::abs(std::log(temperatures[k] / xIs)), out.crossingRung = static_cast<Index>(k);
        const double inverse = 1.0 / xIs + out.inverseShift;
        out.harmonicGaussianCompactivity = inverse > 0.0 ? 1.0 / inverse : kNaN;
        // σ(1/X) from X_IS's error and the shift's, in quadrature; then σ(X) = X² σ(1/X).
        const double sigmaInverse = std::hypot(inherent.compactivity.standardError / (xIs * xIs), out.inverseShiftError);
        out.harmonicGaussianError = inverse > 0.0 ? sigmaInverse / (inverse * inverse) : kNaN;
        const auto k = static_cast<std::size_t>(out.crossingRung);
        double meanE = 0.0;
        for (const EnsembleQuenches& f : files) meanE += f.meanEnergy.at(k) / static_cast<double>(files.size());
        out.thermalExcess = (meanE - out.trends[k].meanEnergy) / out.trends[k].meanEnergy;
    } else {
        out.harmonicGaussianCompactivity = out.harmonicGaussianError = kNaN;
    }

    // Like with like: the stress of the shear's inherent structures against the ensemble's.
    std::vector<double> shearP, shearS;
    for (const ShearInput& s : inherent.shear) {
        const auto first = static_cast<std::size_t>(std::floor(inherent.settings.discard * static_cast<double>(s.inherentPressure.size())));
        for (std::size_t i = first; i < s.inherentPressure.size(); ++i) shearP.push_back(s.inherentPressure[i]), shearS.push_back(s.inherentShearStress[i]);
    }
    out.shear = summarise(shearP, shearS);
    std::vector<double> allP, allS, crossP, crossS;
    for (const Sample& s : all) {
        if (s.q->kind != 0) continue;
        allP.push_back(s.q->pressure), allS.push_back(s.q->shearStress);
        if (s.q->rung == out.crossingRung) crossP.push_back(s.q->pressure), crossS.push_back(s.q->shearStress);
    }
    out.ensembleAll = summarise(allP, allS);
    out.ensembleAtCrossing = summarise(crossP, crossS);
    if (shearP.empty()) {
        out.conditionedCompactivity = out.conditionedError = kNaN;
        out.conditionedNote = "the shear file has no inherent-structure stress (shear_md older than the flat measure)";
    } else {
        const StressSummary& w = out.shear;
        const auto inside = [&](const EnsembleQuench& q) {
            return q.shearStress >= w.lowShearStress && q.shearStress <= w.highShearStress && q.pressure >= w.lowPressure && q.pressure <= w.highPressure;
        };
        for (const Sample& s : all) out.conditionedSamples += s.q->kind == 0 && inside(*s.q);
        out.conditionedCompactivity = crossing(all, temperatures, target, inside);
        std::vector<double> xs;
        for (const auto& pick : picks) {
            std::vector<Sample> chosen;
            for (const Index b : pick)
                for (const Sample* s : byBlock[static_cast<std::size_t>(b)]) chosen.push_back(*s);
            xs.push_back(crossing(chosen, temperatures, target, inside));
        }
        out.conditionedError = sd(xs);
        if (!std::isfinite(out.conditionedCompactivity))
            out.conditionedNote = "no crossing: the conditioned ensemble's <E_IS>(T*) does not reach the shear's, or a rung keeps < 2 quenches";
    }
    return out;
}

} // namespace compare
