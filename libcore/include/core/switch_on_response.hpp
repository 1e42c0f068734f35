// SPDX-License-Identifier: MIT
/// SwitchOnResponse<Law>: the mobility response to a force switched on at t = 0, averaged over
/// realisations branched from a running, unperturbed simulation.
#pragma once

#include "core/probe_force.hpp"
#include "core/simulation.hpp"
#include "core/state_archive.hpp"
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

    /// Checkpoints everything under `prefix`: the sums, the completed realisations, and each
    /// running replica with its whole simulation state, so a resumed run continues bit-identically.
    void save(StateArchive& archive, const std::string& prefix) const
    {
        archive.putScalar(prefix + "samples", static_cast<double>(samples_));
        archive.putScalar(prefix + "started", static_cast<double>(started_));
        archive.putScalar(prefix + "completed", static_cast<double>(completed_));
        for (std::size_t k = 0; k < 3; ++k) {
            const std::string slotName = std::to_string(k);
            archive.put(prefix + "sum" + slotName, sum_[k]);
            archive.put(prefix + "sum_squares" + slotName, sumSquares_[k]);
            Eigen::MatrixXd finished(lags_ + 1, static_cast<Index>(finished_.size()));
            for (std::size_t r = 0; r < finished_.size(); ++r) finished.col(static_cast<Index>(r)) = finished_[r][k];
            archive.put(prefix + "finished" + slotName, finished);
        }
        archive.putScalar(prefix + "active", static_cast<double>(active_.size()));
        Index a = 0;
        for (const Replica& r : active_) {
            const std::string name = prefix + "replica" + std::to_string(a++) + "/";
            archive.putState(name + "state", r.sim.state());
            archive.put(name + "charge", r.charge);
            archive.put(name + "z_replica0", r.zReplica0);
            archive.put(name + "z_main0", r.zMain0);
            Eigen::MatrixXd response(lags_ + 1, 3);
            for (int k = 0; k < 3; ++k) response.col(k) = r.response[static_cast<std::size_t>(k)];
            archive.put(name + "response", response);
            archive.putScalar(name + "lag", static_cast<double>(r.lag));
        }
    }

    /// Restores what save() wrote into a response constructed with the same arguments; the
    /// replicas run with `threads` OpenMP threads.
    void load(const StateArchive& archive, const std::string& prefix, int threads)
    {
        samples_ = archive.getIndex(prefix + "samples");
        started_ = archive.getIndex(prefix + "started");
        completed_ = archive.getIndex(prefix + "completed");
        finished_.assign(static_cast<std::size_t>(completed_), {});
        for (std::size_t k = 0; k < 3; ++k) {
            const std::string slotName = std::to_string(k);
            sum_[k] = archive.get(prefix + "sum" + slotName).col(0);
            sumSquares_[k] = archive.get(prefix + "sum_squares" + slotName).col(0);
            const Eigen::MatrixXd finished = archive.get(prefix + "finished" + slotName);
            for (Index r = 0; r < completed_; ++r) finished_[static_cast<std::size_t>(r)][k] = finished.col(r);
        }
        active_.clear();
        const Index active = archive.getIndex(prefix + "active");
        for (Index a = 0; a < active; ++a) {
            const std::string name = prefix + "replica" + std::to_string(a) + "/";
            Replica r{Simulation<Law>::fromState(archive.getState(name + "state"), law_), archive.get(name + "charge").col(0),
                      archive.get(name + "z_replica0").col(0), archive.get(name + "z_main0").col(0), {},
                      archive.getIndex(name + "lag")};
            r.sim.setThreads(threads);
            r.sim.setProbeForce(ProbeForce{force_, r.charge, wavenumber_});
            const Eigen::MatrixXd response = archive.get(name + "response");
            for (int k = 0; k < 3; ++k) r.response.push_back(response.col(k));
            active_.push_back(std::move(r));
        }
    }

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
