// SPDX-License-Identifier: MIT
/// The paper's claims against the study's numbers (physics.md §1.4 lists them with the runs they
/// come from). Every verdict is a two-sided test at 95% confidence (|z| ≤ 1.96), and a number too
/// noisy to decide (relative error above 50%, or fewer than three resolved rates for a slope)
/// makes the row inconclusive rather than "compatible".
#include "claims.hpp"

#include "core/types.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace study {

namespace {

constexpr double kZ95 = 1.96;          ///< two-sided 95%
constexpr double kResolved = 0.5;      ///< largest relative error of a number that counts

std::string number(double x, int digits = 3)
{
    std::ostringstream s;
    s << std::setprecision(digits) << x;
    return s.str();
}

std::string withError(double value, double error, const std::string& unit = "")
{
    std::string out = number(value) + " ± " + number(error, 2);
    if (!unit.empty() && unit != "1") out += " " + unit;
    return out;
}

std::string withError(const Measured& m) { return withError(m.value, m.error, m.unit); }

bool resolved(const Measured& m)
{
    return std::isfinite(m.value) && m.value > 0.0 && std::isfinite(m.error) && m.error > 0.0 &&
           m.error / m.value < kResolved;
}

/// a/b with the first-order error of independent a and b.
Measured ratio(const Measured& a, const Measured& b)
{
    Measured r;
    r.value = a.value / b.value;
    r.error = std::abs(r.value) * std::hypot(a.error / a.value, b.error / b.value);
    r.unit = "1";
    return r;
}

/// Weighted least squares of y against x: slope, its standard error, and χ²/(n − 2).
struct Slope {
    double value = NAN, error = NAN, reducedChi2 = NAN;
    int points = 0;
};

Slope fitSlope(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma)
{
    Slope s;
    s.points = static_cast<int>(x.size());
    if (s.points < 3) return s;
    std::vector<double> w(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) w[i] = 1.0 / (sigma[i] * sigma[i]);
    double c0, c1, cov00, cov01, cov11, chi2;
    gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &chi2);
    s.value = c1;
    s.reducedChi2 = chi2 / (s.points - 2);
    // Scatter beyond the error bars widens the slope's error (never narrows it).
    s.error = std::sqrt(cov11 * std::max(1.0, s.reducedChi2));
    return s;
}

/// ln(quantity) against ln(γ̇) over the grid points of one (friction, φ) whose quantity is resolved.
template <class Get>
Slope logSlope(const StudyData& study, const std::string& friction, const std::string& phi, Get get, std::string& rates)
{
    std::vector<double> x, y, sigma;
    for (const GridPoint& p : study.grid) {
        if (p.friction != friction || p.phi != phi) continue;
        const Measured m = get(p);
        if (!resolved(m)) continue;
        x.push_back(std::log(p.shearRate.value));
        y.push_back(std::log(m.value));
        sigma.push_back(m.error / m.value);
        rates += (rates.empty() ? "r = " : ", ") + p.rate;
    }
    return fitSlope(x, y, sigma);
}

std::string zText(double z) { return "z = " + number(z, 2); }

/// The verdict of "x equals target": reproduced, refuted, or inconclusive when x is not resolved.
std::string compare(const Measured& x, double target, bool isResolved, std::string& statistic)
{
    if (!isResolved) {
        statistic = "relative error above " + number(100 * kResolved) + "%: not resolved";
        return "inconclusive";
    }
    const double z = (x.value - target) / x.error;
    statistic = zText(z) + " against " + number(target) + " (two-sided, 95%: |z| ≤ 1.96)";
    return std::abs(z) <= kZ95 ? "reproduced" : "refuted";
}

const GridPoint* findPoint(const StudyData& s, const std::string& friction, const std::string& phi, bool fastest)
{
    const GridPoint* best = nullptr;
    for (const GridPoint& p : s.grid) {
        if (p.friction != friction || p.phi != phi) continue;
        if (!best || (fastest ? p.shearRate.value > best->shearRate.value : p.shearRate.value < best->shearRate.value)) best = &p;
    }
    return best;
}

std::string pointName(const GridPoint& p) { return p.friction + " φ = " + p.phi + ", r = " + p.rate; }

