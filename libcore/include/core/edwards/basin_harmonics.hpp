// SPDX-License-Identifier: MIT
/// The harmonic basin of a minimum of E: what its vibrational partition function needs.
///
/// Why: the flat (Edwards) measure counts each mechanically stable packing once, while the thermal
/// inherent-structure ensemble at T weights minimum ν by its basin integral
/// Z_ν(T) = ∫_{B_ν} e^{−E/T}. Converting one into the other divides each sample by
/// z_ν(T) = e^{E_ν/T} Z_ν(T) (physics.md §6.3b). Harmonically, with the rattlers free in their cages,
///   ln z_ν(T) = (d_ν/2) ln(2πT) − ½ L_ν + Σ_rattlers ln v_cage + ln(translation volume),
/// L_ν = ln det′H over the backbone (translations and rattlers removed), d_ν = 3 n_backbone − 3
/// (the translations are common to every minimum and drop out of every ratio). The anharmonic rest
/// is measured by basin_integration.hpp.
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/edwards/jammed_energy.hpp"
#include "core/particle_system.hpp"

#include <string>
#include <vector>

namespace core::edwards {

/// What the Hessian says the point is. Only a Minimum enters the flat weights.
enum class BasinKind {
    Minimum,  ///< no negative mode and exactly the 3 translations as zero modes of the backbone
    Saddle,   ///< a negative mode of the backbone Hessian: a saddle taken for a minimum
    Floppy,   ///< a zero mode beyond the translations in the backbone (a loose particle, a mechanism)
    Empty,    ///< no backbone at all (every sphere a rattler: not a jammed state)
};

/// "minimum", "saddle", "floppy", "empty": the names written to files.
std::string toString(BasinKind kind);

struct BasinParams {
    double zeroModeTolerance = 1e-10; ///< a zero mode: |λ| ≤ this · max λ (as the stationary-point search)
    double negativeTolerance = 1e-10; ///< a negative mode: λ < −this · max λ
    Index cageVoxels = 110592;        ///< voxels (48³) of the cube a rattler's cage is flood-filled in
    bool allImages = false;           ///< every overlapping image (tiny boxes; evaluateLandscapeAllImages)
    double skin = 5e-6;               ///< neighbour-list skin of the landscape evaluation [m]
};

struct BasinHarmonics {
    BasinKind kind = BasinKind::Empty;
    Index backbone = 0;             ///< spheres with ≥ 4 contacts among the backbone (iterated)
    Index rattlers = 0;             ///< the others (free in a cage at the minimum)
    std::vector<bool> inBackbone;   ///< per sphere: true for the backbone, false for a rattler
    Index modes = 0;                ///< d_ν = 3·backbone − 3, the backbone's vibrational modes
    Index negativeModes = 0;
    Index extraZeroModes = 0;       ///< zero modes of the backbone beyond the 3 translations
    double logPseudoDeterminant = 0.0; ///< L_ν = Σ ln λ over the backbone's positive modes (H in N/m)
    double softestRatio = 0.0;      ///< smallest positive λ over the largest
    double logCageVolume = 0.0;     ///< Σ over rattlers of ln(free volume of its cage [m³])
    double energy = 0.0;            ///< E at the point [J]
    Mat3 pressureTensor = Mat3::Zero(); ///< contact pressure tensor P_ab (physics.md §4.3) [Pa]

    double pressure() const { return pressureTensor.trace() / 3.0; }
    /// σ_xy = −P_xy [Pa].
    double shearStress() const { return -pressureTensor(kFlowAxis, kGradientAxis); }
};

/// The contact pressure tensor of a landscape, P_ab = (1/V) Σ_contacts r n_a (−V') n_b [Pa].
Mat3 landscapePressureTensor(const Landscape& landscape, double volume);

/// The same for the frictionless Hertz E of `particles` in `box` (the stress of an inherent
/// structure: sheared states keep a residual σ_xy at their minimum) [Pa].
Mat3 elasticPressureTensor(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box, double skin);

/// Analyses the configuration `particles` (positions; assumed a minimum of the frictionless Hertz
/// E, e.g. from minimize::quenchToMinimum) in `box`: rattlers removed iteratively (fewer than 4
/// contacts, d + 1 in 3D frictionless), the dense backbone Hessian's spectrum (one eigen-
/// decomposition, ~35 ms at N = 200), each rattler's cage volume (the positions where it overlaps
/// no backbone sphere, flood-filled on voxels of a cube grown until it holds the cage), and the stress.
/// The cage term is the T → 0 limit of the rattler's configurational integral: exact for a
/// rattler whose cage walls are hard on the scale of T, an approximation otherwise.
BasinHarmonics analyseBasin(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box, const BasinParams& params);

/// ln of the harmonic z_ν(T) up to the constant common to every minimum (the translations):
/// (d_ν/2) ln(2πT) − ½ L_ν + logCageVolume, in ln of m^(d_ν + 3·rattlers). @pre kind == Minimum, T > 0 [J]
double logHarmonicBasin(const BasinHarmonics& basin, double temperature);

} // namespace core::edwards
