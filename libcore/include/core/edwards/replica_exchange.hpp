// SPDX-License-Identifier: MIT
/// Replica exchange (parallel tempering) over a ladder of temperatures: the inherent-structure
/// ensemble sampled canonically on E at each T, or the Makse–Kurchan measure with a ladder in T_aux.
///
/// Why replica exchange: canonical Langevin on a dense glassy packing at low T stays in the basin
/// it starts in; swaps with hotter replicas carry configurations over the barriers while every
/// rung keeps its exact stationary measure (detailed balance of the swap, Swendsen & Wang, PRL 57,
/// 2607 (1986); Hukushima & Nemoto, JPSJ 65, 1604 (1996); Earl & Deem, PCCP 7, 3910 (2005)).
#pragma once

#include "core/edwards/edwards_sampler.hpp"
#include "core/random/random_stream.hpp"
#include "core/simulation.hpp"
#include "core/types.hpp"

#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace core::edwards {

/// Which measure the rungs sample and which temperature the ladder varies.
enum class ExchangeMode {
    /// Rung k samples e^{−E/T_k} (T* = T_aux = T_k, c_J = 0, so U = E): the canonical measure whose
    /// quenched samples are the inherent-structure ensemble at T_k. Swaps are accepted on E.
    Canonical,
    /// Rung k samples e^{−E/T* − E_J/T_aux,k} at one fixed T* (physics.md §6.1). The factor e^{−E/T*}
    /// is common to every rung, so swaps are accepted on E_J alone.
    MakseKurchan,
};

/// The bookkeeping of a temperature ladder: which replica sits at which rung, the swap attempts
/// between neighbouring rungs (even pairs (0,1), (2,3), … and odd pairs (1,2), (3,4), …
/// alternately) with their own acceptance stream, and the round trips of the replicas.
///
/// Temperatures are exchanged, not configurations: replica r keeps its configuration, its noise
/// stream and its time step, and only its rung changes. Results are then a function of the run
/// seed alone, and a checkpoint is the replicas' states plus state().
class ExchangeLadder {
public:
    /// @param temperatures T_0 < T_1 < … [J], at least two, all finite and > 0 (InputError otherwise)
    /// @param runSeed seed of the acceptance stream (StreamId::ReplicaSwap)
    ExchangeLadder(std::vector<double> temperatures, std::uint64_t runSeed);

    Index size() const { return static_cast<Index>(temperatures_.size()); }
    /// T of rung k [J].
    double temperature(Index rung) const { return temperatures_[static_cast<std::size_t>(rung)]; }
    const std::vector<double>& temperatures() const { return temperatures_; }
    /// The replica at rung k.
    Index replicaAt(Index rung) const { return replicaAt_[static_cast<std::size_t>(rung)]; }
    /// The rung of replica r.
    Index rungOf(Index replica) const { return rungOf_[static_cast<std::size_t>(replica)]; }

    /// log of the Metropolis ratio of exchanging the configurations of rungs i and j, whose
    /// replicas have energies e_i, e_j conjugate to the ladder's temperature:
    ///   ln A = (1/T_i − 1/T_j)(e_i − e_j),   accepted with probability min(1, A).
    /// Canonical: e = E, the measure ∏ e^{−E_k/T_k}. Makse–Kurchan: e = E_J; the rungs' weights
    /// e^{−E/T* − E_J/T_aux,k} share e^{−E/T*}, which cancels from the ratio of the swapped and
    /// unswapped products, leaving exp[−E_J,j/T_i − E_J,i/T_j + E_J,i/T_i + E_J,j/T_j].
    static double logAcceptance(double tI, double tJ, double eI, double eJ) { return (1.0 / tI - 1.0 / tJ) * (eI - eJ); }