std::vector<std::string> phisOf(const StudyData& s, const std::string& friction)
{
    std::vector<std::string> out;
    for (const GridPoint& p : s.grid)
        if (p.friction == friction && std::find(out.begin(), out.end(), p.phi) == out.end()) out.push_back(p.phi);
    return out;
}

Claim missing(const std::string& claim, const std::string& paper, const std::string& what)
{
    return {claim, paper, "—", what, "inconclusive", "not in this study"};
}

/// "r = …: value ± error" at every rate of one (friction, φ).
std::string valuesByRate(const StudyData& s, const std::string& friction, const std::string& phi, Measured GridPoint::*quantity)
{
    std::string out;
    for (const GridPoint& p : s.grid)
        if (p.friction == friction && p.phi == phi)
            out += (out.empty() ? "" : ", ") + std::string("r = ") + p.rate + ": " + withError(p.*quantity);
    return out;
}

/// How far the T_eff errors of one (friction, φ) are from 15%: their range, and the factor in run
/// length that the largest needs at error ∝ t^(−1/2).
std::string runLengthNeeded(const StudyData& s, const std::string& friction, const std::string& phi)
{
    double lo = INFINITY, hi = 0.0;
    for (const GridPoint& p : s.grid) {
        if (p.friction != friction || p.phi != phi || !std::isfinite(p.effective.error)) continue;
        const double r = p.effective.error / std::abs(p.effective.value);
        lo = std::min(lo, r);
        hi = std::max(hi, r);
    }
    if (!(hi > 0.0) || !std::isfinite(hi)) return "";
    const double factor = std::max(1.0, (hi / 0.15) * (hi / 0.15));
    return " (relative errors " + number(lo, 2) + "-" + number(hi, 2) + "; 15% at every rate needs about " + number(factor, 2) +
           "x the run length, error ∝ t^-1/2)";
}

/// T_eff independent of γ̇: the slope of ln T_eff against ln γ̇ is 0.
void rateIndependence(const StudyData& s, std::vector<Claim>& out)
{
    const std::string claim = "\"T_eff is independent of the shear rate\" in jammed states";
    const std::string paper = "slope 0 for φ ≳ 0.68 frictionless, φ ≳ 0.63 frictional";
    bool any = false;
    for (const std::string friction : {"frictionless", "frictional"}) {
        const double from = friction == "frictionless" ? 0.68 : 0.63;
        for (const std::string& phi : phisOf(s, friction)) {
            if (std::stod(phi) < from) continue;
            any = true;
            std::string rates;
            const Slope slope = logSlope(s, friction, phi, [](const GridPoint& p) { return p.effective; }, rates);
            Claim c{claim, paper, "", friction + " φ = " + phi + (rates.empty() ? "" : " (" + rates + ")"), "", ""};
            if (slope.points < 3) {
                c.ours = "T_eff resolved at " + std::to_string(slope.points) + " rates: " + valuesByRate(s, friction, phi, &GridPoint::effective) +
                         runLengthNeeded(s, friction, phi);
                c.verdict = "inconclusive";
                c.statistic = "a slope needs T_eff with relative error below 50% at 3 rates or more";
            } else {
                c.ours = "d ln T_eff / d ln γ̇ = " + withError(slope.value, slope.error);
                const double z = slope.value / slope.error;
                c.statistic = "weighted fit over " + std::to_string(slope.points) + " rates, χ²/dof = " +
                              number(slope.reducedChi2, 2) + "; " + zText(z) + " against 0";
                // A slope of ±0.5 must be excluded for "independent" to mean anything.
                if (std::abs(z) > kZ95) c.verdict = "refuted";
                else if (slope.error * kZ95 < 0.5) c.verdict = "reproduced";
                else {
                    c.verdict = "inconclusive";
                    c.statistic += "; the 95% interval does not exclude a slope of ±0.5";
                }
            }
            out.push_back(c);
        }
    }
    if (!any) out.push_back(missing(claim, paper, "no jammed state in the grid"));
}

