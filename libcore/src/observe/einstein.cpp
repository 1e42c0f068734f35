// SPDX-License-Identifier: MIT
/// MSD, average displacement and T_eff = D_z/χ_z per species.
#include "core/observe/einstein.hpp"

#include "core/observe/linear_fit.hpp"
#include "core/observe/thermo.hpp"

#include <cmath>
#include <limits>

namespace core::observe {

/// The correlator channels and, for each (species, charge) group, where its channels are.
struct EinsteinMeasurement::Layout {
    std::vector<Channel> channels;
    std::vector<Group> groups;
};

EinsteinMeasurement::EinsteinMeasurement(const ParticleSystem& particles, const Eigen::VectorXd& charge, double force,
                                         Index maxLag, Index originStride)
    : EinsteinMeasurement(
          [&] {
              // Each (species, charge) group contributes the mean and the mean square of Δz over its
              // members; without a probe there is one group per species.
              Layout layout;
              const Index n = particles.size();
              const bool probe = charge.size() == n;
              for (const int species : {kAll, kSmall, kLarge}) {
                  const Index inSpecies = countOf(particles, species);
                  for (const double sign : probe ? std::vector<double>{1.0, -1.0} : std::vector<double>{0.0}) {
                      Eigen::VectorXd mask = Eigen::VectorXd::Zero(n);
                      for (Index p = 0; p < n; ++p)
                          mask[p] = (species == kAll || particles.species[p] == species) &&
                                            (sign == 0.0 || charge[p] == sign)
                                        ? 1.0
                                        : 0.0;
                      const double members = mask.sum();
                      if (members == 0.0) continue;
                      const auto first = static_cast<Index>(layout.channels.size());
                      const std::string name = std::to_string(species) + "/" + std::to_string(static_cast<int>(sign));
                      layout.channels.push_back({name + "/mean", mask / members, 1});
                      layout.channels.push_back({name + "/square", mask / members, 2});
                      layout.groups.push_back({species, sign, members / static_cast<double>(inSpecies), first, first + 1});
                  }
              }
              return layout;
          }(),
          particles.size(), charge.size() == particles.size() ? force : 0.0, maxLag, originStride)
{
}

EinsteinMeasurement::EinsteinMeasurement(Layout layout, Index nParticles, double force, Index maxLag, Index originStride)
    : groups_(std::move(layout.groups)),
      correlator_(nParticles, maxLag, originStride, std::move(layout.channels)), force_(force), maxLag_(maxLag)
{
}

void EinsteinMeasurement::add(const ParticleSystem& particles, double boxLengthZ)
{
    const Eigen::VectorXd z =
        particles.position.row(2).transpose() + boxLengthZ * particles.image.row(2).transpose().cast<double>();
    correlator_.add(z);
}

EinsteinCurves EinsteinMeasurement::curves(int species, double sampleTime) const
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
        const Eigen::VectorXd mean = correlator_.mean(g.linear);
        const Eigen::VectorXd square = correlator_.mean(g.square);
        // Variance within the group: ⟨Δz²⟩ − ⟨Δz⟩² (the drift of the group removed).
        c.msd += g.share * (square - mean.cwiseProduct(mean));
        c.msdError += (g.share * correlator_.standardError(g.square)).cwiseAbs2();
        if (hasProbe()) {
            c.ad += g.share * g.charge * mean;
            c.adError += (g.share * correlator_.standardError(g.linear)).cwiseAbs2();
        }
    }
    c.msdError = c.msdError.cwiseSqrt();
    if (hasProbe()) c.adError = c.adError.cwiseSqrt();
    return c;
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
    return e;
}

} // namespace core::observe
