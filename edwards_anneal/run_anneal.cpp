// SPDX-License-Identifier: MIT
/// runAnneal: the stages of edwards_anneal — packing, then the schedule's paths in tree order.
#include "run_anneal.hpp"

#include "core/contact/contact_law.hpp"
#include "core/edwards/edwards_sampler.hpp"
#include "core/edwards/end_state.hpp"
#include "core/edwards/schedule.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/h5_file.hpp"
#include "core/io/h5md_writer.hpp"
#include "core/observe/thermo.hpp"
#include "core/prepare/cursor_counters.hpp"
#include "core/prepare/packing.hpp"
#include "core/run/progress_line.hpp"
#include "core/run/resume_check.hpp"
#include "core/run/results.hpp"
#include "core/simulation.hpp"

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
using core::edwards::EdwardsSampler;
using core::edwards::PathSpec;
using core::edwards::Segment;

/// The samples recorded along a path: one series each under /paths/<name>/ (the first is the
/// clock the others share step/time with).
struct PathObservables {
    static constexpr int kCount = 12;
    static constexpr const char* kNames[kCount] = {"T_star", "T_aux", "E", "E_J", "U", "rms_force", "max_force",
                                                   "kinetic_temperature", "T_conf_numerator", "T_conf_denominator",
                                                   "time_step", "segment"};
    static constexpr const char* kUnits[kCount] = {"J", "J", "J", "J", "J", "N", "N", "J", "N2", "N m-1", "s", "1"};
    static constexpr const char* kDescriptions[kCount] = {
        "compactivity-like temperature T* of the measure exp(-E/T* - E_J/T_aux)",
        "auxiliary temperature T_aux (the bath temperature)",
        "Hertz elastic energy E",
        "jammed energy E_J = c_J sum_i |F_i|^2",
        "U = (T_aux/T*) E + E_J",
        "sqrt(sum_i |F_i|^2 / N), F = -grad E (residual force)",
        "max_i |F_i|",
        "(2/3N) sum 1/2 m c^2 (all translational degrees of freedom)",
        "grad U . grad E = a|F|^2 - grad E_J . F (T_conf = <this>/<lap E>)",
        "Laplacian of E, sum_pairs 2[V'' + 2V'/r]",
        "time step",
        "index of the segment of the path (0-based)"};
};

/// Ratio estimate T_conf/T_aux = ⟨num/T_aux⟩/⟨∇²E⟩ over one segment, with the standard error
/// from the spread of the ratio over 10 consecutive blocks (valid when a block spans many
/// correlation times; NaN with fewer than 20 samples).
struct RatioEstimate {
    double ratio = std::numeric_limits<double>::quiet_NaN();
    double error = std::numeric_limits<double>::quiet_NaN();
    Index samples = 0;
};

RatioEstimate ratioEstimate(const std::vector<double>& numerator, const std::vector<double>& denominator)
{
    RatioEstimate out;
    out.samples = static_cast<Index>(numerator.size());
    if (numerator.empty()) return out;
    double sn = 0.0, sd = 0.0;
    for (std::size_t k = 0; k < numerator.size(); ++k) sn += numerator[k], sd += denominator[k];
    out.ratio = sn / sd;
    constexpr std::size_t kBlocks = 10;
    if (numerator.size() < 2 * kBlocks) return out;
    const std::size_t per = numerator.size() / kBlocks;
    const std::size_t skip = numerator.size() - per * kBlocks; // drop the oldest, like estimateFromBlocks
    std::vector<double> r(kBlocks);
    double mean = 0.0;
    for (std::size_t b = 0; b < kBlocks; ++b) {
        double bn = 0.0, bd = 0.0;
        for (std::size_t k = skip + b * per; k < skip + (b + 1) * per; ++k) bn += numerator[k], bd += denominator[k];
        r[b] = bn / bd;
        mean += r[b] / kBlocks;
    }
    double var = 0.0;
    for (const double v : r) var += (v - mean) * (v - mean);
    out.error = std::sqrt(var / (kBlocks - 1) / kBlocks);
    return out;
}

/// FNV-1a of a path name: the path's noise seed does not depend on the order of the file.
std::uint64_t hashName(const std::string& name)
{
    std::uint64_t h = 1469598103934665603ull;
    for (const unsigned char c : name) h = (h ^ c) * 1099511628211ull;
    return h;
}