    /// Attempts the swaps of this round's pairs (even and odd rounds alternate, starting with
    /// even), each with one uniform draw whether or not it is needed (the stream stays aligned),
    /// and returns the lower rungs k of the accepted pairs (k, k+1). `energyOf(replica)` gives
    /// the conjugate energy e of a replica [J]. Updates the map, the counters and round trips.
    template <class EnergyOf>
    std::vector<Index> attemptSwaps(EnergyOf&& energyOf)
    {
        std::vector<Index> accepted;
        for (Index k = round_ % 2; k + 1 < size(); k += 2) {
            const Index a = replicaAt(k), b = replicaAt(k + 1);
            const double logA = logAcceptance(temperature(k), temperature(k + 1), energyOf(a), energyOf(b));
            const double u = acceptance_.uniform();
            ++attempts_[static_cast<std::size_t>(k)];
            if (!(logA >= 0.0 || u < std::exp(logA))) continue;
            ++accepts_[static_cast<std::size_t>(k)];
            std::swap(replicaAt_[static_cast<std::size_t>(k)], replicaAt_[static_cast<std::size_t>(k + 1)]);
            rungOf_[static_cast<std::size_t>(a)] = k + 1;
            rungOf_[static_cast<std::size_t>(b)] = k;
            accepted.push_back(k);
        }
        ++round_;
        updateRoundTrips();
        return accepted;
    }

    /// Swaps attempted and accepted between rungs k and k+1 (k = 0 … size−2).
    Index attempts(Index pair) const { return attempts_[static_cast<std::size_t>(pair)]; }
    Index accepts(Index pair) const { return accepts_[static_cast<std::size_t>(pair)]; }
    /// accepts/attempts of pair (k, k+1); NaN before the first attempt.
    double acceptanceRate(Index pair) const;
    /// Completed round trips: a replica's return to rung 0 after it reached the top rung, summed
    /// over the replicas.
    Index roundTrips() const { return roundTrips_; }

    /// Everything needed to continue bit-identically (for checkpoints).
    struct State {
        std::vector<Index> replicaAt;
        std::vector<Index> attempts;
        std::vector<Index> accepts;
        std::vector<int> lastEnd; ///< per replica: −1 none yet, 0 last end visited was the bottom, 1 the top
        Index roundTrips = 0;
        Index round = 0;
        std::vector<unsigned char> acceptance; ///< generator state of the acceptance stream
    };
    State state() const;
    /// @throws InputError when the state does not fit this ladder
    void restore(const State& state);

private:
    void updateRoundTrips();

    std::vector<double> temperatures_;
    std::vector<Index> replicaAt_;
    std::vector<Index> rungOf_;
    std::vector<Index> attempts_;
    std::vector<Index> accepts_;
    std::vector<int> lastEnd_;
    Index roundTrips_ = 0;
    Index round_ = 0;
    random::RandomStream acceptance_;
};

/// A ladder of replicas advanced together, with swaps every `swapEvery` steps. Generic in the
/// replica, which must provide
///   void step();                         one step of its own dynamics at its current temperature
///   double exchangeEnergy() const;       the energy conjugate to the ladder temperature [J]
///   void moveToTemperature(double T);    change rung: new bath temperature (velocities rescaled by
///                                        √(T_new/T_old), the time step made valid for it)
/// EdwardsReplica is the one for Hertz packings; the tests also run it on closed-form landscapes
/// (the two-basin and harmonic checks), through this same loop.
template <class Replica>
class ReplicaExchange {
public:
    /// @param replicas replica r starts at rung r (its temperature already set by the caller)
    /// @pre replicas.size() == ladder.size(), swapEvery ≥ 1 (InputError otherwise)
    ReplicaExchange(std::vector<Replica> replicas, ExchangeLadder ladder, Index swapEvery)
        : replicas_(std::move(replicas)), ladder_(std::move(ladder)), swapEvery_(swapEvery)
    {
        if (static_cast<Index>(replicas_.size()) != ladder_.size())
            throw InputError("replica exchange: " + std::to_string(replicas_.size()) + " replicas for " +
                             std::to_string(ladder_.size()) + " temperatures");
        if (swapEvery_ < 1) throw InputError("replica exchange: swap-every = " + std::to_string(swapEvery_) + "; it must be >= 1");
    }

