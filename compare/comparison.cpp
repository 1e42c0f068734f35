// SPDX-License-Identifier: MIT
/// compareSides: the shear distribution, E_final(T*), X_E, the ratio and the verdict.
#include "comparison.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

namespace compare {

Comparison compareSides(std::vector<ShearInput> shear, std::vector<AnnealInput> anneal,
                        const ComparisonSettings& settings)
{
    checkSameSystem(shear, anneal);
    Comparison c;
    c.settings = settings;

    // Shear side: the pooled histogram; blocks are cut per file so none straddles two runs.
    std::vector<double> pooled;
    double weights = 0.0, weighted = 0.0;
    if (!(settings.discard >= 0.0 && settings.discard < 1.0))
        throw core::InputError("discard = " + std::to_string(settings.discard) + " must be in [0, 1)");
    for (ShearInput& s : shear) {
        const auto drop = static_cast<std::ptrdiff_t>(settings.discard * static_cast<double>(s.energy.size()));
        s.energy.erase(s.energy.begin(), s.energy.begin() + drop);
        s.time.erase(s.time.begin(), s.time.begin() + std::min<std::ptrdiff_t>(drop, std::ssize(s.time)));
        pooled.insert(pooled.end(), s.energy.begin(), s.energy.end());
        const EnergyDistribution own = energyDistribution(s.energy, settings.bins, settings.blocks, settings.coverage);
        c.shearBlockMeans.insert(c.shearBlockMeans.end(), own.blockMeans.begin(), own.blockMeans.end());
        const double w = 1.0 / (s.effectiveTemperatureError * s.effectiveTemperatureError);
        weights += w;
        weighted += w * s.effectiveTemperature;
    }
    c.distribution = energyDistribution(pooled, settings.bins, settings.blocks * static_cast<Index>(shear.size()),
                                        settings.coverage);
    c.effectiveTemperature = weighted / weights;
    c.effectiveTemperatureError = 1.0 / std::sqrt(weights);
    if (shear.size() == 1) { // an exact copy (avoids 1/√(1/σ²) roundoff)
        c.effectiveTemperature = shear.front().effectiveTemperature;
        c.effectiveTemperatureError = shear.front().effectiveTemperatureError;
    }

    // Anneal side: all leaves of all files, grouped by T*.
    std::vector<Leaf> leaves;
    for (const AnnealInput& a : anneal)
        for (const Leaf& l : a.leaves) {
            leaves.push_back(l);
            c.leaves.push_back({l, a.path, isInside(c.distribution, l.energyFinal)});
        }
    c.ladder = groupByTemperature(leaves);
    if (c.ladder.size() < 2)
        throw core::InputError("the anneal files hold leaves at " + std::to_string(c.ladder.size()) +
                               " distinct T*; E_final(T*) needs at least 2 (a T* ladder schedule)");
    c.curveMethod = energyCurve(c.ladder).method();
    double lowest = c.ladder.front().energyMean, highest = lowest;
    for (const LadderPoint& p : c.ladder) lowest = std::min(lowest, p.energyMean), highest = std::max(highest, p.energyMean);
    c.shearEnergyPosition = c.distribution.mean > highest ? "above" : c.distribution.mean < lowest ? "below" : "inside";

    c.compactivity = compactivity(c.ladder, c.shearBlockMeans, settings.replicas, settings.seed);
    c.ratio = compactivityOverEffectiveTemperature(c.compactivity.value, c.compactivity.standardError,
                                                   c.effectiveTemperature, c.effectiveTemperatureError);
    c.verdict = ergodicityVerdict(c.ratio, settings.confidence);
    // Error against run time: the same bootstrap on prefixes of the first shear series (the ladder
    // is kept whole), with a quarter of the replicas.
    const ShearInput& first = shear.front();
    for (double fraction : {0.125, 0.25, 0.5, 1.0}) {
        const auto n = static_cast<Index>(fraction * static_cast<double>(first.energy.size()));
        if (n < settings.blocks) continue;
        const std::span<const double> prefix(first.energy.data(), static_cast<std::size_t>(n));
        const EnergyDistribution part = energyDistribution(prefix, 1, settings.blocks, settings.coverage);
        const Compactivity x = compactivity(c.ladder, part.blockMeans, std::max<std::size_t>(settings.replicas / 4, 2),
                                            settings.seed);
        const double time = first.time.size() == first.energy.size()
                                ? first.time[static_cast<std::size_t>(n - 1)] - first.time.front()
                                : std::nan("");
        c.compactivityErrorVsTime.push_back({fraction, time, x.standardError});
    }
    c.shear = std::move(shear);
    c.anneal = std::move(anneal);
    return c;
}

} // namespace compare