class AnnealRun {
public:
    explicit AnnealRun(const AnnealConfig& config)
        : config_(config), schedule_(core::edwards::readSchedule(config.schedule)),
          hertz_{{config.material.effectiveModulus(), 0.0}}
    {
    }

    int run()
    {
        std::map<std::string, double> counters;
        std::optional<core::SimulationState> resumed;
        if (config_.resume) {
            resumed = core::io::readCheckpointFile(checkpointPath(), counters);
            file_.emplace(core::io::H5File::openForAppend(config_.out + ".tmp"));
            core::run::requireSameConfiguration(*file_, resolvedKeys(config_), {"run.checkpoint-interval"});
        } else {
            file_.emplace(core::io::H5File::create(config_.out));
        }
        if (resumed && !core::prepare::inPreparation(counters)) {
            if (!file_->hasObject("/prepared")) throw core::InputError("--resume: '" + config_.out + ".tmp' holds no /prepared state");
            prepared_ = core::io::readState(*file_, "/prepared");
            energyUnit_ = file_->doubleAttribute("/paths", "temperature_unit");
            jammedCoefficient_ = file_->doubleAttribute("/paths", "c_J");
            writer_.emplace(*file_, prepared_.particles, metadata());
            std::cout << "resuming from " << checkpointPath() << "\n";
        } else {
            // Afresh, or continuing a preparation that a kill interrupted: then no path has begun.
            prepared_ = resumed ? continuedPreparation(*resumed, counters) : preparedState();
            resumed.reset();
            counters.clear();
            chooseScales();
            writer_->writeSnapshot(0, 0.0, prepared_.particles, prepared_.box, 0.0);
            file_->writeString("/parameters/schedule", schedule_.text, "", "the annealing schedule file as read");
            file_->writeString("/parameters/schedule_file", config_.schedule);
        }
        std::cout << "temperature unit " << std::setprecision(4) << energyUnit_ << " J, c_J = " << jammedCoefficient_
                  << " m/N, " << schedule_.paths.size() << " paths, " << totalSteps() << " steps\n";

        for (std::size_t k = 0; k < schedule_.paths.size(); ++k) {
            const PathSpec& path = schedule_.paths[k];
            if (file_->hasObject(pathGroup(path) + "/end_state")) continue; // computed before a kill
            const bool midPath = resumed && counters.count("path") && static_cast<std::size_t>(counters.at("path")) == k;
            runPath(k, midPath ? &*resumed : nullptr, midPath ? &counters : nullptr);
        }
        progress_.done();
        summarise();
        file_->setAttribute("/", "complete", static_cast<std::int64_t>(1));
        writer_->flush();
        file_->commit();
        if (config_.resume) std::filesystem::rename(config_.out + ".tmp", config_.out);
        std::filesystem::remove(checkpointPath());
        std::cout << "output: " << config_.out << "  (" << std::setprecision(3) << progress_.elapsed() << " s, "
                  << std::setprecision(3) << (stepsRun_ > 0 ? 1e6 * samplingWall_ / static_cast<double>(stepsRun_) : 0.0)
                  << " s per million steps)\n";
        return 0;
    }

private:
    std::string checkpointPath() const { return config_.out + ".checkpoint.h5"; }
    static std::string pathGroup(const PathSpec& p) { return "/paths/" + p.name; }

    Index totalSteps() const
    {
        Index n = 0;
        for (const PathSpec& p : schedule_.paths) n += p.totalSteps();
        return n;
    }

    core::io::RunMetadata metadata() const
    {
        core::io::RunMetadata m;
        m.program = "edwards_anneal";
        m.seed = config_.seed;
        m.schemaVersion = kSchemaVersion;
        m.configuration = resolvedKeys(config_);
        m.units = keyUnits();
        return m;
    }

    using PreparationLaw = core::contact::FrictionlessHertz;

    PreparationLaw preparationLaw() const
    {
        return {core::contact::Hertz{{config_.material.effectiveModulus(), config_.material.dampingRatio}}, {}};
    }

