// SPDX-License-Identifier: MIT
/// The flat measure from the thermal inherent-structure ensemble: MBAR over the rungs, X_E two
/// ways, diagnostics, bootstrap over blocks.
#include "core/edwards/flat_measure.hpp"

#include "core/observe/mbar.hpp"
#include "core/observe/running_stats.hpp"
#include "core/random/random_stream.hpp"

#include <Eigen/Eigenvalues>
#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace core::edwards {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The pooled ensemble of a selection of samples (a bootstrap replica or all of them).
struct Pooled {
    std::vector<FlatSample> samples;
    Eigen::MatrixXd logQ; ///< ln q_k(n) = −E_n/T_k + ln z_n(T_k)
    std::vector<Index> counts;
    observe::MbarSolution mbar;
    bool valid = false;   ///< every rung has a sample
};

Pooled pool(const std::vector<FlatSample>& all, const Eigen::MatrixXd& logBasin, const std::vector<Index>& pick,
            const std::vector<double>& temperatures, const Eigen::VectorXd* start)
{
    Pooled p;
    const auto k = static_cast<Index>(temperatures.size());
    p.counts.assign(static_cast<std::size_t>(k), 0);
    p.logQ.resize(static_cast<Index>(pick.size()), k);
    for (std::size_t r = 0; r < pick.size(); ++r) {
        const FlatSample& s = all[static_cast<std::size_t>(pick[r])];
        p.samples.push_back(s);
        ++p.counts[static_cast<std::size_t>(s.rung)];
        for (Index t = 0; t < k; ++t)
            p.logQ(static_cast<Index>(r), t) = -s.energy / temperatures[static_cast<std::size_t>(t)] + logBasin(pick[r], t);
    }
    p.valid = std::all_of(p.counts.begin(), p.counts.end(), [](Index c) { return c > 0; });
    if (p.valid) p.mbar = observe::solveMbar(p.logQ, p.counts, 1e-9, 200, start);
    return p;
}

std::vector<double> flatLogWeights(const std::vector<FlatSample>& samples, const Eigen::VectorXd& logDenominator, double x)
{
    std::vector<double> lw(samples.size());
    for (std::size_t n = 0; n < samples.size(); ++n) lw[n] = -samples[n].energy / x - logDenominator(static_cast<Index>(n));
    return lw;
}

double weightedMean(const std::vector<FlatSample>& samples, const std::vector<double>& logWeights)
{
    const double top = *std::max_element(logWeights.begin(), logWeights.end());
    double sw = 0.0, swe = 0.0;
    for (std::size_t n = 0; n < samples.size(); ++n) {
        const double w = std::exp(logWeights[n] - top);
        sw += w;
        swe += w * samples[n].energy;
    }
    return swe / sw;
}

/// X with ⟨E⟩_flat,X = target by bisection in ln X on [lo, hi] (⟨E⟩_X rises with X: its derivative
/// is var_X(E)/X²). NaN when the target lies outside [⟨E⟩_lo, ⟨E⟩_hi]; `position` says which side.
double solveCompactivity(const Pooled& p, double target, double lo, double hi, std::string* position)
{
    const auto mean = [&](double x) { return flatMeanEnergy(p.samples, p.mbar.logDenominator, x); };
    const double eLo = mean(lo), eHi = mean(hi);
    if (target > eHi) {
        if (position) *position = "above the peak of Omega(E)";
        return kNaN;
    }
    if (target < eLo) {
        if (position) *position = "below every sampled minimum";
        return kNaN;
    }
    if (position) *position = "inside";
    double a = std::log(lo), b = std::log(hi);
    for (int it = 0; it < 100 && b - a > 1e-10; ++it) {
        const double m = 0.5 * (a + b);
        (mean(std::exp(m)) < target ? a : b) = m;
    }
    return std::exp(0.5 * (a + b));
}

