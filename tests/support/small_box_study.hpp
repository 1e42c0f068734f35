// SPDX-License-Identifier: MIT
/// The two tiny-box studies shared by the physics and validation tests: the inherent-structure
/// ensemble at T (canonical Langevin + FIRE quench) against the harmonic superposition of the
/// enumerated minima, and the Makse–Kurchan annealing protocol against the MK weights.
#pragma once

#include "small_box_runs.hpp"

#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace test {

inline const std::vector<core::enumerate::StationaryRecord>& shippedCatalogue()
{
    static const auto c = readCatalogueTable(std::string(GRANTHERM_DATA_DIR) + "/reference/small_box_stationary.txt");
    return c;
}

inline bool isRegularMinimum(const core::enumerate::StationaryRecord& r) { return r.index == 0 && r.extraZeroModes() == 0; }
inline bool isRegular(const core::enumerate::StationaryRecord& r) { return r.extraZeroModes() == 0; }

/// Measured and predicted occupations at one T, with σ from the spread of independent runs.
struct InherentComparison {
    double temperature = 0.0;
    double meanEnergy = 0.0, energyError = 0.0, predictedEnergy = 0.0; ///< ⟨E_IS⟩ [J]
    int lowest = -1;                    ///< the class of the lowest minimum
    double lowestShare = 0.0, lowestError = 0.0, predictedLowestShare = 0.0;
    double unidentifiedShare = 0.0;
    double maxOccupationZ = 0.0;        ///< max over classes of |p − p_harmonic|/σ_p
    /// The exact reference (Metropolis, the same quench), when asked for.
    double exactEnergy = NAN, exactEnergyError = NAN;
    double exactLowestShare = NAN, exactLowestError = NAN;
    double exactConfigurationalTemperature = NAN, exactConfigurationalError = NAN; ///< [J]
};

/// Mean and standard error of the mean from the spread of independent runs.
inline std::pair<double, double> meanOverRuns(const std::vector<double>& v)
{
    double m = 0.0, q = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) q += (x - m) * (x - m);
    return {m, std::sqrt(q / (static_cast<double>(v.size()) - 1.0) / static_cast<double>(v.size()))};
}

/// Σa/Σb over independent runs with its jackknife error (leave one run out): a ratio of means
/// with no 1/n bias from the single runs' ratios.
inline std::pair<double, double> ratioOverRuns(const std::vector<double>& a, const std::vector<double>& b)
{
    const double n = static_cast<double>(a.size());
    double sa = 0.0, sb = 0.0;
    for (std::size_t r = 0; r < a.size(); ++r) {
        sa += a[r];
        sb += b[r];
    }
    const double ratio = sa / sb;
    double q = 0.0;
    for (std::size_t r = 0; r < a.size(); ++r) {
        const double left = (sa - a[r]) / (sb - b[r]);
        q += (left - ratio) * (left - ratio);
    }
    return {ratio, std::sqrt((n - 1.0) / n * q)};
}

/// Metropolis runs per temperature and their length, for compareInherent's exact reference.
/// Within a basin E decorrelates in τ_int = 19 sweeps at T = 1e-5 J and 85 at 2e-5 J (acceptance
/// 0.4, measured); hops between basins are slower: with 2000 sweeps of equilibration and 100
/// between quenches the lowest minimum's share at 1e-5 J came out 0.69 ± 0.17 (runs stuck above
/// it) against 0.94–0.98, hence 20000 and 500. A sweep costs 7 µs against 2 ms for a quench, so
/// the quenches set the cost. The errors come from the spread of the runs.
struct MetropolisPlan {
    int runs = 0;               ///< 0: no reference
    Index equilibrationSweeps = 20000;
    Index quenches = 150;
    Index sweepsBetween = 500;
};

