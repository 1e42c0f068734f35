// SPDX-License-Identifier: MIT
/// Self-intermediate scattering function and S(k) along z.
#include "core/observe/self_scattering.hpp"

#include "core/types.hpp"

#include <cmath>
#include <complex>
#include <utility>

namespace core::observe {

double structureFactorZ(const ParticleSystem& particles, double wavenumber, int species)
{
    std::complex<double> sum = 0.0;
    Index count = 0;
    for (Index p = 0; p < particles.size(); ++p) {
        if (species >= 0 && particles.species[p] != species) continue;
        sum += std::polar(1.0, wavenumber * particles.position(2, p));
        ++count;
    }
    return count > 0 ? std::norm(sum) / static_cast<double>(count) : 0.0;
}

int structureFactorPeak(const Eigen::MatrixXd& zSamples, double boxLengthZ, int nMax)
{
    int best = 1;
    double bestValue = -1.0;
    for (int n = 1; n <= nMax; ++n) {
        const double k = commensurateWavenumber(n, boxLengthZ);
        double s = 0.0;
        for (Index c = 0; c < zSamples.cols(); ++c) {
            std::complex<double> sum = 0.0;
            for (Index p = 0; p < zSamples.rows(); ++p) sum += std::polar(1.0, k * zSamples(p, c));
            s += std::norm(sum) / static_cast<double>(zSamples.rows());
        }
        if (s > bestValue) {
            bestValue = s;
            best = n;
        }
    }
    return best;
}

SelfScattering::SelfScattering(double wavenumber, Index maxLag, Index originStride, Eigen::VectorXi species)
    : k_(wavenumber), maxLag_(maxLag), stride_(originStride), species_(std::move(species)),
      sum_(Eigen::MatrixXd::Zero(maxLag + 1, 3)), count_(Eigen::Matrix<Index, Eigen::Dynamic, 1>::Zero(maxLag + 1))
{
}

void SelfScattering::add(const Eigen::VectorXd& z)
{
    const Eigen::VectorXd cosine = (k_ * z).array().cos().matrix();
    const Eigen::VectorXd sine = (k_ * z).array().sin().matrix();
    if (samples_ % stride_ == 0) origins_.push_back({cosine, sine, samples_});
    const auto n = static_cast<double>(z.size());
    Index small = 0;
    for (Index p = 0; p < species_.size(); ++p) small += species_[p] == kSmall ? 1 : 0;
    for (const Origin& o : origins_) {
        const Index lag = samples_ - o.start;
        const Eigen::VectorXd overlap = cosine.cwiseProduct(o.cosine) + sine.cwiseProduct(o.sine);
        sum_(lag, 0) += overlap.sum() / n;
        if (species_.size() == z.size()) {
            double sumSmall = 0.0;
            for (Index p = 0; p < z.size(); ++p) sumSmall += species_[p] == kSmall ? overlap[p] : 0.0;
            if (small > 0) sum_(lag, 1) += sumSmall / static_cast<double>(small);
            if (small < z.size()) sum_(lag, 2) += (overlap.sum() - sumSmall) / (n - static_cast<double>(small));
        }
        ++count_[lag];
    }
    while (!origins_.empty() && samples_ - origins_.front().start >= maxLag_) origins_.pop_front();
    ++samples_;
}

void SelfScattering::save(StateArchive& archive, const std::string& prefix) const
{
    archive.putScalar(prefix + "samples", static_cast<double>(samples_));
    archive.put(prefix + "sums", sum_);
    archive.put(prefix + "counts", count_.cast<double>());
    const auto n = static_cast<Index>(origins_.size());
    const Index particles = n > 0 ? origins_.front().cosine.size() : 0;
    Eigen::MatrixXd cosine(particles, n), sine(particles, n), start(1, n);
    for (Index o = 0; o < n; ++o) {
        const Origin& origin = origins_[static_cast<std::size_t>(o)];
        cosine.col(o) = origin.cosine;
        sine.col(o) = origin.sine;
        start(0, o) = static_cast<double>(origin.start);
    }
    archive.put(prefix + "origin_cos", cosine);
    archive.put(prefix + "origin_sin", sine);
    archive.put(prefix + "origin_start", start);
}

void SelfScattering::load(const StateArchive& archive, const std::string& prefix)
{
    samples_ = archive.getIndex(prefix + "samples");
    sum_ = archive.get(prefix + "sums");
    count_ = archive.get(prefix + "counts").col(0).cast<Index>();
    const Eigen::MatrixXd cosine = archive.get(prefix + "origin_cos");
    const Eigen::MatrixXd sine = archive.get(prefix + "origin_sin");
    const Eigen::MatrixXd start = archive.get(prefix + "origin_start");
    origins_.clear();
    for (Index o = 0; o < start.cols(); ++o)
        origins_.push_back({cosine.col(o), sine.col(o), static_cast<Index>(start(0, o))});
}

Eigen::VectorXd SelfScattering::mean(int species) const
{
    if (species != -1 && species_.size() == 0)
        throw InputError("SelfScattering::mean: per-species F_s needs the species at construction");
    const Index column = species == -1 ? 0 : (species == kSmall ? 1 : 2);
    Eigen::VectorXd out(maxLag_ + 1);
    for (Index l = 0; l <= maxLag_; ++l)
        out[l] = count_[l] > 0 ? sum_(l, column) / static_cast<double>(count_[l]) : std::nan("");
    return out;
}

} // namespace core::observe
