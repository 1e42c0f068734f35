// SPDX-License-Identifier: MIT
/// Checkpoints of a preparation: the cursor as checkpoint counters and back (a checkpoint taken
/// during a preparation, stage 0, holds the simulation state and these numbers, which together
/// continue it bit-identically), and the periodic checkpoint callback. Shared by every program
/// that prepares its own packing.
#pragma once

#include "core/io/checkpoint.hpp"
#include "core/prepare/packing.hpp"

#include <chrono>
#include <functional>
#include <map>
#include <string>

namespace core::prepare {

/// The cursor as counters, with "stage" = 0 (the preparation).
inline std::map<std::string, double> countersOf(const PreparationCursor& c)
{
    const PackingState& p = c.previous;
    return {{"stage", 0.0}, {"phase", c.phase}, {"start_length", c.startLength}, {"final_length", c.finalLength},
            {"elapsed", c.elapsed}, {"since_adapt", static_cast<double>(c.sinceAdapt)},
            {"relaxing", c.relaxing ? 1.0 : 0.0}, {"relax_start", c.relaxStart}, {"expansion_phi", c.expansionPhi},
            {"window_steps", static_cast<double>(c.windowSteps)}, {"window_done", static_cast<double>(c.windowDone)},
            {"previous_phi", p.phi}, {"previous_pressure", p.pressure}, {"previous_coordination", p.coordination},
            {"previous_rattlers", static_cast<double>(p.rattlers)}, {"previous_elastic_energy", p.elasticEnergy},
            {"previous_kinetic_energy", p.kineticEnergy}, {"previous_max_overlap", p.maxRelativeOverlap},
            {"previous_converged", p.converged ? 1.0 : 0.0}, {"previous_time", p.time}};
}

/// True when the counters are those of a checkpoint taken during a preparation.
inline bool inPreparation(const std::map<std::string, double>& counters)
{
    const auto stage = counters.find("stage");
    return stage != counters.end() && stage->second == 0.0;
}

/// The cursor written by countersOf. @throws std::out_of_range when a counter is missing
inline PreparationCursor cursorOf(const std::map<std::string, double>& m)
{
    PreparationCursor c;
    c.phase = static_cast<int>(m.at("phase"));
    c.startLength = m.at("start_length");
    c.finalLength = m.at("final_length");
    c.elapsed = m.at("elapsed");
    c.sinceAdapt = static_cast<Index>(m.at("since_adapt"));
    c.relaxing = m.at("relaxing") != 0.0;
    c.relaxStart = m.at("relax_start");
    c.expansionPhi = m.at("expansion_phi");
    c.windowSteps = static_cast<Index>(m.at("window_steps"));
    c.windowDone = static_cast<Index>(m.at("window_done"));
    PackingState& p = c.previous;
    p.phi = m.at("previous_phi");
    p.pressure = m.at("previous_pressure");
    p.coordination = m.at("previous_coordination");
    p.rattlers = static_cast<Index>(m.at("previous_rattlers"));
    p.elasticEnergy = m.at("previous_elastic_energy");
    p.kineticEnergy = m.at("previous_kinetic_energy");
    p.maxRelativeOverlap = m.at("previous_max_overlap");
    p.converged = m.at("previous_converged") != 0.0;
    p.time = m.at("previous_time");
    return c;
}

/// The checkpoint callback of a preparation: at most one checkpoint file every `interval` seconds
/// of wall time since `last` (which it updates; a program keeps one clock for all its stages),
/// each written after `flushOutput()` so that the output file can be reopened on resume. `stage`
/// is the counter "stage" it writes: 0 for a preparation, another for a program's own relaxation
/// stage that reuses the preparation's cursor (shear_md's relaxation after the shear: 2).
template <class Law>
PreparationCheckpoint periodicCheckpoint(const Simulation<Law>& sim, std::string path, double interval,
                                         std::chrono::steady_clock::time_point& last,
                                         std::function<void()> flushOutput, double stage = 0.0)
{
    return [&sim, path = std::move(path), interval, &last, flush = std::move(flushOutput), stage](const PreparationCursor& c) {
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() < interval) return;
        flush();
        std::map<std::string, double> counters = countersOf(c);
        counters["stage"] = stage;
        io::writeCheckpointFile(path, sim.state(), counters);
        last = std::chrono::steady_clock::now();
    };
}

} // namespace core::prepare
