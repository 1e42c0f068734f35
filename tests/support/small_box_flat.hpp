// SPDX-License-Identifier: MIT
/// The flat measure's known answer on the tiny box (8 glass spheres, φ = 0.75, every image): the
/// estimator of core/edwards/flat_measure.hpp fed by the ergodicity test's own sampler (canonical
/// replica exchange, FIRE quench), with each visited minimum's basin from its Hessian
/// (basin_harmonics.hpp) and its anharmonic part by basin-restricted thermodynamic integration
/// (basin_integration.hpp), against the exact flat average over the enumerated minima
/// (data/reference/small_box_stationary.txt), each labelled minimum counted once (1/σ per class).
#pragma once

#include "core/edwards/basin_harmonics.hpp"
#include "core/edwards/basin_integration.hpp"
#include "core/edwards/flat_measure.hpp"

#include "small_box_study.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <vector>

namespace test {

/// One quenched minimum of the sampler.
struct QuenchRecord {
    Index rung = 0;
    Index run = 0;
    int catalogueClass = -1; ///< −1: not identified (not a catalogued minimum)
    double energy = 0.0;     ///< [J]
};

/// The minima of `runs` independent replica-exchange runs over `temperatures`, every rung quenched
/// every `between` steps (as sampleInherentStructures), with a representative of each class visited.
struct QuenchedMinima {
    std::vector<QuenchRecord> records;
    std::map<int, core::ParticleSystem> representative; ///< per class: the first quenched minimum in it
};

inline QuenchedMinima sampleQuenchedMinima(const std::vector<double>& temperatures, int runs, Index equilibration, Index quenches,
                                           Index between, std::uint64_t seedBase)
{
    const auto s = smallBox();
    const auto& cat = shippedCatalogue();
    QuenchedMinima out;
    for (int r = 0; r < runs; ++r) {
        auto exchange = smallBoxExchange(s, temperatures, seedBase + static_cast<std::uint64_t>(r), equilibration);
        for (Index q = 0; q < quenches; ++q) {
            for (Index k = 0; k < between; ++k) exchange.step();
            for (std::size_t rung = 0; rung < temperatures.size(); ++rung) {
                core::ParticleSystem p = exchange.atRung(static_cast<Index>(rung)).sampler().particles();
                p.velocity.setZero();
                const auto is = core::minimize::quenchToMinimum(s.hertz, p, s.box, 1e-6, 1e-10, 50000, true);
                QuenchRecord rec{static_cast<Index>(rung), r, is.converged ? identify(cat, is.energy, 0) : -1, is.energy};
                if (rec.catalogueClass >= 0 && !out.representative.count(rec.catalogueClass)) out.representative.emplace(rec.catalogueClass, p);
                out.records.push_back(rec);
            }
        }
    }
    return out;
}

/// The exact flat ⟨E⟩ at X over the catalogue's regular minima, each class weighted by 1/σ (the
/// labelled count), or by 1 (`dropSymmetry`: the negative control).
inline double exactFlatEnergy(double compactivity, bool dropSymmetry = false)
{
    const auto& cat = shippedCatalogue();
    double lowest = INFINITY;
    for (const auto& r : cat)
        if (isRegularMinimum(r)) lowest = std::min(lowest, r.energy);
    double z = 0.0, ze = 0.0;
    for (const auto& r : cat) {
        if (!isRegularMinimum(r)) continue;
        const double w = std::exp(-(r.energy - lowest) / compactivity) / (dropSymmetry ? 1.0 : static_cast<double>(r.symmetryNumber));
        z += w;
        ze += w * r.energy;
    }
    return ze / z;
}

/// Which basin model the estimator is given.
enum class BasinModel {
    Full,         ///< harmonic (Hessian) + anharmonic (thermodynamic integration)
    HarmonicOnly, ///< negative control: the Hessian alone
    None,         ///< negative control: ln z = 0, the thermal ensemble taken as flat
};

/// The estimates at given X and the compactivity at a target energy, for the three basin models,
/// from one sampling, with everything the tests assert.
struct FlatStudy {
    std::vector<double> compactivities;                 ///< X [J]
    std::vector<double> exact, exactWithoutSymmetry;    ///< [J]
    core::edwards::FlatMeasureEstimate full, harmonicOnly, unweighted;
    double targetCompactivity = 0.0;                    ///< the X whose exact ⟨E⟩ is the target [J]
    Index classesVisited = 0, unidentified = 0, quenches = 0;
    double seconds = 0.0;                               ///< wall time of the whole study
};

struct FlatPlan {
    std::vector<double> temperatures{1e-5, 1.5e-5, 2e-5}; ///< the sampler's rungs [J]
    int runs = 8;                   ///< independent replica-exchange runs: the bootstrap's blocks
    Index equilibration = 10000;
    Index quenches = 150;           ///< per run and rung
    Index between = 1000;           ///< steps between quenches (≈ 3 decorrelation times at 1e-5 J)
    Index integrationSamples = 150; ///< basin-restricted HMC trajectories per temperature of the integration (more where the direct estimate is used)
    Index integrationPoints = 12;   ///< its temperatures, log-spaced from 1e-8 J (E_anh/T < 0.02 there) to the top rung
    std::uint64_t seed = 1000;
    std::vector<double> compactivities{1.5e-5, 1.75e-5, 2e-5};
    double targetCompactivity = 2e-5;
    Index bootstrap = 200;
};

inline void printFlat(const char* model, const FlatStudy& study, const core::edwards::FlatMeasureEstimate& e, double target)
{
    std::cout << std::setprecision(4) << "  basin model " << model << ":\n";
    for (std::size_t c = 0; c < study.compactivities.size(); ++c)
        std::cout << "    X = " << study.compactivities[c] << " J: <E>_flat = " << e.curveEnergy[c].value << " +- " << e.curveEnergy[c].error
                  << " J, exact " << study.exact[c] << " (z = " << (e.curveEnergy[c].value - study.exact[c]) / e.curveEnergy[c].error
                  << "), without 1/sigma " << study.exactWithoutSymmetry[c] << "; ESS " << e.curveDiagnostics[c].effectiveSamples << " of "
                  << e.samples << ", k = " << e.curveDiagnostics[c].paretoShape << ", largest share " << e.curveDiagnostics[c].largestShare << "\n";
    std::cout << "    X at <E> = " << target << " J: " << e.compactivity.value << " +- " << e.compactivity.error << " J (exact "
              << study.targetCompactivity << "), from d ln Omega/dE " << e.compactivityFromSlope.value << " +- " << e.compactivityFromSlope.error
              << " J; determined: " << (e.determined ? "yes" : "no (" + e.reason + ")") << "; single rungs p = " << e.consistencyPValue << "\n";
}

inline FlatStudy studyFlatMeasure(const FlatPlan& plan)
{
    const auto clock = std::chrono::steady_clock::now();
    const auto s = smallBox();
    const QuenchedMinima sampled =
        sampleQuenchedMinima(plan.temperatures, plan.runs, plan.equilibration, plan.quenches, plan.between, plan.seed);
    FlatStudy out;
    out.compactivities = plan.compactivities;
    for (const double x : plan.compactivities) {
        out.exact.push_back(exactFlatEnergy(x));
        out.exactWithoutSymmetry.push_back(exactFlatEnergy(x, true));
    }
    out.targetCompactivity = plan.targetCompactivity;
    out.classesVisited = static_cast<Index>(sampled.representative.size());

    // Each visited minimum's basin, once: its Hessian and its thermodynamic integration.
    core::edwards::BasinParams bp;
    bp.allImages = true;
    core::edwards::BasinSamplingParams ip;
    ip.allImages = true;
    ip.samples = plan.integrationSamples;
    ip.equilibration = plan.integrationSamples / 4;
    for (Index j = 0; j < plan.integrationPoints; ++j)
        ip.temperatures.push_back(1e-8 * std::pow(plan.temperatures.back() / 1e-8, static_cast<double>(j) / static_cast<double>(plan.integrationPoints - 1)));
    std::map<int, core::edwards::BasinHarmonics> harmonics;
    std::map<int, core::edwards::BasinIntegration> integration;
    std::map<int, Index> visits;
    for (const QuenchRecord& r : sampled.records) ++visits[r.catalogueClass];
    for (const auto& [cls, minimum] : sampled.representative) {
        harmonics[cls] = core::edwards::analyseBasin(s.hertz, minimum, s.box, bp);
        ip.seed = plan.seed + 7919 * static_cast<std::uint64_t>(cls + 1);
        // The samples go where the weight is: an error of A_ν moves ⟨E⟩_flat by ~p_ν|E_ν − ⟨E⟩|, so
        // the lowest minimum (2/3 of the visits) needs the most; the direct estimates at the top
        // temperatures carry the noise (the virial ones below are nearly free of it), so there
        // the samples grow up to 16× with the share of visits.
        const double share = static_cast<double>(visits[cls]) / static_cast<double>(sampled.records.size());
        ip.directSamplesFactor = static_cast<Index>(4.0 * std::clamp(1.0 + 25.0 * share, 1.0, 16.0));
        if (harmonics[cls].kind == core::edwards::BasinKind::Minimum)
            integration[cls] = core::edwards::integrateBasin(s.hertz, minimum, s.box, harmonics[cls], ip);
    }

    std::vector<core::edwards::FlatSample> samples;
    std::vector<int> classOf;
    for (const QuenchRecord& r : sampled.records) {
        ++out.quenches;
        if (r.catalogueClass < 0 || harmonics[r.catalogueClass].kind != core::edwards::BasinKind::Minimum) {
            ++out.unidentified; // never enters the flat weights (the tests require none)
            continue;
        }
        samples.push_back({r.rung, r.run, r.energy});
        classOf.push_back(r.catalogueClass);
    }
    const auto rungs = static_cast<Index>(plan.temperatures.size());
    const auto basinMatrix = [&](BasinModel model, const std::map<int, core::edwards::BasinIntegration>& anharmonic) {
        Eigen::MatrixXd m(static_cast<Index>(samples.size()), rungs);
        for (std::size_t n = 0; n < samples.size(); ++n)
            for (Index k = 0; k < rungs; ++k) {
                const double t = plan.temperatures[static_cast<std::size_t>(k)];
                const int cls = classOf[n];
                double v = model == BasinModel::None ? 0.0 : core::edwards::logHarmonicBasin(harmonics.at(cls), t);
                if (model == BasinModel::Full) v += core::edwards::anharmonicAt(anharmonic.at(cls), t).first;
                m(static_cast<Index>(n), k) = v;
            }
        return m;
    };
    core::edwards::FlatMeasureSettings settings;
    settings.temperatures = plan.temperatures;
    settings.targetEnergy = exactFlatEnergy(plan.targetCompactivity);
    settings.curveCompactivity = plan.compactivities;
    settings.bootstrap = plan.bootstrap;
    settings.seed = plan.seed;
    out.harmonicOnly = core::edwards::estimateFlatMeasure(samples, basinMatrix(BasinModel::HarmonicOnly, integration), settings);
    out.unweighted = core::edwards::estimateFlatMeasure(samples, basinMatrix(BasinModel::None, integration), settings);
    // The full model carries the integration's own errors into the bootstrap.
    auto rng = std::make_shared<core::random::RandomStream>(plan.seed, core::random::StreamId::Test);
    settings.perturbedBasin = [&, rng](Index) {
        std::map<int, core::edwards::BasinIntegration> drawn;
        for (const auto& [cls, ti] : integration) drawn[cls] = core::edwards::perturbIntegration(ti, *rng);
        return basinMatrix(BasinModel::Full, drawn);
    };
    out.full = core::edwards::estimateFlatMeasure(samples, basinMatrix(BasinModel::Full, integration), settings);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();

    std::cout << std::setprecision(4) << "flat measure on the 8-sphere box (" << plan.runs << " runs x " << plan.quenches
              << " quenches at T = " << plan.temperatures.front() << " ... " << plan.temperatures.back() << " J, seed " << plan.seed << "; "
              << out.classesVisited << " minima visited, " << out.unidentified << " of " << out.quenches << " quenches unidentified; "
              << out.seconds << " s)\n";
    printFlat("Hessian + integration", out, out.full, settings.targetEnergy);
    printFlat("Hessian only (control)", out, out.harmonicOnly, settings.targetEnergy);
    printFlat("none, the thermal ensemble as flat (control)", out, out.unweighted, settings.targetEnergy);
    return out;
}

} // namespace test
