// SPDX-License-Identifier: MIT
/// Two-protocol convergence test over independent trunks, the decision rule, and the
/// adapter from edwards_anneal ladders.
#include "convergence.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <numeric>
#include <sstream>

namespace compare {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Replicas whose statistic equals the observed one up to roundoff (the same split of the trunks,
// summed in another order) count as "at least as extreme".
constexpr double kTieTolerance = 1e-12;
// T* of two ladders are the same rung when equal to a relative 1e-6 (groupByTemperature's rule).
constexpr double kSameTemperature = 1e-6;

/// Per-T means, errors and z of the rows `a` and `b` of `rows` (indices), on every column.
struct Moments {
    double mean = 0.0, error = 0.0;
    core::Index count = 0;
};

Moments moments(const std::vector<const std::vector<double>*>& rows, std::size_t column)
{
    Moments m;
    double sum = 0.0;
    for (const auto* r : rows)
        if (std::isfinite((*r)[column])) {
            sum += (*r)[column];
            ++m.count;
        }
    if (m.count == 0) {
        m.mean = m.error = std::nan("");
        return m;
    }
    m.mean = sum / static_cast<double>(m.count);
    double q = 0.0;
    for (const auto* r : rows)
        if (std::isfinite((*r)[column])) q += ((*r)[column] - m.mean) * ((*r)[column] - m.mean);
    m.error = m.count >= 2 ? std::sqrt(q / static_cast<double>(m.count - 1) / static_cast<double>(m.count)) : std::nan("");
    return m;
}

/// z of one column: ±∞ for a difference without scatter, 0 for identical constants, NaN when
/// a protocol has fewer than 2 trunks there.
double zScore(const Moments& a, const Moments& b)
{
    if (a.count < 2 || b.count < 2) return std::nan("");
    const double d = a.mean - b.mean;
    const double se = std::hypot(a.error, b.error);
    if (se > 0.0) return d / se;
    return d == 0.0 ? 0.0 : std::copysign(kInfinity, d);
}

/// The two statistics of one set of z over the testable columns.
struct Statistics {
    double maxAbs = 0.0, sumAbs = 0.0;
};

Statistics statistics(std::span<const double> z)
{
    Statistics s;
    double sum = 0.0;
    bool infinite = false;
    for (double v : z) {
        if (std::isnan(v)) continue; // a column a replica leaves with < 2 trunks: no information
        s.maxAbs = std::max(s.maxAbs, std::abs(v));
        if (std::isinf(v)) infinite = true;
        else sum += v;
    }
    s.sumAbs = infinite ? kInfinity : std::abs(sum);
    return s;
}

/// p(x) = (1 + #{replicas ≥ x})/(B + 1) for every x of `values` itself and for `observed`.
class TailProbability {
public:
    explicit TailProbability(std::vector<double> replicas) : sorted_(std::move(replicas))
    {
        std::sort(sorted_.begin(), sorted_.end());
    }
    double operator()(double x) const
    {
        const double threshold = x - kTieTolerance * std::abs(x);
        const auto atLeast = sorted_.end() - std::lower_bound(sorted_.begin(), sorted_.end(), threshold);
        return (1.0 + static_cast<double>(atLeast)) / (1.0 + static_cast<double>(sorted_.size()));
    }

private:
    std::vector<double> sorted_;
};

std::string listTemperatures(const ProtocolTest& t, bool failing)
{
    std::ostringstream s;
    s.precision(3);
    bool first = true;
    for (const TemperatureShift& p : t.shifts)
        if (failing ? (p.testable && !p.within) : !p.testable) {
            s << (first ? "" : ", ") << p.temperature << " J (z = " << std::fixed << std::setprecision(2) << p.z
              << std::defaultfloat << std::setprecision(3) << ")";
            first = false;
        }
    return s.str();
}

} // namespace

// Why this statistic:
// - The z of one trunk's temperatures are correlated (its leaves branch off one trajectory; a
//   trunk that froze high stays high), so Σz/√n, which assumes independent z, overstates the
//   significance: with a within-trunk correlation ρ its variance is 1 + (n − 1)ρ, not 1.
// - A χ² dᵀC⁻¹d with C estimated from the trunks needs C invertible, but the scatter of k_a + k_b
//   trunks has rank ≤ k_a + k_b − 2: 6 for the 4-seed ladders against their 7 T*. A shrunk C would
//   work but the statistic would then depend on the shrinkage.
// - So two statistics that need no inverse: max|z| (a shift at one T; it is the simultaneous
//   version of the per-T rule) and |Σz| (a drift of one sign over all T, what Stouffer was for),
//   combined by min-p (Westfall & Young 1993): the global p is the resampled probability that the
//   smaller of the two p-values is as small as observed. Both are computed from the same z, so a
//   replica keeps the correlation between the temperatures and between the two statistics.
// - The null distribution comes from moving whole trunks (a trunk keeps all its temperatures):
//   by default a permutation of the trunks between the protocols, which is exact at any number of
//   trunks when the trunks of both protocols are exchangeable under "no difference" (a Monte Carlo
//   permutation p-value with the +1 has P(p ≤ α) ≤ α). With unequal spreads in the two protocols
//   it is only asymptotically valid (studentised statistics: Janssen 1997, Chung & Romano 2013).
//   The bootstrap (each protocol resampled from its own centred trunks) keeps unequal spreads but
//   is only asymptotic: with 4 trunks per protocol its studentised replicas have too heavy a tail
//   and it rejects at 1.8% instead of 5% (tests/unit/convergence_test.cpp), losing power; that is
//   why it is not the default.
ProtocolTest testProtocols(std::span<const double> temperature, const TrunkTable& a, const TrunkTable& b,
                           const ProtocolTestSettings& settings)
{
    const std::size_t columns = temperature.size();
    for (const TrunkTable* t : {&a, &b})
        for (const auto& row : t->values)
            if (row.size() != columns)
                throw core::InputError("testProtocols: a trunk has " + std::to_string(row.size()) + " values for " +
                                       std::to_string(columns) + " temperatures");
    ProtocolTest out;
    out.settings = settings;

    // The data: per-T moments and z.
    std::vector<const std::vector<double>*> rowsA, rowsB;
    for (const auto& r : a.values) rowsA.push_back(&r);
    for (const auto& r : b.values) rowsB.push_back(&r);
    std::vector<std::size_t> tested; // columns with ≥ 2 trunks in each protocol
    std::vector<double> observedZ;
    for (std::size_t j = 0; j < columns; ++j) {
        const Moments ma = moments(rowsA, j), mb = moments(rowsB, j);
        TemperatureShift s;
        s.temperature = temperature[j];
        s.trunksA = ma.count;
        s.trunksB = mb.count;
        s.meanA = ma.mean;
        s.meanB = mb.mean;
        s.errorA = ma.error;
        s.errorB = mb.error;
        s.difference = ma.mean - mb.mean;
        s.standardError = std::hypot(ma.error, mb.error);
        s.z = zScore(ma, mb);
        s.testable = !std::isnan(s.z);
        s.within = s.testable && std::abs(s.z) <= settings.tolerance;
        if (s.testable) {
            tested.push_back(j);
            observedZ.push_back(s.z);
        }
        out.shifts.push_back(s);
    }
    out.testable = static_cast<core::Index>(tested.size());
    out.complete = out.testable == static_cast<core::Index>(columns) && columns > 0;
    out.allWithin = out.complete && std::all_of(out.shifts.begin(), out.shifts.end(), [](const TemperatureShift& s) { return s.within; });
    const Statistics observed = statistics(observedZ);
    out.maxAbsZ = observed.maxAbs;
    double sum = 0.0;
    for (double z : observedZ) sum += z;
    out.sumZ = sum;
    out.stoufferZ = tested.empty() ? std::nan("") : sum / std::sqrt(static_cast<double>(tested.size()));
    if (settings.resampling == Resampling::Permutation) {
        const double n = static_cast<double>(a.values.size() + b.values.size()), k = static_cast<double>(a.values.size());
        out.distinctSplits = std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0));
        out.distinctSplits = std::round(out.distinctSplits) / (a.values.size() == b.values.size() ? 2.0 : 1.0);
    }
    if (tested.empty() || settings.replicas < 1) return out;

    // The null: replicas of both protocols from whole trunks.
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), static_cast<unsigned long>(settings.seed));
    std::vector<std::vector<double>> pool; // permutation: all trunks; bootstrap: centred and inflated
    std::size_t firstB = a.values.size();
    if (settings.resampling == Resampling::Permutation) {
        pool.insert(pool.end(), a.values.begin(), a.values.end());
        pool.insert(pool.end(), b.values.begin(), b.values.end());
    } else {
        for (const auto* rows : {&rowsA, &rowsB})
            for (const auto* r : *rows) {
                std::vector<double> c(columns);
                for (std::size_t j = 0; j < columns; ++j) {
                    const Moments m = moments(*rows, j);
                    const double inflation = m.count >= 2 ? std::sqrt(static_cast<double>(m.count) / static_cast<double>(m.count - 1)) : 1.0;
                    c[j] = ((*r)[j] - m.mean) * inflation;
                }
                pool.push_back(std::move(c));
            }
    }
    std::vector<std::size_t> order(pool.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> maxAbs(settings.replicas), sumAbs(settings.replicas);
    std::vector<std::size_t> exceedPrefix(tested.size(), 0), exceedSingle(tested.size(), 0);
    std::vector<const std::vector<double>*> replicaA(a.values.size()), replicaB(b.values.size());
    std::vector<double> z(tested.size());
    for (std::size_t r = 0; r < settings.replicas; ++r) {
        if (settings.resampling == Resampling::Permutation) {
            gsl_ran_shuffle(rng.get(), order.data(), order.size(), sizeof(std::size_t));
            for (std::size_t k = 0; k < replicaA.size(); ++k) replicaA[k] = &pool[order[k]];
            for (std::size_t k = 0; k < replicaB.size(); ++k) replicaB[k] = &pool[order[firstB + k]];
        } else {
            for (auto& p : replicaA) p = &pool[gsl_rng_uniform_int(rng.get(), firstB)];
            for (auto& p : replicaB) p = &pool[firstB + gsl_rng_uniform_int(rng.get(), pool.size() - firstB)];
        }
        bool exceeded = false;
        for (std::size_t i = 0; i < tested.size(); ++i) {
            z[i] = zScore(moments(replicaA, tested[i]), moments(replicaB, tested[i]));
            const bool over = std::abs(z[i]) > settings.tolerance; // NaN: not over
            exceedSingle[i] += over ? 1 : 0;
            exceeded = exceeded || over;
            exceedPrefix[i] += exceeded ? 1 : 0;
        }
        const Statistics s = statistics(z);
        maxAbs[r] = s.maxAbs;
        sumAbs[r] = s.sumAbs;
    }
    out.replicas = settings.replicas;
    const double replicas = static_cast<double>(settings.replicas);
    double survive = 1.0;
    for (std::size_t i = 0; i < tested.size(); ++i) {
        out.ruleFalseAlarm.push_back(static_cast<double>(exceedPrefix[i]) / replicas);
        survive *= 1.0 - static_cast<double>(exceedSingle[i]) / replicas;
        out.ruleFalseAlarmIfIndependent.push_back(1.0 - survive);
    }

    // min-p: each replica's smaller p-value against the observed one.
    const TailProbability pMax(maxAbs), pSum(sumAbs);
    out.maxAbsZPValue = pMax(observed.maxAbs);
    out.sumZPValue = pSum(observed.sumAbs);
    std::vector<double> replicaMinP(settings.replicas);
    for (std::size_t r = 0; r < settings.replicas; ++r) replicaMinP[r] = -std::min(pMax(maxAbs[r]), pSum(sumAbs[r]));
    out.pValue = TailProbability(std::move(replicaMinP))(-std::min(out.maxAbsZPValue, out.sumZPValue));
    out.globalPass = out.pValue > settings.significance;
    return out;
}