/// The inherent-structure ensemble at each T of `temperatures` from `runs` independent canonical
/// replica-exchange runs over that ladder, against the harmonic superposition of the enumerated
/// minima and, when `exact.runs` ≥ 2, against Metropolis runs at each T.
inline std::vector<InherentComparison> compareInherent(const std::vector<double>& temperatures, int runs, Index equilibration,
                                                       Index quenches, Index between, const MetropolisPlan& exact = {})
{
    const auto s = smallBox();
    const auto& cat = shippedCatalogue();
    int lowest = -1;
    double lowE = INFINITY;
    for (std::size_t k = 0; k < cat.size(); ++k)
        if (isRegularMinimum(cat[k]) && cat[k].energy < lowE) {
            lowE = cat[k].energy;
            lowest = static_cast<int>(k);
        }
    std::vector<std::vector<InherentRun>> byRun; // [run][rung]
    for (int r = 0; r < runs; ++r)
        byRun.push_back(sampleInherentStructures(s, cat, temperatures, 1000 + static_cast<std::uint64_t>(r), equilibration, quenches, between));
    std::vector<InherentComparison> all;
    for (std::size_t rung = 0; rung < temperatures.size(); ++rung) {
        const double temperature = temperatures[rung];
        const auto harmonic = core::enumerate::weighClasses(cat, temperature, core::enumerate::ClassWeight::HarmonicBasin, isRegularMinimum);
        InherentComparison out;
        out.temperature = temperature;
        out.predictedEnergy = harmonic.meanEnergy;
        out.lowest = lowest;
        out.predictedLowestShare = harmonic.probability[static_cast<std::size_t>(lowest)];
        std::vector<std::vector<double>> shares;
        std::vector<double> energies;
        double unidentified = 0.0;
        for (const auto& runs_ : byRun) {
            const InherentRun& run = runs_[rung];
            std::vector<double> p = run.counts;
            for (double& x : p) x /= static_cast<double>(run.quenches);
            shares.push_back(p);
            energies.push_back(run.meanEnergy);
            unidentified += static_cast<double>(run.unidentified) / static_cast<double>(run.quenches);
        }
        std::tie(out.meanEnergy, out.energyError) = meanOverRuns(energies);
        out.unidentifiedShare = unidentified / runs;
        for (std::size_t k = 0; k < cat.size(); ++k) {
            std::vector<double> col;
            for (const auto& p : shares) col.push_back(p[k]);
            const auto [m, e] = meanOverRuns(col);
            if (static_cast<int>(k) == lowest) {
                out.lowestShare = m;
                out.lowestError = e;
            }
            // σ floor: one quench in all runs (a class never seen has σ = 0 from the spread).
            const double sigma = std::max(e, 1.0 / (static_cast<double>(runs) * static_cast<double>(quenches)));
            if (m > 0.0 || harmonic.probability[k] > 0.01)
                out.maxOccupationZ = std::max(out.maxOccupationZ, std::abs(m - harmonic.probability[k]) / sigma);
        }
        std::cout << std::setprecision(4) << "IS ensemble T = " << temperature << " J (replica exchange, " << runs
                  << " runs): <E_IS> = " << out.meanEnergy << " +- " << out.energyError << " J (harmonic " << out.predictedEnergy
                  << "), lowest minimum p = " << out.lowestShare << " +- " << out.lowestError << " (harmonic "
                  << out.predictedLowestShare << "), max occupation z = " << out.maxOccupationZ << ", unidentified "
                  << out.unidentifiedShare << "\n";
        if (exact.runs >= 2) {
            std::vector<double> exactEnergies, exactLowest, forceSquared, laplacian;
            for (int r = 0; r < exact.runs; ++r) {
                const auto run = sampleInherentStructuresMetropolis(s, cat, temperature, 3000 + static_cast<std::uint64_t>(r),
                                                                   exact.equilibrationSweeps, exact.quenches, exact.sweepsBetween);
                exactEnergies.push_back(run.inherent.meanEnergy);
                exactLowest.push_back(run.inherent.counts[static_cast<std::size_t>(lowest)] / static_cast<double>(run.inherent.quenches));
                forceSquared.push_back(run.forceSquared);
                laplacian.push_back(run.laplacian);
            }
            std::tie(out.exactEnergy, out.exactEnergyError) = meanOverRuns(exactEnergies);
            std::tie(out.exactLowestShare, out.exactLowestError) = meanOverRuns(exactLowest);
            std::tie(out.exactConfigurationalTemperature, out.exactConfigurationalError) = ratioOverRuns(forceSquared, laplacian);
            std::cout << "  exact (Metropolis, " << exact.runs << " runs): <E_IS> = " << out.exactEnergy << " +- "
                      << out.exactEnergyError << " J, lowest minimum p = " << out.exactLowestShare << " +- " << out.exactLowestError
                      << ", T_conf/T = " << out.exactConfigurationalTemperature / temperature << " +- "
                      << out.exactConfigurationalError / temperature << "\n";
        }
        all.push_back(out);
    }
    return all;
}

/// (a − b)/√(σ_a² + σ_b²): the shift between two independent estimates in units of its error.
inline double shiftZ(double a, double sa, double b, double sb) { return (a - b) / std::sqrt(sa * sa + sb * sb); }

