// SPDX-License-Identifier: MIT
/// What a state of the Edwards landscape is: a minimum or a saddle of E, a quasi-stationary point
/// (a local minimum of E_J = c_J|∇E|² with E_J > 0), near a stationary point, or none of these;
/// with the stationary point a Newton search reaches from it and the inherent structure (the
/// minimum a FIRE quench reaches) below it. One call, one plain result (style.md rule 14).
///
/// Why E_J has minima that are not stationary points of E: ∇E_J = −2c_J H F vanishes whenever
/// the force F lies in the null space of the Hessian H (Doye & Wales, J. Chem. Phys. 116, 3777
/// (2002)). The annealing (physics.md §6) can freeze there with residual forces, so every
/// annealed end state is classified before its energy enters the ergodicity test.
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/minimize/inherent_structure.hpp"
#include "core/minimize/stationary_point.hpp"
#include "core/particle_system.hpp"

#include <string>

namespace core::edwards {

enum class EndStateKind {
    Minimum,         ///< max|F| < forceTolerance·⟨F_n⟩ and no negative Hessian mode
    Saddle,          ///< max|F| < forceTolerance·⟨F_n⟩ with negative modes (index ≥ 1)
    QuasiStationary, ///< not force-balanced, at a local minimum of E_J with E_J > 0 (see classifyEndState)
    NearStationary,  ///< not force-balanced, but Newton converges to a stationary point within nearDistance
    Unresolved,      ///< none of these (still relaxing along slow modes)
};

/// "minimum", "saddle", "quasi-stationary", "near-stationary", "unresolved": the names written to files.
std::string toString(EndStateKind kind);

struct EndStateParams {
    double forceTolerance = 1e-6;    ///< stationary: max_i |F_i| < this·⟨F_n⟩ (issue: 10⁻⁶)
    double negativeTolerance = 1e-6; ///< a negative mode: λ < −this·max|λ|
    double zeroModeTolerance = 1e-10; ///< a zero mode: |λ| ≤ this·max|λ| (translations, rattlers)
    double softModeTolerance = 1e-3;  ///< a soft mode: |λ| < this·max|λ|, for softForceFraction
    double nearDistance = 0.1;       ///< near-stationary: the Newton end point within this·R_min per particle
    double skin = 5e-6;              ///< neighbour-list skin [m]
    double jammedCoefficient = 1.0;  ///< c_J [m/N] of E_J
    Index newtonIterations = 40;     ///< cap of the Newton search (each iteration is one dense eigendecomposition)
    bool allImages = false;          ///< every overlapping image (tiny boxes; see evaluateLandscapeAllImages)
    bool stateOnly = false;          ///< only the state's own numbers (E, E_J, forces, contacts): no Hessian, Newton or quench, kind Unresolved
};

struct EndState {
    EndStateKind kind = EndStateKind::Unresolved;
    // The state itself.
    double energy = 0.0;           ///< E [J]
    double jammedEnergy = 0.0;     ///< E_J [J]
    double maxForce = 0.0;         ///< max_i |F_i| [N]
    double rmsForce = 0.0;         ///< sqrt(Σ|F_i|²/N) [N]
    double meanContactForce = 0.0; ///< ⟨F_n⟩ over contacts [N], the scale of maxForce
    double coordination = 0.0;     ///< Z without rattlers
    Index rattlers = 0;
    Index contacts = 0;
    minimize::HessianSpectrum spectrum; ///< of H at the state
    /// |P_soft F|²/|F|²: the share of the residual force in soft modes of H (|λ| < softModeTolerance·max|λ|,
    /// zero modes included). Near 1: ∇E_J = −2c_J H F is small although F is not.
    double softForceFraction = 0.0;
    /// E_J at the minimum of its local quadratic model, over E_J: E_J* = E_J − ½ ∇E_Jᵀ H_J⁺ ∇E_J, with
    /// H_J = 2c_J (H² + Σ_k F_k-weighted third derivatives) the full Hessian of E_J. Near 1 with
    /// H_J ≥ 0: a local minimum of E_J that keeps its residual forces.
    double jammedMinimumFraction = 0.0;
    Index jammedNegativeModes = 0; ///< eigenvalues of H_J below −negativeTolerance·max|λ(H_J)|
    // The stationary point Newton–Raphson reaches from the state (any index). Not attempted at a
    // stationary or quasi-stationary state (it would not move): `nearest` is then the state itself.
    bool newtonAttempted = false;
    minimize::StationaryPoint nearest;
    // The inherent structure: the minimum of E a FIRE quench reaches.
    minimize::InherentStructure inherent;
    Index inherentNegativeModes = 0;
    bool inherentIsMinimum = false; ///< the quench converged (force balance) and no negative mode

    bool isStationary() const { return kind == EndStateKind::Minimum || kind == EndStateKind::Saddle; }
};

/// Classifies the state of `particles` (positions; velocities ignored) on E of frictionless Hertz
/// spheres in `box`. Cost for N = 200: a few dense 600×600 eigendecompositions (~0.1 s each) plus
/// the Newton iterations (only where neither 1 nor 2 holds). Order of the tests:
///  1. force balance at the state → Minimum or Saddle by the index;
///  2. else H_J ≥ 0 and jammedMinimumFraction ≥ ½ → QuasiStationary;
///  3. else Newton converged within nearDistance → NearStationary;
///  4. else Unresolved.
EndState classifyEndState(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box,
                          const EndStateParams& params);

/// The dense landscape of E for the stationary-point search: E, ∇E and the Hessian of the
/// frictionless Hertz spheres `particles` (radii, species) at coordinates x (flat, unwrapped; each
/// call wraps a copy and keeps its own neighbour list). With `allImages` every overlapping image
/// counts (evaluateLandscapeAllImages; `skin` unused).
minimize::DenseLandscape hertzDenseLandscape(const contact::Hertz& hertz, const ParticleSystem& particles,
                                             const Box& box, double skin, bool allImages = false);

} // namespace core::edwards