const char* nameOf(ConvergenceOutcome outcome)
{
    switch (outcome) {
    case ConvergenceOutcome::Converged: return "converged";
    case ConvergenceOutcome::NotConverged: return "not converged";
    case ConvergenceOutcome::NotEstablished: return "not established";
    }
    return "not established";
}

ConvergenceVerdict convergenceVerdict(const ProtocolTest* cheaper, double costRatio, const ProtocolTest* heating)
{
    ConvergenceVerdict v;
    std::ostringstream why;
    why.precision(3);
    std::vector<std::string> differences, untested;
    const auto check = [&](const ProtocolTest* t, const std::string& what, const std::string& against) {
        if (!t) return;
        if (!t->complete) untested.push_back("no comparison with " + against + " at " + listTemperatures(*t, false) + " (fewer than 2 trunks)");
        if (t->distinctSplits * t->settings.significance < 1.0) {
            std::ostringstream m;
            m << "too few trunks against " << against << " for the global statistic (" << t->distinctSplits
              << " distinct splits: p ≥ " << 1.0 / t->distinctSplits << " > " << t->settings.significance << ")";
            untested.push_back(m.str());
        }
        const std::string failing = listTemperatures(*t, true);
        std::ostringstream d;
        d.precision(3);
        if (!failing.empty()) {
            d << what << " beyond " << t->settings.tolerance << "σ at T* = " << failing;
            if (!t->ruleFalseAlarm.empty())
                d << " (with no difference this rule would fail " << 100.0 * t->ruleFalseAlarm.back() << "% of the time here)";
        }
        if (!t->globalPass)
            d << (failing.empty() ? what + " by" : ";") << " the global statistic (p = " << t->pValue << " ≤ "
              << t->settings.significance << ")";
        if (!d.str().empty()) differences.push_back(d.str());
    };
    check(cheaper, "differs from the cheaper protocol", "the cheaper protocol");
    check(heating, "heating differs from cooling", "heating");
    if (!differences.empty()) {
        v.outcome = ConvergenceOutcome::NotConverged;
        for (std::size_t i = 0; i < differences.size(); ++i) why << (i ? "; " : "") << differences[i];
        v.reason = why.str();
        return v;
    }
    if (!cheaper) untested.push_back("no cheaper protocol given");
    else if (!(costRatio >= kMinimumCostRatio * (1.0 - kTieTolerance)))
        untested.push_back("the cheaper protocol is only " + [&] {
            std::ostringstream r;
            r.precision(3);
            r << costRatio;
            return r.str();
        }() + "× cheaper (the rule needs ≥ 4×)");
    if (!heating) untested.push_back("hysteresis not tested (no heating ladder)");
    if (!untested.empty()) {
        v.outcome = ConvergenceOutcome::NotEstablished;
        why << "no difference found, but ";
        for (std::size_t i = 0; i < untested.size(); ++i) why << (i ? "; " : "") << untested[i];
        v.reason = why.str();
        return v;
    }
    v.outcome = ConvergenceOutcome::Converged;
    why << "agrees with a " << costRatio << "× cheaper protocol and with heating at every T*, and globally";
    v.reason = why.str();
    return v;
}

