// SPDX-License-Identifier: MIT
/// Effective sample size, largest share and Pareto tail index of importance weights.
#include "core/observe/importance_weights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace core::observe {

namespace {
/// Distinct values a tail needs before a Pareto shape is fitted to it.
constexpr std::size_t kMinimumTailLevels = 10;
} // namespace

double generalisedParetoShape(std::span<const double> exceedances)
{
    std::vector<double> x(exceedances.begin(), exceedances.end());
    if (x.size() < 2) throw InputError("generalised Pareto fit: needs at least 2 exceedances");
    std::sort(x.begin(), x.end());
    const auto n = static_cast<double>(x.size());
    // Zhang & Stephens: a grid of m values of θ = −k/σ around the data, each weighted by its profile
    // likelihood; θ is the weighted mean and k = −mean ln(1 − θx) (here with the usual sign, k > 0
    // for heavy tails).
    constexpr double kPrior = 3.0;
    const int m = 30 + static_cast<int>(std::sqrt(n));
    const double quartile = x[static_cast<std::size_t>(std::max(0.0, std::floor(n / 4.0 + 0.5) - 1.0))];
    std::vector<double> theta(static_cast<std::size_t>(m)), logLikelihood(theta.size());
    for (int j = 0; j < m; ++j) {
        const double t = 1.0 - std::sqrt(static_cast<double>(m) / (static_cast<double>(j + 1) - 0.5));
        theta[static_cast<std::size_t>(j)] = t / (kPrior * quartile) + 1.0 / x.back();
        double k = 0.0;
        for (const double v : x) k += std::log1p(-theta[static_cast<std::size_t>(j)] * v);
        k /= n;
        logLikelihood[static_cast<std::size_t>(j)] = n * (std::log(-theta[static_cast<std::size_t>(j)] / k) - k - 1.0);
    }
    // Posterior weights w_j = 1/Σ_l exp(L_l − L_j), negligible ones dropped.
    double wSum = 0.0, thetaMean = 0.0;
    for (int j = 0; j < m; ++j) {
        double s = 0.0;
        for (int l = 0; l < m; ++l) s += std::exp(logLikelihood[static_cast<std::size_t>(l)] - logLikelihood[static_cast<std::size_t>(j)]);
        const double w = 1.0 / s;
        if (!(w >= 10.0 * std::numeric_limits<double>::epsilon())) continue;
        wSum += w;
        thetaMean += w * theta[static_cast<std::size_t>(j)];
    }
    thetaMean /= wSum;
    double k = 0.0;
    for (const double v : x) k += std::log1p(-thetaMean * v);
    k /= n;
    // The weakly informative prior of Vehtari et al. (a = 10 pseudo-observations at k = ½).
    constexpr double kPseudo = 10.0;
    return (k * n + kPseudo * 0.5) / (n + kPseudo);
}

ImportanceDiagnostics diagnoseLogWeights(std::span<const double> logWeights)
{
    double top = -std::numeric_limits<double>::infinity();
    for (const double v : logWeights)
        if (std::isfinite(v)) top = std::max(top, v);
    if (!std::isfinite(top)) throw InputError("importance weights: no finite log-weight");
    std::vector<double> w;
    double sum = 0.0, squares = 0.0;
    for (const double v : logWeights) {
        const double x = std::isfinite(v) ? std::exp(v - top) : 0.0;
        w.push_back(x);
        sum += x;
        squares += x * x;
    }
    ImportanceDiagnostics d;
    d.samples = static_cast<Index>(w.size());
    d.effectiveSamples = sum * sum / squares;
    d.largestShare = 1.0 / sum; // the largest weight is exp(0) = 1
    const double n = static_cast<double>(w.size());
    d.tailSamples = static_cast<Index>(std::min(n / 5.0, 3.0 * std::sqrt(n)));
    d.paretoShape = std::numeric_limits<double>::quiet_NaN();
    if (d.tailSamples >= 10) {
        std::sort(w.begin(), w.end(), std::greater<>());
        const double threshold = w[static_cast<std::size_t>(d.tailSamples)];
        std::vector<double> exceedances;
        for (Index k = 0; k < d.tailSamples; ++k) {
            const double e = w[static_cast<std::size_t>(k)] - threshold;
            if (e > 0.0) exceedances.push_back(e);
        }
        // Ties at the threshold (equal weights) leave no tail: the weights are as light as can be.
        // A tail of a few distinct values (a revisited minimum repeats its weight, as in a small
        // system's ensemble) is a finite discrete distribution, whose variance exists; a Pareto fit
        // to a handful of levels means nothing, so k̂ is left undefined there.
        std::vector<double> levels = exceedances;
        std::sort(levels.begin(), levels.end());
        levels.erase(std::unique(levels.begin(), levels.end(), [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(a, b); }),
                     levels.end());
        if (exceedances.size() < 2) d.paretoShape = 0.0;
        else if (levels.size() >= kMinimumTailLevels) d.paretoShape = generalisedParetoShape(exceedances);
    }
    return d;
}

std::string failedThresholds(const ImportanceDiagnostics& d, const ImportanceThresholds& t)
{
    std::ostringstream why;
    const auto add = [&](const std::string& s) { why << (why.tellp() > 0 ? "; " : "") << s; };
    std::ostringstream n;
    n.precision(3);
    if (!(d.effectiveSamples >= t.minEffectiveSamples)) {
        n.str("");
        n << "effective sample size " << d.effectiveSamples << " of " << d.samples << " < " << t.minEffectiveSamples;
        add(n.str());
    }
    if (!(d.largestShare <= t.maxLargestShare)) {
        n.str("");
        n << "the largest weight carries " << 100.0 * d.largestShare << "% > " << 100.0 * t.maxLargestShare << "%";
        add(n.str());
    }
    if (std::isfinite(d.paretoShape) && !(d.paretoShape < t.maxParetoShape)) {
        n.str("");
        n << "Pareto tail index " << d.paretoShape << " >= " << t.maxParetoShape;
        add(n.str());
    }
    return why.str();
}

} // namespace core::observe
