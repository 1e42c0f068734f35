// SPDX-License-Identifier: MIT
/// Schedule parsing and validation: every rejection names the file, the path and the segment.
#include "core/edwards/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace core::edwards {

double Segment::interpolate(double from, double to, Index step) const
{
    if (from == to || steps == 0) return from;
    const double s = static_cast<double>(step) / static_cast<double>(steps);
    if (step >= steps) return to; // exact end values, so a child starts where the parent ended
    if (kind == RampKind::Linear) return from + (to - from) * s;
    return from * std::pow(to / from, s);
}

Index PathSpec::totalSteps() const
{
    Index total = 0;
    for (const Segment& s : segments) total += s.steps;
    return total;
}

bool AnnealingSchedule::isLeaf(const std::string& name) const
{
    return std::none_of(paths.begin(), paths.end(), [&](const PathSpec& p) { return p.parent == name; });
}

const PathSpec& AnnealingSchedule::path(const std::string& name) const
{
    for (const PathSpec& p : paths)
        if (p.name == name) return p;
    throw InputError("schedule: no path named '" + name + "'");
}

namespace {

/// Most steps one path may take (segments summed), and most steps between samples: far beyond any
/// run (10^9 s at 10^6 steps/s), and small enough that counts of steps stay exact in a double and
/// sums over thousands of paths fit an Index.
constexpr double kMaxSteps = 1e15;
/// Seeds are read as doubles; the cast to uint64 is defined below 2^64.
constexpr double kSeedLimit = 18446744073709551616.0;

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

/// A temperature token before resolution: `x`, `x->y` or `->y`.
struct RampToken {
    std::optional<double> start;
    double end = 0.0;
    bool ramped = false;
};

/// One segment as written, before its values are resolved against the path's current state.
struct RawSegment {
    int line = 0;
    std::optional<Index> steps;
    std::optional<RampToken> tStar, tAux;
    RampKind kind = RampKind::Geometric;
};

struct RawPath {
    std::string name, parent;
    std::uint64_t seed = 0;
    int line = 0;
    std::vector<RawSegment> segments;
};

class Parser {
public:
    explicit Parser(std::string origin) : origin_(std::move(origin)) {}

    [[noreturn]] void fail(int line, const std::string& what) const
    {
        throw InputError("schedule '" + origin_ + "' line " + std::to_string(line) + ": " + what);
    }

    double number(const std::string& s, int line, const std::string& what) const
    {
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(s, &used);
        } catch (const std::exception&) {
            fail(line, what + " = '" + s + "' is not a number");
        }
        if (used != s.size() || !std::isfinite(v)) fail(line, what + " = '" + s + "' is not a finite number");
        return v;
    }

    RampToken ramp(const std::string& value, int line, const std::string& what) const
    {
        RampToken t;
        const auto arrow = value.find("->");
        if (arrow == std::string::npos) {
            t.start = t.end = number(value, line, what);
            return t;
        }
        t.ramped = true;
        if (arrow > 0) t.start = number(value.substr(0, arrow), line, what);
        t.end = number(value.substr(arrow + 2), line, what);
        return t;
    }

    RawSegment segment(const std::string& value, int line) const
    {
        RawSegment seg;
        seg.line = line;
        std::istringstream in(value);
        std::string token;
        while (in >> token) {
            const auto eq = token.find('=');
            if (eq == std::string::npos) fail(line, "segment token '" + token + "' is not key=value");
            const std::string key = token.substr(0, eq);
            const std::string v = token.substr(eq + 1);
            if (key == "steps") {
                const double s = number(v, line, "steps");
                if (s != std::floor(s)) fail(line, "steps = " + v + " is not an integer");
                if (!(std::abs(s) <= kMaxSteps)) fail(line, "steps = " + v + " is out of range; allowed: an integer in [1, 1e15]");
                seg.steps = static_cast<Index>(s);
            } else if (key == "T_star") {
                seg.tStar = ramp(v, line, "T_star");
            } else if (key == "T_aux") {
                seg.tAux = ramp(v, line, "T_aux");
            } else if (key == "ramp") {
                if (v == "linear") seg.kind = RampKind::Linear;
                else if (v == "geometric") seg.kind = RampKind::Geometric;
                else fail(line, "ramp = '" + v + "'; allowed: linear, geometric");
            } else {
                fail(line, "unknown segment key '" + key + "'; allowed: steps, T_star, T_aux, ramp");
            }
        }
        return seg;
    }

    std::string origin_;
};

} // namespace

