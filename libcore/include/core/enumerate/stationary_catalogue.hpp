// SPDX-License-Identifier: MIT
/// A catalogue of distinct stationary points of E: each class recorded once up to translation,
/// permutation of equal spheres and the cubic point group, with what its configurational weights
/// need (E, index, zero modes, ln|det′H|, marginality, symmetry number), and the weighted averages
/// over it (Makse–Kurchan, harmonic inherent-structure and flat weights).
#pragma once

#include "core/box.hpp"
#include "core/minimize/stationary_point.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace core::enumerate {

/// One class of stationary points.
struct StationaryRecord {
    Eigen::Matrix3Xd position;    ///< one representative (wrapped) [m]
    Eigen::VectorXd eigenvalues;  ///< of the Hessian of E, ascending [N/m]
    double energy = 0.0;          ///< E [J]
    double maxForce = 0.0;        ///< max_i |∇_i E| at the representative [N]
    Index index = 0;              ///< negative modes (λ < −zero threshold)
    Index zeroModes = 0;          ///< |λ| ≤ zeroModeTolerance·max|λ|, translations included
    double logPseudoDeterminant = 0.0; ///< ln|det′H| (H in N/m), over the non-zero modes
    double marginality = 0.0;     ///< min non-zero |λ| / max |λ|
    Index contacts = 0;           ///< contacting images
    Index rattlers = 0;           ///< spheres with fewer than 4 contacts (4 = d+1, frictionless)
    Index symmetryNumber = 1;     ///< σ: order of the stabiliser (cubic_symmetry.hpp)
    Index timesFound = 0;         ///< searches that ended in this class
    Index firstFound = 0;         ///< the search (0-based) that found it first
    /// Zero modes beyond the 3 translations (rattlers, degenerate directions).
    Index extraZeroModes() const { return zeroModes - 3; }
    bool isMinimum() const { return index == 0; }
};

struct CatalogueParams {
    double energyTolerance = 1e-8;     ///< same class only if |ΔE| ≤ this·E
    double spectrumTolerance = 1e-5;   ///< and every sorted λ within this·max|λ|
    double alignmentTolerance = 0.0;   ///< and an explicit alignment within this distance [m]
};

/// Distinct stationary points, filtered by the fingerprint (E, sorted spectrum) and confirmed by
/// an explicit alignment. The box must be cubic and unsheared (cubic_symmetry.hpp).
class StationaryCatalogue {
public:
    StationaryCatalogue(Box box, Eigen::VectorXi species, CatalogueParams params);

    /// Adds `candidate` (its symmetryNumber is computed here) or counts it as a further find of
    /// the class it aligns with. Returns the class's position in records() and whether it is new.
    std::pair<Index, bool> insert(StationaryRecord candidate, Index search);

    const std::vector<StationaryRecord>& records() const { return records_; }
    const Box& box() const { return box_; }
    const Eigen::VectorXi& species() const { return species_; }
    /// Fingerprint matches that the alignment rejected (distinct points with the same E and
    /// spectrum to tolerance: should be rare; a large count means the tolerances are too loose).
    Index fingerprintCollisions() const { return collisions_; }

private:
    Box box_;
    Eigen::VectorXi species_;
    CatalogueParams params_;
    std::vector<StationaryRecord> records_;
    Index collisions_ = 0;
};

/// Configurational weights of a class at temperature T (E/T in the exponent):
enum class ClassWeight {
    MakseKurchan,  ///< e^{−E/T}/(σ|det′H|): the T_aux → 0 limit of the Makse–Kurchan measure (physics.md §6.3)
    HarmonicBasin, ///< e^{−E/T}/(σ√det′H): the harmonic inherent-structure weight (minima only)
    Flat,          ///< e^{−E/T}/σ
};

/// A weighted average over selected classes.
struct ClassAverage {
    double meanEnergy = 0.0;          ///< Σ p_ν E_ν [J]
    std::vector<double> probability;  ///< p_ν per record (0 for classes not selected)
    double effectiveClasses = 0.0;    ///< 1/Σ p_ν²
};

/// p_ν ∝ weight(ν, T) over the records `select` accepts (all with the same number of zero modes,
/// or the weights of different powers of the temperature are compared: the caller selects).
/// @pre T > 0 [J]; at least one record selected
ClassAverage weighClasses(const std::vector<StationaryRecord>& records, double temperature, ClassWeight weight,
                          const std::function<bool(const StationaryRecord&)>& select);

/// ln of the weight of one class (see ClassWeight).
double logClassWeight(const StationaryRecord& record, double temperature, ClassWeight weight);

} // namespace core::enumerate
