// SPDX-License-Identifier: MIT
/// Material constants of the grains and their Hertz–Mindlin combinations.
#pragma once

namespace core::contact {

/// Elastic and frictional constants of one grain material (physics.md §2.2).
/// Defaults: soda-lime glass beads as in Makse et al. (G = 29 GPa, ν = 0.2); the density is not in
/// the paper and is the usual value for glass.
struct Material {
    double shearModulus = 29e9;  ///< G [Pa]
    double poissonRatio = 0.2;   ///< ν, in (−1, 0.5)
    double density = 2500.0;     ///< ρ [kg/m³]
    double friction = 0.3;       ///< Coulomb coefficient μ ≥ 0 (used only by frictional laws)
    double dampingRatio = 0.2;   ///< ζ of the normal viscous damping, in [0, 1)

    /// E* = G/(1−ν) for two grains of this material (= E/[2(1−ν²)], physics.md §2.1) [Pa].
    double effectiveModulus() const { return shearModulus / (1.0 - poissonRatio); }
    /// G* = G/[2(2−ν)] for two grains of this material [Pa]; tangential stiffness 8G*a.
    double effectiveShearModulus() const { return shearModulus / (2.0 * (2.0 - poissonRatio)); }
};

/// Checks every field and throws InputError naming the first one out of range.
void validate(const Material& material);

/// Restitution coefficient of a binary Hertz collision with the normal damping of `Hertz`
/// (F_d = −2ζ√(m* k_n(δ)) v_n, k_n = 2E*√(R*δ)). The law is scale-free, so e depends on ζ only; it
/// is computed once by integrating the dimensionless collision with GSL's rk8pd to 1e-10.
double restitutionCoefficient(double dampingRatio);

/// Inverse of restitutionCoefficient: the ζ that gives restitution e ∈ (0, 1] (GSL Brent root).
double dampingRatioForRestitution(double restitution);

} // namespace core::contact
