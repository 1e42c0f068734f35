// SPDX-License-Identifier: MIT
/// LAMMPS `atom_style sphere` data files: parsing, validation, unit conversion and atomic writing.
#include "core/io/lammps_data.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace core::io {
namespace {

/// One non-blank line of the file: its 1-based number, whitespace-separated fields, and the text
/// after '#' (LAMMPS comments; "Atoms # sphere" carries the atom style there).
struct SourceLine {
    std::size_t number;
    std::vector<std::string> tokens;
    std::string comment;
};

struct AtomRecord {
    long long id;
    long long type;
    double diameter;
    double density;
    Vec3 position;
    Vec3i image;
    std::size_t line;
};

struct VelocityRecord {
    long long id;
    Vec3 velocity;
    Vec3 angularVelocity;
    std::size_t line;
};

/// Shortest decimal that reads back to `value` (for messages; the writer uses 17 digits).
std::string formatNumber(double value)
{
    std::array<char, 32> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (ec != std::errc()) return "?";
    return std::string(buffer.data(), end);
}

std::string trim(std::string_view text)
{
    const auto first = text.find_first_not_of(" \t\r\f\v");
    if (first == std::string_view::npos) return {};
    const auto last = text.find_last_not_of(" \t\r\f\v");
    return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> splitFields(std::string_view text)
{
    std::vector<std::string> fields;
    std::size_t pos = 0;
    while (true) {
        pos = text.find_first_not_of(" \t\r\f\v", pos);
        if (pos == std::string_view::npos) break;
        const std::size_t end = std::min(text.find_first_of(" \t\r\f\v", pos), text.size());
        fields.emplace_back(text.substr(pos, end - pos));
        pos = end;
    }
    return fields;
}

std::string joined(const std::vector<std::string>& tokens)
{
    std::string out;
    for (const auto& t : tokens) {
        if (!out.empty()) out += ' ';
        out += t;
    }
    return out;
}

/// A section keyword starts with a letter; every header and data line starts with a number.
bool isKeyword(const SourceLine& line)
{
    return std::isalpha(static_cast<unsigned char>(line.tokens.front().front())) != 0;
}

/// Parsing context: the file name for messages and the typed field readers.
class Parser {
public:
    explicit Parser(std::string path) : path_(std::move(path)) {}

    [[noreturn]] void fail(std::size_t line, const std::string& what) const
    {
        std::ostringstream msg;
        msg << "LAMMPS data file '" << path_ << "'";
        if (line > 0) msg << ", line " << line;
        msg << ": " << what;
        throw InputError(msg.str());
    }

    /// Field `field` (0-based) of `line` as a finite real; `column` names it in messages.
    double real(const SourceLine& line, std::size_t field, const char* column) const
    {
        const std::string& token = line.tokens[field];
        const char* first = token.data();
        const char* last = first + token.size();
        if (first != last && *first == '+') ++first;
        double value = 0.0;
        const auto [end, ec] = std::from_chars(first, last, value);
        if (ec == std::errc::result_out_of_range && end == last) {
            // Overflow becomes ±HUGE_VAL (rejected below); underflow keeps strtod's tiny value.
            value = std::strtod(token.c_str(), nullptr);
        } else if (ec != std::errc() || end != last) {
            fail(line.number, label(field, column) + " ('" + token +
                                  "') is not a number; a real number is required");
        }
        if (!std::isfinite(value)) {
            fail(line.number, label(field, column) + " ('" + token +
                                  "') is not finite; every number must be finite");
        }
        return value;
    }

    /// Field `field` of `line` as an integer in [lowest, highest].
    long long integer(const SourceLine& line, std::size_t field, const char* column,
                      long long lowest, long long highest) const
    {
        const std::string& token = line.tokens[field];
        const char* first = token.data();
        const char* last = first + token.size();
        if (first != last && *first == '+') ++first;
        long long value = 0;
        const auto [end, ec] = std::from_chars(first, last, value);
        if (ec != std::errc() || end != last) {
            fail(line.number, label(field, column) + " ('" + token +
                                  "') is not an integer; an integer is required");
        }
        if (value < lowest || value > highest) {
            fail(line.number, label(field, column) + " is " + token + "; it must lie in [" +
                                  std::to_string(lowest) + ", " + std::to_string(highest) + "]");
        }
        return value;
    }

private:
    static std::string label(std::size_t field, const char* column)
    {
        return "field " + std::to_string(field + 1) + " (" + column + ")";
    }

    std::string path_;
};

/// Header values; a missing required line is reported after the header ends.
struct Header {
    std::optional<long long> atoms;
    std::optional<long long> atomTypes;
    std::array<std::optional<std::array<double, 2>>, 3> bounds;
    std::array<std::size_t, 3> boundsLine{};
    std::array<double, 3> tilt{0.0, 0.0, 0.0};
    std::size_t tiltLine = 0;
};

Header parseHeader(const Parser& parser, const std::vector<SourceLine>& lines, std::size_t& pos)
{
    constexpr long long kMaxCount = std::numeric_limits<int>::max();
    constexpr std::array<const char*, 3> kLo{"xlo", "ylo", "zlo"};
    constexpr std::array<const char*, 3> kHi{"xhi", "yhi", "zhi"};
    Header header;
    for (; pos < lines.size() && !isKeyword(lines[pos]); ++pos) {
        const SourceLine& line = lines[pos];
        const auto& t = line.tokens;
        auto once = [&](bool alreadySet, const char* what) {
            if (alreadySet) parser.fail(line.number, std::string("second '") + what + "' line");
        };
        if (t.size() == 2 && t[1] == "atoms") {
            once(header.atoms.has_value(), "atoms");
            header.atoms = parser.integer(line, 0, "atom count", 1, kMaxCount);
            continue;
        }
        if (t.size() == 3 && t[1] == "atom" && t[2] == "types") {
            once(header.atomTypes.has_value(), "atom types");
            header.atomTypes = parser.integer(line, 0, "atom type count", 1, kMaxCount);
            continue;
        }
        bool matched = false;
        for (int a = 0; a < 3; ++a) {
            if (t.size() == 4 && t[2] == kLo[a] && t[3] == kHi[a]) {
                once(header.bounds[a].has_value(), kLo[a]);
                header.bounds[a] = std::array<double, 2>{parser.real(line, 0, kLo[a]),
                                                         parser.real(line, 1, kHi[a])};
                header.boundsLine[a] = line.number;
                matched = true;
            }
        }
        if (matched) continue;
        if (t.size() == 6 && t[3] == "xy" && t[4] == "xz" && t[5] == "yz") {
            once(header.tiltLine != 0, "xy xz yz");
            header.tilt = {parser.real(line, 0, "xy"), parser.real(line, 1, "xz"),
                           parser.real(line, 2, "yz")};
            header.tiltLine = line.number;
            continue;
        }
        parser.fail(line.number, "unsupported header line '" + joined(t) +
                                     "'; allowed: 'N atoms', 'N atom types', 'xlo xhi', "
                                     "'ylo yhi', 'zlo zhi', 'xy xz yz' (atom_style sphere)");
    }

    if (!header.atoms) parser.fail(0, "the header has no 'N atoms' line; it is required");
    if (!header.atomTypes) parser.fail(0, "the header has no 'N atom types' line; it is required");
    for (int a = 0; a < 3; ++a) {
        if (!header.bounds[a]) {
            parser.fail(0, std::string("the header has no '") + kLo[a] + " " + kHi[a] +
                               "' line; all three box bounds are required");
        }
        const auto [lo, hi] = *header.bounds[a];
        if (!(hi > lo)) {
            parser.fail(header.boundsLine[a], std::string("zero-sized box: ") + kLo[a] + " " +
                                                  kHi[a] + " = " + formatNumber(lo) + " " +
                                                  formatNumber(hi) + "; " + kHi[a] +
                                                  " must exceed " + kLo[a]);
        }
    }
    if (header.tilt[1] != 0.0 || header.tilt[2] != 0.0) {
        parser.fail(header.tiltLine, "tilt xz = " + formatNumber(header.tilt[1]) +
                                         ", yz = " + formatNumber(header.tilt[2]) +
                                         "; only an xy tilt is supported (xz = yz = 0)");
    }
    return header;
}

/// Takes exactly `count` data lines after the keyword at `pos`; fewer or more is an error.
std::vector<const SourceLine*> sectionRows(const Parser& parser,
                                           const std::vector<SourceLine>& lines, std::size_t& pos,
                                           const std::string& name, long long count)
{
    std::vector<const SourceLine*> rows;
    ++pos;
    while (static_cast<long long>(rows.size()) < count) {
        if (pos == lines.size() || isKeyword(lines[pos])) {
            const std::string where = pos == lines.size()
                                          ? std::string("at the end of the file")
                                          : "at '" + joined(lines[pos].tokens) + "'";
            parser.fail(pos == lines.size() ? 0 : lines[pos].number,
                        name + " section ends after " + std::to_string(rows.size()) + " lines " +
                            where + "; the header declares " + std::to_string(count) + " atoms");
        }
        rows.push_back(&lines[pos++]);
    }
    if (pos < lines.size() && !isKeyword(lines[pos])) {
        parser.fail(lines[pos].number, name + " section has more than " + std::to_string(count) +
                                           " lines; the header declares " + std::to_string(count) +
                                           " atoms");
    }
    return rows;
}

std::vector<AtomRecord> parseAtoms(const Parser& parser, const std::vector<const SourceLine*>& rows,
                                   long long atomTypes)
{
    constexpr long long kMaxId = std::numeric_limits<int>::max();
    // Image flags stay far from the int range: the wrap (±2 at most, see readLammpsData) and
    // the tilt's correction ix −= iy·shift (|shift| <= 2) must not overflow.
    constexpr long long kMaxImage = std::numeric_limits<int>::max() / 4;
    std::vector<AtomRecord> atoms;
    atoms.reserve(rows.size());
    for (const SourceLine* row : rows) {
        const SourceLine& line = *row;
        const std::size_t n = line.tokens.size();
        if (n != 7 && n != 10) {
            parser.fail(line.number, "Atoms line has " + std::to_string(n) +
                                         " fields; atom_style sphere needs 7 (id type diameter "
                                         "density x y z) or 10 (plus ix iy iz)");
        }
        AtomRecord a{};
        a.line = line.number;
        a.id = parser.integer(line, 0, "id", 1, kMaxId);
        a.type = parser.integer(line, 1, "type", 1, atomTypes);
        a.diameter = parser.real(line, 2, "diameter");
        if (a.diameter < 0.0) {
            parser.fail(line.number, "negative diameter " + line.tokens[2] + "; it must be > 0");
        }
        if (a.diameter == 0.0) {
            parser.fail(line.number,
                        "diameter 0 (a LAMMPS point particle); spheres need a diameter > 0");
        }
        a.density = parser.real(line, 3, "density");
        if (!(a.density > 0.0)) {
            parser.fail(line.number, "density " + line.tokens[3] + "; it must be > 0");
        }
        a.position = {parser.real(line, 4, "x"), parser.real(line, 5, "y"),
                      parser.real(line, 6, "z")};
        a.image = Vec3i::Zero();
        if (n == 10) {
            for (int k = 0; k < 3; ++k) {
                constexpr std::array<const char*, 3> kImage{"ix", "iy", "iz"};
                a.image[k] = static_cast<int>(parser.integer(line, 7 + static_cast<std::size_t>(k),
                                                             kImage[static_cast<std::size_t>(k)],
                                                             -kMaxImage, kMaxImage));
            }
        }
        atoms.push_back(a);
    }
    return atoms;
}

std::vector<VelocityRecord> parseVelocities(const Parser& parser,
                                            const std::vector<const SourceLine*>& rows)
{
    constexpr long long kMaxId = std::numeric_limits<int>::max();
    std::vector<VelocityRecord> velocities;
    velocities.reserve(rows.size());
    for (const SourceLine* row : rows) {
        const SourceLine& line = *row;
        if (line.tokens.size() != 7) {
            parser.fail(line.number, "Velocities line has " + std::to_string(line.tokens.size()) +
                                         " fields; atom_style sphere needs 7 "
                                         "(id vx vy vz wx wy wz)");
        }
        VelocityRecord v{};
        v.line = line.number;
        v.id = parser.integer(line, 0, "id", 1, kMaxId);
        v.velocity = {parser.real(line, 1, "vx"), parser.real(line, 2, "vy"),
                      parser.real(line, 3, "vz")};
        v.angularVelocity = {parser.real(line, 4, "wx"), parser.real(line, 5, "wy"),
                             parser.real(line, 6, "wz")};
        velocities.push_back(v);
    }
    return velocities;
}

template <class Record>
void sortAndRejectDuplicates(const Parser& parser, std::vector<Record>& records,
                             const std::string& section)
{
    std::stable_sort(records.begin(), records.end(),
                     [](const Record& a, const Record& b) { return a.id < b.id; });
    for (std::size_t i = 1; i < records.size(); ++i) {
        if (records[i].id == records[i - 1].id) {
            const std::size_t later = std::max(records[i].line, records[i - 1].line);
            const std::size_t earlier = std::min(records[i].line, records[i - 1].line);
            parser.fail(later, "duplicated atom id " + std::to_string(records[i].id) + " in " +
                                   section + " (first on line " + std::to_string(earlier) +
                                   "); ids must be unique");
        }
    }
}

std::vector<SourceLine> readLines(const std::string& path)
{
    std::ifstream in(path);
    if (!in) {
        const int error = errno;
        throw InputError("cannot open LAMMPS data file '" + path + "': " + std::strerror(error));
    }
    std::vector<SourceLine> lines;
    std::string text;
    std::size_t number = 0;
    while (std::getline(in, text)) {
        ++number;
        if (number == 1) continue; // LAMMPS always skips the title line
        std::string comment;
        if (const auto hash = text.find('#'); hash != std::string::npos) {
            comment = trim(std::string_view(text).substr(hash + 1));
            text.resize(hash);
        }
        std::vector<std::string> tokens = splitFields(text);
        if (tokens.empty()) continue;
        lines.push_back({number, std::move(tokens), std::move(comment)});
    }
    if (in.bad()) throw InputError("error while reading LAMMPS data file '" + path + "'");
    return lines;
}

} // namespace

UnitScale hertzReducedUnits(double largeDiameter, double density, double effectiveModulus,
                            double reducedKn)
{
    const std::array<std::pair<const char*, double>, 4> args{
        {{"largeDiameter", largeDiameter},
         {"density", density},
         {"effectiveModulus", effectiveModulus},
         {"reducedKn", reducedKn}}};
    for (const auto& [name, value] : args) {
        if (!(value > 0.0) || !std::isfinite(value)) {
            throw InputError(std::string("hertzReducedUnits: ") + name + " = " +
                             formatNumber(value) + "; it must be positive and finite");
        }
    }
    const double hertzPrefactor = 4.0 / 3.0 * effectiveModulus; // k_n [Pa]
    return {largeDiameter, density * largeDiameter * largeDiameter * largeDiameter,
            largeDiameter * std::sqrt(reducedKn * density / hertzPrefactor)};
}

LammpsData readLammpsData(const std::string& path, const UnitScale& units, double shearRate)
{
    const Parser parser(path);
    const auto positiveFinite = [](double x) { return x > 0.0 && std::isfinite(x); };
    if (!positiveFinite(units.length) || !positiveFinite(units.mass) ||
        !positiveFinite(units.time)) {
        parser.fail(0, "unit scale (length " + formatNumber(units.length) + " m, mass " +
                           formatNumber(units.mass) + " kg, time " + formatNumber(units.time) +
                           " s) must be positive and finite");
    }
    if (!std::isfinite(shearRate)) {
        parser.fail(0, "shear rate " + formatNumber(shearRate) + " 1/s must be finite");
    }

    const std::vector<SourceLine> lines = readLines(path);
    std::size_t pos = 0;
    const Header header = parseHeader(parser, lines, pos);
    const long long n = *header.atoms;

    std::optional<std::vector<AtomRecord>> atoms;
    std::optional<std::vector<VelocityRecord>> velocities;
    while (pos < lines.size()) {
        const SourceLine& keyword = lines[pos];
        const std::string name = joined(keyword.tokens);
        if (name == "Atoms") {
            if (atoms) parser.fail(keyword.number, "second Atoms section");
            if (!keyword.comment.empty() && keyword.comment != "sphere") {
                parser.fail(keyword.number, "Atoms section is for atom_style '" + keyword.comment +
                                                "'; only atom_style sphere is supported");
            }
            atoms = parseAtoms(parser, sectionRows(parser, lines, pos, name, n), *header.atomTypes);
        } else if (name == "Velocities") {
            if (velocities) parser.fail(keyword.number, "second Velocities section");
            velocities = parseVelocities(parser, sectionRows(parser, lines, pos, name, n));
        } else {
            parser.fail(keyword.number, "unknown section '" + name +
                                            "'; supported sections: Atoms, Velocities "
                                            "(write_data ... nocoeff omits the others)");
        }
    }
    if (!atoms) parser.fail(0, "no Atoms section; it is required");
    sortAndRejectDuplicates(parser, *atoms, "Atoms");
    if (velocities) {
        sortAndRejectDuplicates(parser, *velocities, "Velocities");
        // Both lists hold n unique ids in ascending order, so they agree up to the first
        // mismatch; there the smaller id is the one that is missing from the other list.
        for (std::size_t i = 0; i < velocities->size(); ++i) {
            const VelocityRecord& v = (*velocities)[i];
            const AtomRecord& a = (*atoms)[i];
            if (v.id < a.id) {
                parser.fail(v.line, "atom id " + std::to_string(v.id) +
                                        " appears in Velocities but not in Atoms; both sections "
                                        "must list the same ids");
            }
            if (a.id < v.id) {
                parser.fail(a.line, "atom id " + std::to_string(a.id) +
                                        " has no Velocities line; both sections must list the "
                                        "same ids");
            }
        }
    }

    // Species from the diameter: at most two distinct values, the larger is kLarge.
    std::vector<double> diameters;
    for (const auto& a : *atoms) diameters.push_back(a.diameter);
    std::sort(diameters.begin(), diameters.end());
    diameters.erase(std::unique(diameters.begin(), diameters.end()), diameters.end());
    if (diameters.size() > 2) {
        std::string list;
        for (double d : diameters) list += (list.empty() ? "" : ", ") + formatNumber(d);
        parser.fail(0, std::to_string(diameters.size()) + " distinct diameters (" + list +
                           "); a bidisperse packing allows at most 2");
    }
    const double largeDiameter = diameters.back();

    // Box: origin moved to (xlo, ylo, zlo); the xy tilt is the Lees–Edwards offset at
    // strain xy/L_y (the image of the cell above sits at +xy in x in both conventions).
    Vec3 lower;
    Vec3 lengthReduced;
    constexpr std::array<const char*, 3> kAxis{"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        lower[a] = (*header.bounds[a])[0];
        lengthReduced[a] = (*header.bounds[a])[1] - (*header.bounds[a])[0];
        const double si = lengthReduced[a] * units.length;
        if (!std::isfinite(lengthReduced[a]) || !(si > 0.0) || !std::isfinite(si)) {
            parser.fail(header.boundsLine[a], std::string("box length along ") + kAxis[a] + " = " +
                                                  formatNumber(lengthReduced[a]) + " is " + formatNumber(si) +
                                                  " m; it must be finite and > 0 in SI units too");
        }
    }
    const double tiltXy = header.tilt[0];
    // write_data keeps |xy| <= L_x/2 (a flipped box); L_x bounds the image corrections below.
    if (!(std::abs(tiltXy) <= lengthReduced.x()) || !std::isfinite(tiltXy / lengthReduced.y())) {
        parser.fail(header.tiltLine, "tilt xy = " + formatNumber(tiltXy) + " with L_x = " +
                                         formatNumber(lengthReduced.x()) + ", L_y = " +
                                         formatNumber(lengthReduced.y()) +
                                         "; allowed: |xy| <= L_x and a finite strain xy/L_y");
    }
    // Periodic coordinates may lie outside the box (read_data remaps them), but not by more than
    // one box length, which keeps the wrap to a few images.
    for (const AtomRecord& a : *atoms) {
        for (int k = 0; k < 3; ++k) {
            const double fromLower = a.position[k] - lower[k];
            if (!(fromLower >= -lengthReduced[k] && fromLower < 2.0 * lengthReduced[k])) {
                parser.fail(a.line, std::string("atom ") + std::to_string(a.id) + ": " + kAxis[k] + " = " +
                                        formatNumber(a.position[k]) +
                                        " lies more than one box length outside the box; allowed: [" +
                                        formatNumber(lower[k] - lengthReduced[k]) + ", " +
                                        formatNumber(lower[k] + 2.0 * lengthReduced[k]) + ")");
            }
        }
    }
    LammpsData data;
    data.box = Box(lengthReduced * units.length);
    data.box.setStrain(tiltXy / lengthReduced.y());
    data.shearRate = shearRate;
    // The brick offset is the tilt folded into [0, L_x): offset = xy + shift·L_x. LAMMPS's
    // unwrapped x is x + ix L_x + iy xy, ours x + ix L_x + iy offset, so ix loses iy·shift.
    const double tiltSi = tiltXy * units.length;
    const int offsetShift =
        static_cast<int>(std::nearbyint((data.box.offset() - tiltSi) / data.box.length().x()));

    const Index count = static_cast<Index>(n);
    ParticleSystem& ps = data.particles;
    ps = ParticleSystem(count);
    data.ids.resize(count);
    data.angularVelocity = Eigen::Matrix3Xd::Zero(3, count);
    const double velocityUnit = units.length / units.time;
    for (Index i = 0; i < count; ++i) {
        const AtomRecord& a = (*atoms)[static_cast<std::size_t>(i)];
        data.ids[i] = static_cast<int>(a.id);
        Vec3 r = (a.position - lower) * units.length;
        if (!r.allFinite()) {
            parser.fail(a.line, "atom " + std::to_string(a.id) +
                                    ": its position overflows in SI units (length unit " +
                                    formatNumber(units.length) + " m)");
        }
        const double yUnwrappedFromBottom = r.y();
        Vec3i image = a.image;
        data.box.wrap(r, image);
        image.x() -= a.image.y() * offsetShift;
        ps.position.col(i) = r;
        ps.image.col(i) = image;
        ps.radius[i] = 0.5 * a.diameter * units.length;
        ps.mass[i] =
            a.density * std::numbers::pi / 6.0 * a.diameter * a.diameter * a.diameter * units.mass;
        ps.inverseMass[i] = 1.0 / ps.mass[i];
        ps.species[i] = a.diameter == largeDiameter ? kLarge : kSmall;
        if (velocities) {
            const VelocityRecord& v = (*velocities)[static_cast<std::size_t>(i)];
            // Peculiar velocity relative to u = γ̇ (y − ylo) x̂ at the file's own y, so that a
            // position the wrap moved across a y face needs no velocity jump.
            Vec3 c = v.velocity * velocityUnit;
            c.x() -= shearRate * yUnwrappedFromBottom;
            ps.velocity.col(i) = c;
            data.angularVelocity.col(i) = v.angularVelocity / units.time;
        }
        // Each value was finite in the file's units; the unit scale may still over- or underflow.
        const bool finiteDynamics = ps.velocity.col(i).allFinite() && data.angularVelocity.col(i).allFinite();
        if (!(ps.radius[i] > 0.0) || !(ps.mass[i] > 0.0) || !std::isfinite(ps.mass[i]) ||
            !std::isfinite(ps.inverseMass[i]) || !finiteDynamics) {
            std::ostringstream what;
            what << "atom " << a.id << " in SI units: radius " << ps.radius[i] << " m, mass " << ps.mass[i]
                 << " kg, velocities " << (finiteDynamics ? "finite" : "not finite")
                 << "; the unit scale over- or underflows them, and every value must be finite (radius, mass > 0)";
            parser.fail(a.line, what.str());
        }
    }
    return data;
}

void writeLammpsData(const std::string& path, const Box& box, const ParticleSystem& particles,
                     const UnitScale& units, double shearRate,
                     const Eigen::Matrix3Xd* angularVelocity)
{
    const Index n = particles.size();
    auto fail = [&](const std::string& what) {
        throw InputError("writing LAMMPS data file '" + path + "': " + what);
    };
    if (!(units.length > 0.0 && units.mass > 0.0 && units.time > 0.0)) {
        fail("the unit scale must be positive");
    }
    if (particles.velocity.cols() != n || particles.image.cols() != n ||
        particles.radius.size() != n || particles.mass.size() != n ||
        particles.species.size() != n) {
        fail("particle arrays have inconsistent sizes (N = " + std::to_string(n) + ")");
    }
    if (angularVelocity != nullptr && angularVelocity->cols() != n) {
        fail("angular velocity has " + std::to_string(angularVelocity->cols()) +
             " columns; N = " + std::to_string(n) + " required");
    }
    const Eigen::Matrix3Xd* omega = angularVelocity;
    if (omega == nullptr && particles.hasRotation()) omega = &particles.angularVelocity;

    // Tilt: the offset folded into [−L_x/2, L_x/2), which LAMMPS accepts without `box tilt large`.
    const Vec3& length = box.length();
    double tiltXy = box.offset();
    int offsetShift = 0; // offset = tilt + offsetShift·L_x
    if (tiltXy >= 0.5 * length.x()) {
        tiltXy -= length.x();
        offsetShift = 1;
    }

    const std::string tmpPath = path + ".tmp";
    {
        std::ofstream out(tmpPath, std::ios::trunc);
        if (!out) {
            const int error = errno;
            fail("cannot create '" + tmpPath + "': " + std::strerror(error));
        }
        out << std::setprecision(17);
        out << "LAMMPS data file written by grantherm (atom_style sphere); 1 length = "
            << units.length << " m, 1 mass = " << units.mass << " kg, 1 time = " << units.time
            << " s\n\n";
        out << n << " atoms\n2 atom types\n\n";
        out << 0.0 << ' ' << length.x() / units.length << " xlo xhi\n";
        out << 0.0 << ' ' << length.y() / units.length << " ylo yhi\n";
        out << 0.0 << ' ' << length.z() / units.length << " zlo zhi\n";
        out << tiltXy / units.length << " 0 0 xy xz yz\n\n";

        // Positions stay in the brick [0, L)³: read_data remaps them into its triclinic cell and
        // updates the image flags, and our own reader reproduces them bit for bit.
        out << "Atoms # sphere\n\n";
        for (Index i = 0; i < n; ++i) {
            const double diameter = 2.0 * particles.radius[i] / units.length;
            const double density = particles.mass[i] / units.mass /
                                   (std::numbers::pi / 6.0 * diameter * diameter * diameter);
            const Vec3 r = particles.position.col(i) / units.length;
            const Vec3i image = particles.image.col(i);
            out << i + 1 << ' ' << (particles.species[i] == kLarge ? 1 : 2) << ' ' << diameter
                << ' ' << density << ' ' << r.x() << ' ' << r.y() << ' ' << r.z() << ' '
                << image.x() + image.y() * offsetShift << ' ' << image.y() << ' ' << image.z()
                << '\n';
        }

        // Lab-frame velocities v = c + γ̇ y x̂ with y measured from ylo = 0.
        const double velocityUnit = units.length / units.time;
        out << "\nVelocities\n\n";
        for (Index i = 0; i < n; ++i) {
            Vec3 v = particles.velocity.col(i);
            v.x() += shearRate * particles.position(1, i);
            v /= velocityUnit;
            const Vec3 w = omega != nullptr ? Vec3(omega->col(i) * units.time) : Vec3(Vec3::Zero());
            out << i + 1 << ' ' << v.x() << ' ' << v.y() << ' ' << v.z() << ' ' << w.x() << ' '
                << w.y() << ' ' << w.z() << '\n';
        }
        out.close();
        if (out.fail()) {
            std::remove(tmpPath.c_str());
            fail("write error on '" + tmpPath + "'");
        }
    }
    if (std::rename(tmpPath.c_str(), path.c_str()) != 0) {
        const int error = errno;
        std::remove(tmpPath.c_str());
        fail("cannot rename '" + tmpPath + "' to '" + path + "': " + std::strerror(error));
    }
}

} // namespace core::io