TrunkTable trunkTable(std::span<const AnnealInput> anneal, std::span<const double> temperature)
{
    std::vector<std::string> names;
    TrunkTable t;
    for (const AnnealInput& in : anneal)
        for (std::size_t i = 0; i < in.leaves.size(); ++i) {
            const std::string& trunk = i < in.leafTrunk.size() ? in.leafTrunk[i] : in.path + ":" + in.leaves[i].name;
            const auto it = std::find(names.begin(), names.end(), trunk);
            const std::size_t k = static_cast<std::size_t>(it - names.begin());
            if (it == names.end()) {
                names.push_back(trunk);
                t.values.emplace_back(temperature.size(), std::nan(""));
            }
            for (std::size_t j = 0; j < temperature.size(); ++j)
                if (std::abs(in.leaves[i].tStar - temperature[j]) <= kSameTemperature * temperature[j]) {
                    if (!std::isnan(t.values[k][j]))
                        throw core::InputError(in.path + ": trunk " + trunk + " has two leaves at T* = " + std::to_string(temperature[j]));
                    t.values[k][j] = in.leaves[i].energyFinal;
                }
        }
    return t;
}

double annealingStepsPerTrunk(std::span<const AnnealInput> anneal)
{
    double steps = 0.0;
    core::Index trunks = 0;
    for (const AnnealInput& in : anneal) {
        steps += in.annealingSteps;
        trunks += in.trunks;
    }
    return trunks > 0 ? steps / static_cast<double>(trunks) : std::nan("");
}