/// The zeroth law: large and small particles have the same T_eff.
void zerothLaw(const StudyData& s, std::vector<Claim>& out)
{
    double chi2 = 0.0, sumW = 0.0, sumRatio = 0.0;
    int k = 0;
    std::string points;
    for (const GridPoint& p : s.grid) {
        if (!resolved(p.effectiveLarge) || !resolved(p.effectiveSmall)) continue;
        const double z = (p.effectiveLarge.value - p.effectiveSmall.value) / std::hypot(p.effectiveLarge.error, p.effectiveSmall.error);
        chi2 += z * z;
        const Measured r = ratio(p.effectiveLarge, p.effectiveSmall);
        sumW += 1.0 / (r.error * r.error);
        sumRatio += r.value / (r.error * r.error);
        ++k;
        points += (points.empty() ? "" : "; ") + pointName(p);
    }
    Claim c{"\"the zeroth law\": T_eff of the large particles equals that of the small", "T_eff,l/T_eff,s = 0.96 (0.1028/0.1068 N·d_1)",
            "", points.empty() ? "no point with both species resolved" : points, "", ""};
    if (k == 0) {
        c.ours = "—";
        c.verdict = "inconclusive";
        c.statistic = "no grid point has both species' T_eff with relative error below 50%";
    } else {
        c.ours = "T_eff,l/T_eff,s = " + withError(sumRatio / sumW, 1.0 / std::sqrt(sumW)) + " (weighted over " + std::to_string(k) + " points)";
        const double p = gsl_cdf_chisq_Q(chi2, k);
        c.statistic = "χ² = " + number(chi2, 3) + " of the differences over " + std::to_string(k) + " points, p = " + number(p, 2);
        c.verdict = p >= 0.05 ? "reproduced" : "refuted";
    }
    out.push_back(c);
}

/// A species ratio at the grid point nearest the paper's.
void speciesRatio(const StudyData& s, std::vector<Claim>& out, const std::string& claim, const std::string& paper, double target,
                  const std::string& friction, const std::string& phi, bool fastest, Measured GridPoint::*small, Measured GridPoint::*large)
{
    const GridPoint* p = findPoint(s, friction, phi, fastest);
    if (!p) {
        // the nearest φ of the same friction
        double best = 1e9;
        for (const std::string& q : phisOf(s, friction))
            if (std::abs(std::stod(q) - std::stod(phi)) < best) {
                best = std::abs(std::stod(q) - std::stod(phi));
                p = findPoint(s, friction, q, fastest);
            }
    }
    if (!p) {
        out.push_back(missing(claim, paper, "no " + friction + " run"));
        return;
    }
    const Measured r = ratio(p->*small, p->*large);
    Claim c{claim, paper, withError(r), pointName(*p) + (p->phi == phi ? "" : " (the paper's φ = " + phi + " is not in the grid)"), "", ""};
    c.verdict = compare(r, target, resolved(p->*small) && resolved(p->*large), c.statistic);
    out.push_back(c);
}

/// D/(γ̇ d²) ≈ 0.046 (frictionless φ = 0.7251, large particles).
void reducedDiffusion(const StudyData& s, std::vector<Claim>& out)
{
    const std::string claim = "D/(γ̇ d²) of the large particles, a \"typical quasi-static value\"";
    const std::string paper = "0.046 (frictionless φ = 0.7251, γ̇ = 5e-6)";
    std::vector<const GridPoint*> points;
    for (const GridPoint& p : s.grid)
        if (p.friction == "frictionless" && p.phi == "0.7251") points.push_back(&p);
    if (points.empty()) {
        out.push_back(missing(claim, paper, "no frictionless φ = 0.7251 run"));
        return;
    }
    std::string all;
    const GridPoint* slowest = points.front();
    for (const GridPoint* p : points) {
        const double scale = p->shearRate.value * p->largeDiameter * p->largeDiameter;
        all += (all.empty() ? "" : ", ") + std::string("r = ") + p->rate + ": " +
               withError(p->diffusionLarge.value / scale, p->diffusionLarge.error / scale);
        if (p->shearRate.value < slowest->shearRate.value) slowest = p;
    }
    const double scale = slowest->shearRate.value * slowest->largeDiameter * slowest->largeDiameter;
    const Measured d{slowest->diffusionLarge.value / scale, slowest->diffusionLarge.error / scale, "1", ""};
    Claim c{claim, paper, withError(d) + " at the slowest rate (all rates: " + all + ")", pointName(*slowest), "", ""};
    c.verdict = compare(d, 0.046, resolved(slowest->diffusionLarge), c.statistic);
    c.statistic += "; d = d_L. Read with d = the radius, ours would be 4x larger; the ratio does not depend on the "
                   "time unit (D and γ̇ share it), so the rate reading I = 10 r changes only which γ̇ is compared";
    out.push_back(c);
}

