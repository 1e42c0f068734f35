// SPDX-License-Identifier: MIT
/// The report of the ergodicity test: JSON summary, Markdown/HTML text, gnuplot figures.
#include "report.hpp"

#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>

namespace compare {

namespace {

std::ofstream openOut(const std::string& path)
{
    std::ofstream out(path);
    if (!out) throw core::InputError("cannot write " + path);
    out << std::setprecision(10);
    return out;
}

// JSON has no NaN: a non-finite number is written as null.
std::string number(double x)
{
    if (!std::isfinite(x)) return "null";
    std::ostringstream s;
    s << std::setprecision(12) << x;
    return s.str();
}

std::string quoted(const std::string& s)
{
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

std::string withError(double x, double e)
{
    std::ostringstream s;
    s << std::setprecision(4) << x << " ± " << std::setprecision(2) << e;
    return s.str();
}

void writeSummary(const Comparison& c, const std::string& dir, const std::string& codeVersion)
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
      << "  \"measure\": \"Makse-Kurchan: exp(-E/T*) over stationary points of E weighted by 1/|det H| (physics.md 6.3, 9)\",\n"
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
          << ", \"is_minimum\": " << (l.leaf.isMinimum ? "true" : "false")
          << ", \"inside_shear_distribution\": " << (l.inside ? "true" : "false") << "}";
    }
    j << "],\n  \"inputs\": [";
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

std::string reportText(const Comparison& c, bool html)
{
    const auto figure = [&](const std::string& name, const std::string& caption) {
        return html ? "<figure><img src=\"" + name + ".svg\" alt=\"" + caption + "\"><figcaption>" + caption +
                          "</figcaption></figure>\n"
                    : "![" + caption + "](" + name + ".png)\n\n" + caption + " (also `" + name + ".svg`).\n\n";
    };
    std::ostringstream r;
    r << std::setprecision(4);
    r << (html ? "<h1>" : "# ") << "Ergodicity test: compactivity X_E against T_eff" << (html ? "</h1>\n<p>" : "\n\n");
    r << "Verdict: **" << c.verdict.outcome << "** at " << 100.0 * c.verdict.confidence << "% confidence (|X_E/T_eff − 1| "
      << (c.verdict.outcome == "consistent" ? "≤ " : "vs ") << c.verdict.zCritical << " σ; z = " << c.verdict.zScore
      << ").\n\n";
    r << "- X_E = " << withError(c.compactivity.value, c.compactivity.standardError) << " J (bootstrap over seeds and "
      << c.shearBlockMeans.size() << " shear blocks, " << c.compactivity.replicas << " replicas, "
      << c.compactivity.failedReplicas << " without a root)\n";
    r << "- T_eff = " << withError(c.effectiveTemperature, c.effectiveTemperatureError) << " J (shear_md "
      << c.shear.front().effectiveTemperatureName << ")\n";
    r << "- X_E/T_eff = " << withError(c.ratio.value, c.ratio.standardError) << "\n";
    r << "- ⟨E⟩_shear = " << withError(c.distribution.mean, c.distribution.meanError) << " J, width (sd) "
      << c.distribution.width << " J, central " << 100.0 * c.distribution.coverage << "%: [" << c.distribution.lowerQuantile
      << ", " << c.distribution.upperQuantile << "] J (the first " << 100.0 * c.settings.discard
      << "% of each series dropped as the transient)\n\n";
    std::size_t minima = 0;
    for (const LeafVerdict& l : c.leaves) minima += l.leaf.isMinimum ? 1 : 0;
    r << "Leaves that end on a minimum of E: " << minima << " of " << c.leaves.size()
      << (minima < c.leaves.size() ? " — the others end on saddles or before force balance (E_J > 0), so E_final(T*) "
                                     "is not a converged curve of minima and X_E inherits that"
                                   : "")
      << ".\n\n";
    r << "Measure tested: e^(−E/T*) over the stationary points of E, each weighted by 1/|det H| (Makse–Kurchan, "
         "physics.md §6.3 and §9); not the basin volume, not a flat measure. E_final(T*) is interpolated in ln T* ("
      << c.curveMethod << ").\n\n";
    if (html) r << "</p>\n<pre>\n";
    r << "| T* [J] | seeds | E_final [J] | SE [J] |\n|---|---|---|---|\n";
    for (const LadderPoint& p : c.ladder)
        r << "| " << p.tStar << " | " << p.energies.size() << " | " << std::setprecision(8) << p.energyMean
          << std::setprecision(3) << " | " << p.energyError << " |\n" << std::setprecision(4);
    r << "\n| leaf | T* [J] | E_final [J] | minimum | inside the shear " << 100.0 * c.distribution.coverage
      << "% |\n|---|---|---|---|---|\n";
    for (const LeafVerdict& l : c.leaves)
        r << "| " << l.leaf.name << " | " << l.leaf.tStar << " | " << std::setprecision(8) << l.leaf.energyFinal
          << std::setprecision(4) << " | " << (l.leaf.isMinimum ? "yes" : "no") << " | " << (l.inside ? "inside" : "outside")
          << " |\n";
    if (html) r << "</pre>\n";
    r << "\n";
    r << figure("energy_distribution", "Shear energy distribution (bin errors from block averages) with the E_final of "
                                       "every annealed leaf");
    r << figure("annealing_paths", "E against T_aux along every annealing path, with the shear distribution "
                                   "beside it on the same E axis (the paper's annealing figure)");
    r << figure("error_vs_time", "Relative standard errors of T_eff (shear_md's prefixes) and of X_E (the bootstrap "
                                 "on prefixes of the shear run) against simulated run time");
    r << figure("energy_curve", "E_final(T*) over the seeds with the interpolant, ⟨E⟩_shear and X_E marked");
    r << (html ? "<p>" : "") << "Inputs:\n\n";
    for (const ShearInput& s : c.shear) r << "- shear " << s.path << " (" << s.codeVersion << ")\n";
    for (const AnnealInput& a : c.anneal) r << "- anneal " << a.path << " (" << a.codeVersion << ")\n";
    if (html) r << "</p>\n";
    return r.str();
}

void writeFigures(const Comparison& c, const std::string& dir)
{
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
        const ShearInput& first = c.shear.front();
        for (std::size_t i = 0; i < first.prefixTime.size() && i < first.prefixEffectiveTemperatureError.size(); ++i)
            ev << first.prefixTime[i] << " " << first.prefixEffectiveTemperatureError[i] / first.effectiveTemperature << "\n";
        ev << "\n\n";
        for (const PrefixError& e : c.compactivityErrorVsTime)
            if (std::isfinite(e.standardError) && std::isfinite(e.time) && e.time > 0.0)
                ev << e.time << " " << e.standardError / c.compactivity.value << "\n";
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
      << "  set title \"Shear energy distribution and annealed E_{final}\"\n"
      << "  set xlabel \"E [J]\"; set ylabel \"probability density [J^{-1}]\"; unset logscale\n"
      << "  set format x \"%.4g\"; set format y \"%.3g\"; set autoscale\n"
      << "  set style fill transparent solid 0.3; set key top right\n"
      << "  set object 1 rect from Elo, graph 0 to Ehi, graph 1 fc rgb \"#dddddd\" fs solid 0.4 behind\n"
      << "  plot \"energy_distribution.dat\" u 1:2:4 w boxes lc rgb \"#3060c0\" t \"shear (" << 100.0 * c.distribution.coverage
      << "% band shaded)\", \\\n"
      << "       \"\" u 1:2:3 w yerrorbars lc rgb \"#203080\" pt 7 ps 0.4 t \"block-average error\", \\\n"
      << "       \"leaves.dat\" u 1:(0):(0):(Ptop) w vectors nohead lc rgb \"#c03020\" dt 2 t \"E_{final} of the leaves\"\n"
      << "  unset object 1\n"
      << "  set output \"energy_curve.\".ext\n"
      << "  set title \"E_{final}(T*) from the annealing ladder\"\n"
      << "  set xlabel \"T* [J]\"; set ylabel \"E_{final} [J]\"; set logscale x; set format x \"%.0e\"; set key bottom right\n"
      << "  set format y \"%.6g\"; set xrange [Xmin:Xmax]; set yrange [Ymin:Ymax]\n"
      << "  set arrow 1 from graph 0, first Emean to graph 1, first Emean nohead lc rgb \"#3060c0\"\n"
      << "  if (XE > 0) { set arrow 2 from XE, graph 0 to XE, graph 1 nohead lc rgb \"#c03020\" lw 2 } else { unset arrow 2 }\n"
      << "  if (Teff > 0) { set arrow 3 from Teff, graph 0 to Teff, graph 1 nohead lc rgb \"#208020\" dt 2 } else { unset arrow 3 }\n"
      << "  plot \"energy_curve.dat\" u 1:2:3 w yerrorbars pt 7 lc rgb \"black\" t \"mean ± SE over seeds\", \\\n"
      << "       \"energy_curve_interpolant.dat\" w l lc rgb \"black\" t \"" << c.curveMethod << " interpolant\", \\\n"
      << "       NaN w l lc rgb \"#3060c0\" t \"<E>_{shear}\", NaN w l lc rgb \"#c03020\" lw 2 t \"X_E\", \\\n"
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
      << "  if (NP > 0) { plot for [i=0:NP-1] \"anneal_paths.dat\" index i u 1:2 w l notitle } else { plot NaN notitle }\n"
      << "  set size 0.3,1; set origin 0.7,0; unset logscale x; set xrange [*:*] noreverse; set format x \"\"\n"
      << "  set xlabel \"p(E), linear\"; set ylabel \"\"; set format y \"\"\n"
      << "  plot \"energy_distribution.dat\" u ($2/2):1:(0):2:($1-$4/2):($1+$4/2) w boxxyerror lc rgb \"#3060c0\" t \"shear\"\n"
      << "  unset multiplot; set size 1,1; set origin 0,0; set bmargin; set tmargin; set yrange [*:*]; set format y \"%g\"\n"
      << "  set output \"error_vs_time.\".ext\n"
      << "  set title \"Relative error against simulated run time (a slope of -1/2 once statistical)\"\n"
      << "  set logscale xy; set xrange [*:*] noreverse; set format x \"%.0e\"; set format y \"%.2g\"\n"
      << "  set xlabel \"shear run time [s]\"; set ylabel \"relative standard error\"; set key top right\n"
      << "  plot \"error_vs_time.dat\" index 0 u 1:2 w lp pt 7 t \"T_{eff}\", \"\" index 1 u 1:2 w lp pt 5 t \"X_E\"\n"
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

void writeReport(const Comparison& comparison, const std::string& dir, const std::string& codeVersion)
{
    writeSummary(comparison, dir, codeVersion);
    openOut(dir + "/report.md") << reportText(comparison, false);
    openOut(dir + "/index.html") << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>grantherm compare</title>"
                                    "</head><body>\n"
                                 << reportText(comparison, true) << "</body></html>\n";
    writeFigures(comparison, dir);
}

} // namespace compare
