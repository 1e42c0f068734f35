// SPDX-License-Identifier: MIT
/// Fuzzes core::edwards::parseSchedule (edwards_anneal --schedule, and compare's reading of
/// /parameters/schedule): the input is the schedule text. An accepted schedule must be one the
/// annealer can run: parents first, every segment at least one step, T* and T_aux positive and
/// finite at every step, and a step count that fits.
#include "fuzz_support.hpp"

#include "core/edwards/schedule.hpp"

#include <cmath>
#include <limits>
#include <set>

namespace {

void checkTemperature(double start, double end, double value, const char* what)
{
    fuzz::require(value > 0.0 && std::isfinite(value), what);
    fuzz::require(value >= std::min(start, end) * (1.0 - 1e-12) && value <= std::max(start, end) * (1.0 + 1e-12),
                  "a ramped temperature stays between its end values");
}

void checkAccepted(const core::edwards::AnnealingSchedule& schedule)
{
    fuzz::require(!schedule.paths.empty(), "a schedule has a path");
    fuzz::require(schedule.sampleEvery >= 1, "sample-every >= 1");
    std::set<std::string> seen;
    for (const core::edwards::PathSpec& p : schedule.paths) {
        fuzz::require(p.parent.empty() || seen.count(p.parent) == 1, "parents precede their children");
        fuzz::require(seen.insert(p.name).second, "path names are unique");
        fuzz::require(&schedule.path(p.name) == &p, "path() finds the path");
        fuzz::require(!p.segments.empty(), "a path has a segment");
        double total = 0.0;
        for (const core::edwards::Segment& s : p.segments) {
            fuzz::require(s.steps >= 1, "a segment has at least one step");
            total += static_cast<double>(s.steps);
            // The ends and a few steps inside, as the annealer evaluates them.
            for (const core::Index step : {core::Index{0}, core::Index{1}, s.steps / 3, s.steps / 2, s.steps - 1, s.steps}) {
                checkTemperature(s.tStarStart, s.tStarEnd, s.tStarAt(step), "T* is positive and finite at every step");
                checkTemperature(s.tAuxStart, s.tAuxEnd, s.tAuxAt(step), "T_aux is positive and finite at every step");
            }
        }
        fuzz::require(total < static_cast<double>(std::numeric_limits<core::Index>::max()), "the path's steps fit an Index");
        fuzz::require(p.totalSteps() >= 1, "totalSteps() is positive");
        (void)schedule.isLeaf(p.name);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        checkAccepted(core::edwards::parseSchedule(text, "fuzz.ini"));
    } catch (const core::InputError& e) {
        fuzz::requireMessage(e);
    }
    return 0;
}
