// SPDX-License-Identifier: MIT
/// runShear<Law>: the stages of shear_md — prepare a packing, shear it — with HDF5 output and
/// checkpoints, for one compiled contact law.
#pragma once

#include "fdr_measurements.hpp"
#include "linear_response_scan.hpp"
#include "progress_line.hpp"
#include "relax_after_shear.hpp"
#include "results.hpp"
#include "shear_md_config.hpp"

#include "core/integrate/time_step.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/extxyz.hpp"
#include "core/io/h5_file.hpp"
#include "core/io/h5_state_archive.hpp"
#include "core/io/h5md_writer.hpp"
#include "core/io/lammps_data.hpp"
#include "core/edwards/basin_harmonics.hpp"
#include "core/minimize/inherent_structure.hpp"
#include "core/run/resume_check.hpp"
#include "core/observe/block_average.hpp"
#include "core/observe/einstein.hpp"
#include "core/observe/error_scaling.hpp"
#include "core/observe/linear_fit.hpp"
#include "core/observe/self_scattering.hpp"
#include "core/observe/thermo.hpp"
#include "core/prepare/cursor_counters.hpp"
#include "core/prepare/packing.hpp"
#include "core/simulation.hpp"
#include "core/switch_on_response.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace shear_md {

/// Version of the layout of shear_md's output file (/results, /packing, /prepared, observables).
inline constexpr int kSchemaVersion = 1;

/// The observables recorded during the shear, each a series under /observables and a block
/// average for the summary and /results.
struct ShearObservables {
    static constexpr int kCount = 8;
    static constexpr const char* kNames[kCount] = {"pressure", "shear_stress", "elastic_energy", "coordination",
                                                   "kinetic_temperature", "kinetic_temperature_large",
                                                   "kinetic_temperature_small", "kinetic_energy"};
    static constexpr const char* kUnits[kCount] = {"Pa", "Pa", "J", "1", "J", "J", "J", "J"};
    static constexpr const char* kDescriptions[kCount] = {
        "contact pressure tr(P_contact)/3", "contact shear stress -P_xy (the paper's sigma_xy)",
        "Hertz elastic energy sum (8/15) E* sqrt(R*) delta^(5/2)", "coordination number, rattlers excluded",
        "T_K = (1/N) sum m c_z^2, all particles", "T_K of the large particles", "T_K of the small particles",
        "peculiar translational kinetic energy"};
};

inline void printState(const char* label, const core::prepare::PackingState& s, double modulus)
{
    std::cout << label << ": phi = " << std::setprecision(5) << s.phi << "  P = " << std::setprecision(4)
              << s.pressure << " Pa (P/E* = " << s.pressure / modulus << ")  Z = " << s.coordination << " ("
              << s.rattlers << " rattlers)  E_el = " << s.elasticEnergy << " J  max overlap = "
              << s.maxRelativeOverlap << " (R_i+R_j)" << (s.converged ? "" : "  [relaxation not converged]")
              << "\n";
}

template <class Law>
class ShearRun {
public:
    ShearRun(const ShearMdConfig& config, const Law& law)
        : config_(config), law_(law), tau_(core::prepare::preparationTimeUnit(config.packing, config.material))
    {
    }

    int run()
    {
        std::map<std::string, double> counters;
        std::optional<core::SimulationState> resumed;
        if (config_.resume) {
            resumed = core::io::readCheckpointFile(checkpointPath(), counters);
            file_.emplace(core::io::H5File::openForAppend(config_.out + ".tmp"));
            // The thread count may change (a run may move to another machine; only the rounding of
            // the force sums changes, so it is then no longer bit-identical).
            core::run::requireSameConfiguration(*file_, resolvedKeys(config_), {"run.threads", "run.checkpoint-interval"});
        } else {
            file_.emplace(core::io::H5File::create(config_.out));
        }
        writer_.emplace(*file_, resumed ? resumed->particles : startParticles(), metadata());
        if (resumed) writer_->discardFramesAfter(resumed->step);

        std::optional<core::Simulation<Law>> sim;
        // A checkpoint of the preparation (stage 0) continues it; one of the shear (stage 1) the
        // shear; one of the relaxation after the shear (stage 2) the relaxation, the shear's
        // results being in the partial output already.
        const bool inPreparation = resumed && core::prepare::inPreparation(counters);
        const bool relaxing = resumed && inRelaxation(counters);
        if (resumed) {
            sim.emplace(core::Simulation<Law>::fromState(*resumed, law_));
            std::cout << "resumed from " << checkpointPath() << " at step " << resumed->step
                      << (inPreparation ? " of the preparation" : relaxing ? " of the relaxation after the shear" : "") << "\n";
            sim->setThreads(config_.threads);
            if (inPreparation) prepare(*sim, core::prepare::cursorOf(counters));
        } else {
            sim.emplace(initialSimulation());
        }
        sim->setThreads(config_.threads);

        if (config_.shearStage() && !relaxing) shear(*sim, resumed && !inPreparation ? &counters : nullptr);
        if (config_.relaxAfter == 1)
            relaxAfter(*sim, relaxing ? std::optional(core::prepare::cursorOf(counters)) : std::nullopt);
        if (!config_.xyz.empty())
            core::io::writeExtendedXyz(config_.xyz, sim->particles(), sim->box(), sim->shearRate(), sim->stepCount(),
                                       sim->time(), false);
        if (!config_.lammps.empty())
            core::io::writeLammpsData(config_.lammps, sim->box(), sim->particles(), lammpsUnits(), sim->shearRate());
        file_->setAttribute("/", "complete", static_cast<std::int64_t>(1));
        writer_->flush();
        file_->commit();
        if (config_.resume) std::filesystem::rename(config_.out + ".tmp", config_.out);
        std::filesystem::remove(checkpointPath());
        std::cout << "output: " << config_.out << "  (" << std::setprecision(3) << progress_.elapsed() << " s)\n";
        return 0;
    }

private:
    std::string checkpointPath() const { return config_.out + ".checkpoint.h5"; }

