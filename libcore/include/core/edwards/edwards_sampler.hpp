// SPDX-License-Identifier: MIT
/// EdwardsSampler: Langevin dynamics on U = (T_aux/T*) E + E_J at temperature T_aux.
#pragma once

#include "core/box.hpp"
#include "core/contact/hertz.hpp"
#include "core/edwards/jammed_energy.hpp"
#include "core/integrate/langevin.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/particle_system.hpp"
#include "core/random/random_stream.hpp"
#include "core/simulation.hpp"

#include <optional>

namespace core::edwards {

/// Sampling parameters that do not change along a schedule.
struct SamplerParams {
    double jammedCoefficient = 1.0; ///< c_J [m/N], ≥ 0 (0: U = aE, the canonical sampler)
    double skin = 10e-6;            ///< neighbour-list skin [m]
    double targetOmegaDt = 0.2;     ///< ω_max Δt chosen at every re-check (Verlet limit: 2)
    double frictionRatio = 0.004;   ///< Langevin friction γ = frictionRatio · ω_max (docs/edwards_anneal.md: slow modes)
    Index recheckEvery = 500;       ///< steps between re-checks of Δt (and on any temperature change of a segment)
    /// Sum over every overlapping image (evaluateLandscapeAllImages) instead of the neighbour
    /// list's minimum image: for boxes smaller than 2(R_i + R_j + skin), O(N²), tiny systems only.
    bool allImages = false;
};

/// Samples P(X) ∝ exp[−E/T* − E_J/T_aux] (physics.md §6.1) by BAOAB Langevin dynamics (§7.1) on
/// U = a E + E_J, a = T_aux/T*, at temperature T_aux. Not a velocity rescaler: BAOAB samples the
/// canonical measure of U exactly for harmonic modes, whatever Δt within stability.
///
/// Masses are the physical (glass) masses: configurational sampling does not depend on them, and
/// rescaling all of them by one factor only rescales time, leaving steps per relaxation unchanged.
/// The time step follows the stiffest mode of the full U (ω_max, power iteration on
/// M^{-1/2}(aH + 2c_J H²)M^{-1/2}), re-checked every `recheckEvery` steps, whenever the stiffest
/// contact has stiffened by 10% (recheckDue()), and at every segment start.
///
/// The force is kept as its two parts (elastic F = −∇E and ∇E_J), so a change of a costs no
/// re-evaluation: particles.force = a F − ∇E_J is rebuilt from them.
class EdwardsSampler {
public:
    /// @param tStar, tAux the temperatures [J] > 0 the sampler starts at
    EdwardsSampler(ParticleSystem particles, Box box, contact::Hertz hertz, SamplerParams params, double tStar,
                   double tAux);

    /// Continues from state() bit-identically (the landscape is a function of the positions and is
    /// recomputed; Δt, friction, neighbour order and the noise generator come from the state).
    /// When the time step was last re-checked; part of a mid-path checkpoint (the next re-check
    /// must fall on the same step).
    struct RecheckClock {
        Index lastRecheck = 0;
        double stiffness = 0.0;  ///< max V'' at that re-check [N/m]
        double omegaDt = 0.0;
    };
    static EdwardsSampler fromState(const SimulationState& state, contact::Hertz hertz, SamplerParams params,
                                    double tStar, const std::optional<RecheckClock>& clock = std::nullopt);
    RecheckClock recheckClock() const { return {lastRecheck_, stiffnessAtRecheck_, omegaDt_}; }
    SimulationState state() const;

    /// Sets T* and T_aux [J] for the following steps (the bath temperature and the weight a).
    void setTemperatures(double tStar, double tAux);
    /// Restarts the Langevin noise from `seed` (each path has its own stream).
    void setNoiseSeed(std::uint64_t seed);
    /// Re-chooses Δt (and γ) from ω_max of U, with the weight a taken as the larger of the current
    /// one and `energyWeightAhead` (the value a will reach before the next re-check).
    void recheckTimeStep(double energyWeightAhead = 0.0);

    /// True when Δt is due for a re-check: `recheckEvery` steps since the last one, or the stiffest
    /// contact has stiffened by more than 10%. The caller re-checks (it knows a ahead).
    bool recheckDue() const
    {
        return step_ - lastRecheck_ >= params_.recheckEvery || landscape_.maxStiffness > 1.1 * stiffnessAtRecheck_;
    }

    /// One BAOAB step at T_aux (does not re-check Δt: see recheckDue()).
    void step();
    /// One velocity-Verlet step on U, without the bath (energy-conservation tests).
    void stepWithoutBath();

    const ParticleSystem& particles() const { return particles_; }
    ParticleSystem& particles() { return particles_; }
    const Box& box() const { return box_; }
    const Landscape& landscape() const { return landscape_; }
    const neighbor::NeighborList& neighbors() const { return neighbors_; }
    double timeStep() const { return dt_; }
    double friction() const { return bath_.friction; }
    double time() const { return time_; }
    Index stepCount() const { return step_; }
    double tStar() const { return tStar_; }
    double tAux() const { return bath_.temperature; }
    /// a = T_aux/T*.
    double energyWeight() const { return bath_.temperature / tStar_; }
    double jammedCoefficient() const { return params_.jammedCoefficient; }
    /// ω_max Δt at the latest re-check.
    double omegaDt() const { return omegaDt_; }
    /// Number of re-checks of Δt so far.
    Index rechecks() const { return rechecks_; }

    /// U = a E + E_J [J].
    double potential() const { return energyWeight() * landscape_.energy + landscape_.jammedEnergy; }
    /// ∇U·∇E = a|F|² − ∇E_J·F, the numerator of T_conf = ⟨∇U·∇E⟩/⟨∇²E⟩ (physics.md §7.2) [N²].
    double configurationalNumerator() const;
    /// (2/3N) Σ ½ m c², all translational degrees of freedom [J].
    double kineticTemperature() const;
    /// ½ Σ m c² [J].
    double kineticEnergy() const;

private:
    EdwardsSampler(ParticleSystem particles, Box box, contact::Hertz hertz, SamplerParams params);
    void computeLandscape();
    void assembleForce();

    ParticleSystem particles_;
    Box box_;
    contact::Hertz hertz_;
    SamplerParams params_;
    neighbor::NeighborList neighbors_;
    Landscape landscape_;
    integrate::Langevin bath_{0.0, 0.0};
    std::optional<random::RandomStream> noise_;
    std::uint64_t noiseSeed_ = 0;
    double tStar_ = 1.0;
    double dt_ = 0.0;
    double time_ = 0.0;
    double omegaDt_ = 0.0;
    double stiffnessAtRecheck_ = 0.0;
    Index step_ = 0;
    Index lastRecheck_ = 0;
    Index rechecks_ = 0;
};

} // namespace core::edwards
