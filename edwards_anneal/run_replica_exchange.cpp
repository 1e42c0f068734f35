// SPDX-License-Identifier: MIT
/// runReplicaExchange: packing, optional hot start, production with swaps, samples and quenches,
/// checkpoints, and the per-temperature results.
#include "run_replica_exchange.hpp"

#include "core/edwards/basin_harmonics.hpp"
#include "core/edwards/jammed_energy.hpp"
#include "core/edwards/replica_exchange.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/h5_file.hpp"
#include "core/io/h5md_writer.hpp"
#include "core/minimize/inherent_structure.hpp"
#include "core/observe/block_average.hpp"
#include "core/run/progress_line.hpp"
#include "core/run/resume_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

namespace edwards_anneal {

namespace {

using core::Index;
using core::edwards::EdwardsReplica;
using core::edwards::ExchangeLadder;
using core::edwards::ExchangeMode;
using Exchange = core::edwards::ReplicaExchange<EdwardsReplica>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The per-rung samples, one series each under /ladder/ with frames of [rungs] (the first is the
/// clock the others share step/time with).
struct RungObservables {
    static constexpr int kCount = 7;
    static constexpr const char* kNames[kCount] = {"E", "E_J", "replica", "kinetic_temperature", "T_conf_numerator",
                                                   "T_conf_denominator", "time_step"};
    static constexpr const char* kUnits[kCount] = {"J", "J", "1", "J", "N2", "N m-1", "s"};
    static constexpr const char* kDescriptions[kCount] = {
        "Hertz elastic energy E of the configuration at each rung",
        "jammed energy E_J = c_J sum_i |F_i|^2 at each rung (0 in the canonical mode, c_J = 0)",
        "index of the replica (configuration) at each rung: round trips of the ladder",
        "(2/3N) sum 1/2 m c^2 at each rung",
        "grad U . grad E at each rung (T_conf = <this>/<lap E> for a = 1: <|F|^2>/<lap E>)",
        "Laplacian of E, sum_pairs 2[V'' + 2V'/r], at each rung",
        "time step of the replica at each rung"};
};

/// The per-rung inherent structures, under /ladder/inherent/: the first three always, the rest with
/// measure.basins (core/edwards/basin_harmonics.hpp).
struct QuenchObservables {
    static constexpr int kCount = 10;
    static constexpr int kAlways = 3;
    static constexpr const char* kNames[kCount] = {"E_inherent", "converged", "steps", "basin_kind", "log_det_hessian", "modes",
                                                   "rattlers", "log_cage_volume", "pressure", "shear_stress"};
    static constexpr const char* kUnits[kCount] = {"J", "1", "1", "1", "1", "1", "1", "1", "Pa", "Pa"};
    static constexpr const char* kDescriptions[kCount] = {
        "E at the minimum a FIRE quench of E reaches from a copy of the configuration at each rung",
        "1 if the quench reached max|F| < measure.quench-tolerance <F_n>, else 0",
        "FIRE steps of the quench",
        ("what the backbone Hessian says: 0 minimum, 1 saddle (a negative mode), 2 floppy (an extra zero mode or a pressed rattler), "
         "3 empty (no backbone); only 0 enters the flat measure"),
        "L = sum of ln(lambda / (1 N/m)) over the backbone's positive Hessian modes (rattlers and the 3 translations removed)",
        "d = 3 x backbone spheres - 3: the backbone's vibrational modes",
        "spheres with fewer than 4 contacts in the backbone (iterated), free in a cage",
        "sum over the rattlers of ln(cage volume / 1 m^3)",
        "contact pressure tr(P)/3 of the inherent structure",
        "contact shear stress sigma_xy = -P_xy of the inherent structure"};
};

/// Ratio ⟨num⟩/⟨den⟩ with the standard error from 10 consecutive blocks (NaN below 20 samples).
std::pair<double, double> ratioOfMeans(const std::vector<double>& num, const std::vector<double>& den)
{
    double sn = 0.0, sd = 0.0;
    for (std::size_t k = 0; k < num.size(); ++k) sn += num[k], sd += den[k];
    if (num.empty()) return {kNaN, kNaN};
    constexpr std::size_t kBlocks = 10;
    if (num.size() < 2 * kBlocks) return {sn / sd, kNaN};
    const std::size_t per = num.size() / kBlocks, skip = num.size() - per * kBlocks;
    std::vector<double> r;
    for (std::size_t b = 0; b < kBlocks; ++b) {
        double bn = 0.0, bd = 0.0;
        for (std::size_t k = skip + b * per; k < skip + (b + 1) * per; ++k) bn += num[k], bd += den[k];
        r.push_back(bn / bd);
    }
    return {sn / sd, core::observe::estimateFromBlocks(r, kBlocks).standardError};
}

/// Mean, blocking error and τ_int [steps] of a series sampled every `every` steps; NaN below 4 samples.
struct SeriesResult {
    double mean = kNaN, error = kNaN, iat = kNaN;
    bool plateau = false;
};
SeriesResult summarise(const std::vector<double>& x, Index every)
{
    SeriesResult out;
    if (x.size() < 4) {
        if (!x.empty()) {
            double s = 0.0;
            for (const double v : x) s += v;
            out.mean = s / static_cast<double>(x.size());
        }
        return out;
    }
    const core::observe::CorrelatedEstimate e = core::observe::correlatedEstimate(x);
    out.mean = e.estimate.mean;
    out.error = e.estimate.standardError;
    out.iat = e.integratedTime * static_cast<double>(every);
    out.plateau = e.plateau;
    return out;
}

class ReplicaRun {
public:
    explicit ReplicaRun(const ReplicaConfig& config)
        : config_(config), hertz_{{config.material.effectiveModulus(), 0.0}},
          mode_(config.mode == "canonical" ? ExchangeMode::Canonical : ExchangeMode::MakseKurchan)
    {
    }

    int run()
    {
        std::map<std::string, double> counters;
        std::vector<core::SimulationState> states;
        std::vector<EdwardsSampler::RecheckClock> clocks;
        std::optional<ExchangeLadder::State> ladderState;
        if (config_.resume) {
            readCheckpoint(counters, states, clocks, ladderState);
            file_.emplace(core::io::H5File::openForAppend(config_.out + ".tmp"));
            core::run::requireSameConfiguration(*file_, resolvedKeys(config_), {"run.checkpoint-interval"});
            if (!file_->hasObject("/prepared")) throw core::InputError("--resume: '" + config_.out + ".tmp' holds no /prepared state");
            prepared_ = core::io::readState(*file_, "/prepared");
            energyUnit_ = file_->doubleAttribute("/ladder", "temperature_unit");
            jammedCoefficient_ = file_->doubleAttribute("/ladder", "c_J");
            writer_.emplace(*file_, prepared_.particles, metadata());
            std::cout << "resuming from " << checkpointPath() << "\n";
        } else {
            file_.emplace(core::io::H5File::create(config_.out));
            const core::io::H5File in = core::io::H5File::openReadOnly(config_.from);
            if (!in.hasObject("/prepared"))
                throw core::InputError("packing.from = '" + config_.from + "' holds no prepared packing (/prepared)");
            prepared_ = core::io::readState(in, "/prepared");
            prepared_.particles.velocity.setZero();
            core::io::writeState(*file_, "/prepared", prepared_);
            writer_.emplace(*file_, prepared_.particles, metadata());
            chooseScales();
        }
        temperatures_.clear();
        for (const double t : ladderTemperatures(config_)) temperatures_.push_back(t * energyUnit_);
        const Index rungs = static_cast<Index>(temperatures_.size());
        const double tStar = config_.tStar * energyUnit_;
        const bool hot = config_.start == "hot";
        hotSteps_ = hot ? config_.hotSteps : 0;

        // The replicas: fresh from the packing (at the top T for a hot start), or from the checkpoint.
        std::vector<EdwardsReplica> replicas;
        if (config_.resume) {
            for (Index r = 0; r < rungs; ++r) {
                const auto& s = states[static_cast<std::size_t>(r)];
                const double t = s.bath->temperature;
                EdwardsSampler sampler = EdwardsSampler::fromState(s, hertz_, samplerParams(), mode_ == ExchangeMode::Canonical ? t : tStar,
                                                                   clocks[static_cast<std::size_t>(r)]);
                sampler.setTemperatures(mode_ == ExchangeMode::Canonical ? t : tStar, t);
                replicas.emplace_back(std::move(sampler), mode_);
            }
        } else {
            const std::vector<double> start = hot ? std::vector<double>(temperatures_.size(), temperatures_.back()) : temperatures_;
            replicas = core::edwards::makeEdwardsReplicas(prepared_, hertz_, samplerParams(), mode_, tStar, start, config_.seed);
        }
        ExchangeLadder ladder(temperatures_, config_.seed);
        if (ladderState) ladder.restore(*ladderState);
        exchange_.emplace(std::move(replicas), std::move(ladder), config_.swapEvery);
        hotDone_ = config_.resume ? static_cast<Index>(counters.at("hot_done")) : 0;
        exchange_->setStepCount(config_.resume ? static_cast<Index>(counters.at("step")) : 0);

        openSeries(rungs);
        std::cout << "temperature unit " << std::setprecision(4) << energyUnit_ << " J, " << rungs << " replicas ("
                  << config_.mode << "), " << config_.steps << " production steps each"
                  << (hot ? ", hot start of " + std::to_string(hotSteps_) + " steps at the top T" : "") << "\n";

        lastCheckpoint_ = std::chrono::steady_clock::now();
        const auto wallStart = std::chrono::steady_clock::now();
        const Index stepsBefore = hotDone_ * rungs + exchange_->stepCount() * rungs;
        try {
            hotStart();
            production();
        } catch (const core::InputError&) {
            std::filesystem::remove(checkpointPath());
            throw;
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        const Index replicaSteps = (hotSteps_ + config_.steps) * rungs - stepsBefore;
        progress_.done();
        for (auto* s : series_) s->flush();
        for (auto* s : quenchSeries_) s->flush();
        for (Index r = 0; r < rungs; ++r)
            core::io::writeState(*file_, "/replicas/" + std::to_string(r) + "/end_state", exchange_->replica(r).sampler().state());
        writeResults(replicaSteps > 0 ? wall / static_cast<double>(replicaSteps) : kNaN);
        file_->setAttribute("/", "complete", static_cast<std::int64_t>(1));
        writer_->flush();
        file_->commit();
        if (config_.resume) std::filesystem::rename(config_.out + ".tmp", config_.out);
        std::filesystem::remove(checkpointPath());
        std::cout << "output: " << config_.out << "  (" << std::setprecision(3) << progress_.elapsed() << " s, "
                  << std::setprecision(3) << (replicaSteps > 0 ? 1e6 * wall / static_cast<double>(replicaSteps) : 0.0)
                  << " s per million replica-steps)\n";
        return 0;
    }

private:
    using EdwardsSampler = core::edwards::EdwardsSampler;

    std::string checkpointPath() const { return config_.out + ".checkpoint.h5"; }

    core::io::RunMetadata metadata() const
    {
        core::io::RunMetadata m;
        m.program = "replica_exchange";
        m.seed = config_.seed;
        m.schemaVersion = kReplicaSchemaVersion;
        m.configuration = resolvedKeys(config_);
        m.units = replicaKeyUnits();
        return m;
    }

    core::edwards::SamplerParams samplerParams() const
    {
        return {mode_ == ExchangeMode::Canonical ? 0.0 : jammedCoefficient_, config_.skin, config_.omegaDt, config_.frictionRatio,
                config_.recheckEvery};
    }

    /// The temperature unit (E/N of the packing by default) and c_J (1/⟨k_n⟩ by default, as
    /// edwards_anneal), stored as attributes of /ladder.
    void chooseScales()
    {
        core::neighbor::NeighborList list(config_.skin);
        list.build(prepared_.particles, prepared_.box);
        core::edwards::Landscape l;
        core::edwards::evaluateLandscape(hertz_, prepared_.particles, prepared_.box, list, 1.0, l);
        if (l.contacts.empty()) throw core::InputError("packing.from = '" + config_.from + "': the packing has no contacts (not jammed)");
        double stiffness = 0.0;
        for (const auto& c : l.contacts) stiffness += c.secondDerivative;
        stiffness /= static_cast<double>(l.contacts.size());
        jammedCoefficient_ = config_.jammedCoefficient > 0.0 ? config_.jammedCoefficient : 1.0 / stiffness;
        energyUnit_ = config_.temperatureUnit == "particle-energy" ? l.energy / static_cast<double>(prepared_.particles.size())
                                                                 : std::stod(config_.temperatureUnit);
        file_->setAttribute("/ladder", "temperature_unit", energyUnit_);
        file_->setAttribute("/ladder", "temperature_unit_description",
                            "J per ladder temperature unit (" + config_.temperatureUnit + ")");
        file_->setAttribute("/ladder", "mode", config_.mode);
        file_->setAttribute("/ladder", "c_J", mode_ == ExchangeMode::Canonical ? 0.0 : jammedCoefficient_);
        file_->setAttribute("/ladder", "c_J_unit", "m/N");
        file_->setAttribute("/ladder", "T_star", mode_ == ExchangeMode::Canonical ? kNaN : config_.tStar * energyUnit_);
        file_->setAttribute("/ladder", "prepared_energy", l.energy);
        jammedCoefficient_ = mode_ == ExchangeMode::Canonical ? 0.0 : jammedCoefficient_;
        std::vector<double> t;
        for (const double x : ladderTemperatures(config_)) t.push_back(x * energyUnit_);
        file_->writeDataset("/ladder/temperature", std::span<const double>(t), {static_cast<Index>(t.size())}, "J",
                            "the rungs' temperatures: T (canonical) or T_aux (makse-kurchan)");
    }

    void openSeries(Index rungs)
    {
        const core::io::Shape shape{rungs}, pairs{rungs - 1};
        series_.push_back(&file_->series(std::string("/ladder/") + RungObservables::kNames[0], shape, RungObservables::kUnits[0],
                                         RungObservables::kDescriptions[0]));
        for (int q = 1; q < RungObservables::kCount; ++q)
            series_.push_back(&file_->linkedSeries(std::string("/ladder/") + RungObservables::kNames[q], *series_[0], shape,
                                                   RungObservables::kUnits[q], RungObservables::kDescriptions[q]));
        series_.push_back(&file_->linkedSeries("/ladder/swap_attempts", *series_[0], pairs, "1",
                                               "cumulative swap attempts of each neighbour pair (k, k+1)"));
        series_.push_back(&file_->linkedSeries("/ladder/swap_accepts", *series_[0], pairs, "1",
                                               "cumulative accepted swaps of each neighbour pair (k, k+1)"));
        quenchSeries_.push_back(&file_->series(std::string("/ladder/inherent/") + QuenchObservables::kNames[0], shape,
                                               QuenchObservables::kUnits[0], QuenchObservables::kDescriptions[0]));
        for (int q = 1; q < quenchCount(); ++q)
            quenchSeries_.push_back(&file_->linkedSeries(std::string("/ladder/inherent/") + QuenchObservables::kNames[q],
                                                         *quenchSeries_[0], shape, QuenchObservables::kUnits[q],
                                                         QuenchObservables::kDescriptions[q]));
        // After a kill: keep the frames up to the checkpoint (none during the hot start).
        const Index step = exchange_->stepCount();
        const auto cut = [&](std::vector<core::io::Series*>& list) {
            const Index keep = config_.resume ? list[0]->framesUpToStep(step) : 0;
            for (auto it = list.rbegin(); it != list.rend(); ++it)
                if ((*it)->frames() > keep) (*it)->truncate(keep);
        };
        cut(series_);
        cut(quenchSeries_);
    }

    /// Every replica at the top temperature for ladder.hot-steps (no swaps), then each to its rung.
    void hotStart()
    {
        if (hotDone_ >= hotSteps_) return;
        const Index rungs = exchange_->size();
        for (Index s = hotDone_ + 1; s <= hotSteps_; ++s) {
            for (Index r = 0; r < rungs; ++r) exchange_->replica(r).step();
            hotDone_ = s;
            progress_("hot", static_cast<double>(s) / static_cast<double>(hotSteps_ + config_.steps), "all replicas at the top T");
            if (s < hotSteps_ && s % config_.sampleEvery == 0) maybeCheckpoint();
        }
        for (Index r = 0; r < rungs; ++r) exchange_->replica(r).moveToTemperature(temperatures_[static_cast<std::size_t>(r)]);
    }

    void production()
    {
        const Index rungs = exchange_->size();
        const Index overlapStep = config_.steps / 10;
        for (Index s = exchange_->stepCount() + 1; s <= config_.steps; ++s) {
            exchange_->step();
            if (s >= overlapStep) requireOverlap(s);
            if (s % config_.sampleEvery != 0) continue;
            record(s);
            if (s % config_.quenchEvery == 0) quench(s);
            if (s < config_.steps) maybeCheckpoint();
            std::ostringstream detail;
            detail << rungs << " replicas, round trips " << exchange_->ladder().roundTrips();
            progress_("ladder", static_cast<double>(hotSteps_ + s) / static_cast<double>(hotSteps_ + config_.steps), detail.str());
        }
    }

    /// A ladder without overlap samples nothing across its gap: stop, naming the pair. Judged from
    /// the first tenth of the run on, and only on a pair with kOverlapAttempts attempts or more: 0 of
    /// 20 bounds its acceptance below 14% at 95% confidence (1 − 0.05^(1/20)), while a single
    /// rejected attempt says nothing (a short run's pair may see one attempt by then).
    void requireOverlap(Index step) const
    {
        constexpr Index kOverlapAttempts = 20;
        const ExchangeLadder& l = exchange_->ladder();
        for (Index k = 0; k + 1 < l.size(); ++k) {
            if (l.accepts(k) > 0 || l.attempts(k) < kOverlapAttempts) continue;
            std::ostringstream msg;
            msg << "ladder.temperatures: no overlap between rungs " << k + 1 << " and " << k + 2 << " (T = "
                << l.temperature(k) / energyUnit_ << " and " << l.temperature(k + 1) / energyUnit_ << " in units of "
                << config_.temperatureUnit << "): 0 of " << l.attempts(k) << " swaps accepted after " << step
                << " steps (acceptance below 14% at 95% confidence); add temperatures between them";
            throw core::InputError(msg.str());
        }
    }

    double meanTime() const
    {
        double t = 0.0;
        for (Index r = 0; r < exchange_->size(); ++r) t += exchange_->replica(r).sampler().time();
        return t / static_cast<double>(exchange_->size());
    }

    void record(Index step)
    {
        const Index rungs = exchange_->size();
        std::vector<std::vector<double>> v(RungObservables::kCount, std::vector<double>(static_cast<std::size_t>(rungs)));
        for (Index k = 0; k < rungs; ++k) {
            const EdwardsSampler& s = exchange_->atRung(k).sampler();
            const auto i = static_cast<std::size_t>(k);
            v[0][i] = s.landscape().energy;
            v[1][i] = s.landscape().jammedEnergy;
            v[2][i] = static_cast<double>(exchange_->ladder().replicaAt(k));
            v[3][i] = s.kineticTemperature();
            v[4][i] = s.configurationalNumerator();
            v[5][i] = s.landscape().laplacian;
            v[6][i] = s.timeStep();
        }
        const double time = meanTime();
        for (int q = 0; q < RungObservables::kCount; ++q) series_[static_cast<std::size_t>(q)]->append(step, time, std::span<const double>(v[static_cast<std::size_t>(q)]));
        std::vector<double> attempts, accepts;
        for (Index k = 0; k + 1 < rungs; ++k) {
            attempts.push_back(static_cast<double>(exchange_->ladder().attempts(k)));
            accepts.push_back(static_cast<double>(exchange_->ladder().accepts(k)));
        }
        series_[RungObservables::kCount]->append(step, time, std::span<const double>(attempts));
        series_[RungObservables::kCount + 1]->append(step, time, std::span<const double>(accepts));
    }

    int quenchCount() const { return config_.basins ? QuenchObservables::kCount : QuenchObservables::kAlways; }

    /// The inherent structure of a copy of every rung's configuration (the replicas are untouched),
    /// with its harmonic basin and stress when measure.basins is set.
    void quench(Index step)
    {
        const Index rungs = exchange_->size();
        std::vector<std::vector<double>> v(static_cast<std::size_t>(quenchCount()), std::vector<double>(static_cast<std::size_t>(rungs)));
        for (Index k = 0; k < rungs; ++k) {
            const EdwardsSampler& s = exchange_->atRung(k).sampler();
            core::ParticleSystem copy = s.particles();
            const core::minimize::InherentStructure is =
                core::minimize::quenchToMinimum(hertz_, copy, s.box(), config_.skin, config_.quenchTolerance, config_.quenchMaxSteps);
            const auto i = static_cast<std::size_t>(k);
            v[0][i] = is.energy;
            v[1][i] = is.converged ? 1.0 : 0.0;
            v[2][i] = static_cast<double>(is.steps);
            if (!config_.basins) continue;
            core::edwards::BasinParams params;
            params.skin = config_.skin;
            const core::edwards::BasinHarmonics b = core::edwards::analyseBasin(hertz_, copy, s.box(), params);
            v[3][i] = is.converged ? static_cast<double>(b.kind) : static_cast<double>(core::edwards::BasinKind::Floppy);
            v[4][i] = b.logPseudoDeterminant;
            v[5][i] = static_cast<double>(b.modes);
            v[6][i] = static_cast<double>(b.rattlers);
            v[7][i] = b.logCageVolume;
            v[8][i] = b.pressure();
            v[9][i] = b.shearStress();
        }
        const double time = meanTime();
        for (int q = 0; q < quenchCount(); ++q) quenchSeries_[static_cast<std::size_t>(q)]->append(step, time, std::span<const double>(v[static_cast<std::size_t>(q)]));
    }

    void maybeCheckpoint()
    {
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - lastCheckpoint_).count() < config_.checkpointInterval) return;
        for (auto* s : series_) s->flush();
        for (auto* s : quenchSeries_) s->flush();
        file_->flush();
        const Index rungs = exchange_->size();
        const auto clockOf = [&](Index r) {
            const auto c = exchange_->replica(r).sampler().recheckClock();
            return std::map<std::string, double>{{"last_recheck", static_cast<double>(c.lastRecheck)},
                                                 {"stiffness_at_recheck", c.stiffness},
                                                 {"omega_dt", c.omegaDt}};
        };
        std::map<std::string, double> counters = clockOf(0);
        counters["step"] = static_cast<double>(exchange_->stepCount());
        counters["hot_done"] = static_cast<double>(hotDone_);
        counters["replicas"] = static_cast<double>(rungs);
        core::io::writeCheckpointFile(checkpointPath(), exchange_->replica(0).sampler().state(), counters, [&](core::io::H5File& f) {
            for (Index r = 1; r < rungs; ++r)
                core::io::writeState(f, "/replicas/" + std::to_string(r), exchange_->replica(r).sampler().state(), clockOf(r));
            const ExchangeLadder::State l = exchange_->ladder().state();
            const auto ints = [](const auto& v) { return std::vector<std::int64_t>(v.begin(), v.end()); };
            const auto put = [&](const char* name, const std::vector<std::int64_t>& v) {
                f.writeDataset(std::string("/ladder_state/") + name, std::span<const std::int64_t>(v), {static_cast<Index>(v.size())}, "1");
            };
            put("replica_at", ints(l.replicaAt));
            put("attempts", ints(l.attempts));
            put("accepts", ints(l.accepts));
            put("last_end", ints(l.lastEnd));
            put("round_trips_round", {l.roundTrips, l.round});
            put("acceptance_stream", ints(l.acceptance));
        });
        lastCheckpoint_ = std::chrono::steady_clock::now();
    }

    void readCheckpoint(std::map<std::string, double>& counters, std::vector<core::SimulationState>& states,
                        std::vector<EdwardsSampler::RecheckClock>& clocks, std::optional<ExchangeLadder::State>& ladder) const
    {
        states.push_back(core::io::readCheckpointFile(checkpointPath(), counters));
        const auto clock = [](const std::map<std::string, double>& c) {
            return EdwardsSampler::RecheckClock{static_cast<Index>(c.at("last_recheck")), c.at("stiffness_at_recheck"), c.at("omega_dt")};
        };
        clocks.push_back(clock(counters));
        const core::io::H5File f = core::io::H5File::openReadOnly(checkpointPath());
        const auto rungs = static_cast<Index>(counters.at("replicas"));
        for (Index r = 1; r < rungs; ++r) {
            std::map<std::string, double> c;
            states.push_back(core::io::readState(f, "/replicas/" + std::to_string(r), &c));
            clocks.push_back(clock(c));
        }
        const auto read = [&](const char* name) { return f.readInts(std::string("/ladder_state/") + name).values; };
        ExchangeLadder::State l;
        for (const auto v : read("replica_at")) l.replicaAt.push_back(v);
        for (const auto v : read("attempts")) l.attempts.push_back(v);
        for (const auto v : read("accepts")) l.accepts.push_back(v);
        for (const auto v : read("last_end")) l.lastEnd.push_back(static_cast<int>(v));
        const auto rr = read("round_trips_round");
        l.roundTrips = rr.at(0);
        l.round = rr.at(1);
        for (const auto v : read("acceptance_stream")) l.acceptance.push_back(static_cast<unsigned char>(v));
        ladder = l;
    }

    /// /results: per temperature ⟨E⟩, ⟨E_IS⟩, ⟨E_J⟩ with blocking errors and τ_int, T_conf, the
    /// neighbour acceptance, the quenches; all from this run (one seed).
    void writeResults(double wallPerReplicaStep)
    {
        const Index rungs = exchange_->size();
        const auto column = [&](core::io::Series* s, Index k, Index every) {
            const std::vector<double> all = s->values();
            const Index frames = s->frames();
            const auto first = static_cast<Index>(std::floor(config_.discard * static_cast<double>(config_.steps) / static_cast<double>(every)));
            std::vector<double> out;
            const std::vector<Index> steps = s->steps();
            for (Index f = 0; f < frames; ++f)
                if (steps[static_cast<std::size_t>(f)] > first * every) out.push_back(all[static_cast<std::size_t>(f * rungs + k)]);
            return out;
        };
        std::map<std::string, std::vector<double>> r;
        for (Index k = 0; k < rungs; ++k) {
            const SeriesResult e = summarise(column(series_[0], k, config_.sampleEvery), config_.sampleEvery);
            const SeriesResult ej = summarise(column(series_[1], k, config_.sampleEvery), config_.sampleEvery);
            const std::vector<double> isAll = column(quenchSeries_[0], k, config_.quenchEvery);
            const std::vector<double> ok = column(quenchSeries_[1], k, config_.quenchEvery);
            std::vector<double> is;
            double failures = 0.0;
            for (std::size_t q = 0; q < isAll.size(); ++q) {
                if (ok[q] > 0.5) is.push_back(isAll[q]);
                else failures += 1.0;
            }
            const SeriesResult eis = summarise(is, config_.quenchEvery);
            const auto [tc, tcErr] = ratioOfMeans(column(series_[4], k, config_.sampleEvery), column(series_[5], k, config_.sampleEvery));
            r["E"].push_back(e.mean), r["E_err"].push_back(e.error), r["E_iat"].push_back(e.iat);
            r["E_plateau"].push_back(e.plateau ? 1.0 : 0.0);
            r["E_J"].push_back(ej.mean), r["E_J_err"].push_back(ej.error), r["E_J_iat"].push_back(ej.iat);
            r["E_inherent"].push_back(eis.mean), r["E_inherent_err"].push_back(eis.error), r["E_inherent_iat"].push_back(eis.iat);
            r["E_inherent_plateau"].push_back(eis.plateau ? 1.0 : 0.0);
            r["quenches"].push_back(static_cast<double>(isAll.size()));
            r["quench_failures"].push_back(failures);
            r["T_conf"].push_back(tc), r["T_conf_err"].push_back(tcErr);
            if (config_.basins) {
                // Only minima enter the flat weights; the others are counted by kind here.
                double kinds[4] = {0.0, 0.0, 0.0, 0.0};
                for (const double c : column(quenchSeries_[3], k, config_.quenchEvery)) kinds[std::clamp(static_cast<int>(c), 0, 3)] += 1.0;
                r["basin_minima"].push_back(kinds[0]);
                r["basin_saddles"].push_back(kinds[1]);
                r["basin_floppy"].push_back(kinds[2]);
                r["basin_empty"].push_back(kinds[3]);
            }
            r["temperature"].push_back(exchange_->ladder().temperature(k));
            r["samples"].push_back(static_cast<double>(column(series_[0], k, config_.sampleEvery).size()));
        }
        for (Index k = 0; k + 1 < rungs; ++k) r["acceptance"].push_back(exchange_->ladder().acceptanceRate(k));
        struct Meta {
            const char* unit;
            const char* description;
        };
        const std::map<std::string, Meta> meta{
            {"temperature", {"J", "T of each rung (canonical) or T_aux (makse-kurchan)"}},
            {"E", {"J", "<E> at each rung over the production after measure.discard"}},
            {"E_err", {"J", "standard error of E (Flyvbjerg-Petersen blocking plateau)"}},
            {"E_iat", {"1", "integrated autocorrelation time of E at each rung, in steps (var(mean) = 2 tau sigma^2/n)"}},
            {"E_plateau", {"1", "1 if the blocking analysis of E reached a plateau (else the error is a lower bound)"}},
            {"E_J", {"J", "<E_J> at each rung"}},
            {"E_J_err", {"J", "standard error of E_J (blocking)"}},
            {"E_J_iat", {"1", "integrated autocorrelation time of E_J, in steps"}},
            {"E_inherent", {"J", "<E_IS>: mean inherent-structure energy of the converged quenches at each rung"}},
            {"E_inherent_err", {"J", "standard error of E_inherent (blocking over the quench series)"}},
            {"E_inherent_iat", {"1", "integrated autocorrelation time of E_IS, in steps"}},
            {"E_inherent_plateau", {"1", "1 if the blocking analysis of E_IS reached a plateau"}},
            {"quenches", {"1", "quenches at each rung after measure.discard"}},
            {"quench_failures", {"1", "of those, quenches that did not reach the tolerance (left out of E_inherent)"}},
            {"T_conf", {"J", "<grad U . grad E>/<lap E> at each rung (= T in equilibrium)"}},
            {"T_conf_err", {"J", "standard error of T_conf from 10 blocks"}},
            {"samples", {"1", "samples of E behind each rung's averages"}},
            {"acceptance", {"1", "accepted/attempted swaps of each neighbour pair (k, k+1) over the whole production"}},
            {"basin_minima", {"1", "quenches after measure.discard whose backbone Hessian is a minimum (the flat measure's samples)"}},
            {"basin_saddles", {"1", "... with a negative mode (a saddle, or a quench that stopped early): never in the flat weights"}},
            {"basin_floppy", {"1", "... with an extra zero mode, a pressed rattler or an unconverged quench: never in the flat weights"}},
            {"basin_empty", {"1", "... without a backbone (no sphere held by 4 contacts)"}},
        };
        for (const auto& [name, values] : r) {
            const Meta& m = meta.at(name);
            file_->writeDataset("/results/" + name, std::span<const double>(values), {static_cast<Index>(values.size())}, m.unit,
                                m.description);
        }
        const auto scalar = [&](const char* name, double v, const char* unit, const char* what) {
            file_->writeDataset(std::string("/results/") + name, std::span<const double>(&v, 1), {}, unit, what);
        };
        scalar("round_trips", static_cast<double>(exchange_->ladder().roundTrips()), "1",
               "returns of a replica to the lowest rung after reaching the top, summed over replicas");
        scalar("seed", static_cast<double>(config_.seed), "1", "sampler.seed of this run: /results are one seed's independent estimate");
        // Outside /results: wall time differs between an uninterrupted and a resumed run.
        file_->writeDataset("/timing/wall_time_per_replica_step", std::span<const double>(&wallPerReplicaStep, 1), {}, "s",
                            "wall time per step of one replica in this process (incl. quenches and output)");
        file_->setAttribute("/results", "per_seed", "every value is this run's (one seed's) estimate; runs with other seeds are independent");

        std::cout << "rung  T/unit       <E>/(N unit)              <E_IS>/(N unit)           tau_E/steps  tau_IS/steps  T_conf/T          acc(k,k+1)  quenches (failed)\n";
        const double n = static_cast<double>(prepared_.particles.size());
        const double u = energyUnit_;
        const auto pm = [](double v, double e, int p) {
            std::ostringstream o;
            o << std::setprecision(p) << v << " +- " << std::setprecision(2) << e;
            return o.str();
        };
        for (Index k = 0; k < rungs; ++k) {
            const auto i = static_cast<std::size_t>(k);
            const double t = r["temperature"][i];
            std::cout << std::left << std::setw(6) << k << std::setw(13) << std::setprecision(4) << t / u << std::setw(26)
                      << pm(r["E"][i] / (n * u), r["E_err"][i] / (n * u), 7) << std::setw(26)
                      << pm(r["E_inherent"][i] / (n * u), r["E_inherent_err"][i] / (n * u), 7) << std::setw(13) << std::setprecision(3)
                      << r["E_iat"][i] << std::setw(14) << r["E_inherent_iat"][i] << std::setw(18)
                      << pm(r["T_conf"][i] / t, r["T_conf_err"][i] / t, 4) << std::setw(12) << std::setprecision(3)
                      << (k + 1 < rungs ? r["acceptance"][i] : kNaN) << r["quenches"][i] << " (" << r["quench_failures"][i] << ")"
                      << std::right << "\n";
        }
        std::cout << "round trips: " << exchange_->ladder().roundTrips() << "\n";
    }

    const ReplicaConfig& config_;
    core::contact::Hertz hertz_;
    ExchangeMode mode_;
    core::run::ProgressLine progress_;
    std::optional<core::io::H5File> file_;
    std::optional<core::io::H5mdWriter> writer_;
    core::SimulationState prepared_;
    std::vector<double> temperatures_;
    std::optional<Exchange> exchange_;
    std::vector<core::io::Series*> series_;
    std::vector<core::io::Series*> quenchSeries_;
    std::chrono::steady_clock::time_point lastCheckpoint_;
    double energyUnit_ = 1.0;
    double jammedCoefficient_ = 0.0;
    Index hotSteps_ = 0;
    Index hotDone_ = 0;
};

} // namespace

int runReplicaExchange(const ReplicaConfig& config)
{
    ReplicaRun run(config);
    return run.run();
}

} // namespace edwards_anneal