/// Exponents from flow_curves' fits against a target (T_K, η/T_K^½).
void exponents(const StudyData& s, std::vector<Claim>& out)
{
    for (const FlowFit& f : s.flows) {
        if (f.friction == "frictional") {
            Claim c{"T_K ∝ γ̇^1.26 \"at high shear rates\" with friction", "1.26", withError(f.kineticExponent),
                    "flow_curves, frictional φ = " + f.phi + " (every rate of the grid)", "", ""};
            c.verdict = compare(f.kineticExponent, 1.26, std::isfinite(f.kineticExponent.error) && f.kineticExponent.error < 0.5, c.statistic);
            out.push_back(c);
        }
        if (std::stod(f.phi) >= 0.6428) {
            // the paper gives a range for jammed states: within it at 95% counts as reproduced
            Claim c{"T_K exponent 0.61-1.01 in jammed states", "0.61-1.01", withError(f.kineticExponent),
                    "flow_curves, " + f.friction + " φ = " + f.phi, "", ""};
            const Measured& e = f.kineticExponent;
            if (!(std::isfinite(e.error) && e.error < 0.5)) {
                c.verdict = "inconclusive";
                c.statistic = "exponent error above 0.5";
            } else {
                const double below = (0.61 - e.value) / e.error, above = (e.value - 1.01) / e.error;
                c.statistic = "distance below 0.61: " + number(below, 2) + " σ, above 1.01: " + number(above, 2) + " σ (95%: 1.96 σ)";
                c.verdict = below > kZ95 || above > kZ95 ? "refuted" : "reproduced";
            }
            out.push_back(c);
        }
        if (f.friction == "frictionless") {
            Claim c{"the exponent of η/T_K^½ against γ̇ tends to −1 as φ grows (frictionless)", "→ −1.0",
                    withError(f.viscosityExponent), "flow_curves, frictionless φ = " + f.phi, "", ""};
            c.verdict = compare(f.viscosityExponent, -1.0, std::isfinite(f.viscosityExponent.error) && f.viscosityExponent.error < 0.5,
                                c.statistic);
            if (std::stod(f.phi) < 0.7) c.statistic += " (the claim is for the densest states; this φ shows the trend)";
            out.push_back(c);
        }
    }
    if (s.flows.empty()) out.push_back(missing("T_K and η/T_K^½ exponents", "1.26; 0.61-1.01; → −1", "no flow-curve fit"));
}

/// Yield stress: none at frictionless 0.6428; Herschel–Bulkley above jamming.
void yieldStress(const StudyData& s, std::vector<Claim>& out)
{
    bool seen = false;
    for (const FlowFit& f : s.flows) {
        const Measured& y = f.yieldStress;
        const bool ok = std::isfinite(y.value) && std::isfinite(y.error) && y.error > 0.0;
        if (f.friction == "frictionless" && f.phi == "0.6428") {
            seen = true;
            Claim c{"frictionless φ = 0.6428 is \"not jammed under shear\": no yield stress", "σ_0 = 0 (σ_xy → 0 after the shear stops)",
                    "σ_0 = " + withError(y), "flow_curves, frictionless φ = 0.6428", "", ""};
            if (!ok) {
                c.verdict = "inconclusive";
                c.statistic = "no finite Herschel-Bulkley fit";
            } else {
                const double z = y.value / y.error;
                c.statistic = zText(z) + " of σ_0 against 0 (the Herschel-Bulkley intercept; the relaxation after the shear "
                                         "stops is not run)";
                c.verdict = std::abs(z) <= kZ95 ? "reproduced" : "refuted";
            }
            out.push_back(c);
        }
        if (std::stod(f.phi) >= 0.6623) {
            Claim c{"Herschel-Bulkley σ_xy = σ_0 + A γ̇^n above jamming", "a yield stress σ_0 > 0 (the paper gives no numbers)",
                    "σ_0 = " + withError(y) + ", A = " + withError(f.consistency) + ", n = " + withError(f.exponent),
                    "flow_curves, " + f.friction + " φ = " + f.phi, "", ""};
            if (!ok) {
                c.ours = "no fit; σ_xy: " + valuesByRate(s, f.friction, f.phi, &GridPoint::stress);
                c.verdict = "inconclusive";
                c.statistic = "the fit did not converge: σ_xy flatter than any power, σ_0 and A γ̇^n cannot be told apart "
                              "(flow_curves: not_measured_because)";
            } else {
                c.statistic = zText(y.value / y.error) + " of σ_0 against 0 (one-sided at 95%: z > 1.64)";
                c.verdict = y.value / y.error > 1.64 ? "reproduced" : (y.value / y.error < -kZ95 ? "refuted" : "inconclusive");
            }
            out.push_back(c);
        }
    }
    if (!seen) out.push_back(missing("frictionless φ = 0.6428 has no yield stress", "σ_0 = 0", "no frictionless φ = 0.6428 fit"));
}

