// SPDX-License-Identifier: MIT
/// Symmetry of a configuration of spheres in a periodic cubic box: the 48 operations of the cubic
/// point group O_h, explicit alignment of two configurations up to translation, permutation of
/// equal spheres and O_h, and the symmetry number (order of the stabiliser).
///
/// Why explicit: configurational weights count every labelled copy of a stationary point. A class
/// found once stands for |S_{N_L}|·|S_{N_S}|·48/σ distinct points modulo translation (σ the order
/// of its stabiliser in permutations × O_h × translations), so its weight carries a factor 1/σ.
#pragma once

#include "core/box.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>

namespace core::enumerate {

/// The 48 orthogonal matrices of O_h (signed permutation matrices), identity first.
const std::array<Mat3, 48>& cubicPointGroup();

/// How b is mapped onto a: a_p ≈ g b_{perm(p)} + t (mod the box) for every p.
struct Alignment {
    int operation = 0;           ///< index into cubicPointGroup()
    Vec3 translation;            ///< t [m]
    Eigen::VectorXi permutation; ///< perm(p): the sphere of b that lands on sphere p of a
    double maxDeviation = 0.0;   ///< max_p |a_p − (g b_perm(p) + t)| (minimum image) [m]
};

/// Finds an alignment of b onto a with every sphere within `tolerance` [m] of a sphere of the same
/// species, trying every operation of O_h and every translation that puts a sphere of b on sphere
/// 0 of a. Positions need not be wrapped.
/// @pre box cubic with zero Lees–Edwards offset (the point group of a sheared box is smaller);
///      throws InputError otherwise
/// @pre tolerance well below the closest approach of two sphere centres (the matching is greedy)
std::optional<Alignment> align(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b, const Eigen::VectorXi& species,
                               const Box& box, double tolerance);

/// Symmetry number σ: the number of (g ∈ O_h, permutation of equal spheres) that map x onto
/// itself up to a translation, within `tolerance` [m]. 1 for a generic configuration.
Index symmetryNumber(const Eigen::Matrix3Xd& x, const Eigen::VectorXi& species, const Box& box, double tolerance);

} // namespace core::enumerate