    /// LAMMPS reduced units of data files read or written: length packing.from-length-unit (d_L by
    /// default), mass ρ·length³, time such that k_n = 10⁴ (the anchors' convention).
    core::io::UnitScale lammpsUnits() const
    {
        const double length = config_.fromLengthUnit > 0.0 ? config_.fromLengthUnit : 2.0 * config_.packing.largeRadius;
        return core::io::hertzReducedUnits(length, config_.material.density, config_.material.effectiveModulus());
    }

    core::io::RunMetadata metadata() const
    {
        core::io::RunMetadata m;
        m.program = "shear_md";
        m.seed = config_.packing.seed;
        m.schemaVersion = kSchemaVersion;
        m.configuration = resolvedKeys(config_);
        m.units = keyUnits();
        return m;
    }

    /// The particles the run starts with (to lay out the output file).
    const core::ParticleSystem& startParticles()
    {
        if (!start_) {
            start_.emplace(loadOrInsert());
            if constexpr (Law::needsRotation) {
                if (!start_->particles.hasRotation()) start_->particles.enableRotation();
            }
        }
        return start_->particles;
    }

    /// The starting state: a packing file given by packing.from, or a fresh random insertion.
    core::SimulationState loadOrInsert()
    {
        using namespace core;
        SimulationState s;
        if (config_.from.empty()) {
            prepare::Insertion in = prepare::insertRandomly(config_.packing, config_.material.density);
            s.particles = std::move(in.particles);
            s.box = in.box;
            return s;
        }
        if (config_.from.ends_with(".h5")) {
            const io::H5File in = io::H5File::openReadOnly(config_.from);
            if (!in.hasObject("/prepared"))
                throw InputError("packing.from = '" + config_.from + "' holds no prepared packing (/prepared); "
                                 "make one with run.stages = prepare");
            s = io::readState(in, "/prepared");
            const auto pressure = in.readDoubles("/packing/pressure").values;
            if (pressure.size() != 1 || !std::isfinite(pressure[0]) || pressure[0] < 0.0)
                throw InputError("packing.from = '" + config_.from + "': /packing/pressure is not one finite pressure >= 0; "
                                 "make the file with run.stages = prepare");
            preparedPressure_ = pressure[0];
            return s;
        }
        io::LammpsData data = io::readLammpsData(config_.from, lammpsUnits(), 0.0);
        if (data.particles.size() != config_.packing.count)
            throw InputError("packing.from = '" + config_.from + "' holds " + std::to_string(data.particles.size()) +
                             " particles but particles.count = " + std::to_string(config_.packing.count));
        s.particles = std::move(data.particles);
        s.particles.velocity.setZero();
        s.box = data.box;
        return s;
    }

    /// Builds the simulation, running the prepare stage when asked.
    core::Simulation<Law> initialSimulation()
    {
        using namespace core;
        SimulationState s = start_ ? *start_ : loadOrInsert();
        const double dt0 = integrate::chooseTimeStep(config_.material, s.particles, 0.0);
        Simulation<Law> sim(s.particles, s.box, law_, config_.skin, dt0);
        sim.setThreads(config_.threads);
        if (!config_.prepareStage()) return sim;
        sim.setDrag(sim.particles().mass.maxCoeff() / (config_.protocol.dampingTime * tau_));
        prepare::PreparationCursor cursor;
        const double phiNow = observe::volumeFraction(sim.particles(), sim.box());
        if (phiNow >= std::max(config_.phi, config_.expandFrom) * (1.0 - 1e-9)) cursor.phase = prepare::PreparationCursor::kRelax;
        prepare(sim, cursor);
        return sim;
    }

    /// The prepare stage from `cursor` on (a fresh one, or one read from a checkpoint): compression
    /// to max(phi, expand-from), relaxation, and expansion to phi below it; checkpointed every
    /// run.checkpoint-interval, so a kill loses at most one interval here too.
    void prepare(core::Simulation<Law>& sim, core::prepare::PreparationCursor cursor)
    {
        using namespace core;
        const auto report = [&](const char* stage, double f) { progress_(stage, f); };
        // (Flushed first: the output file as it stands, to be reopened on resume.)
        const auto checkpoint = prepare::periodicCheckpoint(sim, checkpointPath(), config_.checkpointInterval,
                                                            lastCheckpoint_, [&] { writer_->flush(); });
        const double compressTo = std::max(config_.phi, config_.expandFrom);
        // The preparation's own μ (prepare.friction); the shear's is switched on at the end.
        sim.setLaw(preparationLaw());
        prepare::PackingState state;
        if (cursor.phase == prepare::PreparationCursor::kCompress)
            state = prepare::compress(sim, config_.material, tau_, compressTo, config_.protocol, report, &cursor, checkpoint);
        else if (cursor.phase == prepare::PreparationCursor::kRelax)
            state = prepare::relax(sim, config_.material, tau_, config_.protocol, report, &cursor, checkpoint);
        if (config_.phi < compressTo) {
            if (cursor.phase != prepare::PreparationCursor::kExpand) {
                progress_.done();
                printState("jammed at", state, config_.material.effectiveModulus());
            }
            state = prepare::expand(sim, config_.material, tau_, config_.phi, config_.protocol, report, &cursor, checkpoint);
        }
        progress_.done();
        printState("prepared", state, config_.material.effectiveModulus());
        sim.setLaw(law_);
        writePacking(sim, state);
    }