ConvergenceAssessment assessConvergence(std::span<const AnnealInput> ladder, std::span<const AnnealInput> cheaper,
                                        std::span<const AnnealInput> heating, const ProtocolTestSettings& settings)
{
    ConvergenceAssessment c;
    for (const AnnealInput& in : ladder)
        for (const Leaf& l : in.leaves)
            if (std::none_of(c.temperature.begin(), c.temperature.end(),
                             [&](double t) { return std::abs(l.tStar - t) <= kSameTemperature * t; }))
                c.temperature.push_back(l.tStar);
    std::sort(c.temperature.begin(), c.temperature.end());
    const TrunkTable self = trunkTable(ladder, c.temperature);
    if (!cheaper.empty()) {
        c.cheaper = testProtocols(c.temperature, self, trunkTable(cheaper, c.temperature), settings);
        c.costRatio = annealingStepsPerTrunk(ladder) / annealingStepsPerTrunk(cheaper);
        double total = 0.0, totalCheaper = 0.0;
        core::Index trunks = 0, trunksCheaper = 0;
        for (const AnnealInput& in : ladder) {
            total += in.totalSteps;
            trunks += in.trunks;
        }
        for (const AnnealInput& in : cheaper) {
            totalCheaper += in.totalSteps;
            trunksCheaper += in.trunks;
        }
        c.totalCostRatio = (total / static_cast<double>(trunks)) / (totalCheaper / static_cast<double>(trunksCheaper));
    }
    if (!heating.empty()) c.heating = testProtocols(c.temperature, self, trunkTable(heating, c.temperature), settings);
    c.verdict = convergenceVerdict(c.cheaper ? &*c.cheaper : nullptr, c.costRatio, c.heating ? &*c.heating : nullptr);
    return c;
}

} // namespace compare
