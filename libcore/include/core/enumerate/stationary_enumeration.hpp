// SPDX-License-Identifier: MIT
/// Enumeration of the stationary points of E for a few Hertz spheres in a tiny periodic cube:
/// Newton searches (minimize::findStationaryPoint, any index) from random starts, every
/// overlapping image counted (edwards::evaluateLandscapeAllImages), distinct classes collected in
/// a StationaryCatalogue, with the discovery curve that says whether the enumeration saturated.
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/material.hpp"
#include "core/enumerate/stationary_catalogue.hpp"
#include "core/particle_system.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace core::enumerate {

/// A bidisperse assembly in a cube: largeCount spheres of R_L and smallCount of sizeRatio·R_L.
struct SmallSystemSpec {
    Index largeCount = 4;
    Index smallCount = 4;
    double largeRadius = 50e-6; ///< R_L [m]
    double sizeRatio = 0.818;   ///< R_S/R_L in (0, 1]
    double phi = 0.75;          ///< volume fraction, in (0, 1)
};

/// The spheres (species 1 large, 0 small; positions at the origin), the cubic box of volume
/// Σ(4/3)πR³/φ and the frictionless, undamped Hertz law of `material`.
struct SmallSystem {
    ParticleSystem particles;
    Box box{Vec3::Ones()};
    contact::Hertz hertz{};
    Eigen::VectorXi species;
};

/// @throws InputError naming the key when the spec is out of range, or when a sphere would
///         overlap its own periodic image (L < 2 R_L: no landscape of distinct spheres)
SmallSystem makeSmallSystem(const SmallSystemSpec& spec, const contact::Material& material);

struct EnumerationParams {
    Index searches = 10000;
    std::uint64_t seed = 1;
    /// Share of starts used as drawn (uniform positions); the others are first relaxed by FIRE on E
    /// for a number of steps drawn log-uniformly in [1, maxRelaxSteps] (up to a full quench).
    double rawFraction = 1.0 / 3.0;
    Index maxRelaxSteps = 20000;
    double relativeForceTolerance = 1e-10; ///< converged: max|∇_i E| < this · ⟨F_n⟩ at the start
    double zeroModeTolerance = 1e-10;      ///< |λ| ≤ this · max|λ| is a zero mode
    double relativeAlignmentTolerance = 1e-5; ///< alignment within this · R_L
    Index newtonIterations = 300;
    Index curveEvery = 100;                ///< searches between points of the discovery curve
};

/// Distinct classes found after a number of searches, by index (entry k: classes of index k).
struct DiscoveryPoint {
    Index searches = 0;
    std::vector<Index> distinctByIndex;
};

struct Enumeration {
    StationaryCatalogue catalogue;
    std::vector<DiscoveryPoint> curve;
    Index converged = 0;   ///< searches that reached a stationary point with contacts
    Index stalled = 0;     ///< ended at a quasi-stationary point (SearchEnd::Stalled)
    Index unfinished = 0;  ///< hit the iteration cap
    Index contactless = 0; ///< converged to a point without contacts, or where every sphere has < 4 (a touching pair in a dilute box): not a jammed state, not recorded
};

/// Describes the stationary point at `position` (Hessian spectrum, contacts, rattlers); the
/// symmetry number is filled in by StationaryCatalogue::insert.
StationaryRecord describeStationaryPoint(const SmallSystem& system, const Eigen::Matrix3Xd& position,
                                         double zeroModeTolerance);

/// Runs params.searches Newton searches from random starts. `progress(k, enumeration)` is called
/// after each search when set.
/// @throws InputError when params.searches < 1
Enumeration enumerateStationaryPoints(const SmallSystem& system, const EnumerationParams& params,
                                      const std::function<void(Index, const Enumeration&)>& progress = {});

} // namespace core::enumerate
