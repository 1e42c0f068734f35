// SPDX-License-Identifier: MIT
/// The report of the ergodicity test: JSON summary, Markdown/HTML text, gnuplot figures.
#include "report.hpp"

#include "convergence.hpp"
#include "report_format.hpp"

#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>
#include <string>
#include <vector>

namespace compare {

namespace {

// The ladder is the inherent-structure ensemble of replica_exchange (blocks and rungs), not
// annealed leaves (seeds and paths): the figures and captions name what was sampled.
bool fromEnsemble(const Comparison& c)
{
    return !c.anneal.empty() && c.anneal.front().program == "replica_exchange";
}

/// The errors of a longer study, from the error-against-run-time scaling: statistical errors fall
/// as (run time)^(-1/2) and as (seeds)^(-1/2). X_E's variance is split into the ladder's part (a
/// bootstrap over the seeds alone, the shear blocks held at their mean) and the shear's (the rest).
struct Extrapolation {
    bool available = false;
    double runTime = 0.0, targetTime = 0.0;  ///< shear run time now and at the target [s]
    Index seeds = 0, targetSeeds = 0;         ///< fewest seeds per T* now, and at the target
    double effectiveTemperatureError = 0.0;   ///< σ(T_eff) at the target [J]
    double ladderPart = 0.0, shearPart = 0.0; ///< σ(X_E) now from the seeds and from the shear [J]
    double compactivityError = 0.0;           ///< σ(X_E) at the target [J]
    double ratioError = 0.0;                  ///< σ(X_E/T_eff) at the target [1]
    double logSlope = std::numeric_limits<double>::quiet_NaN(); ///< shear_md's measured d ln σ(T_eff)/d ln t
    double effectiveTemperatureErrorAtSlope = std::numeric_limits<double>::quiet_NaN(); ///< σ(T_eff) at the target at that slope [J]
};

/// σ(X_E) split into its parts from the ladder's seeds (a bootstrap over the seeds alone, the shear
/// blocks held at their mean) and from the shear (the rest, in quadrature) [J].
std::pair<double, double> compactivityErrorParts(const Comparison& c)
{
    const std::vector<double> held(c.shearBlockMeans.size(), c.distribution.mean);
    const Compactivity seedsOnly = compactivity(c.ladder, held, c.settings.replicas, c.settings.seed);
    const double total = c.compactivity.standardError;
    const double ladder = std::isfinite(seedsOnly.standardError) ? std::min(seedsOnly.standardError, total) : 0.0;
    return {ladder, std::sqrt(std::max(0.0, total * total - ladder * ladder))};
}

/// The largest relative change of σ(X_E/T_eff) that a correlation between ⟨E⟩_shear and T_eff
/// (both from the same shear run, |ρ| ≤ 1) could make: the ratio's variance gains at most
/// 2 (σ_X,shear/X)(σ_T/T) relative to (σ_X/X)² + (σ_T/T)².
double correlationBound(const Comparison& c)
{
    if (!std::isfinite(c.compactivity.value)) return std::numeric_limits<double>::quiet_NaN();
    const double x = compactivityErrorParts(c).second / c.compactivity.value;
    const double t = c.effectiveTemperatureError / c.effectiveTemperature;
    const double q = c.compactivity.standardError / c.compactivity.value;
    return std::sqrt(1.0 + 2.0 * x * t / (q * q + t * t)) - 1.0;
}

Extrapolation extrapolate(const Comparison& c, const ReportContext& ctx)
{
    Extrapolation e;
    const ShearInput& first = c.shear.front();
    if (ctx.targetStrain <= 0.0 || !(first.shearRate > 0.0)) return e;
    e.available = true;
    e.runTime = !first.prefixTime.empty() ? first.prefixTime.back() : first.time.back() - first.time.front();
    e.targetTime = ctx.targetStrain / first.shearRate;
    e.seeds = static_cast<Index>(c.ladder.front().energies.size());
    for (const LadderPoint& p : c.ladder) e.seeds = std::min(e.seeds, static_cast<Index>(p.energies.size()));
    e.targetSeeds = ctx.targetSeeds > 0 ? ctx.targetSeeds : e.seeds;
    const double timeScale = std::sqrt(e.runTime / e.targetTime);
    const double seedScale = std::sqrt(static_cast<double>(e.seeds) / static_cast<double>(e.targetSeeds));
    e.effectiveTemperatureError = c.effectiveTemperatureError * timeScale;
    if (first.prefixTime.size() >= 2 && first.prefixEffectiveTemperatureError.size() == first.prefixTime.size()) {
        const std::size_t a = first.prefixTime.size() / 2, b = first.prefixTime.size() - 1; // the later half: past the transient
        e.logSlope = std::log(first.prefixEffectiveTemperatureError[b] / first.prefixEffectiveTemperatureError[a]) /
                     std::log(first.prefixTime[b] / first.prefixTime[a]);
        if (std::isfinite(e.logSlope))
            e.effectiveTemperatureErrorAtSlope = c.effectiveTemperatureError * std::pow(e.targetTime / e.runTime, e.logSlope);
    }
    e.ladderPart = e.shearPart = e.compactivityError = e.ratioError = std::numeric_limits<double>::quiet_NaN();
    if (!std::isfinite(c.compactivity.value)) return e; // no X_E: only T_eff's error extrapolates
    std::tie(e.ladderPart, e.shearPart) = compactivityErrorParts(c);
    e.compactivityError = std::hypot(e.ladderPart * seedScale, e.shearPart * timeScale);
    e.ratioError = compactivityOverEffectiveTemperature(c.compactivity.value, e.compactivityError, c.effectiveTemperature,
                                                        e.effectiveTemperatureError).standardError;
    return e;
}

/// The energy scale P d_L³ of the dimensionless groups T_eff/(P d³) and X_E/(P d³) [J].
double energyScale(const Comparison& c)
{
    const ShearInput& s = c.shear.front();
    return s.pressure * s.largeDiameter * s.largeDiameter * s.largeDiameter;
}

/// One sentence on what the verdict rests on, including the case without X_E.
std::string verdictSentence(const Comparison& c, const std::string& x = "X_E")
{
    std::ostringstream r;
    r << std::setprecision(4);
    if (c.shearEnergyPosition == "above")
        r << "⟨E⟩_shear lies above E_final(T*) at every T* of the ladder (up to " << c.ladder.back().tStar
          << " J = " << c.ladder.back().tStar / c.effectiveTemperature
          << " T_eff): no T* of the ladder reproduces the shear energy, so " << x << " is undetermined here";
    else if (c.shearEnergyPosition == "below")
        r << "⟨E⟩_shear lies below E_final(T*) at every T* of the ladder (down to " << c.ladder.front().tStar
          << " J = " << c.ladder.front().tStar / c.effectiveTemperature
          << " T_eff): no T* of the ladder reproduces the shear energy, so " << x << " is undetermined here";
    else
        r << x << "/T_eff = " << withError(c.ratio.value, c.ratio.standardError) << ", z = " << show(c.verdict.zScore, 3)
          << " against the critical " << show(c.verdict.zCritical, 3);
    return r.str();
}

/// The classes of core/edwards/end_state.hpp, in the order the report lists them.
const std::vector<std::string> kEndStates{"minimum", "saddle", "quasi-stationary", "near-stationary", "unresolved"};

/// Per T* of the ladder (and "all" last): how many leaves end in each class of kEndStates.
struct EndStateCount {
    std::string tStar; ///< shown T* [J], or "all"
    std::vector<std::size_t> count; ///< per class of kEndStates
    std::size_t leaves = 0;
};

std::vector<EndStateCount> endStateCounts(const Comparison& c)
{
    std::vector<EndStateCount> out;
    EndStateCount all{"all", std::vector<std::size_t>(kEndStates.size(), 0)};
    for (const LadderPoint& p : c.ladder) {
        EndStateCount row{show(p.tStar), std::vector<std::size_t>(kEndStates.size(), 0)};
        for (const LeafVerdict& l : c.leaves) {
            if (std::abs(l.leaf.tStar - p.tStar) > 1e-6 * p.tStar) continue;
            for (std::size_t k = 0; k < kEndStates.size(); ++k)
                if (l.leaf.endState == kEndStates[k]) ++row.count[k], ++all.count[k];
            ++row.leaves, ++all.leaves;
        }
        out.push_back(row);
    }
    out.push_back(all);
    return out;
}

/// The convergence section: per T* the ladder against the cheaper protocol and against heating,
/// the global statistic, the per-T* rule's false-alarm rate against the number of T*, the verdict.
/// How the report names the protocols of the convergence check: an annealing ladder's cooling and
/// heating, or the ensemble's runs from a hot start and from the cold packing.
struct ProtocolNames {
    std::string self;    ///< "this ladder" / "these runs"
    std::string forward; ///< "cooling" / "hot start"
    std::string reverse; ///< "heating" / "cold start"
    std::string cost;    ///< how the cost is counted
};

ProtocolNames protocolNames(bool ensemble)
{
    if (ensemble)
        return {"these runs", "hot start", "cold start", "production replica-steps per trunk (block)"};
    return {"this ladder", "cooling", "heating", "MD steps of the segments that ramp T* or T_aux, per trunk"};
}

std::string convergenceText(const ConvergenceAssessment& a, const std::string& leafEnergy, double confidence, bool html,
                            const ProtocolNames& names)
{
    const auto paragraph = [&](const std::string& text) { return html ? "<p>" + text + "</p>\n" : text + "\n\n"; };
    const auto bold = [&](const std::string& text) { return html ? "<b>" + text + "</b>" : "**" + text + "**"; };
    const auto difference = [](const TemperatureShift& s) {
        return withError(s.difference, s.standardError) + " (z = " + show(s.z, 3) + ")";
    };
    const auto pass = [](const TemperatureShift& s) { return s.testable ? (s.within ? "pass" : "FAIL") : "untested"; };
    std::ostringstream r;
    std::vector<std::string> header{"T* [J]", leafEnergy + ", " + names.self + " [J] (trunks)"};
    if (a.cheaper) {
        header.push_back("cheaper protocol [J] (trunks)");
        header.push_back("this − cheaper [J]");
        header.push_back("within 2σ");
    }
    if (a.heating) {
        header.push_back(names.reverse + " [J] (trunks)");
        header.push_back(names.forward + " − " + names.reverse + " [J]");
        header.push_back("within 2σ");
    }
    Table t(header);
    const auto side = [](double mean, double error, Index trunks) { return withError(mean, error) + " (" + std::to_string(trunks) + ")"; };
    for (std::size_t j = 0; j < a.temperature.size(); ++j) {
        const ProtocolTest& any = a.cheaper ? *a.cheaper : *a.heating;
        const TemperatureShift& self = any.shifts[j];
        std::vector<std::string> row{show(a.temperature[j]), side(self.meanA, self.errorA, self.trunksA)};
        for (const auto* test : {a.cheaper ? &*a.cheaper : nullptr, a.heating ? &*a.heating : nullptr}) {
            if (!test) continue;
            const TemperatureShift& s = test->shifts[j];
            row.push_back(side(s.meanB, s.errorB, s.trunksB));
            row.push_back(difference(s));
            row.push_back(pass(s));
        }
        t.add(row);
    }
    r << t.text(html);
    std::ostringstream m;
    m << "Errors from the scatter of independent trunks (seeds): the T* of one trunk share its trajectory and are correlated, so "
         "the global statistic's null distribution comes from "
      << (a.cheaper ? a.cheaper->replicas : a.heating->replicas)
      << " permutations of whole trunks between the two protocols (each keeps all its T*): the min-p combination of max|z| (a shift "
         "at one T*) and |Σz| (a drift of one sign), false-alarm rate "
      << show(100.0 * (1.0 - confidence), 3)
      << "% (at most that when the trunks of both protocols are exchangeable under no difference).";
    const auto splits = [&](const char* name, const std::optional<ProtocolTest>& test) {
        if (!test || !std::isfinite(test->distinctSplits)) return;
        const double n = test->distinctSplits, alpha = test->settings.significance;
        m << " " << name << ": " << show(n, 6) << " distinct splits of the trunks, so the smallest attainable p is about "
          << show(1.0 / n, 3) << " and the attained false-alarm rate is " << show(100.0 * std::floor(n * alpha) / n, 3) << "%"
          << (n * alpha < 1.0 ? " (" + bold("too few trunks: the global statistic cannot reject") + ")"
              : n * alpha < 2.0 ? " (the min-p combination then rejects only when the observed split is the most extreme one for both "
                                  "max abs(z) and |Σz|; more trunks give the global test power)"
                                : "")
          << ".";
    };
    splits("This vs cheaper", a.cheaper);
    splits("Cooling vs heating", a.heating);
    r << paragraph(m.str());
    Table g({"test", "max abs(z)", "p", "Σz", "p", "global p", "Σz/√n (old, assumes independent T*)"});
    const auto global = [&](const std::string& name, const ProtocolTest& p) {
        g.add({name, show(p.maxAbsZ, 3), show(p.maxAbsZPValue, 3), show(p.sumZ, 3), show(p.sumZPValue, 3),
               show(p.pValue, 3) + (p.globalPass ? " (pass)" : " (FAIL)"), show(p.stoufferZ, 3)});
    };
    if (a.cheaper) global("this vs cheaper", *a.cheaper);
    if (a.heating) global(names.forward + " vs " + names.reverse, *a.heating);
    r << g.text(html);
    const ProtocolTest& f = a.cheaper ? *a.cheaper : *a.heating;
    if (!f.ruleFalseAlarm.empty()) {
        Table fa({"T* tested", "false alarm of \"within 2σ at every T*\" (resampled)", "if the T* were independent"});
        for (std::size_t k = 0; k < f.ruleFalseAlarm.size(); ++k)
            fa.add({std::to_string(k + 1), show(100.0 * f.ruleFalseAlarm[k], 3) + "%", show(100.0 * f.ruleFalseAlarmIfIndependent[k], 3) + "%"});
        r << paragraph("How often the per-T* rule fails with no difference at all, against the number of T* it is applied to (the first "
                       "k of the ladder; from the same permutations, "
                       + (a.cheaper ? std::string("this vs cheaper") : names.forward + " vs " + names.reverse) +
                       "): with few trunks a single z has heavier tails than a normal one, and each added T* adds a chance to fail.");
        r << fa.text(html);
    }
    std::ostringstream v;
    v << "Rule: " << leafEnergy << "(T*) counts as converged only when two protocols that differ ≥ 4× in cost agree "
         "within 2σ at every T*, and the "
      << names.reverse << " protocol agrees with the " << names.forward
      << " one; here also the global statistic must pass. Cost (" << names.cost << ") of " << names.self << " over the cheaper protocol: "
      << show(a.costRatio, 3) << "× (" << show(a.totalCostRatio, 3) << "× in all MD steps, holds included). "
      << (a.heating ? "" : "Hysteresis not tested (no --anneal-heating). ") << "Verdict: " << bold(nameOf(a.verdict.outcome)) << ": "
      << a.verdict.reason << ".";
    r << paragraph(v.str());
    return r.str();
}

/// The convergence check in summary.json.
void writeConvergenceJson(std::ostream& j, const ConvergenceAssessment& a)
{
    const auto test = [&](const char* name, const std::optional<ProtocolTest>& t) {
        j << "    " << quoted(name) << ": ";
        if (!t) {
            j << "null";
            return;
        }
        j << "{\"max_abs_z\": " << number(t->maxAbsZ) << ", \"max_abs_z_p\": " << number(t->maxAbsZPValue) << ", \"sum_z\": "
          << number(t->sumZ) << ", \"sum_z_p\": " << number(t->sumZPValue) << ", \"p_value\": " << number(t->pValue)
          << ", \"global_pass\": " << (t->globalPass ? "true" : "false") << ", \"all_within\": " << (t->allWithin ? "true" : "false")
          << ", \"stouffer_z\": " << number(t->stoufferZ) << ", \"replicas\": " << t->replicas << ", \"tolerance_sigma\": "
          << number(t->settings.tolerance) << ", \"significance\": " << number(t->settings.significance) << ", \"rule_false_alarm\": [";
        for (std::size_t k = 0; k < t->ruleFalseAlarm.size(); ++k) j << (k ? ", " : "") << number(t->ruleFalseAlarm[k]);
        j << "], \"rule_false_alarm_if_independent\": [";
        for (std::size_t k = 0; k < t->ruleFalseAlarmIfIndependent.size(); ++k) j << (k ? ", " : "") << number(t->ruleFalseAlarmIfIndependent[k]);
        j << "], \"points\": [";
        for (std::size_t k = 0; k < t->shifts.size(); ++k) {
            const TemperatureShift& s = t->shifts[k];
            j << (k ? ", " : "") << "{\"T_star\": " << number(s.temperature) << ", \"mean_a\": " << number(s.meanA) << ", \"err_a\": "
              << number(s.errorA) << ", \"trunks_a\": " << s.trunksA << ", \"mean_b\": " << number(s.meanB) << ", \"err_b\": "
              << number(s.errorB) << ", \"trunks_b\": " << s.trunksB << ", \"difference\": " << number(s.difference)
              << ", \"difference_err\": " << number(s.standardError) << ", \"z\": " << number(s.z) << ", \"within\": "
              << (s.within ? "true" : "false") << "}";
        }
        j << "]}";
    };
    j << "  \"convergence\": {\n    \"verdict\": " << quoted(nameOf(a.verdict.outcome)) << ",\n    \"reason\": " << quoted(a.verdict.reason)
      << ",\n    \"cost_ratio\": " << number(a.costRatio) << ",\n    \"total_cost_ratio\": " << number(a.totalCostRatio)
      << ",\n    \"hysteresis\": " << quoted(a.heating ? "tested" : "not tested") << ",\n";
    test("cheaper", a.cheaper);
    j << ",\n";
    test("heating", a.heating);
    j << "\n  },\n";
}

void writeSummary(const Comparison& c, const std::string& dir, const std::string& codeVersion, const ReportContext& ctx)
{
    std::ofstream j = openOut(dir + "/summary.json");
    const double shearMean = c.distribution.mean;
    j << "{\n"
      << "  \"program\": \"compare\",\n  \"code_version\": " << quoted(codeVersion) << ",\n"
      << "  \"unit\": {\"X_E\": \"J\", \"T_eff\": \"J\", \"E\": \"J\", \"ratio\": \"1\"},\n"
      << "  \"X_E\": " << number(c.compactivity.value) << ",\n"
      << "  \"X_E_err\": " << number(c.compactivity.standardError) << ",\n"
      << "  \"T_eff\": " << number(c.effectiveTemperature) << ",\n"
      << "  \"T_eff_err\": " << number(c.effectiveTemperatureError) << ",\n"
      << "  \"ratio\": " << number(c.ratio.value) << ",\n"
      << "  \"ratio_err\": " << number(c.ratio.standardError) << ",\n"
      << "  \"verdict\": " << quoted(c.verdict.outcome) << ",\n"
      << "  \"confidence\": " << number(c.verdict.confidence) << ",\n"
      << "  \"z_score\": " << number(c.verdict.zScore) << ",\n"
      << "  \"measure\": "
      << quoted(fromEnsemble(c) ? "thermal inherent-structure ensemble: minima of E weighted by their basins' Boltzmann integral at T* "
                                  "(X_E here is X_IS; the flat measure is under measures.flat)"
                                : "Makse-Kurchan: exp(-E/T*) over stationary points of E weighted by 1/|det H| (physics.md 6.3, 9)")
      << ",\n"
      << "  \"energy\": " << quoted(c.shear.front().energyName) << ",\n"
      << "  \"shear_energy_position\": " << quoted(c.shearEnergyPosition) << ",\n"
      << "  \"dimensionless\": {\"energy_scale_P_d3\": " << number(energyScale(c)) << ", \"T_eff\": "
      << number(c.effectiveTemperature / energyScale(c)) << ", \"T_eff_err\": " << number(c.effectiveTemperatureError / energyScale(c))
      << ", \"X_E\": " << number(c.compactivity.value / energyScale(c)) << ", \"X_E_err\": "
      << number(c.compactivity.standardError / energyScale(c)) << "},\n"
      << "  \"shear_energy\": {\"mean\": " << number(shearMean) << ", \"mean_err\": " << number(c.distribution.meanError)
      << ", \"width\": " << number(c.distribution.width) << ", \"lower_quantile\": " << number(c.distribution.lowerQuantile)
      << ", \"upper_quantile\": " << number(c.distribution.upperQuantile) << ", \"coverage\": "
      << number(c.distribution.coverage) << ", \"blocks\": " << c.shearBlockMeans.size() << ", \"discarded_fraction\": " << number(c.settings.discard) << "},\n"
      << "  \"bootstrap\": {\"replicas\": " << c.compactivity.replicas << ", \"failed\": " << c.compactivity.failedReplicas
      << ", \"seed\": " << c.settings.seed << "},\n"
      << "  \"curve\": {\"interpolation\": " << quoted(c.curveMethod) << ", \"variable\": \"ln T*\", \"points\": [";
    for (std::size_t i = 0; i < c.ladder.size(); ++i)
        j << (i ? ", " : "") << "{\"T_star\": " << number(c.ladder[i].tStar) << ", \"E_final\": "
          << number(c.ladder[i].energyMean) << ", \"E_final_err\": " << number(c.ladder[i].energyError)
          << ", \"seeds\": " << c.ladder[i].energies.size() << "}";
    j << "]},\n  \"X_E_err_vs_time\": [";
    for (std::size_t i = 0; i < c.compactivityErrorVsTime.size(); ++i)
        j << (i ? ", " : "") << "{\"fraction\": " << number(c.compactivityErrorVsTime[i].fraction) << ", \"time\": "
          << number(c.compactivityErrorVsTime[i].time) << ", \"X_E_err\": " << number(c.compactivityErrorVsTime[i].standardError)
          << "}";
    j << "],\n  \"leaves\": [";
    for (std::size_t i = 0; i < c.leaves.size(); ++i) {
        const LeafVerdict& l = c.leaves[i];
        j << (i ? ",\n    " : "\n    ") << "{\"name\": " << quoted(l.leaf.name) << ", \"file\": " << quoted(l.source)
          << ", \"T_star\": " << number(l.leaf.tStar) << ", \"E_final\": " << number(l.leaf.energyFinal)
          << ", \"is_minimum\": " << (l.leaf.isMinimum ? "true" : "false") << ", \"end_state\": " << quoted(l.leaf.endState)
          << ", \"inside_shear_distribution\": " << (l.inside ? "true" : "false") << "}";
    }
    j << "],\n  \"end_states\": [";
    const std::vector<EndStateCount> classes = endStateCounts(c);
    for (std::size_t i = 0; i < classes.size(); ++i) {
        j << (i ? ",\n    " : "\n    ") << "{\"T_star\": " << (classes[i].tStar == "all" ? quoted("all") : classes[i].tStar)
          << ", \"leaves\": " << classes[i].leaves;
        for (std::size_t k = 0; k < kEndStates.size(); ++k) j << ", " << quoted(kEndStates[k]) << ": " << classes[i].count[k];
        j << "}";
    }
    j << "],\n";
    if (ctx.control) {
        const Comparison& k = *ctx.control;
        j << "  \"control\": {\"energy\": " << quoted(k.shear.front().energyName) << ", \"report\": " << quoted(ctx.controlDirectory)
          << ", \"X_E\": " << number(k.compactivity.value) << ", \"X_E_err\": " << number(k.compactivity.standardError)
          << ", \"ratio\": " << number(k.ratio.value) << ", \"ratio_err\": " << number(k.ratio.standardError)
          << ", \"verdict\": " << quoted(k.verdict.outcome) << ", \"shear_energy_position\": " << quoted(k.shearEnergyPosition) << "},\n";
    } else {
        j << "  \"control\": null,\n";
    }
    if (ctx.shorter) {
        const Comparison& k = *ctx.shorter;
        j << "  \"shorter_anneal\": {\"X_E\": " << number(k.compactivity.value) << ", \"X_E_err\": " << number(k.compactivity.standardError)
          << ", \"ratio\": " << number(k.ratio.value) << ", \"verdict\": " << quoted(k.verdict.outcome)
          << ", \"shear_energy_position\": " << quoted(k.shearEnergyPosition) << "},\n";
    }
    if (ctx.convergence) writeConvergenceJson(j, *ctx.convergence);
    const Extrapolation e = extrapolate(c, ctx);
    if (e.available)
        j << "  \"extrapolated\": {\"shear_strain\": " << number(ctx.targetStrain) << ", \"shear_time\": " << number(e.targetTime)
          << ", \"seeds\": " << e.targetSeeds << ", \"T_eff_err\": " << number(e.effectiveTemperatureError)
          << ", \"X_E_err\": " << number(e.compactivityError) << ", \"ratio_err\": " << number(e.ratioError)
          << ", \"T_eff_err_at_measured_slope\": " << number(e.effectiveTemperatureErrorAtSlope) << ", \"measured_slope\": " << number(e.logSlope)
          << ", \"X_E_err_ladder_now\": " << number(e.ladderPart) << ", \"X_E_err_shear_now\": " << number(e.shearPart) << "},\n";
    if (fromEnsemble(c)) writeFlatMeasureJson(j, c, ctx.flat, ctx.flatNote, ctx.paperMethod);
    if (ctx.rates) writeRatesJson(j, *ctx.rates);
    j << "  \"inputs\": [";
    bool first = true;
    for (const ShearInput& s : c.shear) {
        j << (first ? "\n    " : ",\n    ") << "{\"kind\": \"shear\", \"file\": " << quoted(s.path)
          << ", \"code_version\": " << quoted(s.codeVersion) << ", \"T_eff_result\": " << quoted(s.effectiveTemperatureName)
          << ", \"particles\": " << s.particles << ", \"phi\": " << number(s.phi) << ", \"energy_samples\": "
          << s.energy.size() << "}";
        first = false;
    }
    for (const AnnealInput& a : c.anneal) {
        j << ",\n    {\"kind\": \"anneal\", \"file\": " << quoted(a.path) << ", \"code_version\": " << quoted(a.codeVersion)
          << ", \"particles\": " << a.particles << ", \"phi\": " << number(a.phi) << ", \"temperature_unit\": "
          << number(a.temperatureUnit) << ", \"leaves\": " << a.leaves.size() << "}";
    }
    j << "\n  ]\n}\n";
}

std::string reportText(const Comparison& c, const ReportContext& ctx, bool html)
{
    const auto figure = [&](const std::string& name, const std::string& caption) {
        return html ? "<figure><img src=\"" + name + ".svg\" alt=\"" + caption + "\" width=\"800\"><figcaption>" + caption +
                          "</figcaption></figure>\n"
                    : "![" + caption + "](" + name + ".png)\n\n" + caption + " (also `" + name + ".svg`).\n\n";
    };
    const auto heading = [&](const std::string& text) { return html ? "<h2>" + text + "</h2>\n" : "## " + text + "\n\n"; };
    const auto paragraph = [&](const std::string& text) { return html ? "<p>" + text + "</p>\n" : text + "\n\n"; };
    const auto bold = [&](const std::string& text) { return html ? "<b>" + text + "</b>" : "**" + text + "**"; };
    const bool inherent = c.shear.front().energyName == "inherent_energy";
    const std::string energy = inherent ? "E of the inherent structures (the minimum of E below each state)" : "E as sampled";
    const double scale = energyScale(c);
    const std::string leafEnergy = inherent ? "E_inherent" : "E_final"; // what each leaf contributes
    std::ostringstream r;
    r << std::setprecision(4);
    const bool ensemble = fromEnsemble(c);
    // An ensemble's crossing is X_IS, the compactivity of the thermal inherent-structure ensemble;
    // X_E is the flat measure's, which leads.
    const std::string x = ensemble ? "X_IS" : "X_E";
    r << (html ? "<h1>" : "# ") << (ensemble ? "Ergodicity test: three measures against T_eff" : "Ergodicity test: compactivity X_E against T_eff")
      << (html ? "</h1>\n" : "\n\n");
    if (ensemble) r << measuresText(c, ctx.flat, ctx.flatNote, ctx.paperMethod, html);
    {
        std::ostringstream v;
        v << (ensemble ? "On the thermal inherent-structure ensemble (X_IS): verdict " : "Verdict: ") << bold(c.verdict.outcome) << " at "
          << 100.0 * c.verdict.confidence << "% confidence. "
          << verdictSentence(c, x) << ". Both sides are compared on " << energy << ".";
        if (ctx.convergence) {
            const ConvergenceVerdict& cv = ctx.convergence->verdict;
            if (cv.outcome == ConvergenceOutcome::NotConverged)
                v << " " << bold("But " + leafEnergy + "(T*) is not converged") << " (" << cv.reason
                  << "; see below): the verdict is that of this protocol at this length.";
            else
                v << " Convergence of " << leafEnergy << "(T*): " << nameOf(cv.outcome) << " (" << cv.reason << "; see below).";
        } else {
            v << " Convergence in annealing length not checked (neither --anneal-shorter nor --anneal-heating).";
        }
        // class "verdict": the element a reader (and clients.report_in_browser) looks for first
        r << (html ? "<p class=\"verdict\" id=\"verdict\">" + v.str() + "</p>\n" : v.str() + "\n\n");
    }
    // The answer first: the verdict, then the two figures it rests on, then the numbers.
    const std::string over = fromEnsemble(c) ? " of the ensemble over its blocks" : " over the seeds";
    const std::string each = fromEnsemble(c) ? "every block and rung of the ensemble" : "every annealed leaf";
    r << figure("energy_curve", leafEnergy + "(T*)" + over + " with the interpolant, ⟨E⟩_shear and " + x + " marked");
    r << figure("energy_distribution",
                "Shear energy distribution (bin errors from block averages) with the " + leafEnergy + " of " + each);
    Table key({"quantity", "value", "standard error", "unit", "/(P d_L³)"});
    key.add({"T_eff (" + c.shear.front().effectiveTemperatureName + ")", show(c.effectiveTemperature), show(c.effectiveTemperatureError, 2), "J",
             show(c.effectiveTemperature / scale, 3)});
    key.add({x, show(c.compactivity.value), show(c.compactivity.standardError, 2), "J", show(c.compactivity.value / scale, 3)});
    key.add({x + "/T_eff", show(c.ratio.value), show(c.ratio.standardError, 2), "1", ""});
    key.add({"⟨E⟩_shear", show(c.distribution.mean), show(c.distribution.meanError, 2), "J", ""});
    key.add({"width (sd) of E_shear", show(c.distribution.width), "", "J", ""});
    key.add({"central " + show(100.0 * c.distribution.coverage, 3) + "% of E_shear",
             interval(c.distribution.lowerQuantile, c.distribution.upperQuantile), "", "J", ""});
    key.add({"pressure P", show(c.shear.front().pressure), "", "Pa", ""});
    key.add({"d_L", show(c.shear.front().largeDiameter), "", "m", ""});
    key.add({"shear rate", show(c.shear.front().shearRate), "", "1/s", ""});
    r << key.text(html);
    {
        std::ostringstream m;
        m << x << ": bootstrap over the seeds of every T* and " << c.shearBlockMeans.size() << " shear blocks, " << c.compactivity.replicas
          << " replicas, " << c.compactivity.failedReplicas << " without a root; the first " << 100.0 * c.settings.discard
          << "% of each shear series is dropped as the transient. E_final(T*) is interpolated in ln T* (" << c.curveMethod << ")."
          << " The ratio's error treats " << x << " and T_eff as independent; both use the same shear run, and a correlation between "
             "⟨E⟩_shear and T_eff could change σ(" << x << "/T_eff) by at most "
          << show(100.0 * correlationBound(c), 2) << "% (" << x << "'s error from the shear blocks against the whole).";
        r << paragraph(m.str());
    }
    const std::vector<EndStateCount> classes = endStateCounts(c);
    if (ctx.rates) r << ratesText(*ctx.rates, ctx.flat, html);
    if (ensemble && ctx.flat) r << flatMeasureSections(c, *ctx.flat, html);
    if (ensemble) {
        r << paragraph("Measure tested: the " + bold("inherent-structure ensemble") +
                       " at temperature T*, P(ν) ∝ ∫ over the basin of ν of e^(−E/T*) — the mechanically stable packings (minima "
                       "of E) weighted by their Boltzmann basin integral, e^(−E_ν/T*)/(σ_ν √det′H_ν) in the harmonic limit. It exists "
                       "at every T* (no T_aux → 0 limit). Sampler: replica exchange (parallel tempering) of canonical BAOAB "
                       "Langevin runs on E at a ladder of T* (replica_exchange, canonical mode), every sample quenched by FIRE to "
                       "its minimum; exact for the canonical measure at each rung, checked against closed forms and the enumerated "
                       "small system (docs/ergodicity-test.md). Each trunk below is one stretch of time of one run (all rungs), so the errors and "
                       "the convergence tests come from independent blocks. The Makse–Kurchan annealing, the paper's method, is "
                       "reported beside it (paper-method/), with the classification of its end states.");
    } else {
        const EndStateCount& all = classes.back();
        std::ostringstream m;
        m << "Measure tested: e^(−E/T*) over the stationary points of E, each weighted by 1/|det H| (Makse–Kurchan, "
             "physics.md §6.3 and §9); not the basin volume, not a flat measure. The annealed end states, classified "
             "(core/edwards/end_state: a minimum or saddle needs max|F| < 10⁻⁶⟨F_n⟩): "
          << all.count[0] << " minima, " << all.count[1] << " saddles, " << bold(std::to_string(all.count[2]) + " quasi-stationary")
          << " (local minima of E_J = c_J|∇E|² with E_J > 0: the residual force lies in soft modes of the Hessian, where "
             "∇E_J = −2c_J H F vanishes), "
          << all.count[3] << " near a stationary point and " << all.count[4] << " unresolved, of " << all.leaves << " leaves."
          << (all.count[0] + all.count[1] < all.leaves ? " Where the ends are not stationary points the sampler does not realise "
                                                         "that measure: the T_aux → 0 limit freezes before it."
                                                       : "");
        r << paragraph(m.str());
        Table t({"T* [J]", "leaves", "minimum", "saddle", "quasi-stationary", "near-stationary", "unresolved"});
        for (const EndStateCount& row : classes) {
            std::vector<std::string> cells{row.tStar, std::to_string(row.leaves)};
            for (const std::size_t n : row.count) cells.push_back(std::to_string(n));
            t.add(cells);
        }
        r << t.text(html);
    }
    if (ctx.shorter || ctx.convergence) r << heading("Convergence in annealing length and hysteresis");
    if (ctx.shorter) {
        const Comparison& k = *ctx.shorter;
        Table t({"ladder", x + " [J]", x + "/T_eff", "⟨E⟩_shear against the ladder", "verdict"});
        t.add({"this one", withError(c.compactivity.value, c.compactivity.standardError), withError(c.ratio.value, c.ratio.standardError),
               c.shearEnergyPosition, c.verdict.outcome});
        t.add({"the cheaper protocol", withError(k.compactivity.value, k.compactivity.standardError),
               withError(k.ratio.value, k.ratio.standardError), k.shearEnergyPosition, k.verdict.outcome});
        r << t.text(html);
    }
    if (ctx.convergence) r << convergenceText(*ctx.convergence, leafEnergy, c.settings.confidence, html, protocolNames(ensemble));
    if (ctx.control || !ctx.controlNote.empty()) {
        const bool controlInherent = ctx.control && ctx.control->shear.front().energyName == "inherent_energy";
        r << heading(std::string("Control: the same test on ") + (ctx.control ? (controlInherent ? "inherent structures" : "E as sampled") : "the other energy"));
        if (ctx.control) {
            const Comparison& k = *ctx.control;
            std::ostringstream m;
            m << "Verdict " << bold(k.verdict.outcome) << ": " << verdictSentence(k) << ". X_E = "
              << withError(k.compactivity.value, k.compactivity.standardError) << " J, ⟨E⟩_shear = "
              << withError(k.distribution.mean, k.distribution.meanError) << " J. The full report is in "
              << (html ? "<a href=\"" + ctx.controlDirectory + "/index.html\">" + ctx.controlDirectory + "/</a>" : "`" + ctx.controlDirectory + "/`")
              << ". " << (controlInherent ? "The inherent structures are the mechanically stable packings below each state: "
                                             "the states Edwards' ensemble is about."
                                           : "E as sampled is the paper's comparison.");
            r << paragraph(m.str());
        } else {
            r << paragraph("Not computed: " + ctx.controlNote);
        }
    }
    const Extrapolation e = extrapolate(c, ctx);
    if (e.available) {
        r << heading("Error bars at the paper's length");
        std::ostringstream m;
        m << "Statistical errors fall as (run time)^(−1/2) and (seeds)^(−1/2); shear_md's measured slope of ln σ(T_eff) against ln t "
             "over the later half of the run is "
          << show(e.logSlope, 2) << ". " << x << "'s error now splits into " << show(e.ladderPart, 2) << " J from the ladder's seeds and "
          << show(e.shearPart, 2) << " J from the shear blocks.";
        m << " If σ(T_eff) kept shrinking at that measured slope instead of −½, it would be " << show(e.effectiveTemperatureErrorAtSlope, 2)
          << " J at the target: the −½ law is the statistical limit, reached only once the errors are dominated by independent "
             "blocks (a mobility error that does not shrink, e.g. from slow drifts of the probe response, keeps the slope above −½).";
        r << paragraph(m.str());
        Table t({"", "shear time [s]", "strain", "seeds per T*", "σ(T_eff) [J]", "σ(" + x + ") [J]", "σ(" + x + "/T_eff)"});
        t.add({"this study", show(e.runTime, 3), show(e.runTime * c.shear.front().shearRate, 3), std::to_string(e.seeds),
               show(c.effectiveTemperatureError, 2), show(c.compactivity.standardError, 2), show(c.ratio.standardError, 2)});
        t.add({"paper length", show(e.targetTime, 3), show(ctx.targetStrain, 3), std::to_string(e.targetSeeds),
               show(e.effectiveTemperatureError, 2), show(e.compactivityError, 2), show(e.ratioError, 2)});
        r << t.text(html);
    }
    r << heading(leafEnergy + "(T*) from the " + (ensemble ? std::string("ensemble (per block of a run)") : std::string("ladder")));
    Table ladder({"T* [J]", "T*/T_eff", "seeds", leafEnergy + " [J]", "SE [J]"});
    for (const LadderPoint& p : c.ladder)
        ladder.add({show(p.tStar), show(p.tStar / c.effectiveTemperature, 3), std::to_string(p.energies.size()), show(p.energyMean, 6),
                    show(p.energyError, 2)});
    r << ladder.text(html);
    Table leaves({"leaf", "T* [J]", leafEnergy + " [J]", "end state", "inside the shear " + show(100.0 * c.distribution.coverage, 3) + "%"});
    for (const LeafVerdict& l : c.leaves)
        leaves.add({l.leaf.name, show(l.leaf.tStar), show(l.leaf.energyFinal, 6), l.leaf.endState, l.inside ? "inside" : "outside"});
    if (html)
        r << "<details><summary>every leaf (" << c.leaves.size() << ")</summary>\n" << leaves.text(html) << "</details>\n";
    else
        r << leaves.text(html);
    r << heading("More figures");
    r << figure("annealing_paths", "E as sampled against T_aux along every annealing path, with the shear distribution of the compared "
                                   "energy beside it on the same E axis (the paper's annealing figure)");
    r << figure("error_vs_time", "Relative standard errors of T_eff (shear_md's prefixes) and of " + x + " (the bootstrap on prefixes of "
                                 "the shear run) against simulated run time");
    r << heading("Inputs");
    std::ostringstream in;
    for (const ShearInput& s : c.shear) in << (html ? "<li>" : "- ") << "shear " << s.path << " (" << s.codeVersion << ")" << (html ? "</li>" : "") << "\n";
    for (const AnnealInput& a : c.anneal) in << (html ? "<li>" : "- ") << "anneal " << a.path << " (" << a.codeVersion << ")" << (html ? "</li>" : "") << "\n";
    r << (html ? "<ul>\n" + in.str() + "</ul>\n" : in.str());
    return r.str();
}

void writeFigures(const Comparison& c, const std::string& dir)
{
    // What each leaf contributes, as gnuplot text.
    const std::string leafLabel = c.shear.front().energyName == "inherent_energy" ? "E_{inherent}" : "E_{final}";
    std::size_t errorPoints[2] = {0, 0}; // plottable points of T_eff and X_E in error_vs_time.dat
    {
        std::ofstream h = openOut(dir + "/energy_distribution.dat");
        h << "# E_centre[J] density[J^-1] density_err[J^-1] bin_width[J]\n";
        for (std::size_t k = 0; k < c.distribution.density.size(); ++k)
            h << 0.5 * (c.distribution.edges[k] + c.distribution.edges[k + 1]) << " " << c.distribution.density[k] << " "
              << c.distribution.densityError[k] << " " << c.distribution.edges[k + 1] - c.distribution.edges[k] << "\n";
        std::ofstream l = openOut(dir + "/leaves.dat");
        l << "# E_final[J] T_star[J] inside(1/0) minimum(1/0) name\n";
        for (const LeafVerdict& v : c.leaves)
            l << v.leaf.energyFinal << " " << v.leaf.tStar << " " << (v.inside ? 1 : 0) << " " << (v.leaf.isMinimum ? 1 : 0)
              << " " << v.leaf.name << "\n";
        // One gnuplot data block per path (blocks separated by two blank lines, addressed by index).
        std::ofstream a = openOut(dir + "/anneal_paths.dat");
        a << "# T_aux[J] E[J], one block per annealing path\n";
        for (const AnnealInput& in : c.anneal)
            for (const AnnealPath& path : in.paths) {
                a << "# " << in.path << " " << path.name << "\n";
                for (std::size_t i = 0; i < path.energy.size() && i < path.auxiliaryTemperature.size(); ++i)
                    if (path.auxiliaryTemperature[i] > 0.0) a << path.auxiliaryTemperature[i] << " " << path.energy[i] << "\n";
                a << "\n\n";
            }
        std::ofstream ev = openOut(dir + "/error_vs_time.dat");
        ev << "# block 0: T_eff prefixes (shear_md): time[s] T_eff_err/T_eff; block 1: X_E prefixes: time[s] X_E_err/X_E\n";
        // Only points a log-log plot can show: a short run's T_eff or X_E may be negative or its
        // error undefined, and gnuplot stops on a plot whose every point is undefined.
        const auto point = [&](double time, double error, double value, std::size_t& count) {
            const double relative = std::abs(error / value);
            if (!(std::isfinite(time) && time > 0.0 && std::isfinite(relative) && relative > 0.0)) return;
            ev << time << " " << relative << "\n";
            ++count;
        };
        const ShearInput& first = c.shear.front();
        for (std::size_t i = 0; i < first.prefixTime.size() && i < first.prefixEffectiveTemperatureError.size(); ++i)
            point(first.prefixTime[i], first.prefixEffectiveTemperatureError[i], first.effectiveTemperature, errorPoints[0]);
        ev << "\n\n";
        for (const PrefixError& e : c.compactivityErrorVsTime)
            point(e.time, e.standardError, c.compactivity.value, errorPoints[1]);
        ev << "\n\n";
        std::ofstream p = openOut(dir + "/energy_curve.dat");
        p << "# T_star[J] E_final_mean[J] E_final_err[J] seeds\n";
        for (const LadderPoint& q : c.ladder)
            p << q.tStar << " " << q.energyMean << " " << (std::isfinite(q.energyError) ? q.energyError : 0.0) << " "
              << q.energies.size() << "\n";
        std::ofstream f = openOut(dir + "/energy_curve_interpolant.dat");
        f << "# T_star[J] E_final(T*)[J] (" << c.curveMethod << " in ln T*)\n";
        const EnergyCurve curve = energyCurve(c.ladder);
        for (int i = 0; i <= 200; ++i) {
            const double t = curve.minTemperature() *
                             std::pow(curve.maxTemperature() / curve.minTemperature(), static_cast<double>(i) / 200.0);
            f << t << " " << curve(t) << "\n";
        }
    }
    // The error figure plots the series that have points, or an empty frame that says so.
    std::string errorPlot = "set xrange [1e-9:1]; set yrange [1e-3:1]; plot NaN t \"no finite relative error yet (run too short)\"";
    if (errorPoints[0] + errorPoints[1] > 0) {
        errorPlot = "plot ";
        if (errorPoints[0] > 0) errorPlot += "\"error_vs_time.dat\" index 0 u 1:2 w lp pt 7 t \"T_{eff}\"";
        if (errorPoints[0] > 0 && errorPoints[1] > 0) errorPlot += ", ";
        if (errorPoints[1] > 0) errorPlot += std::string("\"error_vs_time.dat\" index 1 u 1:2 w lp pt 5 t \"") + (fromEnsemble(c) ? "X_{IS}" : "X_E") + "\"";
    }
    // One gnuplot script, run once per terminal: the same figures as PNG and SVG.
    std::ofstream g = openOut(dir + "/figures.gp");
    const double x = c.compactivity.value;
    // Ranges that show ⟨E⟩_shear, X_E and T_eff even when they lie outside the ladder.
    double eLo = c.distribution.mean, eHi = c.distribution.mean;
    double tLo = c.ladder.front().tStar, tHi = c.ladder.back().tStar;
    for (const LadderPoint& q : c.ladder) {
        const double err = std::isfinite(q.energyError) ? q.energyError : 0.0;
        eLo = std::min(eLo, q.energyMean - err);
        eHi = std::max(eHi, q.energyMean + err);
    }
    for (double t : {x, c.effectiveTemperature})
        if (std::isfinite(t) && t > 0.0) {
            tLo = std::min(tLo, t);
            tHi = std::max(tHi, t);
        }
    // The annealing figure's E axis: every path sample and the whole shear histogram.
    std::size_t paths = 0;
    double pathLo = c.distribution.edges.front(), pathHi = c.distribution.edges.back();
    for (const AnnealInput& in : c.anneal)
        for (const AnnealPath& path : in.paths) {
            ++paths;
            for (double e : path.energy) {
                pathLo = std::min(pathLo, e);
                pathHi = std::max(pathHi, e);
            }
        }
    const double pad = 0.05 * (eHi - eLo > 0.0 ? eHi - eLo : std::abs(eHi) + 1e-300);
    g << "# gnuplot script written by compare; run in this directory: gnuplot figures.gp\n"
      << "NP = " << paths << "\nPlo = " << pathLo << "\nPhi = " << pathHi
      << "\nYmin = " << eLo - pad << "\nYmax = " << eHi + pad << "\nXmin = " << tLo / 1.5 << "\nXmax = " << tHi * 1.5 << "\n"
      << "Emean = " << c.distribution.mean << "\nElo = " << c.distribution.lowerQuantile << "\nEhi = "
      << c.distribution.upperQuantile << "\nPtop = " << 1.1 * *std::max_element(c.distribution.density.begin(), c.distribution.density.end())
      << "\nXE = " << (std::isfinite(x) ? x : -1.0) << "\nTeff = " << c.effectiveTemperature
      << "\n"
      << "do for [ext in \"png svg\"] {\n"
      << "  if (ext eq \"png\") { set terminal pngcairo size 900,600 enhanced font \",11\" } else { set terminal svg size 900,600 enhanced font \",11\" }\n"
      << "  set output \"energy_distribution.\".ext\n"
      << "  set title \"Shear energy distribution and " << (fromEnsemble(c) ? "the ensemble's " : "annealed ") << leafLabel << "\"\n"
      << "  set xlabel \"E [J]\"; set ylabel \"probability density [J^{-1}]\"; unset logscale\n"
      << "  set format x \"%.4g\"; set format y \"%.3g\"; set autoscale\n"
      << "  set style fill transparent solid 0.3; set key top right\n"
      << "  set object 1 rect from Elo, graph 0 to Ehi, graph 1 fc rgb \"#dddddd\" fs solid 0.4 behind\n"
      << "  plot \"energy_distribution.dat\" u 1:2:4 w boxes lc rgb \"#3060c0\" t \"shear (" << 100.0 * c.distribution.coverage
      << "% band shaded)\", \\\n"
      << "       \"\" u 1:2:3 w yerrorbars lc rgb \"#203080\" pt 7 ps 0.4 t \"block-average error\", \\\n"
      << "       \"leaves.dat\" u 1:(0):(0):(Ptop) w vectors nohead lc rgb \"#c03020\" dt 2 t \"" << leafLabel << (fromEnsemble(c) ? " of the blocks" : " of the leaves") << "\"\n"
      << "  unset object 1\n"
      << "  set output \"energy_curve.\".ext\n"
      << "  set title \"" << leafLabel << "(T*) from the "
      << (fromEnsemble(c) ? "inherent-structure ensemble" : "annealing ladder") << "\"\n"
      << "  set xlabel \"T* [J]\"; set ylabel \"" << leafLabel << " [J]\"; set logscale x; set format x \"%.0e\"; set key bottom right\n"
      << "  set format y \"%.6g\"; set xrange [Xmin:Xmax]; set yrange [Ymin:Ymax]\n"
      << "  set arrow 1 from graph 0, first Emean to graph 1, first Emean nohead lc rgb \"#3060c0\"\n"
      << "  if (XE > 0) { set arrow 2 from XE, graph 0 to XE, graph 1 nohead lc rgb \"#c03020\" lw 2 } else { unset arrow 2 }\n"
      << "  if (Teff > 0) { set arrow 3 from Teff, graph 0 to Teff, graph 1 nohead lc rgb \"#208020\" dt 2 } else { unset arrow 3 }\n"
      << "  plot \"energy_curve.dat\" u 1:2:3 w yerrorbars pt 7 lc rgb \"black\" t \"mean ± SE over " << (fromEnsemble(c) ? "blocks" : "seeds") << "\", \\\n"
      << "       \"energy_curve_interpolant.dat\" w l lc rgb \"black\" t \"" << c.curveMethod << " interpolant\", \\\n"
      << "       NaN w l lc rgb \"#3060c0\" t \"<E>_{shear}\", NaN w l lc rgb \"#c03020\" lw 2 t \"" << (fromEnsemble(c) ? "X_{IS}" : "X_E") << "\", \\\n"
      << "       NaN w l lc rgb \"#208020\" dt 2 t \"T_{eff}\"\n"
      << "  unset arrow 1; unset arrow 2; unset arrow 3; unset logscale x; set format x \"%g\"\n"
      // The paper's annealing figure: E against T_aux along each path (T_aux falls to the right),
      // with the shear distribution beside it on the same E axis.
      << "  set output \"annealing_paths.\".ext\n"
      << "  set yrange [*:*]; set xrange [*:*]; set autoscale; unset title\n"
      << "  set bmargin 4; set tmargin 3\n"
      << "  set multiplot layout 1,2 title \"Annealing paths and the shear energy distribution\"\n"
      << "  set size 0.7,1; set origin 0,0; set logscale x; set xrange [*:*] reverse; set format x \"%.0e\"\n"
      << "  set xlabel \"T_{aux} [J]\"; set ylabel \"E [J]\"; set format y \"%.4g\"; set yrange [Plo:Phi]\n"
      << "  if (NP > 0) { plot for [i=0:NP-1] \"anneal_paths.dat\" index i u 1:2 w l notitle } else { set xrange [1:1e-12]; plot NaN notitle }\n"
      << "  set size 0.3,1; set origin 0.7,0; unset logscale x; set xrange [*:*] noreverse; set format x \"\"\n"
      << "  set xlabel \"p(E), linear\"; set ylabel \"\"; set format y \"\"\n"
      << "  plot \"energy_distribution.dat\" u ($2/2):1:(0):2:($1-$4/2):($1+$4/2) w boxxyerror lc rgb \"#3060c0\" t \"shear\"\n"
      << "  unset multiplot; set size 1,1; set origin 0,0; set bmargin; set tmargin; set yrange [*:*]; set format y \"%g\"\n"
      << "  set output \"error_vs_time.\".ext\n"
      << "  set title \"Relative error against simulated run time (a slope of -1/2 once statistical)\"\n"
      << "  set logscale xy; set xrange [*:*] noreverse; set format x \"%.0e\"; set format y \"%.2g\"\n"
      << "  set xlabel \"shear run time [s]\"; set ylabel \"relative standard error\"; set key top right\n"
      << "  " << errorPlot << "\n"
      << "  unset logscale; set format x \"%g\"\n"
      << "  unset multiplot; set size 1,1; set origin 0,0; set bmargin; set tmargin; set yrange [*:*]; set format y \"%g\"\n"
      << "}\n";
    g.close();
    const std::string command = "cd '" + dir + "' && gnuplot figures.gp > gnuplot.log 2>&1";
    if (std::system(command.c_str()) != 0) {
        std::ifstream log(dir + "/gnuplot.log");
        const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
        throw core::InputError("gnuplot failed (is gnuplot installed? scripts/install-deps): " + text.substr(0, 600));
    }
}

} // namespace

void writeReport(const Comparison& comparison, const std::string& dir, const std::string& codeVersion, const ReportContext& context)
{
    writeSummary(comparison, dir, codeVersion, context);
    openOut(dir + "/report.md") << reportText(comparison, context, false);
    openOut(dir + "/index.html") << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>grantherm compare</title>\n"
                                    "<style>body{font-family:sans-serif;max-width:60em;margin:auto}table{border-collapse:collapse;margin:1em 0}"
                                    "td,th{border:1px solid #aaa;padding:0.2em 0.6em;text-align:left}th{background:#eee}</style>"
                                    "</head><body>\n"
                                 << reportText(comparison, context, true) << "</body></html>\n";
    writeFigures(comparison, dir);
}

} // namespace compare
