// SPDX-License-Identifier: MIT
/// Bootstrap of X_E over seeds and shear blocks; the ratio X_E/T_eff and the verdict.
#include "ergodicity_test.hpp"

#include "core/types.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>

namespace compare {

namespace {

double mean(std::span<const double> x)
{
    double s = 0.0;
    for (double v : x) s += v;
    return s / static_cast<double>(x.size());
}

} // namespace

Compactivity compactivity(std::span<const LadderPoint> ladder, std::span<const double> shearBlockMeans,
                          std::size_t replicas, std::uint64_t seed)
{
    if (shearBlockMeans.size() < 2) throw core::InputError("X_E needs at least 2 shear blocks");
    Compactivity x;
    x.value = energyCurve(ladder).inverse(mean(shearBlockMeans)).value_or(std::nan(""));

    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
    const auto draw = [&](std::span<const double> v) {
        double s = 0.0;
        for (std::size_t i = 0; i < v.size(); ++i) s += v[gsl_rng_uniform_int(rng.get(), v.size())];
        return s / static_cast<double>(v.size());
    };
    std::vector<LadderPoint> replica(ladder.begin(), ladder.end());
    for (std::size_t r = 0; r < replicas; ++r) {
        for (std::size_t i = 0; i < ladder.size(); ++i) replica[i].energyMean = draw(ladder[i].energies);
        const double shearMean = draw(shearBlockMeans);
        ++x.replicas;
        if (const auto root = energyCurve(replica).inverse(shearMean))
            x.samples.push_back(*root);
        else
            ++x.failedReplicas;
    }
    // No X_E of the data themselves: the replicas that found one do not make an error bar.
    if (x.samples.size() >= 2 && std::isfinite(x.value)) {
        const double m = mean(x.samples);
        double q = 0.0;
        for (double s : x.samples) q += (s - m) * (s - m);
        x.standardError = std::sqrt(q / static_cast<double>(x.samples.size() - 1));
    } else {
        x.standardError = std::nan("");
    }
    return x;
}

Ratio compactivityOverEffectiveTemperature(double compactivity, double compactivityError,
                                           double effectiveTemperature, double effectiveTemperatureError)
{
    const double r = compactivity / effectiveTemperature;
    const double a = compactivityError / compactivity, b = effectiveTemperatureError / effectiveTemperature;
    return {r, std::abs(r) * std::sqrt(a * a + b * b)};
}

Verdict ergodicityVerdict(const Ratio& ratio, double confidence)
{
    Verdict v;
    v.confidence = confidence;
    v.zCritical = gsl_cdf_ugaussian_Qinv(0.5 * (1.0 - confidence));
    v.zScore = (ratio.value - 1.0) / ratio.standardError;
    if (!std::isfinite(ratio.value) || !std::isfinite(ratio.standardError) || !(ratio.standardError > 0.0))
        v.outcome = "undetermined";
    else
        v.outcome = std::abs(v.zScore) <= v.zCritical ? "consistent" : "inconsistent";
    return v;
}

} // namespace compare