    /// Advances every replica one step; after every `swapEvery`-th step, one round of swaps.
    /// @return true when swaps were attempted after this step
    bool step()
    {
        for (Replica& r : replicas_) r.step();
        ++steps_;
        if (steps_ % swapEvery_ != 0) return false;
        const std::vector<Index> swapped = ladder_.attemptSwaps([&](Index r) { return replica(r).exchangeEnergy(); });
        for (const Index k : swapped) {
            replica(ladder_.replicaAt(k)).moveToTemperature(ladder_.temperature(k));
            replica(ladder_.replicaAt(k + 1)).moveToTemperature(ladder_.temperature(k + 1));
        }
        return true;
    }

    Index stepCount() const { return steps_; }
    /// Sets the step counter (resume: the swap rounds fall on the same steps).
    void setStepCount(Index steps) { steps_ = steps; }
    Index swapEvery() const { return swapEvery_; }
    Index size() const { return ladder_.size(); }
    const ExchangeLadder& ladder() const { return ladder_; }
    ExchangeLadder& ladder() { return ladder_; }
    Replica& replica(Index r) { return replicas_[static_cast<std::size_t>(r)]; }
    const Replica& replica(Index r) const { return replicas_[static_cast<std::size_t>(r)]; }
    /// The replica currently at rung k.
    Replica& atRung(Index rung) { return replica(ladder_.replicaAt(rung)); }
    const Replica& atRung(Index rung) const { return replica(ladder_.replicaAt(rung)); }

private:
    std::vector<Replica> replicas_;
    ExchangeLadder ladder_;
    Index swapEvery_;
    Index steps_ = 0;
};

/// One rung's sampler for a Hertz packing: EdwardsSampler at (T*, T_aux) = (T, T) with c_J = 0 in
/// the canonical mode, at (T*, T_aux,k) in the Makse–Kurchan mode. Re-checks Δt when due before
/// each step (ω_max of U, with a = T_aux/T* as it stands).
class EdwardsReplica {
public:
    /// @param sampler already at this replica's temperatures
    EdwardsReplica(EdwardsSampler sampler, ExchangeMode mode) : sampler_(std::move(sampler)), mode_(mode) {}

    void step()
    {
        if (sampler_.recheckDue()) sampler_.recheckTimeStep();
        sampler_.step();
    }
    /// E (canonical) or E_J (Makse–Kurchan) of the current configuration [J].
    double exchangeEnergy() const
    {
        return mode_ == ExchangeMode::Canonical ? sampler_.landscape().energy : sampler_.landscape().jammedEnergy;
    }
    /// The ladder temperature of this replica: T (canonical) or T_aux [J].
    double temperature() const { return sampler_.tAux(); }
    /// Moves to rung temperature T [J]: velocities × √(T/T_old) (they stay Maxwellian at the new
    /// T, so the swap is exact for positions and momenta together), then the new (T*, T_aux).
    /// Δt: canonical, U = E for every T, so ω_max and Δt depend on the configuration alone, which
    /// did not move: Δt stays valid. Makse–Kurchan: a = T_aux/T* changes, so Δt is re-checked at once.
    void moveToTemperature(double t);

    EdwardsSampler& sampler() { return sampler_; }
    const EdwardsSampler& sampler() const { return sampler_; }
    ExchangeMode mode() const { return mode_; }

private:
    EdwardsSampler sampler_;
    ExchangeMode mode_;
};

/// The noise seed of replica r: a SplitMix64 mix of (run seed, r), so each replica has its own
/// Langevin stream and no two replicas (or runs with different seeds) correlate.
std::uint64_t replicaNoiseSeed(std::uint64_t runSeed, Index replica);

/// The ladder of EdwardsReplicas: replica r starts from `start` at rung r, with its own noise
/// stream (replicaNoiseSeed). Canonical: c_J in `params` is replaced by 0 and tStar is ignored.
/// @param temperatures the rungs' T (canonical) or T_aux (Makse–Kurchan) [J]
/// @param tStar T* of the Makse–Kurchan mode [J]
std::vector<EdwardsReplica> makeEdwardsReplicas(const SimulationState& start, const contact::Hertz& hertz,
                                                SamplerParams params, ExchangeMode mode, double tStar,
                                                const std::vector<double>& temperatures, std::uint64_t runSeed);

} // namespace core::edwards
