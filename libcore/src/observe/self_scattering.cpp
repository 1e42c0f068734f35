// SPDX-License-Identifier: MIT
/// Self-intermediate scattering function and S(k) along z.
#include "core/observe/self_scattering.hpp"

#include <cmath>
#include <complex>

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

SelfScattering::SelfScattering(double wavenumber, Index maxLag, Index originStride)
    : k_(wavenumber), maxLag_(maxLag), stride_(originStride), sum_(Eigen::VectorXd::Zero(maxLag + 1)),
      count_(Eigen::Matrix<Index, Eigen::Dynamic, 1>::Zero(maxLag + 1))
{
}

void SelfScattering::add(const Eigen::VectorXd& z)
{
    const Eigen::VectorXd cosine = (k_ * z).array().cos().matrix();
    const Eigen::VectorXd sine = (k_ * z).array().sin().matrix();
    if (samples_ % stride_ == 0) origins_.push_back({cosine, sine, samples_});
    const double inverseN = 1.0 / static_cast<double>(z.size());
    for (const Origin& o : origins_) {
        const Index lag = samples_ - o.start;
        sum_[lag] += inverseN * (cosine.dot(o.cosine) + sine.dot(o.sine));
        ++count_[lag];
    }
    while (!origins_.empty() && samples_ - origins_.front().start >= maxLag_) origins_.pop_front();
    ++samples_;
}

Eigen::VectorXd SelfScattering::mean() const
{
    Eigen::VectorXd out(maxLag_ + 1);
    for (Index l = 0; l <= maxLag_; ++l)
        out[l] = count_[l] > 0 ? sum_[l] / static_cast<double>(count_[l]) : std::nan("");
    return out;
}

} // namespace core::observe