    /// The packing the roots start from: packing.from, or the engine's protocol (insertion,
    /// compression with drag, relaxation), as shear_md's prepare stage.
    core::SimulationState preparedState()
    {
        using namespace core;
        if (!config_.from.empty()) {
            const io::H5File in = io::H5File::openReadOnly(config_.from);
            if (!in.hasObject("/prepared"))
                throw InputError("packing.from = '" + config_.from + "' holds no prepared packing (/prepared)");
            SimulationState s = io::readState(in, "/prepared");
            s.particles.velocity.setZero();
            writer_.emplace(*file_, s.particles, metadata());
            writeState(s, "/prepared");
            return s;
        }
        const prepare::Insertion in = prepare::insertRandomly(config_.packing, config_.material.density);
        Simulation<PreparationLaw> sim(in.particles, in.box, preparationLaw(), config_.skin,
                                       integrate::chooseTimeStep(config_.material, in.particles, 0.0));
        sim.setDrag(sim.particles().mass.maxCoeff() / (config_.protocol.dampingTime * preparationTimeUnit()));
        writer_.emplace(*file_, sim.particles(), metadata());
        return prepare(sim, {});
    }

    /// The preparation continued from its checkpoint (`counters` at stage 0).
    core::SimulationState continuedPreparation(const core::SimulationState& resumed, const std::map<std::string, double>& counters)
    {
        auto sim = core::Simulation<PreparationLaw>::fromState(resumed, preparationLaw());
        writer_.emplace(*file_, sim.particles(), metadata());
        writer_->discardFramesAfter(-1); // the packing's snapshot, if the kill came after it
        std::cout << "resumed from " << checkpointPath() << " at step " << resumed.step << " of the preparation\n";
        return prepare(sim, core::prepare::cursorOf(counters));
    }

    double preparationTimeUnit() const { return core::prepare::preparationTimeUnit(config_.packing, config_.material); }

    /// Compression and relaxation from `cursor` on, checkpointed every run.checkpoint-interval
    /// (stage 0 of the counters), so a kill loses at most one interval here too.
    core::SimulationState prepare(core::Simulation<PreparationLaw>& sim, core::prepare::PreparationCursor cursor)
    {
        using namespace core;
        // (Flushed first: the output file as it stands, to be reopened on resume.)
        const auto checkpoint = prepare::periodicCheckpoint(sim, checkpointPath(), config_.checkpointInterval,
                                                            lastCheckpoint_, [&] { writer_->flush(); });
        const auto report = [&](const char* stage, double f) { progress_(stage, f); };
        const prepare::PackingState state = prepare::compress(sim, config_.material, preparationTimeUnit(), config_.phi,
                                                              config_.protocol, report, &cursor, checkpoint);
        progress_.done();
        std::cout << "prepared: phi = " << std::setprecision(5) << state.phi << "  P = " << std::setprecision(4)
                  << state.pressure << " Pa  Z = " << state.coordination << " (" << state.rattlers
                  << " rattlers)  E = " << state.elasticEnergy << " J" << (state.converged ? "" : "  [not converged]") << "\n";
        const auto put = [&](const char* name, double v, const char* unit) {
            file_->writeDataset(std::string("/packing/") + name, std::span<const double>(&v, 1), {}, unit);
        };
        put("phi", state.phi, "1");
        put("pressure", state.pressure, "Pa");
        put("coordination", state.coordination, "1");
        put("rattlers", static_cast<double>(state.rattlers), "1");
        put("elastic_energy", state.elasticEnergy, "J");
        put("converged", state.converged ? 1.0 : 0.0, "1");
        sim.particles().velocity.setZero();
        SimulationState s = sim.state();
        writeState(s, "/prepared");
        return s;
    }

    void writeState(const core::SimulationState& s, const std::string& group) { core::io::writeState(*file_, group, s); }