/// Frictional 0.6318 shear-jams: under shear P does not scale as Bagnold's γ̇² (a fluid) but
/// stays finite as γ̇ falls (slope of ln P against ln γ̇ well below 2).
void shearJamming(const StudyData& s, std::vector<Claim>& out)
{
    const std::string claim = "frictional φ = 0.6318 \"shear-jams\"";
    std::string rates;
    const Slope slope = logSlope(s, "frictional", "0.6318", [](const GridPoint& p) { return p.pressure; }, rates);
    if (slope.points < 3) {
        out.push_back(missing(claim, "jammed under shear below RCP", "frictional φ = 0.6318 at 3 rates or more"));
        return;
    }
    std::string fluidRates;
    const Slope fluid = logSlope(s, "frictionless", "0.6318", [](const GridPoint& p) { return p.pressure; }, fluidRates);
    Claim c{claim, "jammed under shear (a yield stress, P finite as γ̇ → 0)",
            "d ln P / d ln γ̇ = " + withError(slope.value, slope.error) +
                (fluid.points >= 3 ? " (frictionless φ = 0.6318: " + withError(fluid.value, fluid.error) + ")" : ""),
            "frictional φ = 0.6318 (" + rates + ")", "", ""};
    const double z = (slope.value - 1.0) / slope.error;
    c.statistic = "a fluid follows Bagnold, P ∝ γ̇² (slope 2); jammed, P stays finite (slope 0). " + zText(z) +
                  " against 1, one-sided: jammed if below −1.64, fluid if above 1.64";
    c.verdict = z < -1.64 ? "reproduced" : (z > 1.64 ? "refuted" : "inconclusive");
    out.push_back(c);
}

void isfAgreement(const StudyData& s, std::vector<Claim>& out)
{
    const std::string claim = "the ISF route agrees with the Einstein route \"at long times\"";
    if (s.isf.empty()) {
        out.push_back(missing(claim, "T_eff(ISF) = T_eff(Einstein)", "no ISF run"));
        return;
    }
    for (const IsfRun& r : s.isf) {
        Claim c{claim, "T_eff(ISF) = T_eff(Einstein)", "ISF " + withError(r.isfTemperature) + ", Einstein " + withError(r.einsteinTemperature),
                r.friction + " φ = " + r.phi + ", r = " + r.rate, "", ""};
        if (!resolved(r.isfTemperature) || !resolved(r.einsteinTemperature)) {
            c.verdict = "inconclusive";
            c.statistic = "one of the two not resolved (relative error above 50% or not positive)";
        } else {
            const double z = (r.isfTemperature.value - r.einsteinTemperature.value) /
                             std::hypot(r.isfTemperature.error, r.einsteinTemperature.error);
            c.statistic = zText(z) + " of the difference (two-sided, 95%)";
            c.verdict = std::abs(z) <= kZ95 ? "reproduced" : "refuted";
        }
        out.push_back(c);
    }
}

