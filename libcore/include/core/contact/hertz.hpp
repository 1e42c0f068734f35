// SPDX-License-Identifier: MIT
/// Hertz normal contact with a viscous damping of constant damping ratio.
#pragma once

#include "core/contact/contact_geometry.hpp"

#include <cmath>

namespace core::contact {

/// Normal part of a contact force.
struct NormalForce {
    double magnitude;  ///< elastic + viscous, clamped at 0 (no tensile force) [N]
    double stiffness;  ///< k_n = dF/dδ = 2E*a [N/m]
};

/// Hertz normal force F = (4/3) E* √R* δ^{3/2}, energy V = (8/15) E* √R* δ^{5/2} (physics.md §2.1),
/// with a viscous force −2ζ √(m* k_n) v_n, k_n = 2E*√(R*δ) (the Tsuji et al. 1992 form: a
/// constant damping ratio ζ per contact, so the restitution coefficient does not depend on the
/// impact velocity; see restitutionCoefficient()).
struct Hertz {
    struct Params {
        double effectiveModulus; ///< E* [Pa]
        double dampingRatio;     ///< ζ ≥ 0
    };
    Params params;

    /// Elastic force magnitude [N] at overlap δ [m] and R* [m].
    double elasticForce(double overlap, double effectiveRadius) const
    {
        return (4.0 / 3.0) * params.effectiveModulus * std::sqrt(effectiveRadius * overlap) * overlap;
    }
    /// Elastic energy (8/15) E* √R* δ^{5/2} [J].
    double energy(double overlap, double effectiveRadius) const
    {
        return (8.0 / 15.0) * params.effectiveModulus * std::sqrt(effectiveRadius * overlap) *
               overlap * overlap;
    }
    /// Normal stiffness 2E*√(R*δ) [N/m].
    double stiffness(double overlap, double effectiveRadius) const
    {
        return 2.0 * params.effectiveModulus * std::sqrt(effectiveRadius * overlap);
    }

    /// Elastic + viscous normal force on i along +n; clamped at zero so that a separating pair
    /// never attracts (LAMMPS' pair granular without limit_damping does not clamp).
    [[gnu::always_inline]] NormalForce evaluate(const ContactGeometry& g) const
    {
        const double k = 2.0 * params.effectiveModulus * g.contactRadius;
        const double elastic = (2.0 / 3.0) * k * g.overlap;
        const double viscous = -2.0 * params.dampingRatio * std::sqrt(g.effectiveMass * k) * g.normalSpeed;
        // (One sqrt for a and one for √(m* k): the fourth root δ^{1/4} has no cheaper form.)
        return {std::max(elastic + viscous, 0.0), k};
    }
};

} // namespace core::contact
