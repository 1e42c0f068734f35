// SPDX-License-Identifier: MIT
/// NeighborList: Verlet list of candidate contacts built from a Lees–Edwards-aware cell list.
#pragma once

#include "core/box.hpp"
#include "core/particle_system.hpp"

#include <compare>
#include <cstdint>
#include <vector>

namespace core::neighbor {

/// An unordered pair, stored with i < j.
struct Pair {
    std::int32_t i;
    std::int32_t j;
    auto operator<=>(const Pair&) const = default;
};

/// Geometric constants of a listed pair, computed once per build so the pair loop needs no
/// division for them (they were a third of the arithmetic of a contact).
struct PairConstants {
    double contactDistance;        ///< R_i + R_j [m]
    double inverseContactDistance; ///< 1/(R_i + R_j) [1/m]
    double effectiveRadius;        ///< R* = R_i R_j/(R_i + R_j) [m]
    double effectiveMass;          ///< m* = m_i m_j/(m_i + m_j) [kg]
    double inverseEffectiveMass;   ///< 1/m* [1/kg]
};

/// Half Verlet list: every pair with r < R_i + R_j + skin, sorted by (i, j).
///
/// Built in O(N) from a cell list whose cells are at least (2 R_max + skin) wide. Rows of cells
/// that wrap across the y faces are searched around x ∓ offset, so pairs across the sliding
/// Lees–Edwards boundary are found without ghost particles. Systems too small for three cells per
/// axis are searched by all pairs (the result is the same).
///
/// Rebuild test (physics.md §8): the separation of any pair changes by at most
/// |D_i| + |D_j| + |Δγ| |dy|, where D is the non-affine displacement since the build and Δγ the
/// strain since the build (the affine part γ̇ dy is the whole relative drift across the LE boundary
/// as well, because the image offset moves by exactly Δγ L_y). The list is rebuilt when
/// 2 max|D| + |Δγ| (2 R_max + 3 skin) > skin.
class NeighborList {
public:
    /// @param skin extra range beyond contact [m], > 0
    explicit NeighborList(double skin);

    /// Rebuilds the list and remembers the positions and strain it was built at.
    /// @throws InputError when 2 R_max + skin ≥ min(L)/2 (the minimum image would be ambiguous)
    void build(const ParticleSystem& particles, const Box& box);
    /// True when some pair may have come within contact range unseen (the test above).
    bool needsRebuild(const ParticleSystem& particles, const Box& box) const;

    const std::vector<Pair>& pairs() const { return pairs_; }
    /// Constants of pairs()[k], in the same order.
    const std::vector<PairConstants>& constants() const { return constants_; }
    double skin() const { return skin_; }
    /// Number of builds so far.
    Index builds() const { return builds_; }

    /// Everything a restart needs to continue bit-identically: the pair order decides the order
    /// of the force sums, and the reference state decides when the next rebuild happens.
    struct State {
        std::vector<Pair> pairs;
        Eigen::Matrix3Xd referencePosition;
        double referenceStrain = 0.0;
        double maxRadius = 0.0;
        Index builds = 0;
    };
    State state() const { return {pairs_, referencePosition_, referenceStrain_, maxRadius_, builds_}; }
    /// Restores a state() of the same particles (the pair constants are recomputed).
    void restore(const State& state, const ParticleSystem& particles);

private:
    void computeConstants(const ParticleSystem& particles);
    void buildAllPairs(const ParticleSystem& particles, const Box& box);
    void buildFromCells(const ParticleSystem& particles, const Box& box, const Vec3i& cells);

    double skin_;
    double maxRadius_ = 0.0;
    std::vector<Pair> pairs_;
    std::vector<PairConstants> constants_;
    Eigen::Matrix3Xd referencePosition_;
    double referenceStrain_ = 0.0;
    Index builds_ = 0;
    // Cell list scratch, kept between builds to avoid reallocations.
    std::vector<std::int32_t> cellStart_;
    std::vector<std::int32_t> cellParticles_;
    std::vector<std::int32_t> cellOf_;
};

} // namespace core::neighbor