    /// The temperature unit (E/N of the prepared packing by default) and c_J (1/⟨k_n⟩ by default:
    /// then c_J|F|² ~ |F|²/k ~ F δ, so E_J and E are of the same order for forces of the
    /// packing's scale).
    void chooseScales()
    {
        core::neighbor::NeighborList list(config_.skin);
        list.build(prepared_.particles, prepared_.box);
        core::edwards::Landscape l;
        core::edwards::evaluateLandscape(hertz_, prepared_.particles, prepared_.box, list, 1.0, l);
        if (l.contacts.empty()) throw core::InputError("the prepared packing has no contacts: raise packing.phi above jamming");
        double stiffness = 0.0;
        for (const auto& c : l.contacts) stiffness += c.secondDerivative;
        stiffness /= static_cast<double>(l.contacts.size());
        jammedCoefficient_ = config_.jammedCoefficient > 0.0 ? config_.jammedCoefficient : 1.0 / stiffness;
        energyUnit_ = schedule_.temperatureUnit == "particle-energy"
                          ? l.energy / static_cast<double>(prepared_.particles.size())
                          : std::stod(schedule_.temperatureUnit);
        file_->setAttribute("/paths", "temperature_unit", energyUnit_);
        file_->setAttribute("/paths", "temperature_unit_description",
                            std::string("J per schedule temperature unit (") + schedule_.temperatureUnit + ")");
        file_->setAttribute("/paths", "c_J", jammedCoefficient_);
        file_->setAttribute("/paths", "c_J_unit", "m/N");
        file_->setAttribute("/paths", "mean_contact_stiffness", stiffness);
    }

    core::edwards::SamplerParams samplerParams() const
    {
        return {jammedCoefficient_, config_.skin, config_.omegaDt, config_.frictionRatio, config_.recheckEvery};
    }

    /// Runs path k from its start (its parent's end state or the packing) or, with `resumed`, from
    /// a mid-path checkpoint.
    void runPath(std::size_t k, const core::SimulationState* resumed, const std::map<std::string, double>* counters)
    {
        const PathSpec& path = schedule_.paths[k];
        const std::string group = pathGroup(path);
        const double unit = energyUnit_;
        std::size_t firstSegment = 0;
        Index firstStep = 0;
        std::optional<EdwardsSampler> sampler;
        if (resumed) {
            firstSegment = static_cast<std::size_t>(counters->at("segment"));
            firstStep = static_cast<Index>(counters->at("step_in_segment"));
            const EdwardsSampler::RecheckClock clock{static_cast<Index>(counters->at("last_recheck")),
                                                     counters->at("stiffness_at_recheck"), counters->at("omega_dt")};
            sampler.emplace(EdwardsSampler::fromState(*resumed, hertz_, samplerParams(),
                                                      unit * path.segments[firstSegment].tStarAt(firstStep), clock));
        } else {
            const Segment& s0 = path.segments.front();
            if (path.parent.empty()) {
                sampler.emplace(prepared_.particles, prepared_.box, hertz_, samplerParams(), unit * s0.tStarAt(0),
                                unit * s0.tAuxAt(0));
            } else {
                const core::SimulationState parent = core::io::readState(*file_, "/paths/" + path.parent + "/end_state");
                sampler.emplace(EdwardsSampler::fromState(parent, hertz_, samplerParams(), unit * s0.tStarAt(0)));
            }
            sampler->setNoiseSeed(config_.seed ^ hashName(path.name) ^ (0x9e3779b97f4a7c15ull * path.seed));
        }
        file_->setAttribute(group, "parent", path.parent);
        file_->setAttribute(group, "leaf", static_cast<std::int64_t>(schedule_.isLeaf(path.name) ? 1 : 0));
        std::vector<core::io::Series*> series;
        series.push_back(&file_->series(group + "/" + PathObservables::kNames[0], {}, PathObservables::kUnits[0],
                                        PathObservables::kDescriptions[0]));
        for (int q = 1; q < PathObservables::kCount; ++q)
            series.push_back(&file_->linkedSeries(group + "/" + PathObservables::kNames[q], *series[0], {},
                                                  PathObservables::kUnits[q], PathObservables::kDescriptions[q]));
        // After a kill: keep the frames up to the checkpoint, or none when the path starts afresh
        // (it may have recorded some before the kill, after the last checkpoint of an earlier path).
        const Index keep = resumed ? series[0]->framesUpToStep(sampler->stepCount()) : 0;
        for (auto it = series.rbegin(); it != series.rend(); ++it)
            if ((*it)->frames() > keep) (*it)->truncate(keep);

        const Index pathSteps = path.totalSteps();
        Index done = 0;
        for (std::size_t s = 0; s < firstSegment; ++s) done += path.segments[s].steps;
        done += firstStep;
        for (std::size_t sg = firstSegment; sg < path.segments.size(); ++sg) {
            const Segment& seg = path.segments[sg];
            const Index start = sg == firstSegment ? firstStep : 0;
            const auto aAt = [&](Index step) { return seg.tAuxAt(std::min(step, seg.steps)) / seg.tStarAt(std::min(step, seg.steps)); };
            if (start == 0) {
                // Segment start: temperatures may jump, so Δt is re-checked for the a ahead.
                sampler->setTemperatures(unit * seg.tStarAt(0), unit * seg.tAuxAt(0));
                sampler->recheckTimeStep(std::max(aAt(0), aAt(config_.recheckEvery)));
            }
            const auto wallStart = std::chrono::steady_clock::now();
            for (Index s = start + 1; s <= seg.steps; ++s) {
                sampler->setTemperatures(unit * seg.tStarAt(s), unit * seg.tAuxAt(s));
                if (sampler->recheckDue()) sampler->recheckTimeStep(aAt(s + config_.recheckEvery));
                sampler->step();
                ++done;
                if (s % schedule_.sampleEvery != 0 && s != seg.steps) continue;
                record(*sampler, series, static_cast<double>(sg));
                const auto now = std::chrono::steady_clock::now();
                if (std::chrono::duration<double>(now - lastCheckpoint_).count() >= config_.checkpointInterval &&
                    s < seg.steps) {
                    for (auto* x : series) x->flush();
                    const auto clock = sampler->recheckClock();
                    core::io::writeCheckpointFile(checkpointPath(), sampler->state(),
                                                  {{"path", static_cast<double>(k)}, {"segment", static_cast<double>(sg)},
                                                   {"step_in_segment", static_cast<double>(s)},
                                                   {"last_recheck", static_cast<double>(clock.lastRecheck)},
                                                   {"stiffness_at_recheck", clock.stiffness}, {"omega_dt", clock.omegaDt}});
                    lastCheckpoint_ = std::chrono::steady_clock::now();
                }
                std::ostringstream detail;
                detail << "path " << path.name << " segment " << sg + 1 << "/" << path.segments.size() << ", T_aux "
                       << std::setprecision(2) << seg.tAuxAt(s) << ", E_J/E " << sampler->landscape().jammedEnergy / sampler->landscape().energy;
                progress_("anneal", static_cast<double>(stepsDone_ + done) / static_cast<double>(totalSteps()), detail.str());
            }
            samplingWall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
            stepsRun_ += seg.steps - start;
        }
        stepsDone_ += pathSteps;
        for (auto* x : series) x->flush();
        writeState(sampler->state(), group + "/end_state");
        writePathResults(path, *sampler, series);
        file_->flush();
    }

