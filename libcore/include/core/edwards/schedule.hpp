// SPDX-License-Identifier: MIT
/// AnnealingSchedule: named paths of (T*, T_aux) segments forming a tree of branch points.
#pragma once

#include "core/types.hpp"

#include <string>
#include <vector>

namespace core::edwards {

/// How a ramped temperature moves between its end values over a segment.
enum class RampKind {
    Linear,    ///< x0 + (x1 − x0) s/S
    Geometric, ///< x0 (x1/x0)^{s/S}: equal time per decade, the natural choice over many decades
};

/// One segment with its end values resolved (held: start == end).
struct Segment {
    Index steps = 0;
    double tStarStart = 0.0, tStarEnd = 0.0; ///< T* [temperature unit]
    double tAuxStart = 0.0, tAuxEnd = 0.0;   ///< T_aux [temperature unit]
    RampKind kind = RampKind::Geometric;

    /// T* after `step` of `steps` steps of this segment (0 ≤ step ≤ steps).
    double tStarAt(Index step) const { return interpolate(tStarStart, tStarEnd, step); }
    double tAuxAt(Index step) const { return interpolate(tAuxStart, tAuxEnd, step); }
    bool holdsTAux() const { return tAuxStart == tAuxEnd; }

private:
    double interpolate(double from, double to, Index step) const;
};

/// A named path: it starts from the end state of `parent` (or from the prepared packing when
/// `parent` is empty) and runs its segments in order.
struct PathSpec {
    std::string name;
    std::string parent;      ///< "" for a root path
    std::uint64_t seed = 0;  ///< mixed with the run seed and the name into the path's noise seed
    std::vector<Segment> segments;

    Index totalSteps() const;
};

/// A validated schedule: paths ordered so that every parent precedes its children.
struct AnnealingSchedule {
    std::string text;               ///< the file as read (recorded in the output)
    std::string temperatureUnit = "particle-energy"; ///< "particle-energy" or a number in J
    Index sampleEvery = 100;        ///< steps between recorded samples
    std::vector<PathSpec> paths;

    /// True when no path names `name` as its parent.
    bool isLeaf(const std::string& name) const;
    const PathSpec& path(const std::string& name) const;
};

/// Parses a schedule (format in docs/edwards_anneal.md, `data/schedules/`): `[schedule]` keys, then one
/// `[path NAME]` section per path with `parent`, `seed` and one `segment = steps=N T_star=…
/// T_aux=… ramp=…` line per segment. A value `x` holds, `x->y` ramps, `->y` ramps from the
/// current value; an omitted temperature is held at its current value.
/// @param origin file name, for messages
/// @throws InputError naming the path and segment: a cycle, an unknown parent, a temperature
///         ≤ 0 or missing, a segment without steps, a path without segments, an unknown key
AnnealingSchedule parseSchedule(const std::string& text, const std::string& origin);

/// Reads and parses a schedule file. @throws InputError when it cannot be read or is invalid
AnnealingSchedule readSchedule(const std::string& path);

} // namespace core::edwards