    /// The law with the Coulomb coefficient of the preparation. At μ = 0 the cone has no room, so
    /// every tangential force is cut to zero: the packing is made frictionless (Vinutha & Sastry,
    /// Nat. Phys. 12, 578 (2016), whose frictionless packings then jam under frictional shear).
    Law preparationLaw() const
    {
        Law law = law_;
        if constexpr (Law::hasHistory) law.tangential.params.friction = preparationFriction(config_);
        return law;
    }

    void writePacking(core::Simulation<Law>& sim, const core::prepare::PackingState& s)
    {
        const auto put = [&](const char* name, double v, const char* unit, const char* what) {
            file_->writeDataset(std::string("/packing/") + name, std::span<const double>(&v, 1), {}, unit, what);
        };
        put("phi", s.phi, "1", "volume fraction of the prepared packing");
        put("pressure", s.pressure, "Pa", "contact pressure");
        put("coordination", s.coordination, "1", "Z with rattlers excluded");
        put("rattlers", static_cast<double>(s.rattlers), "1", "particles with too few contacts");
        put("elastic_energy", s.elasticEnergy, "J", "Hertz elastic energy");
        put("max_relative_overlap", s.maxRelativeOverlap, "1", "largest overlap / (R_i + R_j)");
        put("converged", s.converged ? 1.0 : 0.0, "1", "1 if the relaxation reached a stationary state");
        preparedPressure_ = s.pressure;
        sim.particles().velocity.setZero();
        if (sim.particles().hasRotation()) sim.particles().angularVelocity.setZero();
        core::io::writeState(*file_, "/prepared", sim.state());
        writer_->writeSnapshot(sim.stepCount(), sim.time(), sim.particles(), sim.box(), 0.0);
        writer_->flush();
    }

    /// The simulated time at which the shear stage began: now, or as the checkpoint recorded it.
    static double shearStartTimeFor(const core::Simulation<Law>& sim, const std::map<std::string, double>* counters)
    {
        return counters ? counters->at("shear_start_time") : sim.time();
    }