    void record(const EdwardsSampler& sampler, const std::vector<core::io::Series*>& series, double segment)
    {
        const core::edwards::Landscape& l = sampler.landscape();
        const double n = static_cast<double>(sampler.particles().size());
        const double values[PathObservables::kCount] = {sampler.tStar(),
                                                        sampler.tAux(),
                                                        l.energy,
                                                        l.jammedEnergy,
                                                        sampler.potential(),
                                                        std::sqrt(l.force.squaredNorm() / n),
                                                        l.force.colwise().norm().maxCoeff(),
                                                        sampler.kineticTemperature(),
                                                        sampler.configurationalNumerator(),
                                                        l.laplacian,
                                                        sampler.timeStep(),
                                                        segment};
        for (int q = 0; q < PathObservables::kCount; ++q)
            series[static_cast<std::size_t>(q)]->append(sampler.stepCount(), sampler.time(), &values[q]);
    }

    /// Per-segment T_conf/T_aux and T_kin/T_aux, the path's T_conf (its last held-T_aux segment), the
    /// end-state analysis, and the convergence of E along the final T_aux ramp.
    void writePathResults(const PathSpec& path, const EdwardsSampler& sampler, const std::vector<core::io::Series*>& series)
    {
        const std::string group = pathGroup(path);
        const std::string results = "/results/paths/" + path.name;
        const auto column = [&](int q) { return series[static_cast<std::size_t>(q)]->values(); };
        const std::vector<double> tAux = column(1), energy = column(2), kinetic = column(7), num = column(8), den = column(9),
                                  segment = column(11);
        const std::size_t segments = path.segments.size();
        std::vector<double> ratio(segments), ratioErr(segments), kinRatio(segments), kinErr(segments), tAuxEnd(segments);
        RatioEstimate held;
        double heldTAux = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t sg = 0; sg < segments; ++sg) {
            std::vector<double> n, d, kn, one;
            for (std::size_t k = 0; k < segment.size(); ++k) {
                if (segment[k] != static_cast<double>(sg)) continue;
                n.push_back(num[k] / tAux[k]);
                d.push_back(den[k]);
                kn.push_back(kinetic[k] / tAux[k]);
                one.push_back(1.0);
            }
            const RatioEstimate r = ratioEstimate(n, d);
            const RatioEstimate kr = ratioEstimate(kn, one);
            ratio[sg] = r.ratio, ratioErr[sg] = r.error, kinRatio[sg] = kr.ratio, kinErr[sg] = kr.error;
            tAuxEnd[sg] = energyUnit_ * path.segments[sg].tAuxEnd;
            if (path.segments[sg].holdsTAux()) held = r, heldTAux = tAuxEnd[sg];
        }
        const core::io::Shape shape{static_cast<Index>(segments)};
        file_->writeDataset(group + "/segments/T_conf_over_T_aux", std::span<const double>(ratio), shape, "1",
                            "<grad U . grad E / T_aux>/<lap E> over each segment (1 in equilibrium)");
        file_->writeDataset(group + "/segments/T_conf_over_T_aux_err", std::span<const double>(ratioErr), shape, "1",
                            "standard error from 10 blocks");
        file_->writeDataset(group + "/segments/T_kin_over_T_aux", std::span<const double>(kinRatio), shape, "1",
                            "<kinetic temperature / T_aux> over each segment");
        file_->writeDataset(group + "/segments/T_kin_over_T_aux_err", std::span<const double>(kinErr), shape, "1",
                            "standard error from 10 blocks");
        file_->writeDataset(group + "/segments/T_aux_end", std::span<const double>(tAuxEnd), shape, "J", "T_aux at the segment end");

