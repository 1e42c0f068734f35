// SPDX-License-Identifier: MIT
/// The ergodicity test across shear rates.
#include "rates.hpp"

#include "report_format.hpp"

#include "core/io/h5_file.hpp"
#include "core/observe/linear_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace compare {

namespace {

RateTrend trendOf(const std::vector<RateRow>& rows, double (*value)(const RateRow&), double (*error)(const RateRow&))
{
    RateTrend t;
    std::vector<double> x, y, s;
    for (const RateRow& r : rows) {
        const double v = value(r), e = error(r);
        if (!(v > 0.0) || !(e > 0.0) || !std::isfinite(v) || !std::isfinite(e)) continue;
        x.push_back(std::log(r.shearRate));
        y.push_back(std::log(v));
        s.push_back(e / v);
    }
    t.points = static_cast<Index>(x.size());
    if (x.size() < 3) {
        t.slope = t.slopeError = std::nan("");
        return t;
    }
    const auto f = core::observe::fitLine(Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Index>(x.size())),
                                          Eigen::Map<Eigen::VectorXd>(y.data(), static_cast<Index>(y.size())),
                                          Eigen::Map<Eigen::VectorXd>(s.data(), static_cast<Index>(s.size())), -1e300, 1e300);
    t.slope = f.slope;
    t.slopeError = f.slopeError;
    return t;
}

} // namespace

RateStudy studyRates(const std::vector<std::string>& shearPaths, const std::vector<AnnealInput>& ensemble, const ComparisonSettings& settings)
{
    RateStudy out;
    for (const std::string& p : shearPaths) {
        std::vector<ShearInput> shear{readShear(p, EnergyKind::Inherent)};
        const Comparison c = compareSides(shear, ensemble, settings);
        RateRow r;
        r.path = p;
        r.shearRate = c.shear.front().shearRate;
        const core::io::H5File f = core::io::H5File::openReadOnly(p);
        r.inertialNumber = f.hasObject("/results/inertial_number") ? f.readDoubles("/results/inertial_number").values.front() : std::nan("");
        r.strain = c.shear.front().time.empty() ? std::nan("") : r.shearRate * (c.shear.front().time.back() - c.shear.front().time.front());
        r.effectiveTemperature = c.effectiveTemperature;
        r.effectiveTemperatureError = c.effectiveTemperatureError;
        r.inherentEnergy = c.distribution.mean;
        r.inherentEnergyError = c.distribution.meanError;
        r.inherentCompactivity = c.compactivity.value;
        r.inherentCompactivityError = c.compactivity.standardError;
        r.inherentRatio = c.ratio;
        r.inherentVerdict = c.verdict.outcome;
        out.rows.push_back(r);
    }
    std::sort(out.rows.begin(), out.rows.end(), [](const RateRow& a, const RateRow& b) { return a.shearRate < b.shearRate; });
    out.effectiveTemperature = trendOf(out.rows, [](const RateRow& r) { return r.effectiveTemperature; },
                                       [](const RateRow& r) { return r.effectiveTemperatureError; });
    out.inherentRatio = trendOf(out.rows, [](const RateRow& r) { return r.inherentRatio.value; }, [](const RateRow& r) { return r.inherentRatio.standardError; });
    return out;
}

std::string ratesText(const RateStudy& r, const FlatMeasureAnalysis* flat, bool html)
{
    std::ostringstream o;
    o << std::setprecision(4);
    o << (html ? "<h2>Shear rate: toward gentle shear</h2>\n" : "## Shear rate: toward gentle shear\n\n");
    const RateRow& slow = r.rows.front();
    std::ostringstream p;
    p << "The paper's claim is for gentle shear, γ̇ → 0. The same ensemble against shear runs at " << r.rows.size()
      << " rates: d ln T_eff/d ln γ̇ = " << withError(r.effectiveTemperature.slope, r.effectiveTemperature.slopeError)
      << " (0: T_eff independent of the rate) and d ln(X_IS/T_eff)/d ln γ̇ = " << withError(r.inherentRatio.slope, r.inherentRatio.slopeError)
      << ". At the slowest rate (I = " << show(slow.inertialNumber, 3) << "), X_IS/T_eff = "
      << withError(slow.inherentRatio.value, slow.inherentRatio.standardError) << ", " << slow.inherentVerdict << " at 95%.";
    if (flat) p << (flat->estimate.determined ? " The flat measure's X_E/T_eff at each rate is in the table." : " The flat measure's X_E is not determined, at any rate.");
    o << (html ? "<p>" + p.str() + "</p>\n" : p.str() + "\n\n");
    Table t({"I", "γ̇ [1/s]", "strain", "T_eff [J]", "⟨E_IS⟩_shear [J]", "X_IS [J]", "X_IS/T_eff", "verdict (X_IS)", "X_E/T_eff (flat)"});
    for (const RateRow& x : r.rows) {
        std::string flatRatio = "not determined";
        if (flat && flat->estimate.determined) {
            const Ratio q = compactivityOverEffectiveTemperature(flat->estimate.compactivity.value, flat->estimate.compactivity.error,
                                                                 x.effectiveTemperature, x.effectiveTemperatureError);
            flatRatio = withError(q.value, q.standardError);
        }
        t.add({show(x.inertialNumber, 3), show(x.shearRate, 4), show(x.strain, 3), withError(x.effectiveTemperature, x.effectiveTemperatureError),
               withError(x.inherentEnergy, x.inherentEnergyError), withError(x.inherentCompactivity, x.inherentCompactivityError),
               withError(x.inherentRatio.value, x.inherentRatio.standardError), x.inherentVerdict, flatRatio});
    }
    o << t.text(html);
    return o.str();
}

void writeRatesJson(std::ostream& j, const RateStudy& r)
{
    j << "  \"rates\": {\"dlnTeff_dlnrate\": " << number(r.effectiveTemperature.slope) << ", \"dlnTeff_dlnrate_err\": "
      << number(r.effectiveTemperature.slopeError) << ", \"dln_ratio_dlnrate\": " << number(r.inherentRatio.slope)
      << ", \"dln_ratio_dlnrate_err\": " << number(r.inherentRatio.slopeError) << ", \"rows\": [";
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
        const RateRow& x = r.rows[k];
        j << (k ? ", " : "") << "{\"file\": " << quoted(x.path) << ", \"shear_rate\": " << number(x.shearRate) << ", \"inertial_number\": "
          << number(x.inertialNumber) << ", \"strain\": " << number(x.strain) << ", \"T_eff\": " << number(x.effectiveTemperature)
          << ", \"T_eff_err\": " << number(x.effectiveTemperatureError) << ", \"E_IS\": " << number(x.inherentEnergy) << ", \"E_IS_err\": "
          << number(x.inherentEnergyError) << ", \"X_IS\": " << number(x.inherentCompactivity) << ", \"X_IS_err\": "
          << number(x.inherentCompactivityError) << ", \"ratio_IS\": " << number(x.inherentRatio.value) << ", \"ratio_IS_err\": "
          << number(x.inherentRatio.standardError) << ", \"verdict_IS\": " << quoted(x.inherentVerdict) << "}";
    }
    j << "]},\n";
}

} // namespace compare
