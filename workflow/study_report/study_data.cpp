// SPDX-License-Identifier: MIT
/// Gathering the study's numbers from its result files into figures' data and the table.
#include "study_data.hpp"

#include "core/types.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <tuple>

namespace study {

namespace {

/// Inverse-variance mean of independent estimates; entries without a finite positive error are
/// left out (a run too short for block errors), NaN when none is left.
Measured weightedMean(const std::vector<Measured>& estimates)
{
    double weights = 0.0, sum = 0.0;
    for (const Measured& m : estimates)
        if (std::isfinite(m.value) && std::isfinite(m.error) && m.error > 0.0) {
            weights += 1.0 / (m.error * m.error);
            sum += m.value / (m.error * m.error);
        }
    Measured mean;
    mean.value = weights > 0.0 ? sum / weights : NAN;
    mean.error = weights > 0.0 ? 1.0 / std::sqrt(weights) : NAN;
    mean.unit = estimates.empty() ? "" : estimates.front().unit;
    mean.source = "inverse-variance mean of " + std::to_string(estimates.size()) + " runs";
    return mean;
}

/// A number of compare's summary.json (null -> NaN). The file is compare's own flat layout.
double jsonNumber(const std::string& json, const std::string& key, const std::string& file)
{
    const std::regex pattern("\"" + key + "\": (null|[-+0-9.eE]+)");
    std::smatch match;
    if (!std::regex_search(json, match, pattern)) throw core::InputError("'" + file + "' has no number \"" + key + "\"");
    return match[1] == "null" ? NAN : std::stod(match[1]);
}

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw core::InputError("cannot read '" + path + "'");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void addRow(StudyData& s, const std::string& quantity, const std::string& friction, const std::string& phi,
            const std::string& rate, const std::string& species, const Measured& m)
{
    s.table.push_back({quantity, friction, phi, rate, species, m});
}

/// /results/<name> of a shear run, its error widened where its block means are correlated
/// (/results/<name>_block_lag1; runs that predate it are taken as they are); `notes` gets why.
Measured checkedBlockAverage(const ResultFile& f, const std::string& name, const std::string& label, std::vector<std::string>& notes)
{
    const Measured m = f.scalar("/results/" + name);
    const std::string lag1 = "/results/" + name + "_block_lag1";
    if (!f.has(lag1)) return m;
    std::string note;
    const Measured widened = widenForCorrelatedBlocks(m, f.scalar(lag1), note);
    if (!note.empty()) notes.push_back(name + " (" + label + "): " + note);
    return widened;
}

} // namespace

StudyData gatherStudy(const std::vector<ManifestEntry>& manifest, const std::string& parametricPath, const Summary* summary)
{
    StudyData s;
    const auto open = [&](const std::string& path) { return summary ? ResultFile(path, *summary) : ResultFile(path); };
    // Grid: the unperturbed runs (F0) give D_z, sigma_xy, T_K; each probe force its own chi_z,
    // T_eff. Several seeds of a point are pooled by inverse-variance weights.
    using Key = std::tuple<std::string, std::string, std::string>;
    struct Probe {
        std::string force, seed;
        Measured diffusion, mobility, temperature, mobilityLarge, mobilitySmall, temperatureLarge, temperatureSmall;
        int errorBlocks = 8;
    };
    struct Runs {
        std::vector<Measured> rate, diffusion, stress, large, small, all, inertial;
        std::vector<std::string> correlated; ///< block means found correlated (seed, observable, r1)
        int errorBlocks = 0;                 ///< the fewest error_blocks (>= 2) of its runs; 0: none recorded
        bool blocksChecked = false;
        std::vector<Measured> pressure, diffusionLarge, diffusionSmall;
        std::map<std::string, Measured> unperturbedDiffusion; ///< D_z of F0 by seed
        std::vector<std::string> regimes;                      ///< diffusiveRegime of each F0
        std::vector<std::string> stationarities;               ///< stationarity of each F0
        std::vector<Probe> probes;
        double largeDiameter = 0.0;
    };
    std::map<Key, Runs> runs;
    std::vector<Key> order;
    bool sawBlocks = false;
    for (const ManifestEntry& e : manifest) {
        if (e.kind != "shear") continue;
        const Key key{e.friction, e.phi, e.rate};
        const ResultFile f = open(e.path);
        // Runs too short for two blocks (0: fit errors only) have no error to test with; the rest
        // set the degrees of freedom of every test.
        if (f.has("/results/all/error_blocks")) {
            const int blocks = static_cast<int>(f.scalar("/results/all/error_blocks").value);
            if (blocks >= 2 && (!sawBlocks || blocks < s.errorBlocks)) s.errorBlocks = blocks;
            sawBlocks = sawBlocks || blocks >= 2;
        }
        if (!runs.count(key)) order.push_back(key);
        Runs& r = runs[key];
        if (f.has("/results/all/error_blocks")) {
            const int blocks = static_cast<int>(f.scalar("/results/all/error_blocks").value);
            if (blocks >= 2 && (r.errorBlocks == 0 || blocks < r.errorBlocks)) r.errorBlocks = blocks;
        }
        const std::string label = " (seed " + e.seed + ")";
        if (std::stod(e.force) == 0.0) {
            r.blocksChecked = f.has("/results/sigma_xy_block_lag1");
            const auto blockAverage = [&](const std::string& name) {
                return checkedBlockAverage(f, name, "seed " + e.seed, r.correlated);
            };
            r.rate.push_back(f.scalar("/results/shear_rate"));
            r.diffusion.push_back(f.scalar("/results/all/D_z"));
            r.unperturbedDiffusion[e.seed] = r.diffusion.back();
            r.stress.push_back(blockAverage("sigma_xy"));
            r.large.push_back(blockAverage("large/T_K"));
            r.small.push_back(blockAverage("small/T_K"));
            r.all.push_back(blockAverage("all/T_K"));
            r.pressure.push_back(blockAverage("pressure"));
            r.inertial.push_back(f.scalar("/results/inertial_number"));
            r.diffusionLarge.push_back(f.scalar("/results/large/D_z"));
            r.diffusionSmall.push_back(f.scalar("/results/small/D_z"));
            r.largeDiameter = 2.0 * f.configuration("particles", "large-radius");
            const auto optional = [&](const std::string& name) { return f.has(name) ? f.scalar(name) : Measured{NAN, NAN, "", ""}; };
            std::vector<DriftCheck> drifts;
            for (const char* name : {"sigma_xy", "pressure", "energy"})
                drifts.push_back({name, f.scalar(std::string("/results/") + name),
                                  optional(std::string("/results/") + name + "_first_block_deviation")});
            r.stationarities.push_back(stationarity(drifts));
            r.regimes.push_back(diffusiveRegime(optional("/results/all/msd_z_fit_start"), r.largeDiameter, r.diffusion.back(),
                                                optional("/results/all/D_z_wide_window")));
            addRow(s, "D_z" + label, e.friction, e.phi, e.rate, "all", r.diffusion.back());
            addRow(s, "sigma_xy" + label, e.friction, e.phi, e.rate, "all", r.stress.back());
            addRow(s, "T_K" + label, e.friction, e.phi, e.rate, "large", r.large.back());
            addRow(s, "T_K" + label, e.friction, e.phi, e.rate, "small", r.small.back());
        } else {
            r.probes.push_back({e.force, e.seed, f.scalar("/results/all/D_z"), f.scalar("/results/all/chi_z"),
                                f.scalar("/results/all/T_eff"), f.scalar("/results/large/chi_z"), f.scalar("/results/small/chi_z"),
                                f.scalar("/results/large/T_eff"), f.scalar("/results/small/T_eff")});
            if (f.has("/results/all/error_blocks") && f.scalar("/results/all/error_blocks").value >= 2)
                r.probes.back().errorBlocks = static_cast<int>(f.scalar("/results/all/error_blocks").value);
            addRow(s, "chi_z (f = " + e.force + " P d_L^2)" + label, e.friction, e.phi, e.rate, "all", r.probes.back().mobility);
            addRow(s, "T_eff (f = " + e.force + " P d_L^2)" + label, e.friction, e.phi, e.rate, "all", r.probes.back().temperature);
        }
    }
    // One seed: the run's own numbers; several: their inverse-variance mean.
    const auto pooled = [](const std::vector<Measured>& m) { return m.size() == 1 ? m.front() : weightedMean(m); };
    for (const Key& key : order) {
        const Runs& r = runs[key];
        if (r.rate.empty())
            throw core::InputError("no unperturbed run (F0) for " + std::get<0>(key) + " phi = " + std::get<1>(key) + " r = " + std::get<2>(key));
        GridPoint p;
        std::tie(p.friction, p.phi, p.rate) = key;
        // the rate has no statistical error (set by I and each packing's P): a plain mean
        p.shearRate = r.rate.front();
        p.shearRate.value = 0.0;
        for (const Measured& m : r.rate) p.shearRate.value += m.value / static_cast<double>(r.rate.size());
        p.diffusion = pooled(r.diffusion);
        p.stress = pooled(r.stress);
        p.kineticLarge = pooled(r.large);
        p.kineticSmall = pooled(r.small);
        p.kineticAll = pooled(r.all);
        p.pressure = pooled(r.pressure);
        p.inertialNumber = pooled(r.inertial);
        p.diffusionLarge = pooled(r.diffusionLarge);
        p.diffusionSmall = pooled(r.diffusionSmall);
        p.largeDiameter = r.largeDiameter;
        p.correlatedBlocks = r.correlated;
        if (r.errorBlocks >= 2) p.errorBlocks = r.errorBlocks;
        p.blocksChecked = r.blocksChecked;
        // The worst seed decides: one sub-diffusive run makes the pooled D_z a mix of regimes.
        for (const std::string& regime : r.regimes)
            if (regime != "not checked" && (p.regime == "not checked" || p.regime == "diffusive")) p.regime = regime;
        for (const std::string& state : r.stationarities)
            if (state != "not checked" && (p.stationarity == "not checked" || p.stationarity == "stationary")) p.stationarity = state;
        // Only probe runs in linear response give a mobility: a probe that changes the unperturbed
        // dynamics measures a non-linear response, whatever its error bar.
        std::vector<Measured> mobility, temperature, mobilityLarge, mobilitySmall, temperatureLarge, temperatureSmall;
        for (const Probe& q : r.probes) {
            const auto unperturbed = r.unperturbedDiffusion.find(q.seed);
            ProbeRun run{q.force, q.seed, {}, "", q.temperatureLarge, q.temperatureSmall, q.errorBlocks};
            run.diffusionRatio = unperturbed == r.unperturbedDiffusion.end() ? Measured{NAN, NAN, "1", ""}
                                                                             : ratioOf(q.diffusion, unperturbed->second);
            run.status = linearResponse(run.diffusionRatio);
            addRow(s, "D_z(f)/D_z(0) (f = " + q.force + " P d_L^2, seed " + q.seed + "): " + run.status, p.friction, p.phi, p.rate,
                   "all", run.diffusionRatio);
            p.probes.push_back(run);
            if (run.status != "linear") continue;
            ++p.linearProbes;
            mobility.push_back(q.mobility);
            temperature.push_back(q.temperature);
            mobilityLarge.push_back(q.mobilityLarge);
            mobilitySmall.push_back(q.mobilitySmall);
            temperatureLarge.push_back(q.temperatureLarge);
            temperatureSmall.push_back(q.temperatureSmall);
        }
        p.mobility = weightedMean(mobility);
        p.effective = weightedMean(temperature);
        p.mobilityLarge = weightedMean(mobilityLarge);
        p.mobilitySmall = weightedMean(mobilitySmall);
        p.effectiveLarge = weightedMean(temperatureLarge);
        p.effectiveSmall = weightedMean(temperatureSmall);
        if (r.rate.size() > 1) {
            addRow(s, "D_z (mean over seeds)", p.friction, p.phi, p.rate, "all", p.diffusion);
            addRow(s, "sigma_xy (mean over seeds)", p.friction, p.phi, p.rate, "all", p.stress);
        }
        // Without a probe run in linear response there is no mean (claims.md lists why).
        if (p.linearProbes > 0 && std::isfinite(p.mobility.value) && std::isfinite(p.effective.value)) {
            addRow(s, "chi_z (mean over the linear probe runs)", p.friction, p.phi, p.rate, "all", p.mobility);
            addRow(s, "T_eff (mean over the linear probe runs)", p.friction, p.phi, p.rate, "all", p.effective);
        }
        if (p.stationarity.rfind("not stationary", 0) == 0) s.notStationary.push_back(p);
        else s.grid.push_back(p);
    }

    for (const ManifestEntry& e : manifest) {
        if (e.kind == "flow") {
            const ResultFile f = open(e.path);
            FlowFit fit{e.friction, e.phi, f.scalar("/fits/herschel_bulkley/sigma_0"), f.scalar("/fits/herschel_bulkley/A"),
                        f.scalar("/fits/herschel_bulkley/n"), f.scalar("/fits/eta_over_sqrt_TK/exponent"),
                        f.scalar("/fits/T_K/exponent")};
            addRow(s, "Herschel-Bulkley sigma_0", e.friction, e.phi, "all", "all", fit.yieldStress);
            addRow(s, "Herschel-Bulkley A", e.friction, e.phi, "all", "all", fit.consistency);
            addRow(s, "Herschel-Bulkley n", e.friction, e.phi, "all", "all", fit.exponent);
            addRow(s, "exponent of eta/T_K^(1/2) (-alpha)", e.friction, e.phi, "all", "all", fit.viscosityExponent);
            addRow(s, "exponent of T_K", e.friction, e.phi, "all", "all", fit.kineticExponent);
            s.flows.push_back(fit);
        } else if (e.kind == "scan" && !summary) { // its curves are not in a summary
            const ResultFile f = open(e.path);
            Scan scan{e.friction, e.phi, e.rate, e.path, f.values("/linear_response/mobility/force"),
                      f.values("/linear_response/mobility/response"), f.values("/linear_response/mobility/response_err"),
                      f.values("/linear_response/mobility/accepted"), {}};
            const std::vector<double> flat = f.values("/linear_response/mobility/response_curves");
            const std::size_t lags = flat.size() / scan.force.size();
            for (std::size_t i = 0; i < scan.force.size(); ++i)
                scan.curves.emplace_back(flat.begin() + static_cast<long>(i * lags), flat.begin() + static_cast<long>((i + 1) * lags));
            addRow(s, "largest linear force of the scan", e.friction, e.phi, e.rate, "all",
                   f.scalar("/results/linear_response/mobility_largest_linear_force"));
            s.scans.push_back(scan);
        } else if (e.kind == "isf") {
            const ResultFile f = open(e.path);
            const auto curve = [&](const char* name) { return summary ? std::vector<double>{} : f.values(name); };
            IsfRun run{e.friction, e.phi, e.rate, e.path, curve("/curves/all/fs_k"), curve("/curves/all/chi_k"),
                       curve("/curves/all/chi_k_err"), f.scalar("/results/all/T_eff_isf"),
                       f.scalar("/results/all/T_eff_switch_on"),
                       f.has("/results/all/chi_z_switch_on") ? f.scalar("/results/all/chi_z_switch_on") : Measured{NAN, NAN, "s kg-1", ""}};
            if (f.has("/results/all/error_blocks") && f.scalar("/results/all/error_blocks").value >= 2)
                run.errorBlocks = static_cast<int>(f.scalar("/results/all/error_blocks").value);
            addRow(s, "T_eff ISF route", e.friction, e.phi, e.rate, "all", run.isfTemperature);
            addRow(s, "T_eff Einstein switch-on", e.friction, e.phi, e.rate, "all", run.einsteinTemperature);
            for (const char* species : {"large", "small"}) {
                addRow(s, "T_eff ISF route", e.friction, e.phi, e.rate, species,
                       f.scalar(std::string("/results/") + species + "/T_eff_isf"));
            }
            s.isf.push_back(run);
        } else if (e.kind == "damping") {
            const ResultFile f = open(e.path);
            std::vector<std::string> notes;
            DampingPoint d{e.friction, e.phi, e.rate, e.force, f.scalar("/results/shear_rate"),
                           checkedBlockAverage(f, "all/T_K", "damping " + e.force + ", seed " + e.seed, notes)};
            addRow(s, "T_K (damping ratio " + e.force + ", seed " + e.seed + ")", e.friction, e.phi, e.rate, "all", d.kineticAll);
            s.damping.push_back(d);
        } else if (e.kind == "relax") {
            const ResultFile f = open(e.path);
            Relaxation x{e.friction, e.phi, e.rate, f.scalar("/results/sigma_xy"), f.scalar("/results/pressure"),
                         f.scalar("/results/relaxed/shear_stress"), f.scalar("/results/relaxed/pressure"),
                         f.scalar("/results/relaxed/unjammed").value != 0.0, f.scalar("/results/relaxed/converged").value != 0.0,
                         f.scalar("/results/relaxed/time").value, e.seed};
            const std::string label = " (seed " + e.seed + ")";
            addRow(s, "sigma_xy sheared, before the relaxation" + label, e.friction, e.phi, e.rate, "all", x.shearedStress);
            addRow(s, "sigma_xy after the shear stops (relaxed)" + label, e.friction, e.phi, e.rate, "all", x.relaxedStress);
            addRow(s, "P after the shear stops (relaxed)" + label, e.friction, e.phi, e.rate, "all", x.relaxedPressure);
            s.relaxations.push_back(x);
        } else if (e.kind == "compare") {
            // the compare directory and, in `force`'s place, nothing: the shear run is the emulsion row
            Ergodicity erg;
            erg.rate = e.rate;
            erg.directory = e.path;
            if (summary) {
                const ResultFile f = open(e.path);
                erg.compactivity = f.scalar("X_E");
                erg.effective = f.scalar("T_eff");
                erg.ratio = f.scalar("ratio");
                const auto word = [&](const char* name) {
                    const Summary::Entry* entry = summary->find(e.path, name);
                    return entry ? entry->value : std::string();
                };
                erg.verdict = word("verdict");
                erg.convergence = word("convergence");
                addRow(s, "X_E (compactivity)", "frictionless", "0.66 (N = 200)", e.rate, "all", erg.compactivity);
                addRow(s, "T_eff (ergodicity shear run)", "frictionless", "0.66 (N = 200)", e.rate, "all", erg.effective);
                addRow(s, "X_E/T_eff", "frictionless", "0.66 (N = 200)", e.rate, "all", erg.ratio);
                s.ergodicity.push_back(erg);
                continue;
            }
            const std::string json = readText(e.path + "/summary.json");
            const std::string file = e.path + "/summary.json";
            erg.compactivity = {jsonNumber(json, "X_E", file), jsonNumber(json, "X_E_err", file), "J", file + ":X_E"};
            erg.effective = {jsonNumber(json, "T_eff", file), jsonNumber(json, "T_eff_err", file), "J", file + ":T_eff"};
            erg.ratio = {jsonNumber(json, "ratio", file), jsonNumber(json, "ratio_err", file), "1", file + ":ratio"};
            std::smatch verdict;
            if (std::regex_search(json, verdict, std::regex("\"verdict\": \"([a-z]+)\""))) erg.verdict = verdict[1];
            if (std::regex_search(json, verdict, std::regex("\"convergence\": \\{\\s*\"verdict\": \"([a-z ]+)\"")))
                erg.convergence = verdict[1];
            const std::regex prefix("\\{\"fraction\": [-+0-9.eE]+, \"time\": ([-+0-9.eE]+), \"X_E_err\": (null|[-+0-9.eE]+)\\}");
            for (std::sregex_iterator it(json.begin(), json.end(), prefix), end; it != end; ++it) {
                erg.xeTime.push_back(std::stod((*it)[1]));
                erg.xeRelativeError.push_back((*it)[2] == "null" ? NAN : std::stod((*it)[2]) / erg.compactivity.value);
            }
            addRow(s, "X_E (compactivity)", "frictionless", "0.66 (N = 200)", e.rate, "all", erg.compactivity);
            addRow(s, "T_eff (ergodicity shear run)", "frictionless", "0.66 (N = 200)", e.rate, "all", erg.effective);
            addRow(s, "X_E/T_eff", "frictionless", "0.66 (N = 200)", e.rate, "all", erg.ratio);
            s.ergodicity.push_back(erg);
        }
    }
    // A summary holds the numbers, not the curves of the figures: the gathering ends here.
    if (summary) return s;
    // The ergodicity runs' T_eff error against simulated time (shear_md's prefixes).
    for (const ManifestEntry& e : manifest) {
        if (e.kind != "emulsion") continue;
        for (Ergodicity& erg : s.ergodicity) {
            if (erg.rate != e.rate) continue;
            erg.shearPath = e.path;
            const ResultFile f = open(e.path);
            erg.teffTime = f.values("/results/error_vs_time/time");
            const std::vector<double> value = f.values("/results/error_vs_time/T_eff"), error = f.values("/results/error_vs_time/T_eff_err");
            for (std::size_t i = 0; i < value.size(); ++i) erg.teffRelativeError.push_back(error[i] / value[i]);
        }
    }

    const ResultFile f(parametricPath);
    s.parametric = {parametricPath, f.configuration("measure", "probe-force"), f.values("/curves/large/msd_z"),
                    f.values("/curves/large/ad_z"), f.values("/curves/small/msd_z"), f.values("/curves/small/ad_z"),
                    f.scalar("/results/large/T_eff_parametric"), f.scalar("/results/small/T_eff_parametric")};
    if (!(s.parametric.force > 0.0))
        throw core::InputError("the parametric MSD-AD run '" + parametricPath + "' has no probe force (report.parametric.force = 0?)");
    ManifestEntry point{"shear", "", "", "", "", "", parametricPath};
    for (const ManifestEntry& e : manifest)
        if (e.path == parametricPath) point = e;
    for (const auto& [species, estimate] : {std::pair{"large", s.parametric.parametricLarge}, std::pair{"small", s.parametric.parametricSmall}})
        addRow(s, "T_eff parametric (f = " + point.force + " P d_L^2)", point.friction, point.phi, point.rate, species, estimate);
    return s;
}

} // namespace study
