// SPDX-License-Identifier: MIT
/// The Edwards landscape: Hertz energy and forces, E_J and its gradient, Hessian products.
#include "core/edwards/jammed_energy.hpp"

#include <cmath>

namespace core::edwards {

void evaluateLandscape(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box,
                       const neighbor::NeighborList& neighbors, double jammedCoefficient, Landscape& out)
{
    const Index n = particles.size();
    out.force.setZero(3, n);
    out.jammedGradient.setZero(3, n);
    out.contacts.clear();
    out.energy = 0.0;
    out.laplacian = 0.0;
    out.maxStiffness = 0.0;
    const auto& pairs = neighbors.pairs();
    const auto& constants = neighbors.constants();
    for (std::size_t slot = 0; slot < pairs.size(); ++slot) {
        const neighbor::Pair pair = pairs[slot];
        const neighbor::PairConstants& pc = constants[slot];
        const PairImage image = box.separation(particles.position.col(pair.i), particles.position.col(pair.j));
        const double distanceSquared = image.dr.squaredNorm();
        if (distanceSquared >= pc.contactDistance * pc.contactDistance) continue;
        const double distance = std::sqrt(distanceSquared);
        const double overlap = pc.contactDistance - distance;
        LandscapeContact c{pair.i, pair.j, image.dr / distance, distance,
                           -hertz.elasticForce(overlap, pc.effectiveRadius),
                           hertz.stiffness(overlap, pc.effectiveRadius)};
        const Vec3 f = -c.firstDerivative * c.normal;
        out.force.col(pair.i) += f;
        out.force.col(pair.j) -= f;
        out.energy += hertz.energy(overlap, pc.effectiveRadius);
        out.laplacian += 2.0 * (c.secondDerivative + 2.0 * c.firstDerivative / distance);
        out.maxStiffness = std::max(out.maxStiffness, c.secondDerivative);
        out.contacts.push_back(c);
    }
    // Second pass: needs every F_i complete, hence after the first. Skipped for c_J = 0 (the
    // canonical sampler), where ∇E_J = 0 exactly.
    const double twoC = 2.0 * jammedCoefficient;
    if (twoC != 0.0) {
        for (const LandscapeContact& c : out.contacts) {
            const Vec3 g = -twoC * c.stiffnessTimes(out.force.col(c.i) - out.force.col(c.j));
            out.jammedGradient.col(c.i) += g;
            out.jammedGradient.col(c.j) -= g;
        }
    }
    out.jammedEnergy = jammedCoefficient * out.force.squaredNorm();
}

void hessianTimes(const Landscape& landscape, const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& out)
{
    out.setZero(3, v.cols());
    for (const LandscapeContact& c : landscape.contacts) {
        const Vec3 k = c.stiffnessTimes(v.col(c.i) - v.col(c.j));
        out.col(c.i) += k;
        out.col(c.j) -= k;
    }
}

Eigen::MatrixXd hessianOfEnergy(const Landscape& landscape, Index particleCount)
{
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3 * particleCount, 3 * particleCount);
    for (const LandscapeContact& c : landscape.contacts) {
        const Mat3 k = c.stiffness();
        const Index i = 3 * static_cast<Index>(c.i);
        const Index j = 3 * static_cast<Index>(c.j);
        h.block<3, 3>(i, i) += k;
        h.block<3, 3>(j, j) += k;
        h.block<3, 3>(i, j) -= k;
        h.block<3, 3>(j, i) -= k;
    }
    return h;
}

double maxAngularFrequency(const Landscape& landscape, const ParticleSystem& particles, double energyWeight,
                           double jammedCoefficient, int iterations)
{
    const Index n = particles.size();
    const Eigen::RowVectorXd invSqrtMass = particles.inverseMass.cwiseSqrt().transpose();
    // Fixed, non-symmetric start so that no mode is missed by symmetry.
    Eigen::Matrix3Xd v(3, n);
    for (Index p = 0; p < n; ++p)
        for (int a = 0; a < 3; ++a) v(a, p) = std::sin(1.0 + 0.7 * static_cast<double>(3 * p + a));
    v /= v.norm();
    Eigen::Matrix3Xd w, hw, hhw;
    double lambda = 0.0;
    for (int it = 0; it < iterations; ++it) {
        w = v.array().rowwise() * invSqrtMass.array();
        hessianTimes(landscape, w, hw);
        hessianTimes(landscape, hw, hhw);
        Eigen::Matrix3Xd next = (energyWeight * hw + 2.0 * jammedCoefficient * hhw).array().rowwise() * invSqrtMass.array();
        lambda = v.cwiseProduct(next).sum(); // Rayleigh quotient, v normalised
        const double norm = next.norm();
        if (!(norm > 0.0)) return 0.0;
        v = next / norm;
    }
    return std::sqrt(std::max(lambda, 0.0));
}

} // namespace core::edwards