    /// The shear stage, from the prepared state or from a checkpoint (`counters` not null).
    void shear(core::Simulation<Law>& sim, const std::map<std::string, double>* counters)
    {
        using namespace core;
        const double diameter = 2.0 * config_.packing.largeRadius;
        double rate = 0.0;
        Index steps = 0;
        Index every = 0;
        Index first = 1;
        if (counters) {
            rate = counters->at("shear_rate");
            steps = static_cast<Index>(counters->at("steps"));
            every = static_cast<Index>(counters->at("every"));
            first = static_cast<Index>(counters->at("step_in_stage")) + 1;
        } else {
            if (!preparedPressure_) preparedPressure_ = observe::pressureTensor(sim.particles(), sim.box(), sim.observeNow().virial).contactPressure();
            rate = config_.shearRate;
            if (rate == 0.0 && config_.inertialNumber > 0.0) {
                if (!(*preparedPressure_ > 0.0))
                    throw InputError("the packing has no pressure, so shear.inertial-number cannot set the rate; give shear.rate");
                rate = config_.inertialNumber / (diameter * std::sqrt(config_.material.density / *preparedPressure_));
            }
            // Peculiar velocities at rest: the affine profile u = γ̇ y x̂ from the first step.
            sim.particles().velocity.setZero();
            if (sim.particles().hasRotation()) sim.particles().angularVelocity.setZero();
            sim.setDrag(config_.drag);
            // Forces (and Δt) from the state at rest, before the flow is switched on: an evaluation
            // with the shear rate set would advance the springs by one affine step.
            const double overlap = 1.5 * sim.observeNow().maxRelativeOverlap * 2.0 * sim.particles().radius.maxCoeff();
            sim.setTimeStep(integrate::chooseTimeStep(config_.material, sim.particles(), overlap));
            sim.setShearRate(rate);
            if (config_.temperature > 0.0)
                sim.setThermostat(integrate::Langevin{config_.temperature, config_.bathFriction}, config_.packing.seed);
            const double duration = config_.duration > 0.0 ? config_.duration : config_.strain / rate;
            steps = static_cast<Index>(std::ceil(duration / sim.timeStep()));
            every = std::max<Index>(1, steps / config_.samples);
        }
        // The start-up is sheared before anything is measured: the first measured step follows the
        // last observation at strain < measure.discard-strain (a function of the run's numbers, so a
        // resumed run finds the same step).
        Index start = 0;
        if (config_.discardStrain > 0.0 && rate > 0.0)
            start = std::min(steps - every, static_cast<Index>(std::ceil(config_.discardStrain / (rate * sim.timeStep()) / static_cast<double>(every))) * every);
        const double measureStartTime = shearStartTimeFor(sim, counters) + static_cast<double>(start) * sim.timeStep();
        // What the scene asks to measure along z (nothing: no charges, no correlators, no replicas),
        // with the forces a linear-response scan chooses.
        ShearMdConfig measured = config_;
        if (counters) {
            // The forces a scan chose and the ISF wavenumber, as they were before the kill.
            measured.probeForce = counters->at("probe_force");
            measured.switchOnForce = counters->at("switch_on_force");
            measured.isfForce = counters->at("isf_force");
            measured.isfMode = static_cast<int>(counters->at("isf_n"));
        } else {
            chooseForces(sim, steps, every, measured);
        }
        FdrMeasurements<Law> fdr(measured, law_, sim, steps - start, every);
        if (counters) {
            const io::H5File checkpoint = io::H5File::openReadOnly(checkpointPath());
            fdr.load(checkpoint, "/measurements", config_.threads);
            loadPrefixes(checkpoint);
        }
        const Index blockSamples = std::max<Index>(1, config_.samples / 10);
        std::vector<io::Series*> series;
        for (int k = 0; k < ShearObservables::kCount; ++k)
            series.push_back(&writer_->observable(ShearObservables::kNames[k], {}, ShearObservables::kUnits[k],
                                                  ShearObservables::kDescriptions[k]));
        io::Series& stress = writer_->observable("stress_tensor_contact", {3, 3}, "Pa", "contact pressure tensor P_ab");
        std::vector<observe::BlockAverage> blocks(ShearObservables::kCount, observe::BlockAverage(blockSamples));
        // On resume, the accumulators are rebuilt from the measured samples already in the file.
        const auto measuredValues = [&](io::Series& recorded) {
            std::vector<double> out;
            const std::vector<double> t = recorded.times(), v = recorded.values();
            for (std::size_t i = 0; i < v.size(); ++i)
                if (t[i] > measureStartTime + 0.5 * sim.timeStep()) out.push_back(v[i]);
            return out;
        };
        for (int k = 0; k < ShearObservables::kCount; ++k)
            for (const double v : measuredValues(*series[static_cast<std::size_t>(k)])) blocks[static_cast<std::size_t>(k)].add(v);
        io::Series* inherent = nullptr;
        if (config_.inherentEvery > 0) {
            inherent = &writer_->observable("inherent_energy", {}, "J",
                                            "E of the inherent structure: FIRE quench of the Hertz energy of a copy of the state at fixed strain");
            inherentPressure_ = &writer_->observable("inherent_pressure", {}, "Pa", "contact pressure tr(P)/3 of the inherent structure");
            inherentShearStress_ = &writer_->observable("inherent_shear_stress", {}, "Pa",
                                                        "residual contact shear stress sigma_xy = -P_xy of the inherent structure (at fixed strain)");
            inherentBlocks_.emplace(std::max<Index>(1, blockSamples / config_.inherentEvery));
            for (const double v : measuredValues(*inherent)) inherentBlocks_->add(v);
        }
        const double snapshotEvery = config_.snapshotStrain > 0.0 ? config_.snapshotStrain : config_.strain;
        double nextSnapshot = sim.box().strain() + snapshotEvery;
        if (counters) nextSnapshot = counters->at("next_snapshot_strain");

        shearStartTime_ = shearStartTimeFor(sim, counters);
        wallBefore_ = counters ? counters->at("shear_wall") : 0.0;
        const auto shearStart = std::chrono::steady_clock::now();
        // The interval runs on from the preparation's last checkpoint (or the start of the run),
        // and on into the relaxation after the shear.
        auto& lastCheckpoint = lastCheckpoint_;
        const Index firstStep = first;
        const int minContacts = prepare::minContactsOf<Law>();
        for (Index s = first; s <= steps; ++s) {
            const bool observe = s % every == 0;
            const bool measuring = s > start;
            const auto& summary = sim.step(observe);
            if (measuring) fdr.step();
            if (sim.box().strain() >= nextSnapshot - 1e-12 * snapshotEvery || s == steps) {
                writer_->writeSnapshot(sim.stepCount(), sim.time(), sim.particles(), sim.box(), rate);
                nextSnapshot += snapshotEvery;
            }
            if (!observe) continue;
            if (measuring) {
                fdr.sample(sim);
                recordPrefix(s - start, steps - start, every, sim, fdr, shearStart, measureStartTime);
            }
            const auto p = observe::pressureTensor(sim.particles(), sim.box(), summary.virial);
            const double values[ShearObservables::kCount] = {
                p.contactPressure(),
                p.contactShearStress(),
                summary.elasticEnergy,
                observe::coordination(sim.contactPairs(), sim.particles().size(), minContacts).meanContacts,
                observe::kineticTemperature(sim.particles()),
                observe::kineticTemperature(sim.particles(), kLarge),
                observe::kineticTemperature(sim.particles(), kSmall),
                observe::kineticEnergy(sim.particles())};
            for (int k = 0; k < ShearObservables::kCount; ++k) {
                series[static_cast<std::size_t>(k)]->append(sim.stepCount(), sim.time(), &values[k]);
                if (measuring) blocks[static_cast<std::size_t>(k)].add(values[k]);
            }
            const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> tensor = p.contact;
            stress.append(sim.stepCount(), sim.time(), tensor.data());
            if (inherent && (s / every) % config_.inherentEvery == 0) recordInherentStructure(sim, *inherent, measuring);
            if ((s / every) % blockSamples == 0) writer_->flush();

            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - lastCheckpoint).count() >= config_.checkpointInterval && s < steps) {
                writer_->flush();
                io::writeCheckpointFile(checkpointPath(), sim.state(),
                                        {{"stage", 1.0}, {"step_in_stage", static_cast<double>(s)},
                                         {"shear_rate", rate}, {"steps", static_cast<double>(steps)},
                                         {"every", static_cast<double>(every)}, {"next_snapshot_strain", nextSnapshot},
                                         {"shear_start_time", shearStartTime_}, {"probe_force", measured.probeForce},
                                         {"switch_on_force", measured.switchOnForce}, {"isf_force", measured.isfForce},
                                         {"isf_n", static_cast<double>(fdr.isfN())},
                                         {"shear_wall", wallBefore_ + std::chrono::duration<double>(now - shearStart).count()}},
                                        [&](io::H5File& file) {
                                            fdr.save(file, "/measurements");
                                            savePrefixes(file);
                                        });
                lastCheckpoint = std::chrono::steady_clock::now();
            }
            const double wall = std::chrono::duration<double>(now - shearStart).count();
            std::ostringstream detail;
            detail << "strain " << std::setprecision(3) << sim.box().strain() << ", "
                   << std::setprecision(0) << std::fixed << static_cast<double>(s - firstStep + 1) / std::max(wall, 1e-9)
                   << " steps/s";
            progress_("shear", static_cast<double>(s) / static_cast<double>(steps), detail.str());
        }
        progress_.done();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - shearStart).count();
        summarise(sim, blocks, rate, steps - firstStep + 1, wall);
        fdr.report(*file_, rate, blocks[0].estimate().mean);
        errorAgainstRunTime(*series[1]);
    }

    /// shear.relax-after: stops the flow and relaxes the packing (relax_after_shear.hpp), from a
    /// fresh start or from the cursor of a stage-2 checkpoint (the state then has the flow stopped
    /// already); checkpointed like the preparation, so a kill loses at most one interval here too.
    void relaxAfter(core::Simulation<Law>& sim, std::optional<core::prepare::PreparationCursor> resumedCursor)
    {
        using namespace core;
        prepare::PreparationCursor cursor;
        cursor.phase = prepare::PreparationCursor::kRelax;
        if (resumedCursor)
            cursor = *resumedCursor;
        else
            stopShear(sim, config_.protocol.dampingTime, tau_);
        const auto checkpoint = prepare::periodicCheckpoint(sim, checkpointPath(), config_.checkpointInterval, lastCheckpoint_,
                                                            [&] { writer_->flush(); }, kRelaxationStage);
        const auto report = [&](const char* stage, double f) { progress_(stage, f); };
        const RelaxedState r = relaxAfterShear(sim, config_.material, tau_, config_.protocol, cursor, report, checkpoint);
        progress_.done();
        // The shear's block means, as written to /results (by this run or by the one it resumes).
        const auto sheared = [&](const char* name) { return file_->readDoubles(std::string("/results/") + name).values.at(0); };
        const double pressure = sheared("pressure"), shearStress = sheared("sigma_xy");
        std::cout << "relaxed after the shear (" << std::setprecision(3) << r.time << " s"
                  << (r.converged ? "" : ", not converged") << (r.unjammed ? ", unjammed" : "") << "): P "
                  << std::setprecision(4) << pressure << " -> " << r.pressure << " Pa, sigma_xy " << shearStress << " -> "
                  << r.shearStress << " Pa, sigma_xy_relaxed/sigma_xy_sheared = " << r.shearStress / shearStress
                  << "  Z = " << r.coordination << "\n";
        writeRelaxed(*file_, r);
    }

    /// Runs the linear-response scans the scene asks for, from the sheared state before the long
    /// run, and puts the largest linear force into `measured` where the scene gives none. A force
    /// the scene does give is checked against the range, and flagged if it lies outside it.
    void chooseForces(core::Simulation<Law>& sim, core::Index steps, core::Index every, ShearMdConfig& measured)
    {
        using namespace core;
        if (config_.scanForces.empty() && config_.isfScanForces.empty()) return;
        const double diameter = 2.0 * config_.packing.largeRadius;
        ScanSpec spec;
        ShearMdConfig scanLag = config_;
        if (config_.scanLag > 0.0) scanLag.maxLag = config_.scanLag;
        spec.lags = correlatorLags(scanLag, steps, every, sim.timeStep());
        spec.every = every;
        spec.realisations = config_.scanRealisations;
        spec.seed = config_.chargeSeed + 2000003;
        spec.forceScale = preparedPressure_ && *preparedPressure_ > 0.0 ? *preparedPressure_ * diameter * diameter : 1.0;
        const auto settle = [&](const observe::LinearRange& range, const char* key, double given, double& target) {
            if (given == 0.0) {
                target = range.largestForce;
                std::cout << "  " << key << " = " << std::setprecision(4) << target << " N (largest linear force)\n";
            } else if (given > range.largestForce * (1.0 + 1e-12)) {
                std::cout << "  WARNING: " << key << " = " << given << " N lies outside the linear range (largest linear "
                          << "force " << range.largestForce << " N): its results are flagged in /results/linear_response\n";
            }
            const double inRange = target <= range.largestForce * (1.0 + 1e-12) ? 1.0 : 0.0;
            writeResult(*file_, std::string("linear_response/") + spec.name + "_force_used", target, 0.0, "N",
                        std::string("force of the long run (") + key + ")");
            writeResult(*file_, std::string("linear_response/") + spec.name + "_force_in_range", inRange, 0.0, "1",
                        "1 if the force of the long run lies inside the linear range");
        };
        if (!config_.scanForces.empty()) {
            spec.name = "mobility";
            spec.forces = forceList("measure.scan-forces", config_.scanForces);
            const auto range = linearResponseScan(sim, law_, spec, *file_);
            // The ISF route needs an unperturbed main run: then the mobility is measured by the
            // switch-on protocol; otherwise by the paper's permanent force.
            if (config_.measuresIsf() || config_.switchOnForce > 0.0)
                settle(range, "measure.switch-on-force", config_.switchOnForce, measured.switchOnForce);
            else
                settle(range, "measure.probe-force", config_.probeForce, measured.probeForce);
        }
        if (!config_.isfScanForces.empty()) {
            spec.name = "isf";
            spec.forces = forceList("measure.isf-scan-forces", config_.isfScanForces);
            spec.wavenumber = observe::commensurateWavenumber(isfMode(config_, sim), sim.box().length().z());
            const auto range = linearResponseScan(sim, law_, spec, *file_);
            settle(range, "measure.isf-force", config_.isfForce, measured.isfForce);
        }
    }

    /// One row of the error-against-run-time table: the Einstein estimates on a prefix of the run.
    struct Prefix {
        double fraction, time, wall, strain;
        core::observe::EinsteinEstimate einstein;
    };
    static constexpr int kPrefixColumns = 10;

    /// The rows of the table so far, for the checkpoint (wall times are those of the killed run).
    void savePrefixes(core::io::H5File& file) const
    {
        Eigen::MatrixXd rows(static_cast<core::Index>(prefixes_.size()), kPrefixColumns);
        for (std::size_t k = 0; k < prefixes_.size(); ++k) {
            const Prefix& p = prefixes_[k];
            const auto& e = p.einstein;
            rows.row(static_cast<core::Index>(k)) << p.fraction, p.time, p.wall, p.strain, e.diffusion, e.diffusionError,
                e.mobility, e.mobilityError, e.temperature, e.temperatureError;
        }
        core::io::H5StateArchive(file, "/measurements").put("prefixes", rows);
    }

    void loadPrefixes(const core::io::H5File& file)
    {
        const Eigen::MatrixXd rows = core::io::H5StateArchive(file, "/measurements").get("prefixes");
        prefixes_.clear();
        for (core::Index k = 0; k < rows.rows(); ++k) {
            Prefix p{rows(k, 0), rows(k, 1), rows(k, 2), rows(k, 3), {}};
            p.einstein.diffusion = rows(k, 4);
            p.einstein.diffusionError = rows(k, 5);
            p.einstein.mobility = rows(k, 6);
            p.einstein.mobilityError = rows(k, 7);
            p.einstein.temperature = rows(k, 8);
            p.einstein.temperatureError = rows(k, 9);
            prefixes_.push_back(p);
        }
    }

    /// At 1/16, 1/8, 1/4, 3/8, 1/2, 3/4 and 1 of the run, keeps the Einstein estimates of the data so far (the shear
    /// stress is re-estimated from its series at the end).
    /// s and steps count from the start of the measurement; the prefix's time from measureStart.
    void recordPrefix(core::Index s, core::Index steps, core::Index every, core::Simulation<Law>& sim,
                      const FdrMeasurements<Law>& fdr, std::chrono::steady_clock::time_point start, double measureStart)
    {
        // Observations come every `every` steps: a prefix is taken at the last one before its end.
        const double fraction = static_cast<double>(s + every) / static_cast<double>(steps);
        if (prefixes_.size() >= kPrefixCount || fraction <= kPrefixFractions[prefixes_.size()]) return;
        Prefix row{kPrefixFractions[prefixes_.size()], sim.time() - measureStart,
                   wallBefore_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                   sim.box().strain(), {}};
        const double nan = std::numeric_limits<double>::quiet_NaN();
        row.einstein = {nan, nan, nan, nan, nan, nan, nan, nan};
        if (fdr.einstein()) {
            try {
                row.einstein = fdr.estimateSoFar();
                // Only block errors are comparable across prefixes: before two blocks are complete
                // the error is the fit's lower bound, and is left out of the table.
                if (row.einstein.blocks < 2)
                    row.einstein.diffusionError = row.einstein.mobilityError = row.einstein.temperatureError = nan;
            } catch (const core::InputError&) {
                // The run is still shorter than the fit window: no estimate yet (NaN in the table).
            }
        }
        prefixes_.push_back(row);
    }

    /// The estimate and its standard error as functions of run time (the user's "error against run
    /// time"): printed as a table with the slope of log(error) against log(time), ≈ −½ once the
    /// run is long enough for the errors to be statistical; written to /results/error_vs_time.
    void errorAgainstRunTime(core::io::Series& shearStress)
    {
        using namespace core;
        if (prefixes_.empty()) return;
        const std::vector<double> stress = shearStress.values();
        const std::size_t n = prefixes_.size();
        std::vector<double> fraction(n), time(n), wall(n), strain(n), sxy(n), sxyErr(n), d(n), dErr(n), chi(n), chiErr(n),
            teff(n), teffErr(n);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t k = 0; k < n; ++k) {
            const Prefix& p = prefixes_[k];
            fraction[k] = p.fraction;
            time[k] = p.time;
            wall[k] = p.wall;
            strain[k] = p.strain;
            d[k] = p.einstein.diffusion;
            dErr[k] = p.einstein.diffusionError;
            chi[k] = p.einstein.mobility;
            chiErr[k] = p.einstein.mobilityError;
            teff[k] = p.einstein.temperature;
            teffErr[k] = p.einstein.temperatureError;
        }
        // σ_xy's error on each prefix from 10 blocks (NaN below 20 samples).
        sxyErr = observe::prefixBlockErrors(stress, fraction, 10);
        for (std::size_t k = 0; k < n; ++k) {
            const auto count = static_cast<std::size_t>(std::llround(fraction[k] * static_cast<double>(stress.size())));
            sxy[k] = std::isfinite(sxyErr[k]) ? observe::estimateFromBlocks(std::span<const double>(stress.data(), count), 10).mean : nan;
        }
        const auto slope = [&](const std::vector<double>& err) { return observe::errorScaling(time, err).slope; };
        // The Einstein columns only when something was measured along z.
        const bool measured = std::any_of(d.begin(), d.end(), [](double v) { return std::isfinite(v); });
        std::cout << "error against run time (block errors on growing prefixes):\n"
                  << "  fraction   time [s]   strain   wall [s]   sigma_xy [Pa]"
                  << (measured ? "          D_z(all) [m^2/s]       T_eff(all) [J]" : "") << "\n";
        for (std::size_t k = 0; k < n; ++k) {
            std::cout << "  " << std::setw(8) << std::setprecision(4) << fraction[k] << std::setw(11) << std::setprecision(3)
                      << time[k] << std::setw(9) << strain[k] << std::setw(10) << wall[k] << "   " << std::setprecision(4)
                      << sxy[k] << " +- " << std::setprecision(2) << sxyErr[k];
            if (measured)
                std::cout << "   " << std::setprecision(4) << d[k] << " +- " << std::setprecision(2) << dErr[k] << "   "
                          << std::setprecision(4) << teff[k] << " +- " << std::setprecision(2) << teffErr[k];
            std::cout << "\n";
        }
        const auto withError = [&](const std::vector<double>& err) {
            const auto s = observe::errorScaling(time, err);
            std::ostringstream out;
            out << std::setprecision(3) << s.slope << " +- " << std::setprecision(2) << s.slopeError;
            return out.str();
        };
        std::cout << "  slope of log(error) vs log(time): sigma_xy " << withError(sxyErr);
        if (measured) std::cout << ", D_z " << withError(dErr) << ", chi_z " << withError(chiErr) << ", T_eff " << withError(teffErr);
        std::cout << " (-1/2 once the error is statistical; early prefixes hold the start-up transient)\n";
        const io::Shape shape{static_cast<Index>(n)};
        const auto put = [&](const char* name, const std::vector<double>& v, const char* unit, const char* what) {
            file_->writeDataset(std::string("/results/error_vs_time/") + name, std::span<const double>(v), shape, unit, what);
        };
        put("fraction", fraction, "1", "fraction of the run");
        put("time", time, "s", "simulated time at the end of the prefix");
        put("wall_time", wall, "s", "wall-clock time of the prefix");
        put("strain", strain, "1", "cumulative strain at the end of the prefix");
        put("sigma_xy", sxy, "Pa", "contact shear stress on the prefix");
        put("sigma_xy_err", sxyErr, "Pa", "its standard error from 10 blocks");
        put("D_z", d, "m2 s-1", "D_z of all particles on the prefix");
        put("D_z_err", dErr, "m2 s-1", "its standard error");
        put("chi_z", chi, "s kg-1", "chi_z of all particles on the prefix");
        put("chi_z_err", chiErr, "s kg-1", "its standard error");
        put("T_eff", teff, "J", "T_eff of all particles on the prefix");
        put("T_eff_err", teffErr, "J", "its standard error");
        const std::vector<double> slopes{slope(sxyErr), slope(dErr), slope(chiErr), slope(teffErr)};
        file_->writeDataset("/results/error_vs_time/log_slopes", std::span<const double>(slopes), io::Shape{4}, "1",
                            "d log(error)/d log(time) of sigma_xy, D_z, chi_z, T_eff");
    }

    /// Quenches a copy of the state at fixed strain to the minimum of E below it (frictionless scenes
    /// only, checked by the configuration); the run itself is untouched. Recorded always, averaged
    /// only when `measuring` (after measure.discard-strain).
    void recordInherentStructure(const core::Simulation<Law>& sim, core::io::Series& series, bool measuring)
    {
        core::ParticleSystem copy = sim.particles();
        const core::contact::Hertz elastic{{config_.material.effectiveModulus(), 0.0}};
        const core::minimize::InherentStructure is = core::minimize::quenchToMinimum(elastic, copy, sim.box(), config_.skin);
        if (!is.converged) ++unconvergedQuenches_;
        series.append(sim.stepCount(), sim.time(), &is.energy);
        const core::Mat3 p = core::edwards::elasticPressureTensor(elastic, copy, sim.box(), config_.skin);
        const double pressure = p.trace() / 3.0, shearStress = -p(core::kFlowAxis, core::kGradientAxis);
        inherentPressure_->append(sim.stepCount(), sim.time(), &pressure);
        inherentShearStress_->append(sim.stepCount(), sim.time(), &shearStress);
        if (measuring) inherentBlocks_->add(is.energy);
    }

    void summarise(core::Simulation<Law>& sim, const std::vector<core::observe::BlockAverage>& blocks, double rate,
                   core::Index stepsRun, double wall)
    {
        using namespace core;
        const double diameter = 2.0 * config_.packing.largeRadius;
        const auto estimate = [&](int k) { return blocks[static_cast<std::size_t>(k)].estimate(); };
        const auto pressure = estimate(0);
        const double phi = observe::volumeFraction(sim.particles(), sim.box());
        const double inertial = pressure.mean > 0.0 ? rate * diameter * std::sqrt(config_.material.density / pressure.mean) : 0.0;
        const double contactTime = M_PI * sim.timeStep() * integrate::TimeStepRule::kCollectiveFactor /
                                   integrate::TimeStepRule::kTargetOmegaDt;
        std::cout << (rate > 0.0 ? "sheared" : "ran") << ": rate = " << std::setprecision(4) << rate << " 1/s to strain " << sim.box().strain()
                  << ", dt = " << sim.timeStep() << " s\n  phi       " << std::setprecision(5) << phi << "\n";
        for (int k = 0; k < ShearObservables::kCount; ++k) {
            const auto e = estimate(k);
            std::cout << "  " << std::left << std::setw(26) << ShearObservables::kNames[k] << std::right
                      << std::setprecision(5) << e.mean << " +- " << std::setprecision(2) << e.standardError << " "
                      << ShearObservables::kUnits[k] << "\n";
        }
        std::cout << "  sigma_xy/P = " << std::setprecision(4) << estimate(1).mean / pressure.mean
                  << "  P/E* = " << pressure.mean / config_.material.effectiveModulus()
                  << "  inertial number I = " << inertial << "  rate x contact time = " << rate * contactTime << "\n";
        if (stepsRun > 0)
            std::cout << "timing: " << std::setprecision(3) << wall << " s, "
                      << 1e9 * wall / (static_cast<double>(stepsRun) * static_cast<double>(sim.particles().size()))
                      << " ns per particle-step\n";
        writeResult(*file_, "pressure", pressure.mean, pressure.standardError, "Pa", "contact pressure");
        writeResult(*file_, "sigma_xy", estimate(1).mean, estimate(1).standardError, "Pa", "contact shear stress");
        writeResult(*file_, "energy", estimate(2).mean, estimate(2).standardError, "J", "elastic energy");
        if (inherentBlocks_) {
            const auto e = inherentBlocks_->estimate();
            std::cout << "  " << std::left << std::setw(26) << "inherent_energy" << std::right << std::setprecision(5) << e.mean
                      << " +- " << std::setprecision(2) << e.standardError << " J"
                      << (unconvergedQuenches_ ? "  [" + std::to_string(unconvergedQuenches_) + " quenches not converged]" : std::string()) << "\n";
            writeResult(*file_, "inherent_energy", e.mean, e.standardError, "J", "E of the inherent structures (minimum below each quenched state)");
            writeResult(*file_, "inherent_quenches_not_converged", static_cast<double>(unconvergedQuenches_), 0.0, "1",
                        "quenches that did not reach max|F| < 1e-9 <F_n> in 20000 FIRE steps (their E is still recorded)");
        }
        writeResult(*file_, "coordination", estimate(3).mean, estimate(3).standardError, "1", "Z, rattlers excluded");
        writeResult(*file_, "all/T_K", estimate(4).mean, estimate(4).standardError, "J", "kinetic temperature");
        writeResult(*file_, "large/T_K", estimate(5).mean, estimate(5).standardError, "J", "kinetic temperature");
        writeResult(*file_, "small/T_K", estimate(6).mean, estimate(6).standardError, "J", "kinetic temperature");
        // The block means behind each block error above (in ShearObservables order).
        const char* const blockNames[] = {"pressure", "sigma_xy", "energy", "coordination", "all/T_K", "large/T_K", "small/T_K"};
        for (std::size_t k = 0; k < std::size(blockNames); ++k) writeBlockCorrelation(blockNames[k], blocks[k]);
        // The steady state behind the averages: σ_xy, P and E of the first block against the rest.
        for (std::size_t k = 0; k < 3; ++k) writeFirstBlockDeviation(blockNames[k], ShearObservables::kUnits[k], blocks[k]);
        writeResult(*file_, "phi", phi, 0.0, "1", "volume fraction");
        writeResult(*file_, "shear_rate", rate, 0.0, "s-1", "shear rate");
        writeResult(*file_, "inertial_number", inertial, inertial * 0.5 * pressure.standardError / pressure.mean, "1",
                    "I = rate d_L sqrt(rho/P)");
    }

    /// /results/<name>_block_lag1: the lag-1 autocorrelation r1 of the block means behind
    /// <name>_err, with 1/sqrt(n) as its error (Bartlett, for independent blocks; |r1| well
    /// above it says the blocks are too short and the error too small), and /results/<name>_blocks = n
    /// (a count, so without _err, like the Einstein route's error_blocks).
    void writeBlockCorrelation(const std::string& name, const core::observe::BlockAverage& blocks)
    {
        const std::vector<double>& means = blocks.blockMeans();
        const double n = static_cast<double>(means.size());
        const double r1 = core::observe::lagOneAutocorrelation(means);
        const double error = std::isfinite(r1) ? 1.0 / std::sqrt(n) : std::numeric_limits<double>::quiet_NaN();
        const std::string what = std::isfinite(r1)
            ? "lag-1 autocorrelation of the block means behind " + name + "_err (0 for independent blocks)"
            : "lag-1 autocorrelation of the block means behind " + name + "_err: NaN, " +
                  (means.size() < 3 ? "fewer than 3 block means" : "the block means do not vary");
        const auto put = [&](const std::string& path, double v, const std::string& description) {
            file_->writeDataset("/results/" + path, std::span<const double>(&v, 1), {}, "1", description);
        };
        put(name + "_block_lag1", r1, what);
        put(name + "_block_lag1_err", error, "its standard error 1/sqrt(blocks) for independent blocks (Bartlett)");
        put(name + "_blocks", n, "number of block means behind " + name + "_err");
    }

    /// /results/<name>_first_block_deviation: the first block mean less the mean of the others, with
    /// its standard error for a stationary run; a start-up not over when the measurement begins
    /// (measure.discard-strain too short) makes it large and significant.
    void writeFirstBlockDeviation(const std::string& name, const std::string& unit, const core::observe::BlockAverage& blocks)
    {
        const auto d = core::observe::firstBlockDeviation(blocks.blockMeans());
        const auto put = [&](const std::string& path, double v, const std::string& description) {
            file_->writeDataset("/results/" + path, std::span<const double>(&v, 1), {}, unit, description);
        };
        put(name + "_first_block_deviation", d.mean,
            "first block mean behind " + name + " less the mean of the other " + std::to_string(std::max<core::Index>(d.blocks - 1, 0)) +
                " (NaN below 4 blocks): a stationarity check");
        put(name + "_first_block_deviation_err", d.standardError,
            "its standard error for a stationary run, sd(other blocks) sqrt(1 + 1/(n - 1)); the ratio is t with n - 2 dof");
    }

    const ShearMdConfig& config_;
    Law law_;
    std::optional<core::observe::BlockAverage> inherentBlocks_; ///< E of the inherent structures, when measured
    core::io::Series* inherentPressure_ = nullptr;               ///< their pressure and residual σ_xy
    core::io::Series* inherentShearStress_ = nullptr;
    core::Index unconvergedQuenches_ = 0;
    double tau_;
    ProgressLine progress_;
    std::optional<core::io::H5File> file_;
    std::optional<core::io::H5mdWriter> writer_;
    std::optional<core::SimulationState> start_;
    std::optional<double> preparedPressure_;
    static constexpr std::size_t kPrefixCount = 7;
    static constexpr double kPrefixFractions[kPrefixCount] = {0.0625, 0.125, 0.25, 0.375, 0.5, 0.75, 1.0};
    std::vector<Prefix> prefixes_;
    double shearStartTime_ = 0.0; ///< simulated time at which the shear stage began [s]
    double wallBefore_ = 0.0;     ///< wall time of the shear stage before a resume [s]
    /// When the last checkpoint was written (the start of the run before the first).
    std::chrono::steady_clock::time_point lastCheckpoint_ = std::chrono::steady_clock::now();
};

/// The whole run for one compiled contact law.
template <class Law>
int runShear(const ShearMdConfig& config, const Law& law)
{
    ShearRun<Law> run(config, law);
    return run.run();
}

} // namespace shear_md