struct Density {
    std::vector<double> logDensity, effective;
    /// ln Σ_b Ω_b over the bins that hold samples: the common offset the report removes (ln Ω is
    /// known up to a constant, and a replica may leave any single bin empty).
    double logTotal() const
    {
        double top = -std::numeric_limits<double>::infinity();
        for (const double v : logDensity) top = std::max(top, v);
        double s = 0.0;
        for (const double v : logDensity)
            if (std::isfinite(v)) s += std::exp(v - top);
        return top + std::log(s);
    }
};

/// ln Ω on fixed bins from the X → ∞ weights w_n = e^{−D_n}, with each bin's Kish ESS.
Density logDensity(const Pooled& p, const std::vector<double>& edges)
{
    const std::size_t bins = edges.size() - 1;
    std::vector<std::vector<double>> lw(bins);
    for (std::size_t n = 0; n < p.samples.size(); ++n) {
        const double e = p.samples[n].energy;
        if (e < edges.front() || e > edges.back()) continue;
        const auto b = std::min(bins - 1, static_cast<std::size_t>((e - edges.front()) / (edges[1] - edges[0])));
        lw[b].push_back(-p.mbar.logDenominator(static_cast<Index>(n)));
    }
    Density d;
    for (std::size_t b = 0; b < bins; ++b) {
        if (lw[b].empty()) {
            d.logDensity.push_back(-std::numeric_limits<double>::infinity());
            d.effective.push_back(0.0);
            continue;
        }
        const double top = *std::max_element(lw[b].begin(), lw[b].end());
        double s = 0.0, q = 0.0;
        for (const double v : lw[b]) {
            const double w = std::exp(v - top);
            s += w;
            q += w * w;
        }
        d.logDensity.push_back(top + std::log(s) - std::log(edges[b + 1] - edges[b]));
        d.effective.push_back(s * s / q);
    }
    return d;
}

/// d ln Ω/dE at the target: a quadratic (linear with fewer than 4 bins) fitted, weighted by the
/// bins' ESS, to the up to 7 bins with ESS ≥ 10 nearest the target; NaN with fewer than 2.
double slopeAt(const Density& d, const std::vector<double>& centres, double target)
{
    std::vector<std::size_t> usable;
    for (std::size_t b = 0; b < centres.size(); ++b)
        if (d.effective[b] >= 10.0 && std::isfinite(d.logDensity[b])) usable.push_back(b);
    std::sort(usable.begin(), usable.end(),
              [&](std::size_t a, std::size_t b) { return std::abs(centres[a] - target) < std::abs(centres[b] - target); });
    if (usable.size() > 7) usable.resize(7);
    if (usable.size() < 2) return kNaN;
    const int order = usable.size() >= 4 ? 2 : 1;
    Eigen::MatrixXd a(static_cast<Index>(usable.size()), order + 1);
    Eigen::VectorXd y(a.rows());
    double scale = 0.0;
    for (const std::size_t b : usable) scale = std::max(scale, std::abs(centres[b] - target));
    for (Index r = 0; r < a.rows(); ++r) {
        const std::size_t b = usable[static_cast<std::size_t>(r)];
        const double u = (centres[b] - target) / scale, w = std::sqrt(d.effective[b]);
        for (int c = 0; c <= order; ++c) a(r, c) = w * std::pow(u, c);
        y(r) = w * d.logDensity[b];
    }
    const Eigen::VectorXd coef = a.colPivHouseholderQr().solve(y);
    return coef(1) / scale;
}

double standardDeviation(const std::vector<double>& v) { return observe::finiteStandardDeviation(v); }

/// One rung's own estimate of ⟨E⟩_flat,X (importance sampling from that rung alone), NaN when its
/// weights fail `thresholds`.
double singleRungEnergy(const Pooled& p, Index rung, double x, const observe::ImportanceThresholds& thresholds)
{
    std::vector<FlatSample> own;
    std::vector<double> lw;
    for (std::size_t n = 0; n < p.samples.size(); ++n) {
        if (p.samples[n].rung != rung) continue;
        own.push_back(p.samples[n]);
        lw.push_back(-p.samples[n].energy / x - p.logQ(static_cast<Index>(n), rung));
    }
    if (own.size() < 2) return kNaN;
    if (!observe::failedThresholds(observe::diagnoseLogWeights(lw), thresholds).empty()) return kNaN;
    return weightedMean(own, lw);
}

} // namespace

