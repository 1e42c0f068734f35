// SPDX-License-Identifier: MIT
/// The paper's claims against the study's numbers (physics.md §1.4 lists them with the runs they
/// come from). Every verdict is a test at 95% confidence against Student's t whose degrees of
/// freedom are the fewest time blocks behind the study's D_z and χ_z errors, less one (7 for
/// shear_md's 8 blocks). A number too noisy to decide (relative error above 50%, or fewer than
/// three resolved rates for a slope) makes the row inconclusive rather than "compatible"; so does
/// a mobility without a probe run in linear response, or a D_z that is not a long-time slope.
/// Holm's correction over every tested row gives the adjusted verdicts.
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
#include <utility>

namespace study {

namespace {

constexpr double kResolved = 0.5;      ///< largest relative error of a number that counts
constexpr double kAlpha = 0.05;        ///< every test's level
/// The degrees of freedom of the test at hand, set by evaluateClaims for each group of claims: the
/// Einstein route's (D_z, χ_z, T_eff) from the fewest MSD time blocks of the study less one
/// (StudyData::errorBlocks); the block averages of T_K, σ_xy and P from their own blocks, at least
/// 8 of a tenth of the samples each (kObservableBlocks).
double degreesOfFreedom = 7.0;
constexpr int kObservableBlocks = 8;

/// Two-sided and one-sided 95% critical values of t (2.36 and 1.89 at 7 degrees of freedom).
double tTwoSided() { return gsl_cdf_tdist_Pinv(1.0 - kAlpha / 2.0, degreesOfFreedom); }
double tOneSided() { return gsl_cdf_tdist_Pinv(1.0 - kAlpha, degreesOfFreedom); }

double twoSidedP(double t) { return 2.0 * gsl_cdf_tdist_Q(std::abs(t), degreesOfFreedom); }
double oneSidedP(double t) { return gsl_cdf_tdist_Q(t, degreesOfFreedom); }

std::string dofText();

std::string tLimit() { return "|t| ≤ " + std::to_string(tTwoSided()).substr(0, 4) + ", " + dofText(); }

std::string number(double x, int digits = 3)
{
    std::ostringstream s;
    s << std::setprecision(digits) << x;
    return s.str();
}

std::string dofText() { return number(degreesOfFreedom) + " dof"; }

/// Sets the degrees of freedom for the tests of one row and restores the group's on leaving.
struct RowDegreesOfFreedom {
    explicit RowDegreesOfFreedom(double dof) : saved(degreesOfFreedom) { degreesOfFreedom = dof; }
    ~RowDegreesOfFreedom() { degreesOfFreedom = saved; }
    RowDegreesOfFreedom(const RowDegreesOfFreedom&) = delete;
    RowDegreesOfFreedom& operator=(const RowDegreesOfFreedom&) = delete;
    double saved;
};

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

/// A grid point whose unperturbed D_z is not a long-time slope (diffusiveRegime): its D_z, χ_z and
/// T_eff decide nothing. Runs that predate the check ("not checked") still count.
bool subDiffusive(const GridPoint& p) { return p.regime.rfind("sub-diffusive", 0) == 0; }

/// A quantity of a point, NaN where the point is sub-diffusive.
Measured ifDiffusive(const GridPoint& p, const Measured& m) { return subDiffusive(p) ? Measured{NAN, NAN, m.unit, m.source} : m; }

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

std::string tText(double t) { return "t = " + number(t, 2); }

/// The verdict of "x equals target": reproduced, refuted, or inconclusive when x is not resolved.
std::string compare(const Measured& x, double target, bool isResolved, std::string& statistic, double& p)
{
    if (!isResolved) {
        statistic = "relative error above " + number(100 * kResolved) + "%: not resolved";
        return "inconclusive";
    }
    const double t = (x.value - target) / x.error;
    p = twoSidedP(t);
    statistic = tText(t) + " against " + number(target) + " (two-sided, 95%: " + tLimit() + ")";
    return std::abs(t) <= tTwoSided() ? "reproduced" : "refuted";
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
    return {claim, paper, "—", what, "inconclusive", "not in this study", NAN, ""};
}

/// "r = …: value ± error" at every rate of one (friction, φ).
std::string valuesByRate(const StudyData& s, const std::string& friction, const std::string& phi, Measured GridPoint::*quantity)
{
    std::string out;
    for (const GridPoint& p : s.grid)
        if (p.friction == friction && p.phi == phi)
            out += (out.empty() ? "" : ", ") + std::string("r = ") + p.rate + ": " +
                   (std::isfinite((p.*quantity).value) ? withError(p.*quantity) : std::string("—"));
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

/// The probe runs of one grid point that failed the linear-response check, as "f = 0.01: D_z(f)/D_z(0)
/// = 16 ± 2 (non-linear)"; "" when every one passed.
std::string probesNotUsed(const GridPoint& p)
{
    std::string out;
    for (const ProbeRun& q : p.probes)
        if (q.status != "linear")
            out += (out.empty() ? "" : ", ") + std::string("f = ") + q.force + ": D_z(f)/D_z(0) = " + withError(q.diffusionRatio) + " (" +
                   q.status + ")";
    return out;
}

/// The grid points of one (friction, φ) whose probes all failed the linear-response check.
std::string nonLinearRates(const StudyData& s, const std::string& friction, const std::string& phi)
{
    std::string out;
    for (const GridPoint& p : s.grid)
        if (p.friction == friction && p.phi == phi && p.linearProbes == 0 && !p.probes.empty())
            out += (out.empty() ? "" : "; ") + std::string("r = ") + p.rate + ": " + probesNotUsed(p);
    return out.empty() ? "" : "; no probe run in linear response at " + out;
}

/// The grid points of one (friction, φ) left out as sub-diffusive, as "; D_z not diffusive at r = …".
std::string subDiffusiveRates(const StudyData& s, const std::string& friction, const std::string& phi)
{
    std::string out;
    for (const GridPoint& p : s.grid)
        if (p.friction == friction && p.phi == phi && subDiffusive(p)) out += (out.empty() ? "" : "; ") + std::string("r = ") + p.rate + ": " + p.regime;
    return out.empty() ? "" : "; D_z not a long-time slope at " + out;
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
            const Slope slope = logSlope(s, friction, phi, [](const GridPoint& p) { return ifDiffusive(p, p.effective); }, rates);
            // t with the fewest time blocks of the rates fitted, less one
            int blocks = 8;
            for (const GridPoint& p : s.grid)
                if (p.friction == friction && p.phi == phi) blocks = std::min(blocks, p.errorBlocks);
            const RowDegreesOfFreedom dof(blocks - 1.0);
            Claim c{claim, paper, "", friction + " φ = " + phi + (rates.empty() ? "" : " (" + rates + ")"), "", "", NAN, ""};
            if (slope.points < 3) {
                c.ours = "T_eff resolved at " + std::to_string(slope.points) + " rates: " + valuesByRate(s, friction, phi, &GridPoint::effective) +
                         runLengthNeeded(s, friction, phi);
                c.verdict = "inconclusive";
                c.statistic = "a slope needs T_eff with relative error below 50% at 3 rates or more" + nonLinearRates(s, friction, phi) +
                              subDiffusiveRates(s, friction, phi);
            } else {
                c.ours = "d ln T_eff / d ln γ̇ = " + withError(slope.value, slope.error);
                const double t = slope.value / slope.error;
                c.pValue = twoSidedP(t);
                c.statistic = "weighted fit over " + std::to_string(slope.points) + " rates, χ²/dof = " +
                              number(slope.reducedChi2, 2) + "; " + tText(t) + " against 0 (" + tLimit() + ")";
                // A slope of ±0.5 must be excluded for "independent" to mean anything.
                if (std::abs(t) > tTwoSided()) c.verdict = "refuted";
                else if (slope.error * tTwoSided() < 0.5) c.verdict = "reproduced";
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

/// The zeroth law: large and small particles have the same T_eff. Tested run by run: each probe
/// run in linear response has its own charges and is independent of the others, and its
/// difference T_eff,l − T_eff,s over its error is a Student t with Welch's degrees of freedom. The
/// grid point's inverse-variance mean over its two runs is not such a t: with errors from 3-4
/// blocks the weights are noisy, the mean follows whichever run drew the smaller error, and its
/// error is too small (the third claims run: χ² = 46 over 25 points, against 22 over 22 runs).
void zerothLaw(const StudyData& s, std::vector<Claim>& out)
{
    double chi2 = 0.0;
    std::vector<double> ratios;
    int k = 0, fewest = 1 << 20, most = 0, above = 0;
    std::string points;
    for (const GridPoint& p : s.grid) {
        if (subDiffusive(p)) continue;
        bool named = false;
        for (const ProbeRun& q : p.probes) {
            if (q.status != "linear" || !resolved(q.temperatureLarge) || !resolved(q.temperatureSmall)) continue;
            // Two errors each from the run's blocks: Welch–Satterthwaite degrees of freedom (between
            // blocks − 1 and twice that). Its normal quantile enters χ², so that errors from a few
            // blocks make χ² neither anti-conservative nor, with blocks − 1 alone, blind.
            const double el = q.temperatureLarge.error, es = q.temperatureSmall.error, nu = q.errorBlocks - 1.0;
            const double t = (q.temperatureLarge.value - q.temperatureSmall.value) / std::hypot(el, es);
            const double dof = std::pow(el * el + es * es, 2) / ((std::pow(el, 4) + std::pow(es, 4)) / nu);
            const double z = gsl_cdf_ugaussian_Qinv(gsl_cdf_tdist_Q(t, dof));
            fewest = std::min(fewest, q.errorBlocks - 1);
            most = std::max(most, q.errorBlocks - 1);
            chi2 += z * z;
            ratios.push_back(q.temperatureLarge.value / q.temperatureSmall.value);
            above += t > 0.0;
            ++k;
            if (!named) points += (points.empty() ? "" : "; ") + pointName(p) + " (f =";
            points += std::string(" ") + q.force;
            named = true;
        }
        if (named) points += ")";
    }
    Claim c{"\"the zeroth law\": T_eff of the large particles equals that of the small", "T_eff,l/T_eff,s = 0.96 (0.1028/0.1068 N·d_1)",
            "", points.empty() ? "no probe run with both species resolved" : points, "", "", NAN, ""};
    if (k == 0) {
        c.ours = "—";
        c.verdict = "inconclusive";
        c.statistic = "no probe run in linear response has both species' T_eff resolved (relative error below 50%)";
    } else {
        std::sort(ratios.begin(), ratios.end());
        const double median = k % 2 ? ratios[k / 2] : 0.5 * (ratios[k / 2 - 1] + ratios[k / 2]);
        c.ours = "T_eff,l/T_eff,s: median " + number(median) + " over " + std::to_string(k) + " probe runs; T_eff,l above T_eff,s in " +
                 std::to_string(above) + " of " + std::to_string(k);
        c.pValue = gsl_cdf_chisq_Q(chi2, k);
        c.statistic = "χ² = " + number(chi2, 3) + " of the differences over " + std::to_string(k) +
                      " independent probe runs in linear response (each a t with Welch's dof from its run's " +
                      (fewest == most ? std::to_string(fewest) : std::to_string(fewest) + "-" + std::to_string(most)) +
                      " per species, mapped to its normal quantile), p = " + number(c.pValue, 2);
        c.verdict = c.pValue >= kAlpha ? "reproduced" : "refuted";
    }
    out.push_back(c);
}

/// A species ratio at the grid point nearest the paper's.
void speciesRatio(const StudyData& s, std::vector<Claim>& out, const std::string& claim, const std::string& paper, double target,
                  const std::string& friction, const std::string& phi, bool fastest, Measured GridPoint::*small, Measured GridPoint::*large,
                  bool fromProbes)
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
    const RowDegreesOfFreedom dof(p->errorBlocks - 1.0);
    const Measured r = ratioOf(p->*small, p->*large);
    Claim c{claim, paper, withError(r), pointName(*p) + (p->phi == phi ? "" : " (the paper's φ = " + phi + " is not in the grid)"), "", "", NAN, ""};
    if (subDiffusive(*p)) {
        c.ours = "—";
        c.verdict = "inconclusive";
        c.statistic = "D_z is not a long-time slope there: " + p->regime;
    } else if (fromProbes && !p->probes.empty() && p->linearProbes == 0) {
        c.ours = "—";
        c.verdict = "inconclusive";
        c.statistic = "no probe run in linear response: " + probesNotUsed(*p) + " (tolerance " + number(kLinearTolerance) + ")";
    } else {
        c.verdict = compare(r, target, resolved(p->*small) && resolved(p->*large), c.statistic, c.pValue);
    }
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
    // The slowest rate whose D_z is a long-time slope: the quasi-static end that the grid measures.
    std::string all;
    const GridPoint* slowest = nullptr;
    for (const GridPoint* p : points) {
        const double scale = p->shearRate.value * p->largeDiameter * p->largeDiameter;
        all += (all.empty() ? "" : ", ") + std::string("r = ") + p->rate + ": " +
               withError(p->diffusionLarge.value / scale, p->diffusionLarge.error / scale) + (subDiffusive(*p) ? " (sub-diffusive)" : "");
        if (!subDiffusive(*p) && (!slowest || p->shearRate.value < slowest->shearRate.value)) slowest = p;
    }
    if (!slowest) {
        out.push_back({claim, paper, "all rates: " + all, "frictionless φ = 0.7251", "inconclusive",
                       "D_z is not a long-time slope at any rate" + subDiffusiveRates(s, "frictionless", "0.7251"), NAN, ""});
        return;
    }
    const RowDegreesOfFreedom dof(slowest->errorBlocks - 1.0);
    const double scale = slowest->shearRate.value * slowest->largeDiameter * slowest->largeDiameter;
    const Measured d{slowest->diffusionLarge.value / scale, slowest->diffusionLarge.error / scale, "1", ""};
    Claim c{claim, paper, withError(d) + " at the slowest diffusive rate (all rates: " + all + ")", pointName(*slowest), "", "", NAN, ""};
    c.verdict = compare(d, 0.046, resolved(slowest->diffusionLarge), c.statistic, c.pValue);
    c.statistic += "; d = d_L. Read with d = the radius, ours would be 4x larger; the ratio does not depend on the "
                   "time unit (D and γ̇ share it), so the rate reading I = 10 r changes only which γ̇ is compared";
    out.push_back(c);
}

/// The grid points of one (friction, φ), slowest first.
std::vector<const GridPoint*> byRate(const StudyData& s, const std::string& friction, const std::string& phi)
{
    std::vector<const GridPoint*> out;
    for (const GridPoint& p : s.grid)
        if (p.friction == friction && p.phi == phi) out.push_back(&p);
    std::sort(out.begin(), out.end(), [](const GridPoint* a, const GridPoint* b) { return a->shearRate.value < b->shearRate.value; });
    return out;
}

/// d ln y / d ln γ̇ over some grid points: a weighted fit through three or more, the chord
/// through two (its error from theirs). NaN when a point is not resolved.
Slope localSlope(const std::vector<const GridPoint*>& points, Measured GridPoint::*quantity)
{
    std::vector<double> x, y, sigma;
    for (const GridPoint* p : points) {
        const Measured& m = p->*quantity;
        if (!resolved(m)) return {};
        x.push_back(std::log(p->shearRate.value));
        y.push_back(std::log(m.value));
        sigma.push_back(m.error / m.value);
    }
    if (x.size() >= 3) return fitSlope(x, y, sigma);
    Slope chord;
    if (x.size() != 2) return chord;
    chord.points = 2;
    chord.value = (y[1] - y[0]) / (x[1] - x[0]);
    chord.error = std::hypot(sigma[0], sigma[1]) / (x[1] - x[0]);
    return chord;
}

std::string ratesOf(const std::vector<const GridPoint*>& points)
{
    std::string out;
    for (const GridPoint* p : points) out += (out.empty() ? "r = " : ", ") + p->rate;
    return out;
}

/// The damping runs of one (friction, φ) as grid points (rate and T_K only), slowest first.
std::vector<GridPoint> dampingPoints(const StudyData& s, const std::string& friction, const std::string& phi, std::string& zeta)
{
    std::vector<GridPoint> out;
    for (const DampingPoint& d : s.damping) {
        if (d.friction != friction || d.phi != phi) continue;
        GridPoint p;
        p.friction = d.friction;
        p.phi = d.phi;
        p.rate = d.rate;
        p.shearRate = d.shearRate;
        p.kineticAll = d.kineticAll;
        out.push_back(p);
        zeta = d.dampingRatio;
    }
    std::sort(out.begin(), out.end(), [](const GridPoint& a, const GridPoint& b) { return a.shearRate.value < b.shearRate.value; });
    return out;
}

/// The rates a T_K exponent is fitted over: the paper's high-rate regime (the two fastest), its
/// jammed low-rate regime (all but the fastest), or every rate.
enum class KineticRegime { kTop, kLow, kAll };

/// T_K's exponent in one regime at the scenes' damping and at the second damping ratio where it
/// was run, with the rates of the fit.
struct KineticExponent {
    Slope scene, second;
    std::string zeta;  ///< the second damping ratio ("" where not run)
    std::string rates; ///< "r = …" of the scenes' fit
};

KineticExponent kineticExponent(const StudyData& s, const std::string& friction, const std::string& phi, KineticRegime regime)
{
    KineticExponent e;
    const auto slice = [regime](std::vector<const GridPoint*> points) {
        if (points.size() < 3) return std::vector<const GridPoint*>{};
        if (regime == KineticRegime::kTop) points.erase(points.begin(), points.end() - 2);
        else if (regime == KineticRegime::kLow) points.pop_back();
        return points;
    };
    const auto scene = slice(byRate(s, friction, phi));
    e.scene = localSlope(scene, &GridPoint::kineticAll);
    e.rates = ratesOf(scene);
    const std::vector<GridPoint> damped = dampingPoints(s, friction, phi, e.zeta);
    std::vector<const GridPoint*> pointers;
    for (const GridPoint& p : damped) pointers.push_back(&p);
    e.second = localSlope(slice(pointers), &GridPoint::kineticAll);
    return e;
}

/// What a T_K row says of the damping: the exponent at the second damping ratio and the change,
/// at this φ or, where it was not run here, at the frictional φ where it was.
std::string dampingSensitivity(const StudyData& s, const std::string& phi, KineticRegime regime)
{
    const std::string model = "; the damping: normal-only viscous, ζ = 0.2 (the paper gives none); ";
    const auto change = [](const KineticExponent& e) {
        const double d = e.second.value - e.scene.value, err = std::hypot(e.second.error, e.scene.error);
        return "at ζ = " + e.zeta + ": " + withError(e.second.value, e.second.error) + ", a change of " + withError(d, err) + " (" +
               tText(d / err) + ")";
    };
    const KineticExponent here = kineticExponent(s, "frictional", phi, regime);
    if (!here.zeta.empty() && std::isfinite(here.second.error)) return model + change(here);
    for (const std::string& other : phisOf(s, "frictional")) {
        const KineticExponent e = kineticExponent(s, "frictional", other, regime);
        if (!e.zeta.empty() && std::isfinite(e.second.error)) return model + "not run at this φ; at φ = " + other + " " + change(e);
    }
    return model + "a second damping model not run, so its influence on this exponent is not measured";
}

/// Whether a state is jammed under shear: P stays finite as γ̇ falls (d ln P / d ln γ̇ below 1
/// at 95%, one-sided) rather than following Bagnold (slope 2). "fluid" when significantly above 1,
/// "" when undecided; `text` gets the slope.
std::string shearState(const StudyData& s, const std::string& friction, const std::string& phi, std::string& text)
{
    std::string rates;
    const Slope slope = logSlope(s, friction, phi, [](const GridPoint& p) { return p.pressure; }, rates);
    text = "P not resolved at 3 rates";
    if (slope.points < 3) return "";
    const double t = (slope.value - 1.0) / slope.error;
    text = "d ln P / d ln γ̇ = " + withError(slope.value, slope.error) + " over " + rates;
    if (!std::isfinite(slope.error)) return "";
    return t < -tOneSided() ? "jammed" : (t > tOneSided() ? "fluid" : "");
}

/// Whether a power law still bends over three rates: the chord exponents of T_K between the first
/// two and the last two, and the t of their difference (the middle point's error enters both).
struct Bend {
    double lower = NAN, upper = NAN, error = NAN, t = NAN;
};

Bend bendOf(const std::vector<const GridPoint*>& points, Measured GridPoint::*quantity)
{
    Bend b;
    if (points.size() < 3) return b; // the three slowest
    double x[3], y[3], e[3];
    for (int i = 0; i < 3; ++i) {
        const Measured& m = points[static_cast<std::size_t>(i)]->*quantity;
        if (!resolved(m)) return b;
        x[i] = std::log(points[static_cast<std::size_t>(i)]->shearRate.value);
        y[i] = std::log(m.value);
        e[i] = m.error / m.value;
    }
    const double l1 = x[1] - x[0], l2 = x[2] - x[1];
    b.lower = (y[1] - y[0]) / l1;
    b.upper = (y[2] - y[1]) / l2;
    b.error = std::sqrt(std::pow(e[0] / l1, 2) + std::pow(e[1] * (1.0 / l1 + 1.0 / l2), 2) + std::pow(e[2] / l2, 2));
    b.t = (b.upper - b.lower) / b.error;
    return b;
}

/// The paper's slowest rate, r = 1e-6 (physics.md §1.4): its jammed low-rate regime spans the
/// decades below ours.
constexpr const char* kPaperSlowestRate = "1e-6";

/// The paper's T_K claims are made for its frictional figure, each in its own regime: 1.26 "at high
/// shear rates", where T_K no longer depends on φ; 0.61-1.01 "where the jammed states are", the low
/// rates, and so only at states jammed under shear. Each is fitted over the rates of its regime
/// only: a fit across a crossover measures neither. Each row says what a second damping ratio
/// (section `damping` of the study) does to its exponent.
void kineticExponents(const StudyData& s, std::vector<Claim>& out)
{
    const std::vector<std::string> phis = phisOf(s, "frictional");
    if (phis.empty()) {
        out.push_back(missing("T_K exponents with friction", "1.26 at high rates; 0.61-1.01 in jammed states", "no frictional run"));
        return;
    }
    // Is the top of the grid in the density-independent regime? T_K/(m (γ̇ d_L)²) at the fastest
    // rate across the frictional φ.
    double lowest = INFINITY, highest = 0.0;
    for (const std::string& phi : phis) {
        const auto points = byRate(s, "frictional", phi);
        if (points.empty() || !resolved(points.back()->kineticAll)) continue;
        const GridPoint& top = *points.back();
        const double scaled = top.kineticAll.value / std::pow(top.shearRate.value * top.largeDiameter, 2);
        lowest = std::min(lowest, scaled);
        highest = std::max(highest, scaled);
    }
    const double spread = highest / lowest;
    for (const std::string& phi : phis) {
        const auto points = byRate(s, "frictional", phi);
        if (points.size() < 3) continue;
        const std::vector<const GridPoint*> top(points.end() - 2, points.end()), low(points.begin(), points.end() - 1);
        {
            const Slope e = kineticExponent(s, "frictional", phi, KineticRegime::kTop).scene;
            Claim c{"T_K ∝ γ̇^1.26 \"at high shear rates\" with friction", "1.26 (where T_K no longer depends on φ)",
                    std::isfinite(e.value) ? withError(e.value, e.error) : "—",
                    "frictional φ = " + phi + " (the two fastest rates, " + ratesOf(top) + ")", "", "", NAN, ""};
            if (!(spread <= 2.0)) {
                c.verdict = "inconclusive";
                c.statistic = "the grid does not reach the high-rate regime: at its fastest rate T_K/(γ̇ d_L)² still varies " +
                              number(spread, 2) + "x across the frictional φ (at most 2x allowed)";
            } else {
                c.verdict = compare({e.value, e.error, "1", ""}, 1.26, std::isfinite(e.error) && e.error < 0.5, c.statistic, c.pValue);
            }
            c.statistic += dampingSensitivity(s, phi, KineticRegime::kTop);
            out.push_back(c);
        }
        {
            const Slope e = kineticExponent(s, "frictional", phi, KineticRegime::kLow).scene;
            std::string stateText;
            const std::string state = shearState(s, "frictional", phi, stateText);
            Claim c{"T_K exponent 0.61-1.01 in the jammed states, with friction", "0.61-1.01 (density dependent)",
                    std::isfinite(e.value) ? withError(e.value, e.error) : "—",
                    "frictional φ = " + phi + " (all but the fastest rate, " + ratesOf(low) + ")", "", "", NAN, ""};
            if (state == "fluid") {
                c.verdict = "not applicable";
                c.statistic = "not a jammed state under shear (" + stateText + ", above 1 at 95%, one-sided, " + dofText() +
                              "): the paper's range is stated for the jammed states";
            } else if (!(std::isfinite(e.error) && e.error < 0.5)) {
                c.verdict = "inconclusive";
                c.statistic = "not resolved: T_K with a relative error above 50% at a rate of the regime, or the exponent's error above 0.5";
            } else if (const Bend bend = bendOf(low, &GridPoint::kineticAll); std::abs(bend.t) > tTwoSided()) {
                // A power law still bending is not yet its low-rate regime: the paper's spans the two
                // decades below the grid, and an exponent that falls toward the slow end may reach its range.
                c.verdict = "inconclusive";
                c.statistic = "the low-rate regime is not reached: T_K's exponent still changes across the fit, " +
                              number(bend.lower) + " from r = " + low[0]->rate + " to " + low[1]->rate + " against " +
                              number(bend.upper) + " from " + low[1]->rate + " to " + low[2]->rate + ", a change of " +
                              withError(bend.upper - bend.lower, bend.error) + " (" + tText(bend.t) + ", " + tLimit() +
                              "); the paper's rates reach r = " + kPaperSlowestRate + ", the grid's " + low[0]->rate +
                              (state == "jammed" ? "; jammed under shear: " + stateText : "");
            } else {
                const double below = (0.61 - e.value) / e.error, above = (e.value - 1.01) / e.error;
                c.pValue = std::min(1.0, 2.0 * oneSidedP(std::max(below, above)));
                c.statistic = "distance below 0.61: " + number(below, 2) + " σ, above 1.01: " + number(above, 2) + " σ (95%: " +
                              number(tTwoSided(), 3) + " σ, " + dofText() + "); one power law over the fit (" + tText(bend.t) +
                              " of its bend), at rates from r = " + low[0]->rate + ", the paper's from " + kPaperSlowestRate +
                              (state == "jammed" ? "; jammed under shear: " + stateText
                                                 : "; jammed under shear not established (" + stateText + "), tested as the others");
                c.verdict = below > tTwoSided() || above > tTwoSided() ? "refuted" : "reproduced";
            }
            c.statistic += dampingSensitivity(s, phi, KineticRegime::kLow);
            out.push_back(c);
        }
    }
}

/// "η/T_K^½ ∝ γ̇^−α, shear-thinning growing with φ": a trend across the frictionless states,
/// tested as one, not point by point: the densest state's exponent below the loosest's, and no step
/// from one φ to the next that rises significantly. (A straight line in φ would misfit a trend
/// that saturates.)
void viscosityTrend(const StudyData& s, std::vector<Claim>& out)
{
    const std::string claim = "the exponent of η/T_K^½ against γ̇ falls toward −1 as φ grows (frictionless: shear-thinning with jamming)";
    std::vector<const FlowFit*> fits;
    std::string sequence;
    for (const FlowFit& f : s.flows) {
        if (f.friction != "frictionless") continue;
        const Measured& e = f.viscosityExponent;
        sequence += (sequence.empty() ? "" : ", ") + std::string("φ = ") + f.phi + ": " + withError(e);
        if (std::isfinite(e.value) && std::isfinite(e.error) && e.error > 0.0 && e.error < 0.5) fits.push_back(&f);
    }
    if (fits.size() < 3) {
        out.push_back(missing(claim, "a trend toward −1", "the exponent resolved at 3 frictionless φ or more"));
        return;
    }
    std::sort(fits.begin(), fits.end(), [](const FlowFit* a, const FlowFit* b) { return std::stod(a->phi) < std::stod(b->phi); });
    const auto step = [](const FlowFit& from, const FlowFit& to) {
        return (to.viscosityExponent.value - from.viscosityExponent.value) / std::hypot(to.viscosityExponent.error, from.viscosityExponent.error);
    };
    int rises = 0;
    for (std::size_t k = 1; k < fits.size(); ++k) rises += step(*fits[k - 1], *fits[k]) > tOneSided();
    const double t = step(*fits.front(), *fits.back());
    Claim c{claim, "a trend toward −1 with φ (the paper: \"the trend is correct\")", sequence,
            "flow_curves, frictionless φ = " + fits.front()->phi + " to " + fits.back()->phi + ", every rate of the grid", "", "", NAN, ""};
    c.pValue = oneSidedP(t); // refuted if the densest exponent lies significantly above the loosest
    c.statistic = tText(t) + " of the change from the loosest to the densest φ (one-sided, " + dofText() + ": falls if below −" +
                  number(tOneSided(), 3) + ", rises if above); " + std::to_string(rises) + " of " + std::to_string(fits.size() - 1) +
                  " steps between neighbouring φ rise significantly";
    c.verdict = t > tOneSided() ? "refuted" : (t < -tOneSided() && rises == 0 ? "reproduced" : "inconclusive");
    out.push_back(c);
}

/// A plateau of σ_xy at the slow end of the flow curve, the paper's own sign of a yield stress:
/// d ln σ_xy / d ln γ̇ over the three slowest rates below kPlateauSlope (plateau) or above it.
constexpr double kPlateauSlope = 0.25;

struct Plateau {
    Slope slope;
    std::string verdict; ///< "plateau", "no plateau" or "" (undecided)
    std::string text;
};

Plateau stressPlateau(const StudyData& s, const std::string& friction, const std::string& phi)
{
    Plateau out;
    auto points = byRate(s, friction, phi);
    if (points.size() > 3) points.resize(3);
    out.slope = localSlope(points, &GridPoint::stress);
    if (!std::isfinite(out.slope.error)) {
        out.text = "σ_xy not resolved at the three slowest rates";
        return out;
    }
    const double upper = out.slope.value + tOneSided() * out.slope.error, lower = out.slope.value - tOneSided() * out.slope.error;
    out.verdict = upper < kPlateauSlope ? "plateau" : (lower > kPlateauSlope ? "no plateau" : "");
    out.text = "d ln σ_xy / d ln γ̇ = " + withError(out.slope.value, out.slope.error) + " over " + ratesOf(points) +
               " (a plateau if its one-sided 95% bound, " + dofText() + ", stays below " + number(kPlateauSlope) + ")";
    return out;
}

/// A relaxed |σ_xy| below this fraction of the sheared one counts as relaxed to zero.
constexpr double kResidualStress = 0.01;

std::string relaxationText(const Relaxation& x)
{
    return "relaxed to P = " + number(x.relaxedPressure.value) + " Pa, σ_xy = " + number(x.relaxedStress.value) + " Pa (" +
           number(x.relaxedStress.value / x.shearedStress.value, 2) + " of the sheared " + withError(x.shearedStress) + ") in " +
           number(x.time, 3) + " s" + (x.unjammed ? ", unjammed" : "") + (x.converged ? "" : ", not stationary");
}

/// A packing that relaxes to a vanishing pressure (unjammed) or keeps less than kResidualStress
/// of its sheared σ_xy has no yield stress.
bool relaxedToZero(const Relaxation& x)
{
    return x.unjammed || std::abs(x.relaxedStress.value) < kResidualStress * std::abs(x.shearedStress.value);
}

/// The relaxations of one (friction, φ): how many packings relaxed to zero, kept a residual
/// stress (stationary, P > 0), or did not become stationary.
struct RelaxationCount {
    int toZero = 0, residual = 0, notStationary = 0;
    double lowest = INFINITY, highest = -INFINITY; ///< relaxed σ_xy over the sheared, of those kept
    std::string text() const
    {
        const int n = toZero + residual + notStationary;
        std::string out = std::to_string(toZero) + " of " + std::to_string(n) + (n == 1 ? " packing" : " packings") +
                          " relaxed to σ_xy ≈ 0, " + std::to_string(residual) + " kept a residual stress";
        if (residual > 0)
            out += residual == 1 ? " (" + number(lowest, 2) + " of the sheared)"
                                 : " (" + number(lowest, 2) + "-" + number(highest, 2) + " of the sheared)";
        if (notStationary > 0) out += ", " + std::to_string(notStationary) + " not stationary";
        return out;
    }
};

RelaxationCount countRelaxations(const StudyData& s, const std::string& friction, const std::string& phi)
{
    RelaxationCount c;
    for (const Relaxation& x : s.relaxations) {
        if (x.friction != friction || x.phi != phi) continue;
        if (relaxedToZero(x)) ++c.toZero;
        else if (!x.converged) ++c.notStationary;
        else {
            ++c.residual;
            const double share = std::abs(x.relaxedStress.value / x.shearedStress.value);
            c.lowest = std::min(c.lowest, share);
            c.highest = std::max(c.highest, share);
        }
    }
    return c;
}

/// The paper's second sign of no yield stress: after the shear stops, σ_xy relaxes to zero.
/// Whether a packing keeps a residual stress is a property of that packing, so the statistic is
/// the share of packings that keep one: the claim, read as "a packing at this φ relaxes", is
/// refuted when more than half keep one at 95% (one-sided binomial, p = P(k or more kept | 1/2))
/// and reproduced when fewer than half do at 95%. One packing decides neither way: it is reported
/// and enters no count of tests. The other (friction, φ) relaxed are set beside it as controls.
Claim relaxationClaim(const StudyData& s, const std::string& friction, const std::string& phi)
{
    const std::string claim = "frictionless φ = " + phi + ": σ_xy relaxes to 0 after the shear stops (no yield stress)";
    const std::string paper = "σ_xy → 0 after the shear stops";
    const Relaxation* x = nullptr;
    std::vector<std::pair<std::string, std::string>> others;
    for (const Relaxation& r : s.relaxations) {
        if (r.friction == friction && r.phi == phi) {
            if (!x) x = &r;
        } else if (std::find(others.begin(), others.end(), std::make_pair(r.friction, r.phi)) == others.end()) {
            others.emplace_back(r.friction, r.phi);
        }
    }
    if (!x) return missing(claim, paper, "no relaxation run at " + friction + " φ = " + phi + " (section relax of the study)");
    std::string controls;
    for (const auto& [f, p] : others) controls += "; control, " + f + " φ = " + p + ": " + countRelaxations(s, f, p).text();
    const RelaxationCount count = countRelaxations(s, friction, phi);
    const int n = count.toZero + count.residual; // the packings that reached a stationary state
    Claim c{claim, paper, count.text(),
            "relax, " + friction + " φ = " + phi + ": sheared at r = " + x->rate +
                " past the start-up, then the shear stopped and each packing relaxed at fixed volume with the preparation's drag",
            "", "", NAN, ""};
    if (n == 0) {
        c.verdict = "inconclusive";
        c.statistic = "no relaxation reached a stationary state within prepare.max-relaxation-time";
    } else if (n == 1) {
        // one packing: a property of it, with no sampling error to test
        c.verdict = count.toZero == 1 ? "reproduced" : "refuted";
        c.ours = relaxationText(*x);
        c.statistic = count.toZero == 1 ? (x->unjammed ? "the pressure vanished (P < 1e-9 E*): unjammed at rest"
                                                       : "|σ_xy| below " + number(kResidualStress) + " of the sheared")
                                        : "a stationary relaxed state with P > 0 and |σ_xy| above " + number(kResidualStress) +
                                              " of the sheared: a solid with a residual stress (one packing, N as in the grid; no test)";
    } else {
        const double kept = count.residual == 0 ? 1.0 : gsl_cdf_binomial_Q(static_cast<unsigned>(count.residual - 1), 0.5, static_cast<unsigned>(n));
        const double relaxed = gsl_cdf_binomial_P(static_cast<unsigned>(count.residual), 0.5, static_cast<unsigned>(n));
        c.pValue = kept;
        c.verdict = c.pValue < kAlpha ? "refuted" : (relaxed < kAlpha ? "reproduced" : "inconclusive");
        c.statistic = "one-sided binomial against half of the packings keeping a residual stress (|σ_xy| above " +
                      number(kResidualStress) + " of the sheared, P > 0, stationary): P(" + std::to_string(count.residual) +
                      " or more of " + std::to_string(n) + ") = " + number(kept, 2) + ", P(" + std::to_string(count.residual) +
                      " or fewer) = " + number(relaxed, 2) + " (N as in the grid)";
    }
    c.statistic += controls;
    return c;
}

/// Yield stress: none at frictionless 0.6428; Herschel–Bulkley above jamming.
void yieldStress(const StudyData& s, std::vector<Claim>& out)
{
    bool seen = false;
    for (const FlowFit& f : s.flows) {
        const Measured& y = f.yieldStress;
        // A fit counts only with a shear-thinning exponent it determines: on a plateau the
        // optimiser can trade σ_0 against A γ̇^n and stop at a degenerate n (frictional 0.6623 of
        // the first claims study: n = 14 ± 6·10¹³, A = 3·10⁻⁶⁵).
        const Measured& n = f.exponent;
        const bool determined = std::isfinite(n.value) && std::isfinite(n.error) && n.value > 0.0 && n.value <= 2.0 && n.error < n.value;
        const bool ok = std::isfinite(y.value) && std::isfinite(y.error) && y.error > 0.0 && determined;
        const Plateau plateau = stressPlateau(s, f.friction, f.phi);
        if (f.friction == "frictionless" && f.phi == "0.6428") {
            seen = true;
            // The paper's evidence is the flow curve without a plateau and σ_xy relaxing to 0 after
            // the shear stops. We test the first; the second needs a relaxation run.
            Claim c{"frictionless φ = 0.6428 is \"not jammed under shear\": no yield stress",
                    "no plateau of σ_xy (and σ_xy → 0 after the shear stops: the next row)",
                    plateau.text + (ok ? "; Herschel-Bulkley σ_0 = " + withError(y) : ""), "frictionless φ = 0.6428, the three slowest rates",
                    "", "", NAN, ""};
            if (plateau.verdict.empty()) {
                c.verdict = "inconclusive";
                c.statistic = "the slope's 95% interval contains " + number(kPlateauSlope) + ": neither a plateau nor its absence";
            } else {
                c.pValue = oneSidedP((kPlateauSlope - plateau.slope.value) / plateau.slope.error);
                c.verdict = plateau.verdict == "no plateau" ? "reproduced" : "refuted";
                c.statistic = "the flow curve's slow end: " + plateau.verdict;
            }
            out.push_back(c);
            out.push_back(relaxationClaim(s, f.friction, f.phi));
        }
        if (std::stod(f.phi) >= 0.6623) {
            Claim c{"Herschel-Bulkley σ_xy = σ_0 + A γ̇^n above jamming", "a yield stress σ_0 > 0, seen as a plateau of σ_xy",
                    ok ? "σ_0 = " + withError(y) + ", A = " + withError(f.consistency) + ", n = " + withError(f.exponent)
                       : (std::isfinite(y.value) ? "a degenerate Herschel-Bulkley fit (σ_0 = " + withError(y) + ", n = " + withError(n) + "); "
                                                 : "no Herschel-Bulkley fit; ") + plateau.text,
                    "flow_curves, " + f.friction + " φ = " + f.phi, "", "", NAN, ""};
            if (ok) {
                const double t = y.value / y.error;
                c.pValue = gsl_cdf_tdist_P(t, degreesOfFreedom); // refuted if σ_0 is significantly below 0
                c.statistic = tText(t) + " of σ_0 against 0 (one-sided at 95%: t > " + number(tOneSided(), 3) + ", " + dofText() + ")";
                c.verdict = t > tOneSided() ? "reproduced" : (t < -tOneSided() ? "refuted" : "inconclusive");
            } else {
                // The paper's own criterion where the fit cannot separate σ_0 from A γ̇^n.
                c.statistic = std::string(std::isfinite(y.value) ? "the fit is degenerate (n not in (0, 2] or not determined)"
                                                                 : "the fit did not converge") +
                              " (σ_xy flatter than any power); the paper's criterion instead: ";
                if (plateau.verdict.empty()) {
                    c.verdict = "inconclusive";
                    c.statistic += "neither a plateau nor its absence";
                } else {
                    c.pValue = oneSidedP((plateau.slope.value - kPlateauSlope) / plateau.slope.error); // refuted: no plateau
                    c.verdict = plateau.verdict == "plateau" ? "reproduced" : "refuted";
                    c.statistic += plateau.verdict;
                }
            }
            out.push_back(c);
        }
    }
    if (!seen) out.push_back(missing("frictionless φ = 0.6428 has no yield stress", "no plateau of σ_xy", "no frictionless φ = 0.6428 fit"));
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
            "frictional φ = 0.6318 (" + rates + ")", "", "", NAN, ""};
    const double t = (slope.value - 1.0) / slope.error;
    c.pValue = oneSidedP(t); // refuted (a fluid) if the slope is significantly above 1
    c.statistic = "a fluid follows Bagnold, P ∝ γ̇² (slope 2); jammed, P stays finite (slope 0). " + tText(t) +
                  " against 1, one-sided (" + dofText() + "): jammed if below −" + number(tOneSided(), 3) + ", fluid if above";
    c.verdict = t < -tOneSided() ? "reproduced" : (t > tOneSided() ? "refuted" : "inconclusive");
    out.push_back(c);
}

void isfAgreement(const StudyData& s, std::vector<Claim>& out)
{
    const std::string claim = "the ISF route agrees with the Einstein route \"at long times\"";
    if (s.isf.empty()) {
        out.push_back(missing(claim, "T_eff(ISF) = T_eff(Einstein)", "no ISF run"));
        return;
    }
    const double gridDegreesOfFreedom = degreesOfFreedom;
    for (const IsfRun& r : s.isf) {
        // The ISF run's own errors: its time blocks, not the grid's fewest.
        degreesOfFreedom = r.errorBlocks - 1.0;
        Claim c{claim, "T_eff(ISF) = T_eff(Einstein)", "ISF " + withError(r.isfTemperature) + ", Einstein " + withError(r.einsteinTemperature),
                r.friction + " φ = " + r.phi + ", r = " + r.rate, "", "", NAN, ""};
        if (!resolved(r.isfTemperature) || !resolved(r.einsteinTemperature)) {
            c.verdict = "inconclusive";
            c.statistic = "one of the two not resolved (relative error above 50% or not positive)";
        } else {
            const double t = (r.isfTemperature.value - r.einsteinTemperature.value) /
                             std::hypot(r.isfTemperature.error, r.einsteinTemperature.error);
            c.pValue = twoSidedP(t);
            c.statistic = tText(t) + " of the difference (two-sided, 95%: " + tLimit() + ")";
            c.verdict = std::abs(t) <= tTwoSided() ? "reproduced" : "refuted";
        }
        out.push_back(c);
    }
    degreesOfFreedom = gridDegreesOfFreedom;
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
                "compare, emulsion r = " + e.rate, "", "", NAN, ""};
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

/// The range of the Einstein route's degrees of freedom over the grid points, "2-3".
std::string einsteinDofRange(const StudyData& s)
{
    int fewest = 1 << 20, most = 0;
    for (const GridPoint& p : s.grid) {
        fewest = std::min(fewest, p.errorBlocks - 1);
        most = std::max(most, p.errorBlocks - 1);
    }
    if (most == 0) return std::to_string(s.errorBlocks - 1);
    return fewest == most ? std::to_string(fewest) : std::to_string(fewest) + "-" + std::to_string(most);
}

/// The header's sentence on the block means behind the errors of T_K, σ_xy and P.
std::string blockCheck(const StudyData& s)
{
    int checked = 0, total = 0;
    std::string correlated;
    for (const GridPoint& p : s.grid) {
        ++total;
        checked += p.blocksChecked;
        for (const std::string& note : p.correlatedBlocks)
            correlated += (correlated.empty() ? "" : "; ") + pointName(p) + ", " + note;
    }
    if (checked == 0) return "The block means behind the errors of T_K, σ_xy and P were not checked for autocorrelation (the runs predate it).";
    return "The block means behind the errors of T_K, σ_xy and P were checked for autocorrelation at " + std::to_string(checked) + " of " +
           std::to_string(total) + " grid points (lag-1 r1 above " + number(kBlockCorrelationZ) +
           "/sqrt(n) counts, one-sided 95%; those errors are widened by sqrt((1 + r1)/(1 − r1)) before any test): " +
           (correlated.empty() ? std::string("none correlated.") : correlated + ". About 5% of the checks flag by chance.");
}

/// The header's sentence on the steady state of the grid's unperturbed runs.
std::string stationarityCheck(const StudyData& s)
{
    int checked = 0;
    for (const GridPoint& p : s.grid) checked += p.stationarity != "not checked";
    checked += static_cast<int>(s.notStationary.size());
    const int total = static_cast<int>(s.grid.size() + s.notStationary.size());
    if (checked == 0) return "The steady state of the unperturbed runs was not checked (the runs predate it).";
    std::string out = "The steady state after the discarded start-up was checked at " + std::to_string(checked) + " of " +
                      std::to_string(total) + " grid points (the first block mean of σ_xy, P and E against the others: more than " +
                      number(kDriftSigmas) + " standard errors and " + number(100 * kDriftFraction) + "% of the mean is a start-up not over): ";
    if (s.notStationary.empty()) return out + "all stationary.";
    out += std::to_string(s.notStationary.size()) + " not stationary, kept in runs.tsv and left out of every verdict: ";
    for (std::size_t k = 0; k < s.notStationary.size(); ++k)
        out += (k ? "; " : "") + pointName(s.notStationary[k]) + " " + s.notStationary[k].stationarity.substr(std::string("not stationary ").size());
    return out + ".";
}

/// The second damping model beside the scenes': T_K's exponent in each regime of the T_K claims
/// and over every rate, at both damping ratios.
void writeDampingTable(std::ostream& md, const StudyData& s)
{
    if (s.damping.empty()) return;
    md << "\n## The damping sensitivity of T_K\n\n"
       << "The unperturbed runs repeated at a second damping ratio ζ (all else equal); T_K's exponent d ln T_K / d ln γ̇ over the "
          "two fastest rates, all but the fastest, and all rates.\n\n"
       << "| friction | φ | regime | ζ = 0.2 | ζ second | second | change | t |\n|---|---|---|---|---|---|---|---|\n";
    std::vector<std::pair<std::string, std::string>> states;
    for (const DampingPoint& d : s.damping)
        if (std::find(states.begin(), states.end(), std::pair{d.friction, d.phi}) == states.end()) states.emplace_back(d.friction, d.phi);
    for (const auto& [friction, phi] : states) {
        for (const auto& [regime, name] : {std::pair{KineticRegime::kTop, "the two fastest rates"},
                                           std::pair{KineticRegime::kLow, "all but the fastest"},
                                           std::pair{KineticRegime::kAll, "all rates"}}) {
            const KineticExponent e = kineticExponent(s, friction, phi, regime);
            if (!std::isfinite(e.scene.value) || !std::isfinite(e.second.value)) continue;
            const double d = e.second.value - e.scene.value, err = std::hypot(e.scene.error, e.second.error);
            md << "| " << friction << " | " << phi << " | " << name << " (" << e.rates << ") | " << withError(e.scene.value, e.scene.error)
               << " | " << e.zeta << " | " << withError(e.second.value, e.second.error) << " | " << withError(d, err) << " | "
               << number(d / err, 2) << " |\n";
        }
    }
}

/// χ_z by the two protocols where both ran: the permanent probe of the grid (its linear probe runs'
/// mean) and the switch-on replicas of the ISF run at the same point (independent realisations,
/// the force switched on at each origin). Equal within errors unless the probe changes the state.
void writeMobilityProtocols(std::ostream& md, const StudyData& s)
{
    std::string rows;
    for (const IsfRun& r : s.isf) {
        const GridPoint* p = nullptr;
        for (const GridPoint& q : s.grid)
            if (q.friction == r.friction && q.phi == r.phi && q.rate == r.rate) p = &q;
        if (!p || !std::isfinite(r.switchOnMobility.value)) continue;
        const double d = r.switchOnMobility.value - p->mobility.value, err = std::hypot(r.switchOnMobility.error, p->mobility.error);
        rows += "| " + r.friction + " | " + r.phi + " | " + r.rate + " | " + withError(p->mobility) + " (" + std::to_string(p->linearProbes) +
                " runs) | " + withError(r.switchOnMobility) + " | " + withError(ratioOf(r.switchOnMobility, p->mobility)) + " | " +
                number(d / err, 2) + (subDiffusive(*p) ? " (grid point sub-diffusive)" : "") + " |\n";
    }
    if (rows.empty()) return;
    md << "\n## The mobility by two protocols\n\n"
       << "χ_z (all particles) from the permanent probe of the grid (the mean over its probe runs in linear response) and from the "
          "switch-on realisations of the ISF run at the same point; t of their difference.\n\n"
       << "| friction | φ | r | permanent probe [s/kg] | switch-on [s/kg] | ratio | t |\n|---|---|---|---|---|---|---|\n"
       << rows;
}

} // namespace

void adjustForMultipleTests(std::vector<Claim>& claims)
{
    std::vector<Claim*> tested;
    for (Claim& c : claims)
        if (std::isfinite(c.pValue)) tested.push_back(&c);
        else c.adjusted = c.verdict;
    std::sort(tested.begin(), tested.end(), [](const Claim* a, const Claim* b) { return a->pValue < b->pValue; });
    const std::size_t m = tested.size();
    bool rejecting = true;
    for (std::size_t k = 0; k < m; ++k) {
        Claim& c = *tested[k];
        rejecting = rejecting && c.pValue <= kAlpha / static_cast<double>(m - k);
        if (c.verdict == "refuted") c.adjusted = rejecting ? "refuted" : "not refuted after Holm";
        else c.adjusted = c.verdict;
    }
}

std::vector<Claim> evaluateClaims(const StudyData& study)
{
    std::vector<Claim> out;
    degreesOfFreedom = study.errorBlocks - 1.0; // the Einstein route
    rateIndependence(study, out);
    zerothLaw(study, out);
    speciesRatio(study, out, "D_s/D_l ≈ 1.23", "1.233 (frictional φ = 0.7251, γ̇ = 1e-2)", 1.233, "frictional", "0.7251", true,
                 &GridPoint::diffusionSmall, &GridPoint::diffusionLarge, false);
    speciesRatio(study, out, "χ_s/χ_l ≈ 1.27", "1.27 (frictionless φ = 0.6104, γ̇ = 5e-6)", 1.27, "frictionless", "0.6104", false,
                 &GridPoint::mobilitySmall, &GridPoint::mobilityLarge, true);
    reducedDiffusion(study, out);
    degreesOfFreedom = kObservableBlocks - 1.0; // block averages of T_K, σ_xy, P
    kineticExponents(study, out);
    viscosityTrend(study, out);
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
    adjustForMultipleTests(out);
    return out;
}

void writeClaimsMarkdown(const std::vector<Claim>& claims, const StudyData& study, const std::string& studyName, const std::string& path)
{
    std::ofstream md(path);
    if (!md) throw core::InputError("cannot write '" + path + "'");
    std::map<std::string, int> count, adjusted;
    int tested = 0;
    for (const Claim& c : claims) {
        ++count[c.verdict.substr(0, c.verdict.find(' '))];
        ++adjusted[c.adjusted];
        if (std::isfinite(c.pValue)) ++tested;
    }
    md << "# What the paper claims and what we find (study `" << studyName << "`)\n\n"
       << "Written by study_report from the study's result files. Errors are standard errors; every verdict is a test at "
          "95% confidence, named in its row, against Student's t with the degrees of freedom of the runs it rests on: for "
          "D_z, χ_z and T_eff the fewest time blocks behind their errors less one ("
       << einsteinDofRange(study)
       << " here; 8 blocks, shear_md's most, where the runs do not record error_blocks), the ISF run's own, and "
       << kObservableBlocks - 1 << " for the block averages of T_K, σ_xy and P; a number with a relative error above 50% decides nothing (inconclusive). "
          "A probe run counts only in linear response: D_z under the probe within "
       << static_cast<int>(100 * kLinearTolerance)
       << "% of D_z without it (the same seed), known to better than that; and a grid point counts only where D_z is a "
          "long-time slope: MSD_z at the fit window's start at least "
       << kDiffusiveMsd << " d_L² and D_z within " << static_cast<int>(100 * kWindowTolerance)
       << "% of its value from a window reaching back to half that start (runs that predate this check: not checked, "
          "counted). The table below the claims lists every probe run and both checks. Rates are the paper's r read as I = 10 r (physics.md §1.5a); each row names the rates its "
          "fit spans.\n\n"
       << blockCheck(study) << " " << stationarityCheck(study) << "\n\n"
       << "Verdicts: " << count["reproduced"] << " reproduced, " << count["refuted"] << " refuted, " << count["inconclusive"]
       << " inconclusive" << (count["not"] ? ", " + std::to_string(count["not"]) + " not applicable" : std::string()) << ". " << tested << " rows carry a test: at 95% each, about " << number(kAlpha * tested, 2)
       << " false refutations are expected by chance if every claim were true. After Holm's correction over those " << tested
       << " tests: " << adjusted["refuted"] << " refuted.\n\n"
       << "| claim | paper | ours | runs | verdict | after Holm | statistic |\n|---|---|---|---|---|---|---|\n";
    // A '|' inside a cell (|z|) would end it.
    const auto cell = [](std::string text) {
        for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
        return text;
    };
    for (const Claim& c : claims)
        md << "| " << cell(c.claim) << " | " << cell(c.paper) << " | " << cell(c.ours) << " | " << cell(c.runs) << " | **"
           << cell(c.verdict) << "** | " << cell(c.adjusted) << " | " << cell(c.statistic) << " |\n";
    // Every probe run with its check: a run that fails it is kept here with the reason and enters no verdict.
    md << "\n## The probe runs and their linear-response check\n\n"
       << "I = 10 r is the nominal inertial number; I measured uses the sheared pressure of the unperturbed run.\n\n"
       << "| friction | φ | r | I = 10 r | I measured | D_z(0) | f [P d_L²] | seed | D_z(f)/D_z(0) | used |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const GridPoint& p : study.grid)
        for (const ProbeRun& q : p.probes)
            md << "| " << p.friction << " | " << p.phi << " | " << p.rate << " | " << number(10.0 * std::stod(p.rate), 2) << " | "
               << withError(p.inertialNumber) << " | " << p.regime << " | " << q.force << " | " << q.seed << " | " << withError(q.diffusionRatio) << " | "
               << (q.status != "linear" ? "no: " + q.status : subDiffusive(p) ? std::string("no: D_z(0) sub-diffusive") : std::string("yes"))
               << " |\n";
    writeDampingTable(md, study);
    writeMobilityProtocols(md, study);
    if (!study.relaxations.empty()) {
        md << "\n## The relaxation after the shear stops\n\n"
           << "Sheared at the rate given past the start-up, then the shear stopped (the affine flow off, the peculiar velocities "
              "kept) and the packing relaxed at fixed volume with the preparation's drag to a stationary state.\n\n"
           << "| friction | φ | r | packing (seed) | sheared σ_xy [Pa] | sheared P [Pa] | relaxed σ_xy [Pa] | relaxed P [Pa] | unjammed | stationary | time [s] |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const Relaxation& x : study.relaxations)
            md << "| " << x.friction << " | " << x.phi << " | " << x.rate << " | " << x.seed << " | " << withError(x.shearedStress) << " | "
               << withError(x.shearedPressure) << " | " << number(x.relaxedStress.value) << " | " << number(x.relaxedPressure.value)
               << " | " << (x.unjammed ? "yes" : "no") << " | " << (x.converged ? "yes" : "no") << " | " << number(x.time, 3) << " |\n";
    }
}

} // namespace study