AnnealingSchedule parseSchedule(const std::string& text, const std::string& origin)
{
    const Parser parser(origin);
    AnnealingSchedule schedule;
    schedule.text = text;
    std::vector<RawPath> raw;
    std::istringstream in(text);
    std::string lineText;
    int line = 0;
    bool inSchedule = false;
    while (std::getline(in, lineText)) {
        ++line;
        const auto hash = lineText.find_first_of("#;");
        const std::string s = trim(hash == std::string::npos ? lineText : lineText.substr(0, hash));
        if (s.empty()) continue;
        if (s.front() == '[') {
            if (s.back() != ']') parser.fail(line, "section header '" + s + "' has no closing ']'");
            const std::string header = trim(s.substr(1, s.size() - 2));
            inSchedule = header == "schedule";
            if (inSchedule) continue;
            if (header.rfind("path ", 0) != 0 || trim(header.substr(5)).empty())
                parser.fail(line, "section '[" + header + "]'; allowed: [schedule] or [path NAME]");
            RawPath p;
            p.name = trim(header.substr(5));
            p.line = line;
            for (const RawPath& q : raw)
                if (q.name == p.name) parser.fail(line, "path '" + p.name + "' is defined twice (also line " + std::to_string(q.line) + ")");
            raw.push_back(p);
            continue;
        }
        const auto eq = s.find('=');
        if (eq == std::string::npos) parser.fail(line, "'" + s + "' is not key = value");
        const std::string key = trim(s.substr(0, eq));
        const std::string value = trim(s.substr(eq + 1));
        if (inSchedule) {
            if (key == "temperature-unit") {
                if (value != "particle-energy" && !(parser.number(value, line, key) > 0.0))
                    parser.fail(line, "temperature-unit = " + value + "; allowed: particle-energy or an energy > 0 in J");
                schedule.temperatureUnit = value;
            } else if (key == "sample-every") {
                const double v = parser.number(value, line, key);
                if (!(v >= 1.0 && v <= kMaxSteps) || v != std::floor(v))
                    parser.fail(line, "sample-every = " + value + "; allowed: an integer in [1, 1e15]");
                schedule.sampleEvery = static_cast<Index>(v);
            } else {
                parser.fail(line, "unknown [schedule] key '" + key + "'; allowed: temperature-unit, sample-every");
            }
            continue;
        }
        if (raw.empty()) parser.fail(line, "'" + key + "' outside a [path NAME] or [schedule] section");
        RawPath& p = raw.back();
        if (key == "parent") p.parent = value;
        else if (key == "seed") {
            const double v = parser.number(value, line, "seed");
            if (v < 0.0 || v >= kSeedLimit || v != std::floor(v))
                parser.fail(line, "seed = " + value + "; allowed: an unsigned integer below 2^64");
            p.seed = static_cast<std::uint64_t>(v);
        } else if (key == "segment") {
            if (value.empty()) parser.fail(line, "path '" + p.name + "' segment " + std::to_string(p.segments.size() + 1) + " is empty");
            p.segments.push_back(parser.segment(value, line));
        } else {
            parser.fail(line, "unknown path key '" + key + "'; allowed: parent, seed, segment");
        }
    }
    if (raw.empty()) throw InputError("schedule '" + origin + "' defines no [path NAME]");

    // Parents must exist and the parent relation must be a forest (no cycles).
    std::map<std::string, const RawPath*> byName;
    for (const RawPath& p : raw) byName[p.name] = &p;
    // Every parent first: the cycle walk below follows parents of parents.
    for (const RawPath& p : raw) {
        if (!p.parent.empty() && !byName.count(p.parent))
            parser.fail(p.line, "path '" + p.name + "' has unknown parent '" + p.parent + "'");
    }
    for (const RawPath& p : raw) {
        std::set<std::string> seen{p.name};
        std::string chain = p.name;
        for (const RawPath* q = &p; !q->parent.empty(); q = byName.at(q->parent)) {
            chain += " -> " + q->parent;
            if (!seen.insert(q->parent).second) parser.fail(p.line, "paths form a cycle: " + chain);
        }
        if (p.segments.empty()) parser.fail(p.line, "path '" + p.name + "' has no segment");
    }

    // Order parents first (depth-first from the roots, in file order) and resolve the values.
    std::map<std::string, std::pair<double, double>> endOf; // (T*, T_aux) at the end of a path
    std::set<std::string> done;
    std::function<void(const RawPath&)> resolve = [&](const RawPath& p) {
        if (done.count(p.name)) return;
        if (!p.parent.empty()) resolve(*byName.at(p.parent));
        PathSpec spec{p.name, p.parent, p.seed, {}};
        std::optional<double> tStar, tAux;
        if (!p.parent.empty()) {
            tStar = endOf.at(p.parent).first;
            tAux = endOf.at(p.parent).second;
        }
        for (std::size_t k = 0; k < p.segments.size(); ++k) {
            const RawSegment& r = p.segments[k];
            const std::string where = "path '" + p.name + "' segment " + std::to_string(k + 1);
            if (!r.steps) parser.fail(r.line, where + " has no steps=N");
            if (*r.steps < 1) parser.fail(r.line, where + " is empty: steps = " + std::to_string(*r.steps) + "; allowed: >= 1");
            Segment seg;
            seg.steps = *r.steps;
            seg.kind = r.kind;
            const auto endpoints = [&](const std::optional<RampToken>& t, std::optional<double>& current, const char* name,
                                       double& start, double& end) {
                if (!t) {
                    if (!current) parser.fail(r.line, where + " needs " + name + " (a root path starts with no value)");
                    start = end = *current;
                } else {
                    if (!t->start && !current) parser.fail(r.line, where + ": " + name + "=->x needs a current value; give x0->x");
                    start = t->start ? *t->start : *current;
                    end = t->end;
                }
                if (!(start > 0.0) || !(end > 0.0))
                    parser.fail(r.line, where + ": " + name + " must be > 0 (got " + std::to_string(start) + " -> " + std::to_string(end) + ")");
                current = end;
            };
            endpoints(r.tStar, tStar, "T_star", seg.tStarStart, seg.tStarEnd);
            endpoints(r.tAux, tAux, "T_aux", seg.tAuxStart, seg.tAuxEnd);
            spec.segments.push_back(seg);
        }
        if (static_cast<double>(spec.totalSteps()) > kMaxSteps)
            parser.fail(p.line, "path '" + p.name + "' has " + std::to_string(spec.totalSteps()) + " steps; allowed: at most 1e15 in all");
        endOf[p.name] = {*tStar, *tAux};
        schedule.paths.push_back(std::move(spec));
        done.insert(p.name);
    };
    for (const RawPath& p : raw) resolve(p);
    return schedule;
}

AnnealingSchedule readSchedule(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw InputError("schedule file '" + path + "' cannot be read (missing or unreadable)");
    std::ostringstream text;
    text << in.rdbuf();
    return parseSchedule(text.str(), path);
}

} // namespace core::edwards
