// SPDX-License-Identifier: MIT
/// The study's figures, drawn by gnuplot from data files written beside the script, so a figure
/// can be redrawn by hand (gnuplot figures.gp in the report directory).
#include "figures.hpp"

#include "core/types.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace study {

namespace {

std::ofstream openOut(const std::string& path)
{
    std::ofstream out(path);
    if (!out) throw core::InputError("cannot write '" + path + "'");
    out.precision(10);
    return out;
}

/// The error bar gnuplot draws: NaN errors become 0 so the point itself is still shown.
double bar(double error) { return std::isfinite(error) ? error : 0.0; }

/// One panel of a quantity against the shear rate, one curve per phi (column y, error y+1).
struct RatePanel {
    std::string name, title, ylabel;
    int column;
    const char* caption;
};

/// eta/T_K^(1/2) [Pa s J^-1/2] and its error, as flow_curves computes them.
std::pair<double, double> scaledViscosity(const GridPoint& p)
{
    const double eta = p.stress.value / p.shearRate.value / std::sqrt(p.kineticAll.value);
    const double relative = std::hypot(p.stress.error / p.stress.value, 0.5 * p.kineticAll.error / p.kineticAll.value);
    return {eta, std::abs(eta) * relative};
}

/// The intercept of the weighted log-log line of slope m through the points (the least-squares
/// intercept for a given slope), so the drawn line is flow_curves' fit.
double logIntercept(const std::vector<GridPoint>& points, double slope)
{
    double weights = 0.0, sum = 0.0;
    for (const GridPoint& p : points) {
        const auto [eta, error] = scaledViscosity(p);
        const double relative = error / eta;
        if (!(eta > 0.0) || !(relative > 0.0) || !std::isfinite(relative)) continue;
        const double w = 1.0 / (relative * relative);
        weights += w;
        sum += w * (std::log(eta) - slope * std::log(p.shearRate.value));
    }
    return weights > 0.0 ? sum / weights : NAN;
}

const std::string kTerminals =
    "do for [ext in \"png svg\"] {\n"
    "  if (ext eq \"png\") { set terminal pngcairo size 900,600 enhanced font \",11\" } "
    "else { set terminal svg size 900,600 enhanced font \",11\" }\n";

} // namespace