        core::edwards::EndStateParams classify;
        classify.negativeTolerance = config_.minimumTolerance;
        classify.skin = config_.skin;
        classify.jammedCoefficient = sampler.jammedCoefficient();
        // A branch's end is a thermal state the next path starts from: only leaves are classified
        // (a Newton search from a thermal state is a dozen dense eigendecompositions for nothing).
        const bool isLeaf = schedule_.isLeaf(path.name);
        classify.stateOnly = !isLeaf;
        const core::edwards::EndState leaf = core::edwards::classifyEndState(hertz_, sampler.particles(), sampler.box(), classify);
        // How far T_aux had to go: the largest T_aux of the last segment after which E stays within
        // 1e-6 of its final value (relative).
        const auto convergedAt = [&](double tolerance) {
            double t = std::numeric_limits<double>::quiet_NaN();
            for (std::size_t k = energy.size(); k-- > 0;) {
                if (segment[k] != static_cast<double>(segments - 1)) break;
                if (std::abs(energy[k] - leaf.energy) > tolerance * std::abs(leaf.energy)) break;
                t = tAux[k];
            }
            return t;
        };
        const double converged = convergedAt(1e-6);
        const double settled = convergedAt(1e-3);
        const auto put = [&](const std::string& name, double v, const char* unit, const std::string& what) {
            file_->writeDataset(results + "/" + name, std::span<const double>(&v, 1), {}, unit, what);
        };
        put("T_star", sampler.tStar(), "J", "T* at the end of the path");
        put("T_aux_final", sampler.tAux(), "J", "T_aux at the end of the path");
        put("E_final", leaf.energy, "J", "elastic energy E at the end of the path");
        put("E_jammed_final", leaf.jammedEnergy, "J", "E_J at the end of the path");
        put("max_force", leaf.maxForce, "N", "max_i |F_i| (residual force) at the end");
        put("rms_force", leaf.rmsForce, "N", "rms residual force at the end");
        put("mean_contact_force", leaf.meanContactForce, "N", "mean normal contact force at the end (scale of max_force)");
        core::run::writeResult(*file_, "paths/" + path.name + "/T_conf", held.ratio * heldTAux, held.error * heldTAux, "J",
                               "configurational temperature <grad U . grad E>/<lap E> over the last held-T_aux segment");
        put("T_conf_T_aux", heldTAux, "J", "the held T_aux T_conf is measured at");
        put("coordination", leaf.coordination, "1", "Z without rattlers at the end");
        put("rattlers", static_cast<double>(leaf.rattlers), "1", "particles with < 4 contacts (iteratively)");
        if (isLeaf) {
            file_->setAttribute(results, "end_state", core::edwards::toString(leaf.kind));
            put("is_minimum", leaf.kind == core::edwards::EndStateKind::Minimum ? 1.0 : 0.0, "1",
                "1 if the end state is a minimum of E: max|F| < 1e-6 <F_n> and no Hessian eigenvalue below -tol max|lambda|");
            put("is_quasi_stationary", leaf.kind == core::edwards::EndStateKind::QuasiStationary ? 1.0 : 0.0, "1",
                "1 if the end state is a local minimum of E_J with E_J > 0 (not force-balanced; see end_state)");
            put("hessian_index", static_cast<double>(leaf.spectrum.negativeModes), "1",
                "Hessian eigenvalues of E below -1e-10 max|lambda| at the end state");
            put("zero_modes", static_cast<double>(leaf.spectrum.zeroModes), "1",
                "Hessian eigenvalues within 1e-10 max|lambda| of 0 (3 translations, 3 per rattler)");
            put("log_det_hessian", leaf.spectrum.logPseudoDeterminant, "ln(N m-1)", "ln|det' H| over the non-zero modes at the end state");
            put("smallest_nonzero_eigenvalue", leaf.spectrum.smallestNonZero, "N m-1", "min |lambda| over the non-zero modes");
            put("max_eigenvalue", leaf.spectrum.maxAbs, "N m-1", "max |lambda| of the Hessian of E");
            put("soft_force_fraction", leaf.softForceFraction, "1",
                "share of |F|^2 in Hessian modes with |lambda| < 1e-3 max|lambda| (zero modes included)");
            put("jammed_minimum_fraction", leaf.jammedMinimumFraction, "1",
                "E_J at the minimum of its local quadratic model (full Hessian of E_J), over E_J");
            put("jammed_negative_modes", static_cast<double>(leaf.jammedNegativeModes), "1", "negative modes of the Hessian of E_J");
            const std::string newton = results + "/newton";
            const auto putNewton = [&](const std::string& name, double v, const char* unit, const std::string& what) {
                file_->writeDataset(newton + "/" + name, std::span<const double>(&v, 1), {}, unit, what);
            };
            putNewton("attempted", leaf.newtonAttempted ? 1.0 : 0.0, "1",
                      "1 if the search ran (0: the end state is stationary, or a local minimum of |grad E|^2 it cannot leave)");
            putNewton("converged", leaf.nearest.converged() ? 1.0 : 0.0, "1",
                      "1 if Newton-Raphson from the end state reached max|F| < 1e-6 <F_n> (a stationary point of any index)");
            putNewton("iterations", static_cast<double>(leaf.nearest.iterations), "1", "Newton iterations (cap 40)");
            putNewton("E", leaf.nearest.energy, "J", "E where the Newton search ended");
            putNewton("max_force", leaf.nearest.maxForce, "N", "max_i |F_i| where it ended");
            putNewton("distance", leaf.nearest.distance, "m", "|X_end - X_start| over all coordinates");
            putNewton("max_displacement", leaf.nearest.maxDisplacement, "m", "max_i |r_i,end - r_i,start|");
            putNewton("hessian_index", static_cast<double>(leaf.nearest.spectrum.negativeModes), "1", "index where it ended");
            putNewton("zero_modes", static_cast<double>(leaf.nearest.spectrum.zeroModes), "1", "zero modes where it ended");
            putNewton("log_det_hessian", leaf.nearest.spectrum.logPseudoDeterminant, "ln(N m-1)", "ln|det' H| where it ended");
            put("E_inherent", leaf.inherent.energy, "J", "E of the inherent structure: the minimum a FIRE quench of E reaches from the end state");
            put("inherent_negative_modes", static_cast<double>(leaf.inherentNegativeModes), "1",
                "Hessian eigenvalues below -tol max|lambda| at the inherent structure (0: a minimum)");
            put("quench_energy_change", (leaf.energy - leaf.inherent.energy) / leaf.energy, "1",
                "(E_final - E_inherent)/E_final: ~0 when the path ends on a minimum");
            put("quench_steps", static_cast<double>(leaf.inherent.steps), "1", "FIRE steps to max|F| < 1e-9 <F_n> (20000: not converged)");
            put("inherent_is_minimum", leaf.inherentIsMinimum ? 1.0 : 0.0, "1",
                "1 if the FIRE quench converged to max|F| < 1e-9 <F_n> and the Hessian there has no negative mode");
        }
        put("T_aux_settled", settled, "J", "largest T_aux of the last segment after which E stays within 1e-3 of E_final");
        put("T_aux_converged", converged, "J", "largest T_aux of the last segment after which E stays within 1e-6 of E_final");
        file_->setAttribute(results, "leaf", static_cast<std::int64_t>(schedule_.isLeaf(path.name) ? 1 : 0));
        rows_.push_back({path.name, schedule_.isLeaf(path.name), sampler.tStar(), leaf, held.ratio, held.error, heldTAux,
                         converged, sampler.tAux()});
    }

    void summarise() const
    {
        if (rows_.empty()) {
            std::cout << "every path was complete before the resume; see the file for results\n";
            return;
        }
        const double u = energyUnit_;
        std::cout << "path       leaf  T*/unit     E_final/(N unit)  E_J/E        max_force/<F>  Z      ratt  end state        dE_FIRE/E T_conf/T_aux       T_aux_conv/unit\n";
        int leaves = 0, minima = 0, quasi = 0;
        for (const Row& r : rows_) {
            const double n = static_cast<double>(prepared_.particles.size());
            std::cout << std::left << std::setw(11) << r.name << std::setw(6) << (r.leaf ? "yes" : "no") << std::setw(12)
                      << std::setprecision(4) << r.tStar / u << std::setw(18) << std::setprecision(8) << r.leaf_.energy / (n * u)
                      << std::setw(13) << std::setprecision(3) << r.leaf_.jammedEnergy / r.leaf_.energy << std::setw(15)
                      << r.leaf_.maxForce / r.leaf_.meanContactForce << std::setw(7) << std::setprecision(4) << r.leaf_.coordination
                      << std::setw(6) << r.leaf_.rattlers << std::setw(17) << (r.leaf ? core::edwards::toString(r.leaf_.kind) : "-") << std::setw(10) << std::setprecision(2)
                      << (r.leaf ? (r.leaf_.energy - r.leaf_.inherent.energy) / r.leaf_.energy : NAN)
                      << std::setprecision(4) << r.ratio << " +- " << std::setw(8) << std::setprecision(2) << r.ratioErr
                      << std::setprecision(3) << r.converged / u << std::right << "\n";
            if (r.leaf) {
                ++leaves;
                if (r.leaf_.kind == core::edwards::EndStateKind::Minimum) ++minima;
                if (r.leaf_.kind == core::edwards::EndStateKind::QuasiStationary) ++quasi;
            }
        }
        std::cout << "leaves that are minima of E: " << minima << " of " << leaves << "; quasi-stationary (local minima of E_J with E_J > 0): "
                  << quasi << " of " << leaves << "\n";
    }

    struct Row {
        std::string name;
        bool leaf;
        double tStar;
        core::edwards::EndState leaf_;
        double ratio, ratioErr, ratioTAux, converged, tAuxFinal;
    };

    const AnnealConfig& config_;
    core::edwards::AnnealingSchedule schedule_;
    core::contact::Hertz hertz_;
    core::run::ProgressLine progress_;
    /// When the last checkpoint was written (or the run began): one clock for the preparation and
    /// every path, so that no stretch of the run goes longer than one interval without one.
    std::chrono::steady_clock::time_point lastCheckpoint_ = std::chrono::steady_clock::now();
    std::optional<core::io::H5File> file_;
    std::optional<core::io::H5mdWriter> writer_;
    core::SimulationState prepared_;
    double energyUnit_ = 1.0;
    double jammedCoefficient_ = 1.0;
    Index stepsDone_ = 0;
    Index stepsRun_ = 0;
    double samplingWall_ = 0.0;
    std::vector<Row> rows_;
};

} // namespace

int runAnneal(const AnnealConfig& config)
{
    AnnealRun run(config);
    return run.run();
}

} // namespace edwards_anneal