/// Class fractions of the Makse–Kurchan annealing protocol at one T*, against the MK weights.
struct AnnealComparison {
    double tStar = 0.0;
    std::vector<double> checkpoints;        ///< T_aux [J]
    std::vector<double> meanEnergy;         ///< ⟨E⟩ at each checkpoint [J]
    std::vector<double> energyError;
    std::vector<double> lowestShare;        ///< share of paths whose nearest stationary point is the lowest minimum
    double predictedEnergy = 0.0;           ///< MK over regular stationary points [J]
    double predictedLowestShare = 0.0;
    double predictedMinimaEnergy = 0.0;     ///< MK restricted to regular minima [J]
    double predictedMinimaLowestShare = 0.0;
    double minimumEnds = 0.0, saddleEnds = 0.0, quasiEnds = 0.0, nearEnds = 0.0, unresolvedEnds = 0.0; ///< end-state kinds
    double endOnMinimum = 0.0;              ///< share whose nearest stationary point is a minimum
};

inline AnnealComparison compareAnneal(double tStar, int runs, Index steps, double tAuxStart, double tAuxEnd)
{
    const auto s = smallBox();
    const auto& cat = shippedCatalogue();
    const double cJ = defaultJammedCoefficient(s);
    const auto mk = core::enumerate::weighClasses(cat, tStar, core::enumerate::ClassWeight::MakseKurchan, isRegular);
    AnnealComparison out;
    out.tStar = tStar;
    out.predictedEnergy = mk.meanEnergy;
    int lowest = -1;
    double lowE = INFINITY;
    for (std::size_t k = 0; k < cat.size(); ++k)
        if (isRegularMinimum(cat[k]) && cat[k].energy < lowE) {
            lowE = cat[k].energy;
            lowest = static_cast<int>(k);
        }
    out.predictedLowestShare = mk.probability[static_cast<std::size_t>(lowest)];
    const auto mkMinima = core::enumerate::weighClasses(cat, tStar, core::enumerate::ClassWeight::MakseKurchan, isRegularMinimum);
    out.predictedMinimaEnergy = mkMinima.meanEnergy;
    out.predictedMinimaLowestShare = mkMinima.probability[static_cast<std::size_t>(lowest)];
    for (double t = tAuxStart / 10.0; t >= tAuxEnd * 0.999; t /= 10.0) out.checkpoints.push_back(t);
    const std::size_t m = out.checkpoints.size();
    std::vector<std::vector<double>> energies(m);
    out.lowestShare.assign(m, 0.0);
    for (int r = 0; r < runs; ++r) {
        const auto path = annealMakseKurchan(s, cat, tStar, tAuxStart, tAuxEnd, steps, cJ, 2000 + static_cast<std::uint64_t>(r), out.checkpoints);
        for (std::size_t k = 0; k < m && k < path.energyAt.size(); ++k) {
            energies[k].push_back(path.energyAt[k]);
            if (path.classAt[k] == lowest) out.lowestShare[k] += 1.0 / runs;
        }
        using core::edwards::EndStateKind;
        const double w = 1.0 / runs;
        switch (path.end.kind) {
        case EndStateKind::Minimum: out.minimumEnds += w; break;
        case EndStateKind::Saddle: out.saddleEnds += w; break;
        case EndStateKind::QuasiStationary: out.quasiEnds += w; break;
        case EndStateKind::NearStationary: out.nearEnds += w; break;
        case EndStateKind::Unresolved: out.unresolvedEnds += w; break;
        }
        if (path.end.nearest.converged() && path.end.nearest.spectrum.negativeModes == 0) out.endOnMinimum += w;
    }
    for (std::size_t k = 0; k < m; ++k) {
        double mean = 0.0, q = 0.0;
        for (double e : energies[k]) mean += e;
        mean /= static_cast<double>(energies[k].size());
        for (double e : energies[k]) q += (e - mean) * (e - mean);
        out.meanEnergy.push_back(mean);
        out.energyError.push_back(std::sqrt(q / (static_cast<double>(energies[k].size()) - 1.0) / static_cast<double>(energies[k].size())));
    }
    std::cout << std::setprecision(4) << "MK protocol T* = " << tStar << " J, c_J = " << cJ << " m/N, " << runs << " paths of " << steps
              << " steps: MK prediction <E> = " << out.predictedEnergy << " J, lowest-minimum share " << out.predictedLowestShare
              << "; MK over minima <E> = " << out.predictedMinimaEnergy << " J, lowest-minimum share " << out.predictedMinimaLowestShare
              << "\n  end states: minimum " << out.minimumEnds << ", saddle " << out.saddleEnds << ", quasi-stationary " << out.quasiEnds
              << ", near-stationary " << out.nearEnds << ", unresolved " << out.unresolvedEnds << "; nearest point a minimum "
              << out.endOnMinimum << "\n";
    for (std::size_t k = 0; k < m; ++k)
        std::cout << "  T_aux = " << out.checkpoints[k] << " J: <E> = " << out.meanEnergy[k] << " +- " << out.energyError[k]
                  << " J, share at the lowest minimum " << out.lowestShare[k] << "\n";
    return out;
}

} // namespace test