std::vector<Figure> drawFigures(const StudyData& s, const std::string& dir)
{
    std::vector<Figure> figures;
    std::ostringstream g;  // the body of the per-terminal loop
    std::set<std::string> frictions;
    std::map<std::pair<std::string, std::string>, std::vector<GridPoint>> byPhi;  // (friction, phi) -> rates
    for (const GridPoint& p : s.grid) {
        frictions.insert(p.friction);
        byPhi[{p.friction, p.phi}].push_back(p);
    }
    // Grid data: one file per (friction, phi): rate, D, chi, T_eff, T_K large, small, sigma, eta with errors.
    for (const auto& [key, points] : byPhi) {
        std::ofstream d = openOut(dir + "/grid_" + key.first + "_phi" + key.second + ".dat");
        d << "# shear_rate[1/s] D_z[m^2/s] err chi_z[s/kg] err T_eff[J] err T_K_large[J] err T_K_small[J] err sigma_xy[Pa] err "
             "eta/T_K^0.5[Pa s J^-0.5] err\n";
        for (const GridPoint& p : points) {
            const auto [eta, etaError] = scaledViscosity(p);
            d << p.shearRate.value << " " << p.diffusion.value << " " << bar(p.diffusion.error) << " " << p.mobility.value << " "
              << bar(p.mobility.error) << " " << p.effective.value << " " << bar(p.effective.error) << " " << p.kineticLarge.value
              << " " << bar(p.kineticLarge.error) << " " << p.kineticSmall.value << " " << bar(p.kineticSmall.error) << " "
              << p.stress.value << " " << bar(p.stress.error) << " " << eta << " " << bar(etaError) << "\n";
        }
    }
    const std::vector<RatePanel> panels = {
        {"D_z", "Diffusivity D_z (unperturbed runs)", "D_z [m^2/s]", 2, "D_z of all particles against the shear rate, one curve per φ (error: fit over time blocks)"},
        {"chi_z", "Mobility χ_z (mean over the probe forces)", "χ_z [s/kg]", 4, "χ_z = slope(AD)/f against the shear rate, inverse-variance mean over the probe forces"},
        {"T_eff", "Effective temperature T_eff = D_z/χ_z", "T_{eff} [J]", 6, "T_eff (Einstein route, permanent probe) against the shear rate, inverse-variance mean over the probe forces"},
    };
    for (const std::string& friction : frictions) {
        // Whether `test` holds for the value of a data-file column at every point (all) or at one (any).
        auto columnHolds = [&](int column, bool all, auto test) {
            for (const auto& [key, points] : byPhi)
                if (key.first == friction)
                    for (const GridPoint& p : points) {
                        const double v = column == 2 ? p.diffusion.value : column == 4 ? p.mobility.value
                                       : column == 6 ? p.effective.value : column == 8 ? std::min(p.kineticLarge.value, p.kineticSmall.value)
                                       : column == 12 ? p.stress.value : scaledViscosity(p).first;
                        if (test(v) != all) return !all;
                    }
            return all;
        };
        // Log axes only when every value is positive (short runs can give a negative chi_z).
        auto allPositive = [&](int column) { return columnHolds(column, true, [](double v) { return v > 0.0; }); };
        // A panel with no finite point (no probe run in linear response, say) says so instead of
        // failing gnuplot on an empty plot.
        auto anyFinite = [&](int column) { return columnHolds(column, false, [](double v) { return std::isfinite(v); }); };
        auto plotPhis = [&](int column, const std::string& extra) {
            if (!anyFinite(column)) {
                g << "  set label 1 \"no point measured (claims.md: the probe runs' linear-response check)\" at graph 0.5, 0.5 center\n"
                  << "  set xrange [1:10]; set yrange [0:1]; plot NaN notitle\n  unset label 1; set autoscale xy\n";
                return;
            }
            std::string sep = "  plot ";
            int style = 1;
            for (const auto& [key, points] : byPhi) {
                if (key.first != friction) continue;
                const std::string file = "grid_" + friction + "_phi" + key.second + ".dat";
                g << sep << "\"" << file << "\" u 1:" << column << ":" << column + 1 << " w yerrorlines lt " << style
                  << " pt 7 t \"φ = " << key.second << "\"";
                sep = ", \\\n       ";
                ++style;
            }
            g << extra << "\n";
        };
        for (const RatePanel& panel : panels) {
            const std::string name = panel.name + "_" + friction;
            g << "  set output \"" << name << ".\".ext\n  set title \"" << panel.title << ", " << friction << "\"\n"
              << "  set xlabel \"shear rate [s^{-1}]\"; set ylabel \"" << panel.ylabel << "\"; set logscale x; "
              << (allPositive(panel.column) ? "set logscale y" : "unset logscale y") << "\n";
            plotPhis(panel.column, "");
            figures.push_back({name, std::string(panel.caption) + "; " + friction + "."});
        }
        // T_K per species: large filled, small open symbols.
        const std::string tk = "T_K_" + friction;
        g << "  set output \"" << tk << ".\".ext\n  set title \"Kinetic temperature per species, " << friction << "\"\n"
          << "  set ylabel \"T_K [J]\"; " << (allPositive(8) ? "set logscale y" : "unset logscale y") << "\n";
        {
            std::string sep = "  plot ";
            int style = 1;
            for (const auto& [key, points] : byPhi) {
                if (key.first != friction) continue;
                const std::string file = "grid_" + friction + "_phi" + key.second + ".dat";
                g << sep << "\"" << file << "\" u 1:8:9 w yerrorlines lt " << style << " pt 7 t \"large, φ = " << key.second
                  << "\", \"" << file << "\" u 1:10:11 w yerrorlines lt " << style << " dt 2 pt 6 t \"small, φ = " << key.second << "\"";
                sep = ", \\\n       ";
                ++style;
            }
            g << "\n";
        }
        figures.push_back({tk, "Kinetic temperature T_K = ⟨m c_z²⟩ of large (filled) and small (open) particles against the shear rate; " + friction + "."});
        // sigma_xy with the Herschel-Bulkley fits, eta/T_K^(1/2) with the fitted power laws.
        std::ostringstream hb, eta;
        int style = 1;
        for (const auto& [key, points] : byPhi) {
            if (key.first != friction) continue;
            for (const FlowFit& fit : s.flows)
                if (fit.friction == friction && fit.phi == key.second) {
                    // A fit that could not be made (NaN, flow_curves says why) draws no curve.
                    if (std::isfinite(fit.yieldStress.value) && std::isfinite(fit.consistency.value) && std::isfinite(fit.exponent.value))
                        hb << ", \\\n       " << fit.yieldStress.value << " + " << fit.consistency.value << " * x**(" << fit.exponent.value
                           << ") w l lt " << style << " t \"HB: σ_0 = " << fit.yieldStress.value << " Pa, n = " << fit.exponent.value << "\"";
                    const double b = logIntercept(points, fit.viscosityExponent.value);
                    if (std::isfinite(b) && std::isfinite(fit.viscosityExponent.value))
                        eta << ", \\\n       exp(" << b << ") * x**(" << fit.viscosityExponent.value << ") w l lt " << style
                            << " t \"slope " << fit.viscosityExponent.value << " ± " << fit.viscosityExponent.error << "\"";
                }
            ++style;
        }
        const std::string sigma = "sigma_xy_" + friction, visc = "eta_" + friction;
        g << "  set output \"" << sigma << ".\".ext\n  set title \"Shear stress and Herschel–Bulkley fits, " << friction << "\"\n"
          << "  set ylabel \"⟨σ_{xy}⟩ [Pa]\"; " << (allPositive(12) ? "set logscale y" : "unset logscale y") << "\n";
        plotPhis(12, hb.str());
        figures.push_back({sigma, "⟨σ_xy⟩ of the unperturbed runs against the shear rate with the Herschel–Bulkley fits σ_0 + A γ̇ⁿ of flow_curves; " + friction + "."});
        g << "  set output \"" << visc << ".\".ext\n  set title \"η/T_K^{1/2} and the fitted power laws, " << friction << "\"\n"
          << "  set ylabel \"η/T_K^{1/2} [Pa s J^{-1/2}]\"; " << (allPositive(14) ? "set logscale y" : "unset logscale y") << "\n";
        plotPhis(14, eta.str());
        figures.push_back({visc, "η/T_K^½ (η = σ_xy/γ̇, T_K of all particles) against the shear rate with flow_curves' power-law fits (slope −α); " + friction + "."});
    }
    g << "  unset logscale\n";

    // The parametric MSD-AD plot for large and small tracers, with the lines of slope 2 T_eff/f.
    {
        const Parametric& p = s.parametric;
        std::ofstream d = openOut(dir + "/parametric.dat");
        d << "# AD[m] MSD[m^2]; block 0 large, block 1 small (" << p.path << ")\n";
        for (std::size_t i = 0; i < p.adLarge.size(); ++i) d << p.adLarge[i] << " " << p.msdLarge[i] << "\n";
        d << "\n\n";
        for (std::size_t i = 0; i < p.adSmall.size(); ++i) d << p.adSmall[i] << " " << p.msdSmall[i] << "\n";
        g << "  set output \"msd_vs_ad.\".ext\n  set title \"Parametric MSD against AD (f = " << p.force << " N)\"\n"
          << "  set xlabel \"AD = ⟨εΔz⟩ [m]\"; set ylabel \"MSD_z [m^2]\"\n"
          << "  plot \"parametric.dat\" index 0 u 1:2 w lp pt 7 lt 1 t \"large\", \"\" index 1 u 1:2 w lp pt 6 lt 2 t \"small\", \\\n"
          << "       2*" << p.parametricLarge.value << "/" << p.force << "*x w l lt 1 dt 2 t \"2T_{eff}/f, large\", \\\n"
          << "       2*" << p.parametricSmall.value << "/" << p.force << "*x w l lt 2 dt 2 t \"2T_{eff}/f, small\"\n";
        figures.push_back({"msd_vs_ad", "MSD_z against AD over the lags of one forced run (" + p.path +
                                            "), large and small tracers; the dashed lines have the fitted parametric slope 2T_eff/f."});
    }
    // Linear-response scans: R(t)/f = AD/f against t/t* per force.
    for (std::size_t k = 0; k < s.scans.size(); ++k) {
        const Scan& sc = s.scans[k];
        const std::string name = "linear_response_" + std::to_string(k + 1);
        std::ofstream d = openOut(dir + "/" + name + ".dat");
        for (std::size_t i = 0; i < sc.curves.size(); ++i) {
            d << "# force " << sc.force[i] << " N, accepted " << sc.accepted[i] << "\n";
            const std::size_t lags = sc.curves[i].size();
            for (std::size_t j = 0; j < lags; ++j) d << (lags > 1 ? double(j) / double(lags - 1) : 0.0) << " " << sc.curves[i][j] << "\n";
            d << "\n\n";
        }
        g << "  set output \"" << name << ".\".ext\n  set title \"Linear-response scan: AD/f, " << sc.friction << " φ = " << sc.phi
          << ", r = " << sc.rate << "\"\n  set xlabel \"t/t*\"; set ylabel \"AD/f [s/kg · s]\"; set key top left\n  plot ";
        for (std::size_t i = 0; i < sc.curves.size(); ++i)
            g << (i ? ", " : "") << "\"" << name << ".dat\" index " << i << " u 1:2 w l lw 2 " << (sc.accepted[i] > 0.5 ? "dt 1" : "dt 3")
              << " t \"f = " << sc.force[i] << " N" << (sc.accepted[i] > 0.5 ? "" : " (non-linear)") << "\"";
        g << "\n  set key default\n";
        figures.push_back({name, "AD/f = R(t)/f against the lag (in units of the scan lag t*) for each force of the scan (" + sc.path +
                                     "); inside the linear range the curves collapse, dotted ones are flagged non-linear."});
    }
    // ISF parametric plot: chi_k against F_s with the lines (1 - F_s)/(2 T) for the two T_eff.
    for (std::size_t k = 0; k < s.isf.size(); ++k) {
        const IsfRun& r = s.isf[k];
        const std::string name = "isf_parametric_" + std::to_string(k + 1);
        std::ofstream d = openOut(dir + "/" + name + ".dat");
        d << "# F_s chi_k[1/J] err\n";
        for (std::size_t i = 0; i < r.selfScattering.size(); ++i)
            d << r.selfScattering[i] << " " << r.chiK[i] << " " << bar(r.chiKError[i]) << "\n";
        g << "  set output \"" << name << ".\".ext\n  set title \"ISF parametric plot, " << r.friction << " φ = " << r.phi << ", r = " << r.rate
          << "\"\n  set xlabel \"F_s(k,t)\"; set ylabel \"χ_k(t) [J^{-1}]\"; set xrange [*:*] reverse\n"
          << "  plot \"" << name << ".dat\" u 1:2:3 w yerrorbars pt 7 t \"all particles\", \\\n"
          << "       (1-x)/(2*" << r.einsteinTemperature.value << ") w l lw 2 t \"Einstein T_{eff} = " << r.einsteinTemperature.value << " J\", \\\n"
          << "       (1-x)/(2*" << r.isfTemperature.value << ") w l dt 2 t \"ISF T_{eff} = " << r.isfTemperature.value << " J\"\n"
          << "  set xrange [*:*] noreverse\n";
        figures.push_back({name, "χ_k against F_s(k, t) of all particles (" + r.path +
                                     "), with the lines 2Tχ_k = 1 − F_s for the Einstein (switch-on) T_eff of the same run and for the ISF fit."});
    }
    // Error against run time for T_eff and X_E (the ergodicity runs).
    for (std::size_t k = 0; k < s.ergodicity.size(); ++k) {
        const Ergodicity& e = s.ergodicity[k];
        const std::string name = "error_vs_time_" + std::to_string(k + 1);
        std::ofstream d = openOut(dir + "/" + name + ".dat");
        d << "# block 0: time[s] T_eff_err/T_eff (" << e.shearPath << "); block 1: time[s] X_E_err/X_E (" << e.directory << ")\n";
        for (std::size_t i = 0; i < e.teffTime.size(); ++i) d << e.teffTime[i] << " " << e.teffRelativeError[i] << "\n";
        d << "\n\n";
        for (std::size_t i = 0; i < e.xeTime.size(); ++i) d << e.xeTime[i] << " " << e.xeRelativeError[i] << "\n";
        g << "  set output \"" << name << ".\".ext\n  set title \"Relative error against run time, emulsion r = " << e.rate << "\"\n"
          << "  set xlabel \"simulated shear time [s]\"; set ylabel \"relative standard error\"; set logscale xy\n"
          << "  plot \"" << name << ".dat\" index 0 u 1:(abs($2)) w lp pt 7 t \"T_{eff}\", \"\" index 1 u 1:(abs($2)) w lp pt 5 t \"X_E\"\n"
          << "  unset logscale\n";
        figures.push_back({name, "Relative standard errors of T_eff (shear_md's prefixes of " + e.shearPath +
                                     ") and of X_E (compare's bootstrap on prefixes) against the simulated shear time; −½ once statistical."});
    }
    std::ofstream script = openOut(dir + "/figures.gp");
    script << "# gnuplot script written by study_report; run in this directory: gnuplot figures.gp\n"
           << "set encoding utf8\n" << kTerminals << g.str() << "}\n";
    script.close();
    const std::string command = "cd '" + dir + "' && gnuplot figures.gp > gnuplot.log 2>&1";
    if (std::system(command.c_str()) != 0) {
        std::ifstream log(dir + "/gnuplot.log");
        std::ostringstream text;
        text << log.rdbuf();
        throw core::InputError("gnuplot failed (is gnuplot installed? scripts/install-deps): " + text.str().substr(0, 800));
    }
    return figures;
}

} // namespace study
