// SPDX-License-Identifier: MIT
/// The Edwards landscape of frictionless Hertz spheres: E, its forces, Laplacian and Hessian, and
/// the jammed energy E_J = c_J Σ_i |F_i|² with its analytic gradient (physics.md §6.1–6.2).
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/particle_system.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace core::edwards {

/// One overlapping pair i < j with what the second pass needs: the pair stiffness block
/// K_ij = V'' n nᵀ + (V'/r)(I − n nᵀ) is rebuilt from these four numbers.
struct LandscapeContact {
    std::int32_t i;
    std::int32_t j;
    Vec3 normal;           ///< unit vector j → i (minimum image, Lees–Edwards aware)
    double distance;       ///< r [m]
    double firstDerivative;  ///< V'(r) = −F_n < 0 [N]
    double secondDerivative; ///< V''(r) = k_n = 2E*√(R*δ) [N/m]

    /// K v for a 3-vector v [N/m · units of v].
    Vec3 stiffnessTimes(const Vec3& v) const
    {
        const double along = normal.dot(v);
        const double transverse = firstDerivative / distance;
        return transverse * v + (secondDerivative - transverse) * along * normal;
    }
    /// The 3×3 block K_ij [N/m].
    Mat3 stiffness() const
    {
        const double transverse = firstDerivative / distance;
        return transverse * Mat3::Identity() + (secondDerivative - transverse) * normal * normal.transpose();
    }
};

/// Everything one evaluation of the landscape produces.
struct Landscape {
    double energy = 0.0;          ///< E = Σ (8/15)E*√R* δ^{5/2} [J]
    double jammedEnergy = 0.0;    ///< E_J = c_J Σ_i |F_i|² [J]
    double laplacian = 0.0;       ///< ∇²E = Σ_pairs 2[V'' + 2V'/r] [N/m]
    double maxStiffness = 0.0;    ///< max_pairs V'' [N/m]
    Eigen::Matrix3Xd force;       ///< F = −∇E (elastic Hertz force, no damping) [N]
    Eigen::Matrix3Xd jammedGradient; ///< ∇E_J [N]
    std::vector<LandscapeContact> contacts; ///< pairs in contact, in neighbour-list order
};

/// Evaluates E, F, ∇²E and the contact list in a pass over the neighbour list, then
/// ∇_k E_J = −2 c_J Σ_j K_kj (F_k − F_j) in one pass over the contacts (the images are those of
/// the first pass, so pairs across periodic and Lees–Edwards boundaries are handled alike).
/// Only the elastic part of the Hertz law is used: the landscape has no damping.
/// @param jammedCoefficient c_J [m/N], ≥ 0 (0: ∇E_J = 0 and E_J = 0 without the second pass)
void evaluateLandscape(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box,
                       const neighbor::NeighborList& neighbors, double jammedCoefficient, Landscape& out);

/// The same landscape summed over every overlapping image of every pair (Box::imageSeparations),
/// for boxes smaller than twice the contact range, where a pair touches through two images at
/// once and the minimum image of evaluateLandscape() gives a different, kinked E. Each contacting
/// image is one entry of `contacts` (so hessianTimes, hessianOfEnergy and ∇E_J need no change),
/// with j's index: a particle's force sums over all images of its partners.
/// Relation to the production path: the neighbour list keeps one (the minimum) image per pair and
/// requires min L > 2(R_i + R_j + skin); in such a box no pair has a second image within contact,
/// so both give the same contacts, E, F, H and ∇E_J up to the order of summation (unit test
/// AllImagesLandscape.MatchesNeighbourListOnLargeBox). Cost O(N² · images): tiny boxes only.
/// @pre no sphere overlaps its own image (shortest lattice vector > 2 R_max), else InputError
/// @param jammedCoefficient c_J [m/N], ≥ 0
void evaluateLandscapeAllImages(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box,
                                double jammedCoefficient, Landscape& out);

/// out = H v, H the Hessian of E (H_ij = −K_ij, H_ii = Σ_j K_ij), from the contacts of `landscape`.
void hessianTimes(const Landscape& landscape, const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& out);

/// The dense 3N×3N Hessian of E (row/column 3p + α for particle p, axis α) [N/m].
Eigen::MatrixXd hessianOfEnergy(const Landscape& landscape, Index particleCount);

/// Largest angular frequency of the linearised dynamics of U = a E + E_J, with E_J's Hessian
/// taken as its Gauss–Newton part 2 c_J H² (exact at force balance; physics.md §6.4):
/// ω_max² = λ_max(M^{-1/2}(aH + 2c_J H²)M^{-1/2}), by `iterations` power iterations from a fixed
/// start (deterministic, so a restarted run chooses the same Δt) [1/s].
double maxAngularFrequency(const Landscape& landscape, const ParticleSystem& particles, double energyWeight,
                           double jammedCoefficient, int iterations = 40);

} // namespace core::edwards
