// SPDX-License-Identifier: MIT
/// The anharmonic part of a basin's vibrational free energy, by thermodynamic integration in
/// temperature of Boltzmann sampling restricted to the basin.
///
/// With Z_ν(T) = ∫_{B_ν} e^{−E/T} and z_ν = e^{E_ν/T} Z_ν, d ln z_ν/dβ = E_ν − ⟨E⟩_ν,T, so
///   ln z_ν(T) = ln z_ν^harmonic(T) + A_ν(T),   A_ν(T) = ∫_0^T E_anh(T′)/T′² dT′,
/// E_anh = ⟨E⟩_ν,T − E_ν − (d_ν/2)T the basin-restricted energy beyond equipartition (Sciortino,
/// Kob & Tartaglia, PRL 83, 3214 (1999); the basin test by quenching as in Martiniani et al., PRE 93,
/// 012906 (2016)). The basin B_ν is that of the sampler's own quench map (FIRE on E): a
/// configuration belongs to it when its quench returns to ν up to a translation, so a permuted or
/// rotated copy of ν is another basin, as in the flat measure's labelled count.
///
/// Sampler: hybrid Monte Carlo (leapfrog on E with the physical masses, Metropolis on E + K at T),
/// an accepted trajectory kept only if its end point quenches back to ν — exact detailed balance
/// for e^{−E/T} restricted to B_ν. The temperatures are visited in increasing order, each
/// starting where the previous one ended.
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/edwards/basin_harmonics.hpp"
#include "core/particle_system.hpp"
#include "core/random/random_stream.hpp"

#include <cstdint>
#include <vector>

namespace core::edwards {

struct BasinSamplingParams {
    std::vector<double> temperatures;  ///< the integration grid [J], increasing; the first low enough that E_anh ∝ T² below it
    Index samples = 400;               ///< trajectories per temperature after equilibration (virial estimate)
    Index directSamplesFactor = 4;     ///< × samples where the direct estimate is used (from a factor 8 below the first escape up)
    Index equilibration = 100;         ///< trajectories per temperature before (the step size adapts there only)
    Index leapfrogSteps = 40;          ///< mean trajectory length (drawn uniformly in [L/2, 3L/2]); the quench, not the force, sets the cost
    double initialOmegaDt = 0.5;       ///< leapfrog step as ω_max Δt at the start of the adaptation (to ½ of the trajectories accepted and in the basin)
    double membershipTolerance = 1e-3; ///< in the basin: every sphere of the quenched point within this·R_min of ν (translation removed)
    double quenchTolerance = 1e-7;     ///< FIRE force tolerance of the membership quench, relative to ⟨F_n⟩
    Index quenchMaxSteps = 50000;
    bool allImages = false;            ///< every overlapping image (tiny boxes)
    double skin = 5e-6;                ///< neighbour-list skin [m]
    std::uint64_t seed = 1;
};

struct BasinIntegration {
    double minimumEnergy = 0.0;              ///< E_ν [J]
    Index modes = 0;                         ///< d_ν
    std::vector<double> temperature;         ///< [J]
    std::vector<double> meanEnergy;          ///< ⟨E⟩_ν,T [J]
    std::vector<double> anharmonicEnergy;    ///< E_anh at each T [J]: the virial form well below the first escape, the direct one above
    std::vector<double> meanEnergyError;     ///< the error of the estimate used [J]
    std::vector<bool> usesVirial;
    std::vector<double> directAnharmonicEnergy; ///< ⟨E⟩ − E_ν − (d/2)T [J]
    std::vector<double> directError;
    std::vector<double> virialAnharmonicEnergy; ///< ⟨E − E_ν − ½ Δx·∇E⟩ [J]: the same up to the basin's surface term, without the harmonic noise
    std::vector<double> virialError;
    std::vector<double> logAnharmonic;       ///< A_ν(T) [1]
    std::vector<double> logAnharmonicError;  ///< its error from the ⟨E⟩ errors [1]
    std::vector<double> acceptance;          ///< Metropolis acceptance of the trajectories
    std::vector<double> escapes;             ///< share of Metropolis-accepted trajectories that left the basin (rejected)
    std::vector<double> moved;               ///< share of trajectories accepted and in the basin (the step adapts it to ½)
    Index quenches = 0;                      ///< membership quenches in all
};

/// Integrates A_ν(T) over params.temperatures for the minimum `minimum` (positions at the minimum,
/// e.g. from minimize::quenchToMinimum; its harmonic analysis `basin` from analyseBasin).
/// @throws InputError when the grid is empty or not increasing, or basin.kind is not Minimum
BasinIntegration integrateBasin(const contact::Hertz& hertz, const ParticleSystem& minimum, const Box& box, const BasinHarmonics& basin,
                                const BasinSamplingParams& params);

/// A draw of the integration from its own errors (each E_anh(T_j) moved by a Gaussian of its
/// standard error, A re-integrated): the basin model's uncertainty in a bootstrap.
BasinIntegration perturbIntegration(const BasinIntegration& integration, random::RandomStream& rng);

/// A_ν(T) at any T within the grid by linear interpolation in ln T (A(T) = 0 below the grid's
/// start is not assumed: A(T) ≈ A(T_0)·T/T_0 there, the E_anh ∝ T² regime).
/// @return {value, error}
std::pair<double, double> anharmonicAt(const BasinIntegration& integration, double temperature);

} // namespace core::edwards
