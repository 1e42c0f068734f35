// SPDX-License-Identifier: MIT
/// The Edwards landscape: Hertz energy and forces, E_J and its gradient, Hessian products.
#include "core/edwards/jammed_energy.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace core::edwards {

namespace {

void clearLandscape(Index n, Landscape& out)
{
    out.force.setZero(3, n);
    out.jammedGradient.setZero(3, n);
    out.contacts.clear();
    out.energy = 0.0;
    out.laplacian = 0.0;
    out.maxStiffness = 0.0;
}

/// Adds the pair (i, image of j) at separation dr = r_i − r_j^image if it overlaps: E, F, ∇²E and
/// one contact entry. The one per-contact step of both evaluation paths. Forced inline: as a call
/// it cost the sampler 8% (32.5 against 30.2 s per 10⁶ steps for N = 200, measured side by side).
[[gnu::always_inline]] inline void addPair(const contact::Hertz& hertz, std::int32_t i, std::int32_t j, const Vec3& dr, double contactDistance,
             double effectiveRadius, Landscape& out)
{
    const double distanceSquared = dr.squaredNorm();
    if (distanceSquared >= contactDistance * contactDistance) return;
    const double distance = std::sqrt(distanceSquared);
    const double overlap = contactDistance - distance;
    LandscapeContact c{i, j, dr / distance, distance, -hertz.elasticForce(overlap, effectiveRadius),
                       hertz.stiffness(overlap, effectiveRadius)};
    const Vec3 f = -c.firstDerivative * c.normal;
    out.force.col(i) += f;
    out.force.col(j) -= f;
    out.energy += hertz.energy(overlap, effectiveRadius);
    out.laplacian += 2.0 * (c.secondDerivative + 2.0 * c.firstDerivative / distance);
    out.maxStiffness = std::max(out.maxStiffness, c.secondDerivative);
    out.contacts.push_back(c);
}

/// Second pass: ∇E_J = −2c_J Σ_j K_kj (F_k − F_j) and E_J; needs every F_i complete. Skipped for
/// c_J = 0 (the canonical sampler), where ∇E_J = 0 exactly.
void addJammedEnergy(double jammedCoefficient, Landscape& out)
{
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

} // namespace

void evaluateLandscape(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box,
                       const neighbor::NeighborList& neighbors, double jammedCoefficient, Landscape& out)
{
    clearLandscape(particles.size(), out);
    const auto& pairs = neighbors.pairs();
    const auto& constants = neighbors.constants();
    for (std::size_t slot = 0; slot < pairs.size(); ++slot) {
        const neighbor::Pair pair = pairs[slot];
        const neighbor::PairConstants& pc = constants[slot];
        const PairImage image = box.separation(particles.position.col(pair.i), particles.position.col(pair.j));
        addPair(hertz, pair.i, pair.j, image.dr, pc.contactDistance, pc.effectiveRadius, out);
    }
    addJammedEnergy(jammedCoefficient, out);
}

void evaluateLandscapeAllImages(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box,
                                double jammedCoefficient, Landscape& out)
{
    const Index n = particles.size();
    clearLandscape(n, out);
    if (n == 0) return;
    std::vector<PairImage> images;
    const double maxRadius = particles.radius.maxCoeff();
    box.imageSeparations(Vec3::Zero(), Vec3::Zero(), 2.0 * maxRadius, images);
    if (!images.empty()) {
        std::ostringstream msg;
        msg << "all-images landscape: a sphere of radius " << maxRadius << " m overlaps its own image at "
            << images.front().dr.norm() << " m (box " << box.length().transpose() << " m); the self-energy is not modelled";
        throw InputError(msg.str());
    }
    for (Index i = 0; i < n; ++i)
        for (Index j = i + 1; j < n; ++j) {
            const double ri = particles.radius(i), rj = particles.radius(j);
            const double contactDistance = ri + rj;
            const double effectiveRadius = ri * rj / contactDistance;
            box.imageSeparations(particles.position.col(i), particles.position.col(j), contactDistance, images);
            for (const PairImage& image : images)
                addPair(hertz, static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), image.dr, contactDistance,
                        effectiveRadius, out);
        }
    addJammedEnergy(jammedCoefficient, out);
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