double flatMeanEnergy(const std::vector<FlatSample>& samples, const Eigen::VectorXd& logDenominator, double compactivity)
{
    return weightedMean(samples, flatLogWeights(samples, logDenominator, compactivity));
}

FlatMeasureEstimate estimateFlatMeasure(const std::vector<FlatSample>& samples, const Eigen::MatrixXd& logBasin,
                                        const FlatMeasureSettings& settings)
{
    const auto& t = settings.temperatures;
    const auto rungs = static_cast<Index>(t.size());
    if (rungs < 1) throw InputError("flat measure: no rung temperatures");
    if (logBasin.rows() != static_cast<Index>(samples.size()) || logBasin.cols() != rungs)
        throw InputError("flat measure: the basin model has " + std::to_string(logBasin.rows()) + " x " + std::to_string(logBasin.cols()) +
                         " entries for " + std::to_string(samples.size()) + " samples and " + std::to_string(rungs) + " rungs");
    if (!logBasin.allFinite()) throw InputError("flat measure: a non-finite ln z in the basin model");
    Index blocks = 0;
    for (const FlatSample& s : samples) {
        if (s.rung < 0 || s.rung >= rungs) throw InputError("flat measure: a sample of rung " + std::to_string(s.rung) + " outside the ladder");
        if (s.block < 0) throw InputError("flat measure: a negative block index");
        blocks = std::max(blocks, s.block + 1);
    }
    if (blocks < 2) throw InputError("flat measure: " + std::to_string(blocks) + " block(s); the errors need >= 2 independent blocks");

    FlatMeasureEstimate out;
    out.samples = static_cast<Index>(samples.size());
    out.blocks = blocks;
    std::vector<Index> everything(samples.size());
    std::iota(everything.begin(), everything.end(), Index{0});
    const Pooled full = pool(samples, logBasin, everything, t, nullptr);
    if (!full.valid) throw InputError("flat measure: a rung without samples");
    out.mbarConverged = full.mbar.converged;
    out.rungOverlap = observe::mbarOverlap(full.logQ, full.mbar, full.counts).scalar;

    const double lo = t.front() / 1000.0, hi = t.back() * 1000.0;
    const double x = solveCompactivity(full, settings.targetEnergy, lo, hi, &out.targetPosition);
    out.diagnostics = observe::diagnoseLogWeights(flatLogWeights(samples, full.mbar.logDenominator, std::isfinite(x) ? x : t.back()));

    // The report's curves on fixed grids (the same for every bootstrap replica).
    out.curveCompactivity = settings.curveCompactivity;
    const bool grid = out.curveCompactivity.empty();
    for (Index c = 0; grid && c < settings.curvePoints; ++c) {
        const double u = settings.curvePoints > 1 ? static_cast<double>(c) / static_cast<double>(settings.curvePoints - 1) : 0.0;
        out.curveCompactivity.push_back(std::exp(std::log(t.front() / 30.0) + u * std::log(30.0 * t.back() / (t.front() / 30.0))));
    }
    for (const double c : out.curveCompactivity)
        out.curveDiagnostics.push_back(observe::diagnoseLogWeights(flatLogWeights(samples, full.mbar.logDenominator, c)));
    double eMin = samples.front().energy, eMax = eMin;
    for (const FlatSample& s : samples) eMin = std::min(eMin, s.energy), eMax = std::max(eMax, s.energy);
    std::vector<double> edges, centres;
    for (Index b = 0; b <= settings.densityBins; ++b)
        edges.push_back(eMin + (eMax - eMin) * static_cast<double>(b) / static_cast<double>(settings.densityBins));
    for (Index b = 0; b < settings.densityBins; ++b) centres.push_back(0.5 * (edges[static_cast<std::size_t>(b)] + edges[static_cast<std::size_t>(b) + 1]));
    out.densityEnergy = centres;
    const Density density = logDensity(full, edges);
    out.densityEffectiveSamples = density.effective;
    const double slope = slopeAt(density, centres, settings.targetEnergy);

    // Bootstrap over blocks: each replica re-pools and re-solves everything.
    std::vector<std::vector<Index>> byBlock(static_cast<std::size_t>(blocks));
    for (std::size_t n = 0; n < samples.size(); ++n) byBlock[static_cast<std::size_t>(samples[n].block)].push_back(static_cast<Index>(n));
    random::RandomStream rng(settings.seed, random::StreamId::Bootstrap);
    std::vector<double> xs, slopes;
    std::vector<std::vector<double>> curve(out.curveCompactivity.size()), logD(centres.size()), rungDiff(static_cast<std::size_t>(rungs));
    Index invalid = 0;
    for (Index r = 0; r < settings.bootstrap; ++r) {
        std::vector<Index> pick;
        for (Index b = 0; b < blocks; ++b) {
            const auto& members = byBlock[rng.uniformInt(static_cast<std::uint64_t>(blocks))];
            pick.insert(pick.end(), members.begin(), members.end());
        }
        const Eigen::MatrixXd perturbed = settings.perturbedBasin ? settings.perturbedBasin(r) : Eigen::MatrixXd();
        if (settings.perturbedBasin && (perturbed.rows() != logBasin.rows() || perturbed.cols() != logBasin.cols() || !perturbed.allFinite()))
            throw InputError("flat measure: a perturbed basin model of the wrong size or with a non-finite entry");
        const Pooled p = pool(samples, settings.perturbedBasin ? perturbed : logBasin, pick, t, &full.mbar.freeEnergy);
        if (!p.valid) {
            ++invalid;
            continue;
        }
        xs.push_back(solveCompactivity(p, settings.targetEnergy, lo, hi, nullptr));
        const Density d = logDensity(p, edges);
        slopes.push_back(slopeAt(d, centres, settings.targetEnergy));
        for (std::size_t c = 0; c < curve.size(); ++c) curve[c].push_back(flatMeanEnergy(p.samples, p.mbar.logDenominator, out.curveCompactivity[c]));
        for (std::size_t b = 0; b < centres.size(); ++b) logD[b].push_back(d.logDensity[b] - d.logTotal());
        if (std::isfinite(x)) {
            const double pooledMean = flatMeanEnergy(p.samples, p.mbar.logDenominator, x);
            for (Index k = 0; k < rungs; ++k) rungDiff[static_cast<std::size_t>(k)].push_back(singleRungEnergy(p, k, x, settings.thresholds) - pooledMean);
        }
    }
    const auto failedShare = [](const std::vector<double>& v) {
        return v.empty() ? 1.0 : static_cast<double>(std::count_if(v.begin(), v.end(), [](double a) { return !std::isfinite(a); })) / static_cast<double>(v.size());
    };
    out.compactivity = {x, standardDeviation(xs)};
    out.entropySlope = {slope, standardDeviation(slopes)};
    std::vector<double> inverse;
    for (const double s : slopes) inverse.push_back(s > 0.0 ? 1.0 / s : kNaN);
    out.compactivityFromSlope = {slope > 0.0 ? 1.0 / slope : kNaN, standardDeviation(inverse)};
    for (std::size_t c = 0; c < curve.size(); ++c)
        out.curveEnergy.push_back({flatMeanEnergy(samples, full.mbar.logDenominator, out.curveCompactivity[c]), standardDeviation(curve[c])});
    for (std::size_t b = 0; b < centres.size(); ++b) out.logDensity.push_back({density.logDensity[b] - density.logTotal(), standardDeviation(logD[b])});

    // The single rungs against the pooled answer: the differences d_k = ⟨E⟩_k − ⟨E⟩_pooled at X over
    // the rungs whose own weights pass, χ² = dᵀ Σ⁺ d with Σ their covariance over the same replicas
    // (they are correlated: every d_k contains the pooled estimate, and the basin model's draw is
    // common to all), its degrees of freedom the rank of Σ.
    std::vector<Index> used;
    Eigen::VectorXd d;
    for (Index k = 0; k < rungs; ++k) {
        const double own = std::isfinite(x) ? singleRungEnergy(full, k, x, settings.thresholds) : kNaN;
        const auto& diffs = rungDiff[static_cast<std::size_t>(k)];
        out.singleRungEnergy.push_back({own, standardDeviation(diffs)});
        if (!std::isfinite(own) || !(standardDeviation(diffs) > 0.0) || failedShare(diffs) > 0.1) continue;
        used.push_back(k);
        d.conservativeResize(d.size() + 1);
        d(d.size() - 1) = own - settings.targetEnergy; // at X the pooled ⟨E⟩ is the target
    }
    out.consistencyRungs = static_cast<Index>(used.size());
    out.consistencyPValue = kNaN;
    if (used.size() >= 2) {
        std::vector<Eigen::VectorXd> rows;
        for (std::size_t r = 0; r < rungDiff[static_cast<std::size_t>(used[0])].size(); ++r) {
            Eigen::VectorXd v(static_cast<Index>(used.size()));
            for (std::size_t u = 0; u < used.size(); ++u) v(static_cast<Index>(u)) = rungDiff[static_cast<std::size_t>(used[u])][r];
            if (v.allFinite()) rows.push_back(v);
        }
        if (rows.size() > used.size() + 1) {
            Eigen::VectorXd mean = Eigen::VectorXd::Zero(d.size());
            for (const auto& v : rows) mean += v;
            mean /= static_cast<double>(rows.size());
            Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(d.size(), d.size());
            for (const auto& v : rows) cov += (v - mean) * (v - mean).transpose();
            cov /= static_cast<double>(rows.size() - 1);
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
            const double top = eig.eigenvalues().maxCoeff();
            double chi2 = 0.0;
            Index rank = 0;
            for (Index i = 0; i < d.size(); ++i) {
                const double lambda = eig.eigenvalues()(i);
                if (!(lambda > 1e-10 * top)) continue;
                const double projected = eig.eigenvectors().col(i).dot(d);
                chi2 += projected * projected / lambda;
                ++rank;
            }
            out.consistencyPValue = rank >= 1 ? gsl_cdf_chisq_Q(chi2, static_cast<double>(rank)) : kNaN;
        }
    }

    // The verdict on the estimate itself.
    std::ostringstream why;
    const auto add = [&](const std::string& s) { why << (why.tellp() > 0 ? "; " : "") << s; };
    if (!full.mbar.converged) add("MBAR did not converge");
    if (out.targetPosition != "inside") add("the target energy lies " + out.targetPosition);
    const std::string weights = observe::failedThresholds(out.diagnostics, settings.thresholds);
    if (!weights.empty()) add("flat weights: " + weights);
    if (!(out.rungOverlap >= settings.minOverlap)) {
        std::ostringstream s;
        s << "rung overlap " << out.rungOverlap << " < " << settings.minOverlap;
        add(s.str());
    }
    if (std::isfinite(out.consistencyPValue) && out.consistencyPValue < settings.consistencyLevel) {
        std::ostringstream s;
        s << "the single rungs disagree with the pooled answer (chi2 p = " << out.consistencyPValue << " over " << out.consistencyRungs
          << " rungs): the basin model z(T) is wrong across the ladder";
        add(s.str());
    }
    if (std::isfinite(x) && failedShare(xs) > 0.1) add("X is not found in more than 10% of the bootstrap replicas");
    if (invalid > settings.bootstrap / 10) add("more than 10% of the bootstrap replicas miss a rung");
    out.reason = why.str();
    out.determined = out.reason.empty();
    return out;
}

} // namespace core::edwards