void edwards(const StudyData& s, std::vector<Claim>& out)
{
    const std::string claim = "X_E ≈ T_eff: the Edwards measure describes the sheared emulsion (200 particles)";
    if (s.ergodicity.empty()) {
        out.push_back(missing(claim, "T* = 2.9e-5 ≈ T_eff = 2.8e-5 J", "no ergodicity comparison"));
        return;
    }
    for (const Ergodicity& e : s.ergodicity) {
        Claim c{claim, "X_E/T_eff ≈ 1 (T* = 2.9e-5 J against T_eff = 2.8e-5 J)",
                "X_E/T_eff = " + withError(e.ratio) + " (X_E = " + withError(e.compactivity) + ", T_eff = " + withError(e.effective) + ")",
                "compare, emulsion r = " + e.rate, "", ""};
        c.statistic = "compare's verdict: " + e.verdict + " at 95%";
        if (e.convergence != "converged") {
            // A verdict that changes with the annealing length belongs to the protocol, not to the measure.
            c.statistic += "; but the annealing's E(T*) is " + (e.convergence.empty() ? std::string("not checked for convergence")
                                                                                      : e.convergence) +
                           " in its length, so the verdict is that of this protocol (see the ergodicity report)";
            c.verdict = "inconclusive";
        } else {
            c.verdict = e.verdict == "consistent" ? "reproduced" : e.verdict == "inconsistent" ? "refuted" : "inconclusive";
        }
        out.push_back(c);
    }
}

} // namespace

std::vector<Claim> evaluateClaims(const StudyData& study)
{
    std::vector<Claim> out;
    rateIndependence(study, out);
    zerothLaw(study, out);
    speciesRatio(study, out, "D_s/D_l ≈ 1.23", "1.233 (frictional φ = 0.7251, γ̇ = 1e-2)", 1.233, "frictional", "0.7251", true,
                 &GridPoint::diffusionSmall, &GridPoint::diffusionLarge);
    speciesRatio(study, out, "χ_s/χ_l ≈ 1.27", "1.27 (frictionless φ = 0.6104, γ̇ = 5e-6)", 1.27, "frictionless", "0.6104", false,
                 &GridPoint::mobilitySmall, &GridPoint::mobilityLarge);
    reducedDiffusion(study, out);
    exponents(study, out);
    yieldStress(study, out);
    shearJamming(study, out);
    isfAgreement(study, out);
    edwards(study, out);
    // Rows of one claim together, in the order the claims first appear.
    std::vector<std::string> order;
    for (const Claim& c : out)
        if (std::find(order.begin(), order.end(), c.claim) == order.end()) order.push_back(c.claim);
    std::stable_sort(out.begin(), out.end(), [&](const Claim& a, const Claim& b) {
        return std::find(order.begin(), order.end(), a.claim) < std::find(order.begin(), order.end(), b.claim);
    });
    return out;
}

void writeClaimsMarkdown(const std::vector<Claim>& claims, const std::string& studyName, const std::string& path)
{
    std::ofstream md(path);
    if (!md) throw core::InputError("cannot write '" + path + "'");
    std::map<std::string, int> count;
    for (const Claim& c : claims) ++count[c.verdict.substr(0, c.verdict.find(' '))];
    md << "# What the paper claims and what we find (study `" << studyName << "`)\n\n"
       << "Written by study_report from the study's result files. Errors are standard errors; every verdict is a test at "
          "95% confidence, named in its row; a number with a relative error above 50% decides nothing (inconclusive). "
          "Rates are the paper's r read as I = 10 r (physics.md §1.5a); dimensionless ratios and exponents do not depend "
          "on that reading.\n\n"
       << "Verdicts: " << count["reproduced"] << " reproduced, " << count["refuted"] << " refuted, " << count["inconclusive"]
       << " inconclusive.\n\n"
       << "| claim | paper | ours | runs | verdict | statistic |\n|---|---|---|---|---|---|\n";
    // A '|' inside a cell (|z|) would end it.
    const auto cell = [](std::string text) {
        for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
        return text;
    };
    for (const Claim& c : claims)
        md << "| " << cell(c.claim) << " | " << cell(c.paper) << " | " << cell(c.ours) << " | " << cell(c.runs) << " | **"
           << cell(c.verdict) << "** | " << cell(c.statistic) << " |\n";
}

} // namespace study
