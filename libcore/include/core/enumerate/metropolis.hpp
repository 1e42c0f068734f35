// SPDX-License-Identifier: MIT
/// Metropolis Monte Carlo of the canonical measure e^{−E/T} on the all-images Hertz landscape of
/// a tiny box: the exact reference against which the Langevin sampler of the inherent-structure
/// ensemble is checked.
///
/// Why a second sampler: BAOAB Langevin samples e^{−E/T} only up to its time-step error, and the
/// harmonic superposition of the enumerated minima is exact only as T → 0 (the Hertz
/// anharmonicity shifts ⟨E_IS⟩ by 4–30% on the tiny box). Single-sphere Metropolis moves obey
/// detailed balance with respect to e^{−E/T} exactly (Metropolis et al., J. Chem. Phys. 21, 1087
/// (1953)), with no time step, no forces and no code in common with the MD path except the Hertz
/// pair energy and the periodic images; what both quench to must then agree within statistics.
#pragma once

#include "core/enumerate/stationary_enumeration.hpp"
#include "core/random/random_stream.hpp"

#include <cstdint>

namespace core::enumerate {

/// Random-walk Metropolis: a sphere chosen uniformly, displaced uniformly in a cube of side
/// 2·stepLength, accepted with min(1, e^{−ΔE/T}). The step is tuned only during equilibration
/// (adapting it while sampling would break detailed balance).
class MetropolisSampler {
public:
    /// @param start positions (need not be wrapped: the images are found from any position)
    /// @param temperature T [J], finite and > 0 (InputError otherwise)
    /// @param seed run seed of the move stream (StreamId::Metropolis)
    /// @throws InputError when a sphere overlaps its own periodic image
    MetropolisSampler(const SmallSystem& system, const ParticleSystem& start, double temperature, std::uint64_t seed);

    /// N trial moves.
    void sweep();
    /// Equilibration: `sweeps` sweeps in blocks of 20, after each the step scaled by
    /// e^{2(acceptance − target)} (target in (0, 1)); the counters are reset at the end.
    void equilibrate(Index sweeps, double target = 0.4);

    const ParticleSystem& particles() const { return particles_; }
    /// E of the current configuration, kept by summing the accepted ΔE [J].
    double energy() const { return energy_; }
    /// E recomputed from scratch (to bound the drift of the running sum) [J].
    double recomputedEnergy() const;
    double temperature() const { return temperature_; }
    double stepLength() const { return step_; }
    /// Accepted/attempted moves since construction or the end of equilibrate().
    double acceptance() const { return attempts_ > 0 ? static_cast<double>(accepts_) / static_cast<double>(attempts_) : 0.0; }

private:
    /// Σ over partners and their overlapping images of the Hertz energy of sphere i at `ri` [J].
    double sphereEnergy(Index i, const Vec3& ri) const;

    const SmallSystem& system_;
    ParticleSystem particles_;
    double temperature_;
    double step_;
    double energy_ = 0.0;
    Index attempts_ = 0, accepts_ = 0;
    random::RandomStream rng_;
    mutable std::vector<PairImage> images_;
};

} // namespace core::enumerate
