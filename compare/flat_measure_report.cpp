// SPDX-License-Identifier: MIT
/// The measures side by side, and the flat measure's sections of the report.
#include "flat_measure_report.hpp"

#include "report_format.hpp"

// property_tree includes boost/bind.hpp, which asks for this to keep its old placeholders quiet.
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace compare {

namespace {

std::string paragraphOf(const std::string& text, bool html) { return html ? "<p>" + text + "</p>\n" : text + "\n\n"; }
std::string headingOf(const std::string& text, bool html) { return html ? "<h2>" + text + "</h2>\n" : "## " + text + "\n\n"; }
std::string boldOf(const std::string& text, bool html) { return html ? "<b>" + text + "</b>" : "**" + text + "**"; }

/// The words of the flat measure's status: its X and ratio, or why there is none.
std::string flatStatus(const Comparison& c, const FlatMeasureAnalysis* flat, const std::string& note)
{
    if (!flat) return "not computed (" + note + ")";
    const FlatVerdict v = flatVerdict(*flat, c);
    if (!v.determined) return "not determined: " + flat->estimate.reason;
    return "X_E = " + withError(flat->estimate.compactivity.value, flat->estimate.compactivity.error) + " J, X_E/T_eff = " +
           withError(v.ratio.value, v.ratio.standardError) + ", " + v.verdict.outcome;
}

} // namespace

OtherMeasure readMeasureSummary(const std::string& path, const std::string& name, const std::string& directory)
{
    boost::property_tree::ptree j;
    try {
        boost::property_tree::read_json(path, j);
    } catch (const std::exception& e) {
        throw core::InputError("--paper-method-summary " + path + ": cannot read it as JSON (" + e.what() + ")");
    }
    const auto value = [&](const char* key) {
        const auto v = j.get_optional<std::string>(key);
        if (!v) throw core::InputError("--paper-method-summary " + path + ": no key " + key + " (not a compare summary.json?)");
        if (*v == "null" || v->empty()) return std::nan("");
        try {
            return std::stod(*v);
        } catch (const std::exception&) {
            throw core::InputError("--paper-method-summary " + path + ": " + key + " = '" + *v + "' is not a number");
        }
    };
    OtherMeasure m;
    m.name = name;
    m.directory = directory;
    m.compactivity = value("X_E");
    m.compactivityError = value("X_E_err");
    m.ratio = value("ratio");
    m.ratioError = value("ratio_err");
    m.verdict = j.get<std::string>("verdict", "undetermined");
    m.convergence = j.get<std::string>("convergence.verdict", "");
    return m;
}

FlatVerdict flatVerdict(const FlatMeasureAnalysis& flat, const Comparison& c)
{
    FlatVerdict v;
    v.determined = flat.estimate.determined;
    const double x = v.determined ? flat.estimate.compactivity.value : std::nan("");
    const double e = v.determined ? flat.estimate.compactivity.error : std::nan("");
    v.ratio = compactivityOverEffectiveTemperature(x, e, c.effectiveTemperature, c.effectiveTemperatureError);
    v.verdict = ergodicityVerdict(v.ratio, c.settings.confidence);
    return v;
}

std::string measuresText(const Comparison& c, const FlatMeasureAnalysis* flat, const std::string& flatNote,
                         const std::optional<OtherMeasure>& paperMethod, bool html)
{
    std::ostringstream r;
    r << std::setprecision(4);
    {
        std::ostringstream p;
        p << "On the " << boldOf("flat measure over jammed states", html)
          << " — the paper's hypothesis: every mechanically stable packing equally probable, each labelled minimum of E counted "
             "once (P ∝ e^(−E/X_E)) — ";
        if (!flat) {
            p << "the compactivity was not computed (" << flatNote << ").";
        } else {
            const FlatVerdict v = flatVerdict(*flat, c);
            if (v.determined)
                p << "X_E = " << withError(flat->estimate.compactivity.value, flat->estimate.compactivity.error)
                  << " J and X_E/T_eff = " << withError(v.ratio.value, v.ratio.standardError) << ": the Edwards hypothesis X_E = T_eff is "
                  << boldOf(v.verdict.outcome, html) << " at " << show(100.0 * c.settings.confidence, 3) << "% confidence (z = "
                  << show(v.verdict.zScore, 3) << ").";
            else
                p << "X_E is " << boldOf("not determined", html) << " by this study (" << flat->estimate.reason
                  << "), so the Edwards hypothesis is neither confirmed nor refuted on it here. Its harmonic-Gaussian approximation "
                     "(below) is "
                  << (std::isfinite(flat->harmonicGaussianCompactivity)
                          ? "X ≈ " + withError(flat->harmonicGaussianCompactivity, flat->harmonicGaussianError) + " J (" +
                                withError(flat->harmonicGaussianCompactivity / c.effectiveTemperature,
                                          flat->harmonicGaussianError / c.effectiveTemperature) +
                                " T_eff)"
                          : std::string("not positive"))
                  << ", valid only for harmonic basins, which these are not (the sampled states lie " << show(flat->thermalExcess, 3)
                  << " E_IS above their minima).";
        }
        p << " The other two measures stand beside it under their own names:";
        r << paragraphOf(p.str(), html);
    }
    Table t({"measure", "what it weighs", "X [J]", "X/T_eff", "verdict", "status"});
    t.add({"flat (Edwards; the paper's)", "each minimum once", flat && flat->estimate.determined ? withError(flat->estimate.compactivity.value, flat->estimate.compactivity.error) : "—",
           flat && flat->estimate.determined ? withError(flatVerdict(*flat, c).ratio.value, flatVerdict(*flat, c).ratio.standardError) : "—",
           flat && flat->estimate.determined ? flatVerdict(*flat, c).verdict.outcome : "not determined",
           flat ? (flat->estimate.determined ? "determined" : "not determined (see below)") : flatNote});
    t.add({"thermal inherent-structure ensemble (X_IS)", "each minimum × its basin's Boltzmann integral at T*",
           withError(c.compactivity.value, c.compactivity.standardError), withError(c.ratio.value, c.ratio.standardError), c.verdict.outcome,
           "a different measure: the basins' vibrational entropy weighs in"});
    if (paperMethod)
        t.add({paperMethod->name, "stationary points of E × 1/|det H| as T_aux → 0", withError(paperMethod->compactivity, paperMethod->compactivityError),
               withError(paperMethod->ratio, paperMethod->ratioError), paperMethod->verdict,
               (paperMethod->convergence.empty() ? std::string("convergence not checked") : "convergence: " + paperMethod->convergence) +
                   " (" + paperMethod->directory + "/)"});
    r << t.text(html);
    return r.str();
}

std::string flatMeasureSections(const Comparison& c, const FlatMeasureAnalysis& f, bool html)
{
    std::ostringstream r;
    r << std::setprecision(4);
    const core::edwards::FlatMeasureEstimate& e = f.estimate;
    r << headingOf("The flat measure: reweighting the ensemble's minima", html);
    {
        std::ostringstream p;
        p << "Each quenched minimum ν of the ensemble, drawn at rung T with P_T(ν) ∝ e^(−E_ν/T) z_ν(T), is weighted by "
             "e^(−E_ν/X)/z_ν(T), all rungs pooled by MBAR (core/edwards/flat_measure.hpp); z_ν from its backbone Hessian, "
             "z_ν ∝ (2πT)^(d/2) e^(−L/2) × the rattlers' cage volumes. The anharmonic part of z_ν is not included at N = "
          << c.shear.front().particles
          << ": its thermodynamic integration (validated on the 8-sphere box) costs ~10³ core-seconds per minimum here. Only minima "
             "enter: "
          << f.minima << " minima, " << f.saddles << " saddles, " << f.floppy << " floppy and " << f.empty << " empty quenches (excluded).";
        r << paragraphOf(p.str(), html);
    }
    Table d({"quantity", "value", "threshold"});
    const core::observe::ImportanceThresholds th;
    d.add({"target ⟨E_IS⟩_shear [J]", withError(c.distribution.mean, c.distribution.meanError), ""});
    d.add({"where the target lies", e.targetPosition, "inside"});
    // A reweighting that fails its diagnostics gives no number, only the reason.
    const auto ifDetermined = [&](const core::edwards::Bootstrapped& b) { return e.determined ? withError(b.value, b.error) : std::string("— (not determined)"); };
    d.add({"X_E from ⟨E⟩_flat,X = target [J]", ifDetermined(e.compactivity), ""});
    d.add({"d ln Ω/dE at the target [1/J]", ifDetermined(e.entropySlope), "> 0 for a positive X_E"});
    d.add({"X_E from 1/(d ln Ω/dE) [J]", ifDetermined(e.compactivityFromSlope), ""});
    d.add({"effective sample size of the flat weights", show(e.diagnostics.effectiveSamples, 3) + " of " + std::to_string(e.samples),
           "≥ " + show(th.minEffectiveSamples, 3)});
    d.add({"largest single weight's share", show(e.diagnostics.largestShare, 3), "≤ " + show(th.maxLargestShare, 3)});
    d.add({"Pareto tail index k̂ of the weights", show(e.diagnostics.paretoShape, 3), "< " + show(th.maxParetoShape, 3)});
    d.add({"MBAR overlap of the rungs (1 − λ₂)", show(e.rungOverlap, 3), "≥ 0.03"});
    d.add({"single rungs against the pool (χ² p)", show(e.consistencyPValue, 3) + " over " + std::to_string(e.consistencyRungs) + " rungs",
           "≥ 0.01"});
    d.add({"verdict", e.determined ? "determined" : "not determined: " + e.reason, ""});
    r << d.text(html);

    r << headingOf("ln det′H against E: what decides the flat X_E", html);
    {
        std::ostringstream p;
        p << "In the harmonic limit, at the peak of the thermal P_T(E), 1/X_flat = 1/T + ½ ∂_E μ_L + ⅛ ∂_E σ²_L, with μ_L and σ²_L "
             "the mean and variance of L = ln det′H among the minima at energy E (physics.md §6.3b): stiffer high-energy minima "
             "(∂_E μ_L > 0) pull X_flat below X_IS. Measured within each rung, and pooled within the "
          << f.pooledRungs.size() << " rungs within a factor 1.5 of X_IS (the slope falls with T* along the ladder; at the shear's energy "
             "those rungs count), errors by a bootstrap over blocks. The pooled shift ½∂μ + ⅛∂σ² = "
          << withError(f.inverseShift, f.inverseShiftError) << " J⁻¹ against 1/X_IS = " << show(1.0 / c.compactivity.value)
          << " J⁻¹ gives X ≈ " << withError(f.harmonicGaussianCompactivity, f.harmonicGaussianError) << " J ("
          << show(f.harmonicGaussianCompactivity / c.effectiveTemperature, 3) << " T_eff). This approximation needs harmonic basins; "
          << "at the crossing rung the sampled states lie " << show(f.thermalExcess, 3)
          << " E_IS above their minima, where the Hertz contacts (V ∝ δ^(5/2)) are far from harmonic, so it is a scale, not X_E.";
        r << paragraphOf(p.str(), html);
    }
    Table h({"T* [J]", "minima", "⟨E_IS⟩ [J]", "sd E_IS [J]", "μ_L", "∂_E μ_L [1/J]", "σ²_L", "∂_E σ²_L [1/J]"});
    const auto row = [&](const HessianTrend& t, const std::string& label) {
        h.add({label, std::to_string(t.samples), show(t.meanEnergy), show(t.energySpread, 3), show(t.meanLogDet, 6), withError(t.slope, t.slopeError),
               show(t.variance, 3), withError(t.varianceSlope, t.varianceSlopeError)});
    };
    for (std::size_t k = 0; k < f.trends.size(); ++k)
        row(f.trends[k], show(f.trends[k].temperature) + (static_cast<Index>(k) == f.crossingRung ? " (crossing)" : ""));
    row(f.pooled, "pooled within the rungs near the crossing");
    r << h.text(html);

    r << headingOf("Like with like: the stress of the inherent structures", html);
    {
        std::ostringstream p;
        p << "The shear's inherent structures keep a residual shear stress; the unstrained ensemble's carry none on average. "
          << (std::isfinite(f.conditionedCompactivity)
                  ? "Restricting the ensemble to the quenches inside the shear's central 95% of σ_xy and of P (" +
                        std::to_string(f.conditionedSamples) + " of " + std::to_string(f.minima) + " minima) moves X_IS from " +
                        withError(c.compactivity.value, c.compactivity.standardError) + " J to " +
                        withError(f.conditionedCompactivity, f.conditionedError) + " J."
                  : "The stress-conditioned X_IS is not available: " + f.conditionedNote + ".");
        r << paragraphOf(p.str(), html);
    }
    Table s({"inherent structures of", "quenches", "P mean ± sd [Pa]", "P 2.5–97.5% [Pa]", "σ_xy mean ± sd [Pa]", "σ_xy 2.5–97.5% [Pa]"});
    const auto stress = [&](const StressSummary& x, const std::string& label) {
        s.add({label, std::to_string(x.samples), withError(x.meanPressure, x.sdPressure), interval(x.lowPressure, x.highPressure),
               withError(x.meanShearStress, x.sdShearStress), interval(x.lowShearStress, x.highShearStress)});
    };
    stress(f.shear, "the shear");
    stress(f.ensembleAtCrossing, "the ensemble at the crossing rung");
    stress(f.ensembleAll, "the ensemble, all rungs");
    r << s.text(html);
    return r.str();
}

void writeFlatMeasureJson(std::ostream& j, const Comparison& c, const FlatMeasureAnalysis* flat, const std::string& flatNote,
                          const std::optional<OtherMeasure>& paperMethod)
{
    j << "  \"measures\": {\n    \"flat\": ";
    if (!flat) {
        j << "{\"determined\": false, \"reason\": " << quoted("not computed: " + flatNote) << "},\n";
    } else {
        const FlatVerdict v = flatVerdict(*flat, c);
        j << "{\"determined\": " << (v.determined ? "true" : "false") << ", \"reason\": " << quoted(flat->estimate.reason)
          << ", \"X_E\": " << number(v.determined ? flat->estimate.compactivity.value : std::nan("")) << ", \"X_E_err\": "
          << number(v.determined ? flat->estimate.compactivity.error : std::nan("")) << ", \"ratio\": " << number(v.ratio.value)
          << ", \"ratio_err\": " << number(v.ratio.standardError) << ", \"verdict\": " << quoted(v.determined ? v.verdict.outcome : "not determined")
          << "},\n";
    }
    j << "    \"inherent_structure\": {\"X\": " << number(c.compactivity.value) << ", \"X_err\": " << number(c.compactivity.standardError)
      << ", \"ratio\": " << number(c.ratio.value) << ", \"ratio_err\": " << number(c.ratio.standardError) << ", \"verdict\": "
      << quoted(c.verdict.outcome) << "},\n    \"makse_kurchan\": ";
    if (paperMethod)
        j << "{\"X\": " << number(paperMethod->compactivity) << ", \"X_err\": " << number(paperMethod->compactivityError) << ", \"ratio\": "
          << number(paperMethod->ratio) << ", \"ratio_err\": " << number(paperMethod->ratioError) << ", \"verdict\": " << quoted(paperMethod->verdict)
          << ", \"convergence\": " << quoted(paperMethod->convergence) << ", \"report\": " << quoted(paperMethod->directory) << "}\n";
    else
        j << "null\n";
    j << "  },\n";
    if (!flat) return;
    const core::edwards::FlatMeasureEstimate& e = flat->estimate;
    const auto shown = [&](double v) { return e.determined ? v : std::nan(""); }; // no number without the diagnostics
    const auto trend = [&](const HessianTrend& t) {
        std::ostringstream o;
        o << "{\"T\": " << number(t.temperature) << ", \"minima\": " << t.samples << ", \"E_IS\": " << number(t.meanEnergy)
          << ", \"E_IS_sd\": " << number(t.energySpread) << ", \"mu_L\": " << number(t.meanLogDet) << ", \"dmu_L_dE\": " << number(t.slope)
          << ", \"dmu_L_dE_err\": " << number(t.slopeError) << ", \"sigma2_L\": " << number(t.variance) << ", \"dsigma2_L_dE\": "
          << number(t.varianceSlope) << ", \"dsigma2_L_dE_err\": " << number(t.varianceSlopeError) << "}";
        return o.str();
    };
    const auto stress = [&](const StressSummary& x) {
        std::ostringstream o;
        o << "{\"quenches\": " << x.samples << ", \"P_mean\": " << number(x.meanPressure) << ", \"P_sd\": " << number(x.sdPressure)
          << ", \"P_low\": " << number(x.lowPressure) << ", \"P_high\": " << number(x.highPressure) << ", \"sigma_xy_mean\": "
          << number(x.meanShearStress) << ", \"sigma_xy_sd\": " << number(x.sdShearStress) << ", \"sigma_xy_low\": " << number(x.lowShearStress)
          << ", \"sigma_xy_high\": " << number(x.highShearStress) << "}";
        return o.str();
    };
    j << "  \"flat_measure\": {\n    \"unit\": {\"X\": \"J\", \"slope\": \"1/J\", \"stress\": \"Pa\"},\n"
      << "    \"basin_model\": \"harmonic: backbone Hessian and rattler cages, no anharmonic part\",\n"
      << "    \"quenches\": {\"minima\": " << flat->minima << ", \"saddles\": " << flat->saddles << ", \"floppy\": " << flat->floppy
      << ", \"empty\": " << flat->empty << "},\n"
      << "    \"target_energy\": " << number(c.distribution.mean) << ", \"target_position\": " << quoted(e.targetPosition) << ",\n"
      << "    \"X_from_mean\": " << number(shown(e.compactivity.value)) << ", \"X_from_mean_err\": " << number(shown(e.compactivity.error)) << ",\n"
      << "    \"dlnOmega_dE\": " << number(shown(e.entropySlope.value)) << ", \"dlnOmega_dE_err\": " << number(shown(e.entropySlope.error)) << ",\n"
      << "    \"X_from_slope\": " << number(shown(e.compactivityFromSlope.value)) << ", \"X_from_slope_err\": " << number(shown(e.compactivityFromSlope.error)) << ",\n"
      << "    \"diagnostics\": {\"effective_samples\": " << number(e.diagnostics.effectiveSamples) << ", \"samples\": " << e.samples
      << ", \"largest_share\": " << number(e.diagnostics.largestShare) << ", \"pareto_k\": " << number(e.diagnostics.paretoShape)
      << ", \"rung_overlap\": " << number(e.rungOverlap) << ", \"single_rung_p\": " << number(e.consistencyPValue) << "},\n"
      << "    \"determined\": " << (e.determined ? "true" : "false") << ", \"reason\": " << quoted(e.reason) << ",\n"
      << "    \"curve\": [";
    // ⟨E⟩_flat(X) and ln Ω(E) with their errors and the weights' ESS, for a figure or a check.
    for (std::size_t k = 0; k < e.curveCompactivity.size(); ++k)
        j << (k ? ", " : "") << "{\"X\": " << number(e.curveCompactivity[k]) << ", \"E_flat\": " << number(e.curveEnergy[k].value)
          << ", \"E_flat_err\": " << number(e.curveEnergy[k].error) << ", \"effective_samples\": " << number(e.curveDiagnostics[k].effectiveSamples) << "}";
    j << "],\n    \"ln_Omega\": [";
    for (std::size_t b = 0; b < e.densityEnergy.size(); ++b)
        j << (b ? ", " : "") << "{\"E\": " << number(e.densityEnergy[b]) << ", \"ln_Omega\": " << number(e.logDensity[b].value) << ", \"err\": "
          << number(e.logDensity[b].error) << ", \"effective_samples\": " << number(e.densityEffectiveSamples[b]) << "}";
    j << "],\n    \"hessian_trend_pooled\": " << trend(flat->pooled) << ",\n    \"hessian_trend\": [";
    for (std::size_t k = 0; k < flat->trends.size(); ++k) j << (k ? ", " : "") << trend(flat->trends[k]);
    j << "],\n    \"inverse_shift\": " << number(flat->inverseShift) << ", \"inverse_shift_err\": " << number(flat->inverseShiftError)
      << ",\n    \"harmonic_gaussian_X\": " << number(flat->harmonicGaussianCompactivity) << ", \"harmonic_gaussian_X_err\": "
      << number(flat->harmonicGaussianError) << ", \"thermal_excess\": " << number(flat->thermalExcess) << ",\n"
      << "    \"stress\": {\"shear\": " << stress(flat->shear) << ", \"ensemble_crossing\": " << stress(flat->ensembleAtCrossing)
      << ", \"ensemble_all\": " << stress(flat->ensembleAll) << ", \"conditioned_X_IS\": " << number(flat->conditionedCompactivity)
      << ", \"conditioned_X_IS_err\": " << number(flat->conditionedError) << ", \"conditioned_quenches\": " << flat->conditionedSamples << "}\n  },\n";
}

std::string flatMeasureLine(const Comparison& c, const FlatMeasureAnalysis* flat, const std::string& flatNote)
{
    return "flat measure (Edwards, the paper's): " + flatStatus(c, flat, flatNote);
}

} // namespace compare
