// SPDX-License-Identifier: MIT
/// MSD, average displacement and T_eff = D_z/χ_z per species.
#include "core/observe/einstein.hpp"

#include "core/observe/linear_fit.hpp"
#include "core/observe/thermo.hpp"

#include <cmath>
#include <utility>
#include <limits>

namespace core::observe {

/// The correlator channels and, for each (species, charge) group, where its channels are.
struct EinsteinMeasurement::Layout {
    std::vector<Channel> channels;
    std::vector<Group> groups;
};

EinsteinMeasurement::EinsteinMeasurement(const ParticleSystem& particles, const Eigen::VectorXd& charge, double force,
                                         Index maxLag, Index originStride, Index samplesPerBlock)
    : EinsteinMeasurement(
          [&] {
              // Each (species, charge) group contributes the mean and the mean square of Δz over its
              // members; without a probe there is one group per species. All particles together are
              // the same groups with shares of N: the variance is taken within each species, so
              // that the two species' different drifts f χ_s t under the probe do not add to the MSD.
              Layout layout;
              const Index n = particles.size();
              const bool probe = charge.size() == n;
              for (const int species : {kSmall, kLarge}) {
                  const Index inSpecies = countOf(particles, species);
                  for (const double sign : probe ? std::vector<double>{1.0, -1.0} : std::vector<double>{0.0}) {
                      Eigen::VectorXd mask = Eigen::VectorXd::Zero(n);
                      for (Index p = 0; p < n; ++p)
                          mask[p] = particles.species[p] == species && (sign == 0.0 || charge[p] == sign) ? 1.0 : 0.0;
                      const double members = mask.sum();
                      if (members == 0.0) continue;
                      const auto first = static_cast<Index>(layout.channels.size());
                      const std::string name = std::to_string(species) + "/" + std::to_string(static_cast<int>(sign));
                      layout.channels.push_back({name + "/mean", mask / members, 1});
                      layout.channels.push_back({name + "/square", mask / members, 2});
                      layout.groups.push_back({species, sign, members / static_cast<double>(inSpecies), first, first + 1});
                      layout.groups.push_back({kAll, sign, members / static_cast<double>(n), first, first + 1});
                  }
              }
              return layout;
          }(),
          particles.size(), charge.size() == particles.size() ? force : 0.0, maxLag, originStride, samplesPerBlock)
{
}

EinsteinMeasurement::EinsteinMeasurement(Layout layout, Index nParticles, double force, Index maxLag, Index originStride,
                                         Index samplesPerBlock)
    : groups_(std::move(layout.groups)), channels_(layout.channels),
      correlator_(nParticles, maxLag, originStride, std::move(layout.channels)), force_(force), maxLag_(maxLag),
      originStride_(originStride), samplesPerBlock_(samplesPerBlock)
{
}

void EinsteinMeasurement::save(StateArchive& archive, const std::string& prefix) const
{
    correlator_.save(archive, prefix + "run/");
    archive.putScalar(prefix + "blocks", static_cast<double>(blocks_.size()));
    for (std::size_t b = 0; b < blocks_.size(); ++b) blocks_[b].save(archive, prefix + "block" + std::to_string(b) + "/");
}

void EinsteinMeasurement::load(const StateArchive& archive, const std::string& prefix)
{
    correlator_.load(archive, prefix + "run/");
    const auto count = static_cast<std::size_t>(archive.getIndex(prefix + "blocks"));
    blocks_.clear();
    for (std::size_t b = 0; b < count; ++b) {
        blocks_.emplace_back(correlator_.particleCount(), maxLag_, originStride_, channels_);
        blocks_.back().load(archive, prefix + "block" + std::to_string(b) + "/");
    }
}

void EinsteinMeasurement::add(const ParticleSystem& particles, double boxLengthZ)
{
    const Eigen::VectorXd z =
        particles.position.row(2).transpose() + boxLengthZ * particles.image.row(2).transpose().cast<double>();
    // Each time block has its own correlator, fed only its own samples: block estimates are
    // independent once blocks are longer than the correlation time (hence ≥ 2 maxLag).
    if (samplesPerBlock_ > 0) {
        const auto block = static_cast<std::size_t>(correlator_.sampleCount() / samplesPerBlock_);
        if (block >= blocks_.size()) blocks_.emplace_back(correlator_.particleCount(), maxLag_, originStride_, channels_);
        blocks_[block].add(z);
    }
    correlator_.add(z);
}

EinsteinCurves EinsteinMeasurement::curves(int species, double sampleTime) const
{
    return curvesOf(correlator_, species, sampleTime);
}

EinsteinCurves EinsteinMeasurement::curvesOf(const DisplacementCorrelator& correlator, int species, double sampleTime) const
{
    EinsteinCurves c;
    c.lagTime = Eigen::VectorXd::LinSpaced(maxLag_ + 1, 0.0, static_cast<double>(maxLag_) * sampleTime);
    c.msd = Eigen::VectorXd::Zero(maxLag_ + 1);
    c.msdError = Eigen::VectorXd::Zero(maxLag_ + 1);
    if (hasProbe()) {
        c.ad = Eigen::VectorXd::Zero(maxLag_ + 1);
        c.adError = Eigen::VectorXd::Zero(maxLag_ + 1);
    }
    for (const Group& g : groups_) {
        if (g.species != species) continue;
        const Eigen::VectorXd mean = correlator.mean(g.linear);
        const Eigen::VectorXd square = correlator.mean(g.square);
        // Variance within the group: ⟨Δz²⟩ − ⟨Δz⟩² (the drift of the group removed).
        c.msd += g.share * (square - mean.cwiseProduct(mean));
        c.msdError += (g.share * correlator.standardError(g.square)).cwiseAbs2();
        if (hasProbe()) {
            c.ad += g.share * g.charge * mean;
            c.adError += (g.share * correlator.standardError(g.linear)).cwiseAbs2();
        }
    }
    c.msdError = c.msdError.cwiseSqrt();
    if (hasProbe()) c.adError = c.adError.cwiseSqrt();
    return c;
}

std::pair<double, double> EinsteinMeasurement::slopes(const DisplacementCorrelator& correlator, int species,
                                                     double sampleTime, double fitFrom) const
{
    const EinsteinCurves c = curvesOf(correlator, species, sampleTime);
    const double lo = fitFrom * c.lagTime[maxLag_];
    const double hi = c.lagTime[maxLag_];
    const double diffusion = 0.5 * fitLine(c.lagTime, c.msd, c.msdError, lo, hi).slope;
    const double mobility = hasProbe() ? fitLine(c.lagTime, c.ad, c.adError, lo, hi).slope / force_
                                       : std::numeric_limits<double>::quiet_NaN();
    return {diffusion, mobility};
}

EinsteinEstimate EinsteinMeasurement::estimate(int species, double sampleTime, double fitFrom) const
{
    const EinsteinCurves c = curves(species, sampleTime);
    EinsteinEstimate e;
    e.fitFrom = fitFrom * c.lagTime[maxLag_];
    e.fitTo = c.lagTime[maxLag_];
    const LinearFit msd = fitLine(c.lagTime, c.msd, c.msdError, e.fitFrom, e.fitTo);
    e.diffusion = 0.5 * msd.slope;
    e.diffusionError = 0.5 * msd.slopeError;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    e.mobility = e.mobilityError = e.temperature = e.temperatureError = nan;
    if (hasProbe()) {
        const LinearFit ad = fitLine(c.lagTime, c.ad, c.adError, e.fitFrom, e.fitTo);
        e.mobility = ad.slope / force_;
        e.mobilityError = ad.slopeError / std::abs(force_);
        e.temperature = e.diffusion / e.mobility;
        e.temperatureError = std::abs(e.temperature) *
                             std::hypot(e.diffusionError / e.diffusion, e.mobilityError / e.mobility);
    }
    // Block errors: the same fits in each complete block; standard error of their mean, and the
    // delta method with the block covariance for the ratio T_eff = D_z/χ_z.
    std::vector<std::pair<double, double>> perBlock;
    for (const auto& block : blocks_) {
        if (block.sampleCount() < samplesPerBlock_) continue; // the unfinished last block
        try {
            perBlock.push_back(slopes(block, species, sampleTime, fitFrom));
        } catch (const InputError&) {
            // a block too short for the fit window contributes nothing
        }
    }
    const auto b = static_cast<double>(perBlock.size());
    if (perBlock.size() >= 2) {
        double md = 0.0, mc = 0.0;
        for (const auto& [d, chi] : perBlock) md += d / b, mc += chi / b;
        double vd = 0.0, vc = 0.0, cdc = 0.0;
        for (const auto& [d, chi] : perBlock) {
            vd += (d - md) * (d - md) / (b - 1);
            vc += (chi - mc) * (chi - mc) / (b - 1);
            cdc += (d - md) * (chi - mc) / (b - 1);
        }
        e.blocks = static_cast<Index>(perBlock.size());
        e.diffusionError = std::sqrt(vd / b);
        if (hasProbe()) {
            e.mobilityError = std::sqrt(vc / b);
            const double relative = vd / (md * md) + vc / (mc * mc) - 2.0 * cdc / (md * mc);
            e.temperatureError = std::abs(e.temperature) * std::sqrt(std::max(relative, 0.0) / b);
        }
    }
    return e;
}

std::pair<double, double> EinsteinMeasurement::parametricTemperature(int species, double sampleTime, double fitFrom) const
{
    if (!hasProbe()) throw InputError("the parametric MSD-AD temperature needs a probe force");
    const auto first = static_cast<Index>(std::ceil(fitFrom * static_cast<double>(maxLag_)));
    const Index count = maxLag_ - first + 1;
    const auto fitOf = [&](const DisplacementCorrelator& correlator) {
        const EinsteinCurves c = curvesOf(correlator, species, sampleTime);
        const Eigen::VectorXd x = c.ad.segment(first, count);
        return fitLine(x, c.msd.segment(first, count), c.msdError.segment(first, count), x.minCoeff(), x.maxCoeff());
    };
    const LinearFit whole = fitOf(correlator_);
    const double temperature = 0.5 * force_ * whole.slope;
    double error = 0.5 * std::abs(force_) * whole.slopeError;
    std::vector<double> perBlock;
    for (const auto& block : blocks_) {
        if (block.sampleCount() < samplesPerBlock_) continue;
        try {
            perBlock.push_back(0.5 * force_ * fitOf(block).slope);
        } catch (const InputError&) {
            // a block too short for the fit window contributes nothing
        }
    }
    if (perBlock.size() >= 2) {
        const auto b = static_cast<double>(perBlock.size());
        double mean = 0.0, variance = 0.0;
        for (const double t : perBlock) mean += t / b;
        for (const double t : perBlock) variance += (t - mean) * (t - mean) / (b - 1.0);
        error = std::sqrt(variance / b);
    }
    return {temperature, error};
}

} // namespace core::observe
