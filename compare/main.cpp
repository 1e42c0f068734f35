// SPDX-License-Identifier: MIT
/// compare: the ergodicity test X_E ≈ T_eff from shear_md and edwards_anneal outputs, as a report.
#include "comparison.hpp"
#include "convergence.hpp"
#include "flat_measure_analysis.hpp"
#include "flat_measure_report.hpp"
#include "rates.hpp"
#include "inputs.hpp"
#include "report.hpp"

#include "core/run/options.hpp"
#include "core/types.hpp"
#include "core/version.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: compare --shear S.h5 [--shear ...] --anneal A.h5 [--anneal ...] --out DIR [options]\n"
    "  --shear FILE       shear_md output with /results/all/T_eff (or T_eff_switch_on) and the\n"
    "                     energy series /observables/inherent_energy or elastic_energy (several: pooled)\n"
    "  --anneal FILE      edwards_anneal output of a T* ladder (several: leaves pooled), or a canonical\n"
    "                     replica_exchange output: the inherent-structure ensemble (with --energy inherent)\n"
    "  --ensemble-blocks N  blocks of each replica_exchange production, the independent trunks (4)\n"
    "  --anneal-shorter FILE  the same protocol >= 4x cheaper (a shorter ladder, shorter runs): the convergence check\n"
    "  --anneal-heating FILE  the same T* reached by heating (tools/heating_ladder.sh): the hysteresis check\n"
    "  --target-strain S  extrapolate the error bars to a shear run of strain S (the paper-length study)\n"
    "  --target-seeds K   ... and to K seeds per T* (default: as given)\n"
    "  --paper-method-summary FILE  summary.json of the Makse-Kurchan protocol's report, shown beside the\n"
    "                     flat measure and the inherent-structure ensemble (its directory relative to --out:\n"
    "                     --paper-method-dir, default paper-method)\n"
    "  --paper-method-dir D  where that report lies, relative to --out (for the link)\n"
    "  --flat-bootstrap N bootstrap replicas of the flat measure over the ensemble's blocks (200)\n"
    "  --rate-shear FILE  a shear_md run at another shear rate (several; with the --shear run, >= 3 give\n"
    "                     the trend of T_eff and X/T_eff with the rate; inherent energies)\n"
    "  --out DIR          report directory: summary.json, report.md, index.html, figures (PNG, SVG);\n"
    "                     written to DIR.tmp and renamed, so a failed run leaves no DIR\n"
    "  --energy KIND      elastic (default): E as sampled (elastic_energy, each leaf's E_final), the\n"
    "                     paper's comparison; inherent: E of the inherent structures on both sides\n"
    "                     (shear_md measure.inherent-every, each leaf's E_inherent). The other kind is\n"
    "                     the control, reported in DIR/<kind>/ when both inputs carry it\n"
    "  --bins N           histogram bins (30)\n"
    "  --blocks N         blocks per shear energy series, for errors and the bootstrap (20)\n"
    "  --discard F        fraction of each energy series dropped at its start, the transient (0)\n"
    "  --coverage P       central probability of the shear interval for the leaf test (0.95)\n"
    "  --confidence P     confidence of the verdict (0.95)\n"
    "  --bootstrap N      bootstrap replicas (2000)\n"
    "  --seed N           bootstrap seed (1)\n"
    "  --help, -h         print this help\n"
    "  --version          print the code version (as written into every output file)\n"
    "exit codes: 0 done, 2 bad input (nothing written)\n";

double parseNumber(const std::string& key, const std::string& text)
{
    std::size_t used = 0;
    double v = 0.0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || text.empty()) throw core::InputError(key + " = '" + text + "' is not a number");
    return v;
}

} // namespace

