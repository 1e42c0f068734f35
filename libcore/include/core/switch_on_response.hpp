// SPDX-License-Identifier: MIT
/// SwitchOnResponse<Law>: the mobility response to a force switched on at t = 0, averaged over
/// realisations branched from a running, unperturbed simulation.
#pragma once

#include "core/probe_force.hpp"
#include "core/simulation.hpp"
#include "core/observe/thermo.hpp"

#include <array>
#include <list>
#include <vector>

namespace core {

/// The switch-on protocol of physics.md §5.1: at regular origins, a replica of the running
/// (unperturbed) simulation is branched with the probe force f ε ẑ switched on, fresh charges per
/// realisation, and run beside it for `lags` samples. The response of a realisation is
/// ⟨ε (Δz_replica − Δz_main)⟩: replica and main share the state and the noise stream at the
/// branch, so the subtraction removes the unperturbed fluctuation of ⟨εΔz⟩ (the subtraction
/// method of non-equilibrium MD) and leaves the response, exactly linear in f for small f.
/// Unlike the permanent force of the paper, this AD(t) pairs with the MSD of the unperturbed run at
/// every t: in equilibrium AD = f MSD/(2T) at all times, including the ballistic ones.
///
/// With a wavenumber k > 0 the replicas feel the ISF force −f ε sin(kz) ẑ instead, and the
/// recorded response is ⟨ε (cos kz_replica − cos kz_main)⟩; χ_k = (k/f)·mean() (physics.md §5.2),
/// which in equilibrium equals (1 − F_s(k, t))/(2T).
template <class Law>
class SwitchOnResponse {
public:
    /// @param force f [N]; @param lags samples per realisation; @param spacing samples between
    /// origins; @param realisations total number; @param seed of the charges (one draw per realisation)
    SwitchOnResponse(const Law& law, double force, Index lags, Index spacing, Index realisations, std::uint64_t seed,
                     double wavenumber = 0.0)
        : law_(law), force_(force), lags_(lags), spacing_(spacing), realisations_(realisations), seed_(seed),
          wavenumber_(wavenumber)
    {
        sum_.assign(3, Eigen::VectorXd::Zero(lags + 1)); // slots: all, small, large
        sumSquares_.assign(3, Eigen::VectorXd::Zero(lags + 1));
    }

    /// Called at every sample of the main run (after its step): starts a realisation every
    /// `spacing` samples while any are left, and advances the replicas to the main run's step,
    /// recording their response at this sample.
    void sample(Simulation<Law>& main)
    {
        if (samples_ % spacing_ == 0 && started_ < realisations_) start(main);
        ++samples_;
        for (auto it = active_.begin(); it != active_.end();) {
            record(*it, main);
            if (it->lag > lags_) {
                finish(*it);
                it = active_.erase(it);
            } else {
                ++it;
            }
        }
    }

    /// Advances every replica by one step (call once per step of the main run, after it).
    void step()
    {
        for (auto& r : active_) r.sim.step();
    }

    /// Mean response ⟨εΔz⟩(lag) per species (kAll, kSmall, kLarge), and its standard error over
    /// the completed realisations.
    Eigen::VectorXd mean(int species) const { return sum_[slot(species)] / static_cast<double>(completed_); }
    Eigen::VectorXd standardError(int species) const
    {
        const double n = static_cast<double>(completed_);
        const Eigen::VectorXd m = mean(species);
        Eigen::VectorXd var = (sumSquares_[slot(species)] / n - m.cwiseAbs2()) * (n / std::max(n - 1.0, 1.0));
        return (var.cwiseMax(0.0) / n).cwiseSqrt();
    }
    /// The response of each completed realisation (rows) per lag (columns), for errors of any
    /// statistic from the spread over realisations.
    Eigen::MatrixXd realisations(int species) const
    {
        Eigen::MatrixXd out(completed_, lags_ + 1);
        for (Index r = 0; r < completed_; ++r) out.row(r) = finished_[static_cast<std::size_t>(r)][slot(species)].transpose();
        return out;
    }
    Index completed() const { return completed_; }
    double force() const { return force_; }

private:
    struct Replica {
        Simulation<Law> sim;
        Eigen::VectorXd charge;
        Eigen::VectorXd zReplica0;
        Eigen::VectorXd zMain0;
        std::vector<Eigen::VectorXd> response; // per species slot, per lag
        Index lag = 0;
    };

    static std::size_t slot(int species) { return species == observe::kAll ? 0 : (species == kSmall ? 1 : 2); }

    static Eigen::VectorXd unwrappedZ(const Simulation<Law>& sim)
    {
        const auto& ps = sim.particles();
        return ps.position.row(2).transpose() + sim.box().length().z() * ps.image.row(2).transpose().template cast<double>();
    }

    void start(Simulation<Law>& main)
    {
        Replica r{Simulation<Law>::fromState(main.state(), law_), balancedCharges(main.particles().species, seed_ + static_cast<std::uint64_t>(started_)),
                  Eigen::VectorXd(), Eigen::VectorXd(), {}, 0};
        r.sim.setThreads(main.threads());
        r.sim.setProbeForce(ProbeForce{force_, r.charge, wavenumber_});
        // The forces of the branched state were evaluated without the probe; add it, so that the
        // first half-kick already feels it (re-evaluating would also advance contact springs).
        r.sim.probeForce()->apply(r.sim.particles());
        r.zReplica0 = unwrappedZ(r.sim);
        r.zMain0 = unwrappedZ(main);
        for (int k = 0; k < 3; ++k) r.response.push_back(Eigen::VectorXd::Zero(lags_ + 1));
        active_.push_back(std::move(r));
        ++started_;
    }

    void record(Replica& r, const Simulation<Law>& main)
    {
        const Eigen::VectorXd difference =
            wavenumber_ == 0.0
                ? Eigen::VectorXd((unwrappedZ(r.sim) - r.zReplica0) - (unwrappedZ(main) - r.zMain0))
                : Eigen::VectorXd((wavenumber_ * r.sim.particles().position.row(2)).array().cos().matrix().transpose() -
                                  (wavenumber_ * main.particles().position.row(2)).array().cos().matrix().transpose());
        const auto& species = main.particles().species;
        for (const int s : {observe::kAll, kSmall, kLarge}) {
            double sum = 0.0;
            Index count = 0;
            for (Index p = 0; p < difference.size(); ++p) {
                if (s != observe::kAll && species[p] != s) continue;
                sum += r.charge[p] * difference[p];
                ++count;
            }
            r.response[slot(s)][r.lag] = count > 0 ? sum / static_cast<double>(count) : 0.0;
        }
        ++r.lag;
    }

    void finish(const Replica& r)
    {
        finished_.push_back({r.response[0], r.response[1], r.response[2]});
        for (std::size_t k = 0; k < 3; ++k) {
            sum_[k] += r.response[k];
            sumSquares_[k] += r.response[k].cwiseAbs2();
        }
        ++completed_;
    }

    Law law_;
    double force_;
    Index lags_;
    Index spacing_;
    Index realisations_;
    std::uint64_t seed_;
    double wavenumber_;
    Index samples_ = 0;
    Index started_ = 0;
    Index completed_ = 0;
    std::list<Replica> active_;
    std::vector<Eigen::VectorXd> sum_;
    std::vector<Eigen::VectorXd> sumSquares_;
    std::vector<std::array<Eigen::VectorXd, 3>> finished_; ///< per completed realisation, per species slot
};

} // namespace core