/// The caveat the report's first line carries, for the terminal's verdict line: the same words.
std::string convergenceCaveat(const compare::ConvergenceAssessment* convergence)
{
    if (!convergence) return "; convergence in annealing length not checked (neither --anneal-shorter nor --anneal-heating)";
    if (convergence->verdict.outcome == compare::ConvergenceOutcome::NotConverged)
        return "; but E(T*) is NOT converged (" + convergence->verdict.reason + "), so this is the verdict of this protocol at this length";
    if (convergence->verdict.outcome == compare::ConvergenceOutcome::NotEstablished)
        return "; convergence of E(T*) not established (" + convergence->verdict.reason + ")";
    return "; E(T*) converged";
}

int main(int argc, char** argv)
{
    namespace fs = std::filesystem;
    std::vector<std::string> shearPaths, annealPaths, shorterPaths, heatingPaths;
    std::string paperMethodSummary, paperMethodDir = "paper-method";
    std::vector<std::string> rateShearPaths;
    core::Index flatBootstrap = 200;
    compare::ReportContext context;
    std::string out;
    compare::ComparisonSettings settings;
    core::Index ensembleBlocks = 4;
    settings.energy = compare::EnergyKind::Elastic;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string key = argv[i];
            if (key == "--help" || key == "-h") {
                std::cout << kUsage;
                return 0;
            }
            if (key == "--version") {
                std::cout << "compare " << core::codeVersion() << "\n";
                return 0;
            }
            if (i + 1 >= argc) throw core::InputError(key + " needs a value (or is unknown); see compare --help");
            const std::string value = argv[++i];
            if (key == "--shear") shearPaths.push_back(value);
            else if (key == "--anneal") annealPaths.push_back(value);
            else if (key == "--anneal-shorter") shorterPaths.push_back(value);
            else if (key == "--anneal-heating") heatingPaths.push_back(value);
            else if (key == "--ensemble-blocks") ensembleBlocks = static_cast<core::Index>(parseNumber(key, value));
            else if (key == "--target-strain") context.targetStrain = parseNumber(key, value);
            else if (key == "--target-seeds") context.targetSeeds = static_cast<core::Index>(parseNumber(key, value));
            else if (key == "--paper-method-summary") paperMethodSummary = value;
            else if (key == "--paper-method-dir") paperMethodDir = value;
            else if (key == "--rate-shear") rateShearPaths.push_back(value);
            else if (key == "--flat-bootstrap") flatBootstrap = static_cast<core::Index>(parseNumber(key, value));
            else if (key == "--out") out = value;
            else if (key == "--energy") {
                if (value == "inherent") settings.energy = compare::EnergyKind::Inherent;
                else if (value == "elastic") settings.energy = compare::EnergyKind::Elastic;
                else throw core::InputError("--energy = '" + value + "': allowed are inherent and elastic");
            } else if (key == "--bins") settings.bins = static_cast<core::Index>(parseNumber(key, value));
            else if (key == "--blocks") settings.blocks = static_cast<core::Index>(parseNumber(key, value));
            else if (key == "--discard") settings.discard = parseNumber(key, value);
            else if (key == "--coverage") settings.coverage = parseNumber(key, value);
            else if (key == "--confidence") settings.confidence = parseNumber(key, value);
            else if (key == "--bootstrap") settings.replicas = static_cast<std::size_t>(parseNumber(key, value));
            else if (key == "--seed") settings.seed = static_cast<std::uint64_t>(parseNumber(key, value));
            else throw core::InputError("unknown option " + key + "; see compare --help");
        }
        if (shearPaths.empty()) throw core::InputError("missing --shear FILE");
        if (annealPaths.empty()) throw core::InputError("missing --anneal FILE");
        if (out.empty()) throw core::InputError("missing --out DIR");
        core::run::requireOutputDirectory(out, "compare", {"summary.json"});
        if (!(settings.confidence > 0.0 && settings.confidence < 1.0))
            throw core::InputError("--confidence must be in (0, 1)");
        if (settings.replicas < 2) throw core::InputError("--bootstrap must be >= 2");
        if (flatBootstrap < 2) throw core::InputError("--flat-bootstrap must be >= 2");
        if (!rateShearPaths.empty() && settings.energy != compare::EnergyKind::Inherent)
            throw core::InputError("--rate-shear needs --energy inherent (the rates are compared on inherent structures)");
        if (!(context.targetStrain >= 0.0) || !std::isfinite(context.targetStrain)) throw core::InputError("--target-strain must be >= 0");
        if (context.targetSeeds < 0) throw core::InputError("--target-seeds must be >= 0");

        const auto readAll = [&](compare::EnergyKind kind, const std::vector<std::string>& annealFiles) {
            std::vector<compare::ShearInput> shear;
            for (const auto& p : shearPaths) shear.push_back(compare::readShear(p, kind));
            std::vector<compare::AnnealInput> anneal;
            for (const auto& p : annealFiles) anneal.push_back(compare::readAnneal(p, kind, ensembleBlocks));
            return std::pair{std::move(shear), std::move(anneal)};
        };
        auto [shear, anneal] = readAll(settings.energy, annealPaths);
        const compare::Comparison c = compare::compareSides(std::move(shear), std::move(anneal), settings);
        std::optional<compare::Comparison> shorter;
        if (!shorterPaths.empty()) {
            auto [s, a] = readAll(settings.energy, shorterPaths);
            shorter = compare::compareSides(std::move(s), std::move(a), settings);
            context.shorter = &*shorter;
        }
        // Convergence: the ladder against the cheaper one and against heating, per independent trunk.
        std::vector<compare::AnnealInput> heating;
        for (const auto& p : heatingPaths) heating.push_back(compare::readAnneal(p, settings.energy, ensembleBlocks));
        compare::checkSameSystem(c.shear, heating);
        std::optional<compare::ConvergenceAssessment> convergence;
        if (shorter || !heating.empty()) {
            compare::ProtocolTestSettings test;
            test.significance = 1.0 - settings.confidence;
            test.replicas = settings.replicas;
            test.seed = settings.seed;
            convergence = compare::assessConvergence(c.anneal, shorter ? std::span<const compare::AnnealInput>(shorter->anneal)
                                                                       : std::span<const compare::AnnealInput>{},
                                                     heating, test);
            context.convergence = &*convergence;
        }
        // The flat measure, the paper's, from the ensemble's minima (replica_exchange with basins).
        std::optional<compare::FlatMeasureAnalysis> flat;
        if (!c.anneal.empty() && c.anneal.front().program == "replica_exchange") {
            // Files without basin data (measure.basins = 0, or older) leave it not computed, with
            // the reason; anything else wrong with them is bad input (exit 2).
            for (const auto& p : annealPaths)
                if (context.flatNote.empty() && !compare::hasBasinData(p))
                    context.flatNote = p + ": no basin data under /ladder/inherent (the flat measure needs replica_exchange measure.basins = 1)";
            if (context.flatNote.empty()) {
                std::vector<compare::EnsembleQuenches> files;
                for (const auto& p : annealPaths) files.push_back(compare::readEnsembleQuenches(p, ensembleBlocks));
                flat = compare::analyseFlatMeasure(files, c, flatBootstrap, settings.seed);
                context.flat = &*flat;
            }
        }
        std::optional<compare::RateStudy> rates;
        if (!rateShearPaths.empty()) {
            std::vector<std::string> all = shearPaths;
            all.insert(all.end(), rateShearPaths.begin(), rateShearPaths.end());
            rates = compare::studyRates(all, c.anneal, settings);
            context.rates = &*rates;
        }
        if (!paperMethodSummary.empty())
            context.paperMethod = compare::readMeasureSummary(paperMethodSummary, "Makse–Kurchan protocol (the paper's method)", paperMethodDir);
        // The control: the same test on the other energy, when both sides carry it.
        compare::ComparisonSettings other = settings;
        other.energy = settings.energy == compare::EnergyKind::Elastic ? compare::EnergyKind::Inherent : compare::EnergyKind::Elastic;
        std::optional<compare::Comparison> control;
        try {
            auto [s, a] = readAll(other.energy, annealPaths);
            control = compare::compareSides(std::move(s), std::move(a), other);
            context.control = &*control;
            context.controlDirectory = compare::nameOf(other.energy);
        } catch (const core::InputError& e) {
            context.controlNote = e.what();
        }

        // All output goes to DIR.tmp first; only a complete report is renamed to DIR.
        const fs::path tmp = out + ".tmp";
        fs::remove_all(tmp);
        fs::create_directories(tmp);
        core::run::markReportDirectory(tmp, "compare");
        try {
            if (control) {
                compare::ReportContext own;
                own.targetStrain = context.targetStrain;
                own.targetSeeds = context.targetSeeds;
                fs::create_directories(tmp / context.controlDirectory);
                compare::writeReport(*control, (tmp / context.controlDirectory).string(), core::codeVersion(), own);
            }
            compare::writeReport(c, tmp.string(), core::codeVersion(), context);
            fs::remove_all(out);
            fs::rename(tmp, out);
        } catch (...) {
            fs::remove_all(tmp);
            throw;
        }
        const bool ensemble = !c.anneal.empty() && c.anneal.front().program == "replica_exchange";
        if (ensemble) std::cout << compare::flatMeasureLine(c, flat ? &*flat : nullptr, context.flatNote) << "\n";
        std::cout << std::setprecision(4) << (ensemble ? "thermal inherent-structure ensemble: X_IS = " : "X_E = ") << c.compactivity.value << " +- " << c.compactivity.standardError
                  << " J   T_eff = " << c.effectiveTemperature << " +- " << c.effectiveTemperatureError
                  << (ensemble ? " J   X_IS/T_eff = " : " J   X_E/T_eff = ") << c.ratio.value << " +- " << c.ratio.standardError << "\n"
                  << "verdict: " << c.verdict.outcome << " at " << 100.0 * c.verdict.confidence << "% confidence (compared on "
                  << compare::nameOf(settings.energy) << " energies; the shear energy lies " << c.shearEnergyPosition
                  << " the ladder's range)"
                  << convergenceCaveat(convergence ? &*convergence : nullptr) << "\n";
        if (control)
            std::cout << "control on " << compare::nameOf(other.energy) << " energies: X_E = " << control->compactivity.value << " +- "
                      << control->compactivity.standardError << " J, X_E/T_eff = " << control->ratio.value << " +- "
                      << control->ratio.standardError << ", " << control->verdict.outcome << " (shear energy " << control->shearEnergyPosition << ")\n";
        if (rates)
            std::cout << "rates: d ln T_eff/d ln rate = " << rates->effectiveTemperature.slope << " +- " << rates->effectiveTemperature.slopeError
                      << ", d ln(X_IS/T_eff)/d ln rate = " << rates->inherentRatio.slope << " +- " << rates->inherentRatio.slopeError
                      << "; at the slowest rate X_IS/T_eff = " << rates->rows.front().inherentRatio.value << " +- "
                      << rates->rows.front().inherentRatio.standardError << " (" << rates->rows.front().inherentVerdict << ")\n";
        if (shorter)
            std::cout << (ensemble ? "shorter runs: X_IS = " : "shorter anneal: X_E = ") << shorter->compactivity.value << " +- " << shorter->compactivity.standardError
                      << (ensemble ? " J, X_IS/T_eff = " : " J, X_E/T_eff = ") << shorter->ratio.value << " +- " << shorter->ratio.standardError << "\n";
        if (convergence)
            std::cout << "convergence of E(T*): " << compare::nameOf(convergence->verdict.outcome) << ": " << convergence->verdict.reason << "\n";
        std::cout << "report: " << (fs::path(out) / "index.html").string() << " (and report.md, summary.json)\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "compare: error: " << e.what() << "\n";
        return 2;
    }
}
